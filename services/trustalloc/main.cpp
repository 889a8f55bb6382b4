// trustalloc — the command line of the trust-based task allocator.
#include "commands.hpp"

#include "trustalloc/config/config_error.hpp"

#include <iostream>

int main(int argc, char** argv) {
  using namespace trustalloc::cli;
  CLI::App app{"trustalloc: trust-based task allocation for human–robot teams"};
  app.require_subcommand(1);
  const Action simulate = add_simulate(app);
  const Action converge = add_converge(app);
  const Action bench = add_bench(app);
  const Action team = add_team(app);
  const Action negotiate = add_negotiate(app);
  const Action security = add_security(app);
  const Action rogue = add_rogue(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kBadInput;
  }
  try {
    if (app.got_subcommand("simulate")) return simulate();
    if (app.got_subcommand("converge")) return converge();
    if (app.got_subcommand("bench")) return bench();
    if (app.got_subcommand("team")) return team();
    if (app.got_subcommand("negotiate")) return negotiate();
    if (app.got_subcommand("security")) return security();
    if (app.got_subcommand("rogue")) return rogue();
  } catch (const trustalloc::config::ConfigError& e) {
    std::cerr << "trustalloc: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "trustalloc: " << e.what() << "\n";
    return kFailure;
  }
  return kBadInput;
}
