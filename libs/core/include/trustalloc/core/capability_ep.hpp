#pragma once
/// Expectation propagation for a capability posterior (docs/model.md, "Exploration"). The
/// one-pass update of CapabilityPosterior (assumed density filtering) decides once, with the
/// marginals of the moment, how much of a failure each dimension takes, and never revisits it:
/// a failure seen before the agent's other dimensions are known is blamed on all of them, and
/// stays so after later successes have shown which dimension it was. Here every failure keeps its
/// own factor per dimension, 1 − c_{k,i} σ_i(λ_i), c_{k,i} = Π_{j≠i} E[σ_j] under the posterior
/// without that failure (its cavity); after each outcome `sweeps` passes over the failures set
/// each c_{k,i} again from the current cavity. A success is exact (its likelihood factorises).
/// With `sweeps` 0 it is the one-pass update (up to rounding).
///
/// A `window` bounds what an outcome costs however long the agent works: only the latest
/// `window` failures are revisited, and an older one's factors are kept as they last were
/// (folded into the rest of the posterior, their tables freed). An old failure's c_{k,i} has
/// settled by then, since the cavity it is read from moves less with every outcome. Memory and
/// the cost of an outcome are O(window · dimensions · cells) instead of growing with the history.
///
/// Usage:
///   CapabilityEp ep(posterior, 256);            // the posterior's grid and prior
///   ep.observe(task, success, posterior, 2);    // learns and writes the marginals back

#include "trustalloc/core/capability_posterior.hpp"
#include "trustalloc/core/types.hpp"

#include <deque>
#include <vector>

namespace trustalloc {

class CapabilityEp {
 public:
  /// Starts from `prior`'s marginals; revisits the latest `window` failures (0: all of them).
  explicit CapabilityEp(const CapabilityPosterior& prior, int window = 0);

  /// The failures whose factors are still revisited.
  std::size_t revisited() const { return failures_.size(); }

  /// Learns one outcome and writes the refined marginals into `posterior` (the one this was
  /// made from, and only ever changed through this).
  void observe(const Vector& requirements, bool success, CapabilityPosterior& posterior,
               int sweeps);

 private:
  struct Failure {
    std::vector<Vector> sigma;     // per dimension: σ_i at each grid point
    std::vector<Vector> rest;      // and 1 − σ_i, without cancellation
    std::vector<Vector> log_site;  // per dimension: log(1 − c_i σ_i)
  };
  void refine(Failure& f);

  int dims_;
  std::size_t window_;            // 0: every failure is revisited
  std::vector<Vector> log_base_;  // per dimension: log prior + Σ log σ over the successes
                                  // + the frozen sites of the failures out of the window
  std::vector<Vector> log_post_;  // per dimension: log_base_ + Σ log_site (unnormalised)
  std::deque<Failure> failures_;  // the latest, revisited
};

}  // namespace trustalloc
