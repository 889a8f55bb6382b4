#pragma once
/// The subcommands of `trustalloc`. Each registers its options on the app and returns the
/// action to run when it was chosen; actions return the process exit code.

#include <CLI/CLI.hpp>

#include <functional>

namespace trustalloc::cli {

/// Exit codes shared by every subcommand.
enum ExitCode : int { kOk = 0, kFailure = 1, kBadInput = 2 };

/// The work a subcommand does once its options are parsed.
using Action = std::function<int()>;

/// `trustalloc simulate`.
Action add_simulate(CLI::App& app);
/// `trustalloc converge`.
Action add_converge(CLI::App& app);
/// `trustalloc bench fit`.
Action add_bench(CLI::App& app);
/// `trustalloc bench e2e` (and its internal `bench pong`), registered under `bench`.
Action add_bench_e2e(CLI::App& bench);
/// `trustalloc bench scale`, registered under `bench`.
Action add_bench_scale(CLI::App& bench);
/// `trustalloc bench negotiation`, registered under `bench`.
Action add_bench_negotiation(CLI::App& bench);
/// `trustalloc bench soak`, registered under `bench`.
Action add_bench_soak(CLI::App& bench);
/// `trustalloc negotiate`.
Action add_negotiate(CLI::App& app);
/// `trustalloc team run` and `trustalloc team status`.
Action add_team(CLI::App& app);
/// `trustalloc security init` and `security revoke`.
Action add_security(CLI::App& app);
/// `trustalloc rogue`: a forger on a team's domain, for tests of DDS Security.
Action add_rogue(CLI::App& app);

}  // namespace trustalloc::cli
