// `trustalloc negotiate --script FILE [--transport core|dds|both] [--json]`: runs a scripted
// negotiation and checks its result against the script's expectation (with `both`: on each
// transport, and that the two transcripts are the same).
#include "commands.hpp"

#include "trustalloc/bench/dds_negotiation.hpp"
#include "trustalloc/config/negotiation_script_loader.hpp"
#include "trustalloc/report/negotiation_report.hpp"

#include <fmt/format.h>

#include <iostream>
#include <memory>

namespace trustalloc::cli {
namespace {

struct NegotiateOptions {
  std::string script;
  std::string transport = "core";
  int domain = 170;
  bool json = false;
};

int run_negotiate(const NegotiateOptions& o) {
  const negotiation::Script script = config::load_negotiation_script(o.script);
  const negotiation::Transcript t = o.transport == "core"
                                        ? negotiation::run_in_memory(script)
                                        : bench::run_script_over_dds(script, o.domain);
  auto diff = negotiation::differences(script, t);
  if (o.transport == "both") {
    // The same inputs give the same transcript over DDS as in memory.
    const negotiation::Transcript core = negotiation::run_in_memory(script);
    for (const auto& d : negotiation::differences(script, core)) diff.push_back("core: " + d);
    for (const auto& d : negotiation::transcript_differences(script, core, t))
      diff.push_back("transcripts differ (core | dds), " + d);
  }
  std::vector<std::string> ids;
  for (const auto& a : script.agents) ids.push_back(a.id);
  if (o.json) {
    auto j = report::transcript_json(t, ids);
    nlohmann::ordered_json out = {{"script", script.name},
                                  {"transport", o.transport},
                                  {"strategy", negotiation::to_string(script.settings.strategy)},
                                  {"pass", diff.empty()},
                                  {"differences", diff}};
    out["result"] = j["result"];
    out["transcript"] = j["transcript"];
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << fmt::format("negotiation '{}' — {} parties, strategy {}, transport {}\n",
                             script.name, script.agents.size(),
                             negotiation::to_string(script.settings.strategy), o.transport);
    std::cout << report::transcript_text(t, ids);
    if (diff.empty()) {
      std::cout << "as expected\n";
    } else {
      std::cout << "NOT as expected:\n";
      for (const auto& d : diff) std::cout << "  - " << d << "\n";
    }
  }
  return diff.empty() ? kOk : kFailure;
}

}  // namespace

Action add_negotiate(CLI::App& app) {
  auto o = std::make_shared<NegotiateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "negotiate", "Run a scripted negotiation and check its result (format: docs/negotiation.md)");
  cmd->add_option("--script", o->script, "Negotiation script YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option(
         "--transport", o->transport,
         "core: every party in memory on a virtual clock; dds: each party its own DDS participant; "
         "both: dds, and its transcript must be the same as core's")
      ->capture_default_str()
      ->check(CLI::IsMember({"core", "dds", "both"}));
  cmd->add_option("--domain", o->domain, "DDS domain id (dds transport)")
      ->capture_default_str()
      ->check(CLI::Range(0, 232));
  cmd->add_flag("--json", o->json, "Print one JSON object");
  return [o] { return run_negotiate(*o); };
}

}  // namespace trustalloc::cli
