// `trustalloc bench negotiation`: the options of bench::run_negotiation_bench (libs/bench) and
// the printing.
#include "cli_support.hpp"
#include "commands.hpp"

#include "trustalloc/bench/negotiation.hpp"

#include <memory>

namespace trustalloc::cli {

Action add_bench_negotiation(CLI::App& bench) {
  auto c = std::make_shared<BenchCommand<bench::NegotiationBenchOptions>>();
  bench::NegotiationBenchOptions* o = &c->bench;
  CLI::App* cmd = bench.add_subcommand(
      "negotiation",
      "What a scripted negotiation costs over DDS, against a raw round trip, in one run");
  cmd->add_option("--script", o->script, "Negotiation script (no late, silent or crashing parties)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--samples", o->samples, "Negotiations (and round trips) measured")
      ->capture_default_str()
      ->check(CLI::Range(5, 100000));
  cmd->add_option("--domain", o->domain, "First of two DDS domain ids used")
      ->capture_default_str()
      ->check(CLI::Range(0, 231));
  cmd->add_flag("--json", c->json, "Print one JSON object");
  return [c] {
    const nlohmann::ordered_json out = bench::run_negotiation_bench(c->bench);
    print_result(out, c->json, [&] { return bench::negotiation_bench_text(out); });
    return static_cast<int>(kOk);
  };
}

}  // namespace trustalloc::cli
