// `trustalloc bench soak`: the options of bench::run_soak (libs/bench) and the printing.
#include "cli_support.hpp"
#include "commands.hpp"

#include "trustalloc/bench/soak.hpp"

#include <memory>

namespace trustalloc::cli {

Action add_bench_soak(CLI::App& bench) {
  auto c = std::make_shared<BenchCommand<bench::SoakOptions>>();
  bench::SoakOptions* o = &c->bench;
  o->scenario = default_scenario("open-ended.yaml");
  o->source_dir = TRUSTALLOC_SOURCE_DIR;
  CLI::App* cmd = bench.add_subcommand(
      "soak",
      "An open-ended team (team up) fed by two sources at once, the Fast DDS task-source and the "
      "Cyclone DDS client, each at half the rate; every process's resident memory sampled: lost, "
      "duplicated, and memory growth from minute 5 to the end");
  cmd->add_option("--minutes", o->minutes, "How long the sources submit")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 10080.0));
  cmd->add_option("--rate", o->rate, "Tasks per second in all")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 1000.0));
  cmd->add_option("--scenario", o->scenario,
                  "An open-ended scenario declaring task-source and cyclone-client")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  cmd->add_option("--domain", o->domain, "DDS domain id")
      ->capture_default_str()
      ->check(CLI::Range(0, 232));
  cmd->add_option("--sample-seconds", o->sample_seconds, "Seconds between memory samples")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 3600.0));
  cmd->add_option("--client", o->client,
                  "A built trustalloc-client (default: build examples/cyclone_client)");
  cmd->add_option("--dir", o->dir, "Directory of the team and the logs (default: a temp one)");
  cmd->add_flag("--json", c->json, "Print one JSON object");
  return [c] {
    const nlohmann::ordered_json out = bench::run_soak(c->bench);
    print_result(out, c->json, [&] { return bench::soak_table(out); });
    const bool passed =
        out["tasks_lost"] == 0 && out["tasks_duplicated"] == 0 && !out["timed_out"].get<bool>();
    return passed ? static_cast<int>(kOk) : static_cast<int>(kFailure);
  };
}

}  // namespace trustalloc::cli
