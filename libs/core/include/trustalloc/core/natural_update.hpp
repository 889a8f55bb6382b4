#pragma once
/// The natural-trust belief update of [BTM] Algorithm 1: a person moves the bounds to the
/// requirement of each observed success or failure.

#include "trustalloc/core/types.hpp"

namespace trustalloc {

/// Smallest width a bound interval keeps; the reference code widens an interval that collapses.
inline constexpr double kMinNaturalWidth = 1e-3;

/// Applies Algorithm 1 to `belief` for one outcome of a task with `requirements`:
/// success: λ̄_i > u_i → u_i ← λ̄_i, else λ̄_i > ℓ_i → ℓ_i ← λ̄_i;
/// failure: λ̄_i < ℓ_i → ℓ_i ← λ̄_i, else λ̄_i < u_i → u_i ← λ̄_i.
/// An interval narrower than kMinNaturalWidth afterwards is widened symmetrically to it.
void natural_update(Bounds& belief, const Vector& requirements, bool success);

}  // namespace trustalloc
