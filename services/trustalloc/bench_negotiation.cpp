// `trustalloc bench negotiation`: what a negotiation costs over DDS, against a raw round trip on
// the same kind of path (participants in this process), interleaved one for one.
#include "cli_support.hpp"
#include "commands.hpp"
#include "negotiate_dds.hpp"

#include "trustalloc/config/negotiation_script_loader.hpp"
#include "trustalloc/dds/ping.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <thread>

namespace trustalloc::cli {
namespace {

struct BenchNegotiationOptions {
  std::string script;
  int samples = 200;
  int domain = 200;
  bool json = false;
};

int run_bench_negotiation(const BenchNegotiationOptions& o) {
  const negotiation::Script script = config::load_negotiation_script(o.script);
  dds::BusOptions ping_options;
  ping_options.domain = o.domain + 1;
  dds::PingEndpoint pong(dds::PingEndpoint::Role::Pong, ping_options);
  dds::PingEndpoint ping(dds::PingEndpoint::Role::Ping, ping_options);
  if (!ping.wait_matched(30)) throw std::runtime_error("the ping endpoints did not match");
  DdsNegotiation rig(script, o.domain);
  rig.set_late_grace(0.0);
  const int warmup = 20;
  std::vector<double> rtt, total, per_round;
  std::vector<int> rounds;
  for (int i = 0; i < o.samples + warmup; ++i) {
    const auto r = ping.measure(1, 2.0);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    const negotiation::Transcript t = rig.run(static_cast<std::uint64_t>(i + 1));
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    if (!t.result) throw std::runtime_error("a negotiation ended without a decision");
    if (i < warmup) continue;
    if (!r.empty()) rtt.push_back(r.front());
    double decided = 0;
    for (const auto& e : t.entries) {
      if (e.event == negotiation::Event::Agreement || e.event == negotiation::Event::Fallback)
        decided = e.time;
    }
    total.push_back(decided * 1e6);
    per_round.push_back(decided * 1e6 / std::max(1, t.result->rounds));
    rounds.push_back(t.result->rounds);
  }
  nlohmann::ordered_json out;
  out["script"] = script.name;
  out["parties"] = script.agents.size();
  out["samples"] = total.size();
  out["rounds"] = rounds.empty() ? 0 : rounds.front();
  out["rounds_constant"] =
      std::all_of(rounds.begin(), rounds.end(), [&](int r) { return r == rounds.front(); });
  out["rtt_p50_us"] = percentile(rtt, 0.5);
  out["rtt_p99_us"] = percentile(rtt, 0.99);
  out["negotiation_p50_us"] = percentile(total, 0.5);
  out["negotiation_p99_us"] = percentile(total, 0.99);
  out["per_round_p50_us"] = percentile(per_round, 0.5);
  out["per_round_p99_us"] = percentile(per_round, 0.99);
  out["negotiation_over_rtt_p50"] =
      out["negotiation_p50_us"].get<double>() / out["rtt_p50_us"].get<double>();
  if (o.json) {
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << fmt::format(
        "negotiation '{}': {} parties, {} rounds (a round = one call out and a reply from "
        "every party back)\n",
        script.name, script.agents.size(), out["rounds"].get<int>());
    std::cout << fmt::format("raw round trip     p50 {:9.1f} µs   p99 {:9.1f} µs\n",
                             out["rtt_p50_us"].get<double>(), out["rtt_p99_us"].get<double>());
    std::cout << fmt::format(
        "negotiation        p50 {:9.1f} µs   p99 {:9.1f} µs   ({:.1f}× the round trip)\n",
        out["negotiation_p50_us"].get<double>(), out["negotiation_p99_us"].get<double>(),
        out["negotiation_over_rtt_p50"].get<double>());
    std::cout << fmt::format("per round          p50 {:9.1f} µs   p99 {:9.1f} µs\n",
                             out["per_round_p50_us"].get<double>(),
                             out["per_round_p99_us"].get<double>());
  }
  return kOk;
}

}  // namespace

Action add_bench_negotiation(CLI::App& bench) {
  auto o = std::make_shared<BenchNegotiationOptions>();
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
  cmd->add_flag("--json", o->json, "Print one JSON object");
  return [o] { return run_bench_negotiation(*o); };
}

}  // namespace trustalloc::cli
