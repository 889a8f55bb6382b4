// `trustalloc bench scale`: the options of bench::run_scale (libs/bench), the check of its
// domains, the progress line, the plot file and the printing.
#include "cli_support.hpp"
#include "commands.hpp"

#include "trustalloc/bench/scale.hpp"
#include "trustalloc/report/write_file.hpp"

#include <fmt/format.h>

#include <iostream>
#include <memory>

namespace trustalloc::cli {
namespace {

// The bench's options, --json and --plot.
struct ScaleCommand : BenchCommand<bench::ScaleOptions> {
  std::string plot;
};

int run_scale(const ScaleCommand& c) {
  const bench::ScaleOptions& o = c.bench;
  const int last_domain = bench::last_domain(o);
  if (last_domain > bench::kMaxDomain) {
    std::cerr << fmt::format(
        "trustalloc: --domain {} with {} sizes needs domains up to {}; the last is {}\n", o.domain,
        o.agents.size(), last_domain, bench::kMaxDomain);
    return kBadInput;
  }
  Progress progress("bench scale");
  bench::ScaleOptions options = o;
  options.progress = [&progress](int done, int total) { progress.update(done, total); };
  const nlohmann::ordered_json out = bench::run_scale(options);
  if (!c.plot.empty()) report::write_file(c.plot, bench::scale_plot_svg(out));
  print_result(out, c.json, [&] { return bench::scale_table(out); });
  return kOk;
}

}  // namespace

Action add_bench_scale(CLI::App& bench) {
  auto c = std::make_shared<ScaleCommand>();
  bench::ScaleOptions* o = &c->bench;
  CLI::App* cmd = bench.add_subcommand("scale",
                                       "Assembly time, idle CPU, lockstep and pipelined "
                                       "throughput, CPU per task and allocation latency "
                                       "of teams of growing size (20 % humans, 80 % robots of a "
                                       "few models), one team size at a time");
  cmd->add_option("--agents", o->agents, "Team sizes measured, a comma list, each 2..128")
      ->delimiter(',')
      ->capture_default_str()
      ->check(CLI::Range(2, 128));
  cmd->add_option("--tasks", o->tasks, "Tasks of the lockstep run, one at a time")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  cmd->add_option(
         "--pipelined-tasks", o->pipelined_tasks,
         "Tasks of the pipelined run (16 in flight), published at once; 0: no pipelined run")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--idle-seconds", o->idle_seconds,
                  "Seconds the assembled team is watched without a task")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 600.0));
  cmd->add_option("--negotiation", o->negotiation,
                  "on | off: negotiate disagreements (evidence strategy)")
      ->capture_default_str()
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_option("--beliefs", o->beliefs,
                  "replicated | published: the lockstep run's team.beliefs (the coordinator learns "
                  "the agents' beliefs itself, or waits for theirs)")
      ->capture_default_str()
      ->check(CLI::IsMember({"replicated", "published"}));
  cmd->add_option("--domain", o->domain, "First DDS domain id; each size uses two more")
      ->capture_default_str()
      ->check(CLI::Range(0, bench::kMaxDomain - 1));
  cmd->add_flag("--discovery-server", o->discovery_server,
                "Discover through a Fast DDS Discovery Server (one per team, "
                "fast-discovery-server) instead of multicast");
  cmd->add_flag("--json", c->json, "Print one JSON object");
  cmd->add_option("--plot", c->plot,
                  "Write CPU per task against team size (log–log) as SVG to this file");
  return [c] { return run_scale(*c); };
}

}  // namespace trustalloc::cli
