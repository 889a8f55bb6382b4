// `trustalloc bench e2e` and its internal `bench pong`: the options of bench::run_e2e and
// bench::run_pong (libs/bench), and the printing.
#include "cli_support.hpp"
#include "commands.hpp"

#include "trustalloc/bench/e2e.hpp"

#include <memory>

namespace trustalloc::cli {

Action add_bench_e2e(CLI::App& bench) {
  auto c = std::make_shared<BenchCommand<bench::E2eOptions>>();
  bench::E2eOptions* o = &c->bench;
  CLI::App* cmd = bench.add_subcommand(
      "e2e", "Raw DDS round trip, team allocation latency and throughput, in one run");
  cmd->add_option("--agents", o->agents, "Agents in the latency team")
      ->capture_default_str()
      ->check(CLI::Range(1, 128));
  cmd->add_option("--samples", o->samples, "Round trips and allocations measured")
      ->capture_default_str()
      ->check(CLI::Range(10, 1000000));
  cmd->add_option("--throughput-tasks", o->throughput_tasks, "Tasks in the throughput run")
      ->capture_default_str()
      ->check(CLI::Range(10, 100000));
  cmd->add_option("--domain", o->domain,
                  "First of three DDS domain ids used (four with --security)")
      ->capture_default_str()
      ->check(CLI::Range(0, 229));
  cmd->add_option("--transport", o->transport, "default | udp")
      ->capture_default_str()
      ->check(CLI::IsMember({"default", "udp"}));
  cmd->add_flag("--json", c->json, "Print one JSON object");
  cmd->add_flag(
      "--security", o->security,
      "Measure twice in this run: a plain team, then the same team with DDS Security (credentials "
      "made "
      "with `trustalloc security init` in the run's temporary directory), and report the ratios");
  auto p = std::make_shared<bench::PongOptions>();
  CLI::App* pong = bench.add_subcommand("pong", "The echoing end of the round-trip measurement");
  pong->group("");  // internal: started by `bench e2e`
  pong->add_option("--domain", p->domain, "DDS domain id");
  pong->add_option("--transport", p->transport, "default | udp");
  pong->add_option("--credentials", p->credentials, "Secured: the pair's credentials directory");
  return [c, p, cmd]() -> int {
    if (!cmd->parsed()) {
      bench::run_pong(*p);
      return kOk;
    }
    const nlohmann::ordered_json out = bench::run_e2e(c->bench);
    print_result(out, c->json, [&] { return bench::e2e_text(c->bench, out); });
    return kOk;
  };
}

}  // namespace trustalloc::cli
