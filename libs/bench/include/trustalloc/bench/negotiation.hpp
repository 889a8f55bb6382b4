#pragma once
/// `trustalloc bench negotiation`: what a negotiation costs over DDS, against a raw round trip on
/// the same kind of path (participants in this process), interleaved one for one.

#include <nlohmann/json.hpp>

#include <string>

namespace trustalloc::bench {

/// What `bench negotiation` measures.
struct NegotiationBenchOptions {
  std::string script;  ///< a negotiation script without late, silent or crashing parties
  int samples = 200;   ///< negotiations (and round trips) measured, after 20 of warm-up
  int domain = 200;    ///< the negotiation's DDS domain; the round trips use the next one
};

/// Runs the bench: the script's name, parties and rounds, and the p50/p99 of the round trip,
/// the negotiation and a round, in microseconds. Throws when a negotiation ends undecided.
nlohmann::ordered_json run_negotiation_bench(const NegotiationBenchOptions& options);

/// The result as the text `bench negotiation` prints.
std::string negotiation_bench_text(const nlohmann::ordered_json& result);

}  // namespace trustalloc::bench
