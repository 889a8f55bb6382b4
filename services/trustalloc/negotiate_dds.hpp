#pragma once
// The DDS transport of `trustalloc negotiate`: the mediator and every party on their own DDS
// participants in this process, on a private domain, in real time.

#include "trustalloc/core/negotiation_script.hpp"

namespace trustalloc::cli {

/// Runs `script` over DDS on `domain` and returns the mediator's transcript.
negotiation::Transcript run_script_over_dds(const negotiation::Script& script, int domain);

}  // namespace trustalloc::cli
