// `trustalloc rogue`: the options of bench::run_rogue (libs/bench), a hostile participant on a
// team's domain for the tests of DDS Security (docs/security.md), and its report printed.
#include "cli_support.hpp"
#include "commands.hpp"

#include "trustalloc/bench/rogue.hpp"

#include <iostream>
#include <memory>

namespace trustalloc::cli {

Action add_rogue(CLI::App& app) {
  auto c = std::make_shared<BenchCommand<bench::RogueOptions>>();
  bench::RogueOptions* o = &c->bench;
  CLI::App* rogue = app.add_subcommand("rogue",
                                       "A hostile participant on a team's domain (for tests of DDS "
                                       "Security): tries to read the team and "
                                       "to publish forged tasks, assignments, coordinator status "
                                       "and outcomes in another agent's name, "
                                       "and reports what the middleware let it do");
  rogue->add_option("--scenario", o->scenario, "Team scenario file")
      ->required()
      ->check(CLI::ExistingFile);
  rogue->add_option("--as", o->as, "Join with this participant's credentials (an impostor)");
  rogue->add_flag("--no-credentials", o->no_credentials,
                  "Join without any credentials (an intruder)");
  rogue->add_option("--credentials", o->credentials,
                    "Credentials directory (default: the scenario's)");
  rogue->add_option("--victim", o->victim,
                    "Agent whose outcomes it forges (default: the first other agent)");
  rogue->add_option("--domain", o->domain, "DDS domain id")
      ->capture_default_str()
      ->check(CLI::Range(0, 232));
  rogue->add_option("--transport", o->transport, "default | udp")
      ->capture_default_str()
      ->check(CLI::IsMember({"default", "udp"}));
  rogue->add_option("--seconds", o->seconds, "How long it keeps trying")->capture_default_str();
  rogue->add_option("--first-task", o->first_task, "Task id of its first forged task")
      ->capture_default_str();
  rogue->add_flag("--json", c->json, "One line of JSON");
  return [c] {
    const nlohmann::json report = bench::run_rogue(c->bench);
    std::cout << (c->json ? report.dump() : report.dump(2)) << "\n";
    return kOk;
  };
}

}  // namespace trustalloc::cli
