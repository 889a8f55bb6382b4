#include "trustalloc/bench/negotiation.hpp"

#include "trustalloc/bench/dds_negotiation.hpp"
#include "trustalloc/bench/percentile.hpp"

#include "trustalloc/config/negotiation_script_loader.hpp"
#include "trustalloc/dds/ping.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <thread>
#include <vector>

namespace trustalloc::bench {
namespace {

// What the interleaved runs measured (microseconds), warm-up left out.
struct NegotiationSamples {
  std::vector<double> rtt, total, per_round;
  std::vector<int> rounds;
};

NegotiationSamples sample(const NegotiationBenchOptions& o, const negotiation::Script& script) {
  dds::BusOptions ping_options;
  ping_options.domain = o.domain + 1;
  dds::PingEndpoint pong(dds::PingEndpoint::Role::Pong, ping_options);
  dds::PingEndpoint ping(dds::PingEndpoint::Role::Ping, ping_options);
  if (!ping.wait_matched(30)) throw std::runtime_error("the ping endpoints did not match");
  DdsNegotiation rig(script, o.domain);
  rig.set_late_grace(0.0);
  const int warmup = 20;
  NegotiationSamples s;
  for (int i = 0; i < o.samples + warmup; ++i) {
    const auto r = ping.measure(1, 2.0);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    const negotiation::Transcript t = rig.run(static_cast<std::uint64_t>(i + 1));
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    if (!t.result) throw std::runtime_error("a negotiation ended without a decision");
    if (i < warmup) continue;
    if (!r.empty()) s.rtt.push_back(r.front());
    double decided = 0;
    for (const auto& e : t.entries) {
      if (e.event == negotiation::Event::Agreement || e.event == negotiation::Event::Fallback)
        decided = e.time;
    }
    s.total.push_back(decided * 1e6);
    s.per_round.push_back(decided * 1e6 / std::max(1, t.result->rounds));
    s.rounds.push_back(t.result->rounds);
  }
  return s;
}

}  // namespace

nlohmann::ordered_json run_negotiation_bench(const NegotiationBenchOptions& o) {
  const negotiation::Script script = config::load_negotiation_script(o.script);
  const NegotiationSamples s = sample(o, script);
  const auto& rounds = s.rounds;
  nlohmann::ordered_json out;
  out["script"] = script.name;
  out["parties"] = script.agents.size();
  out["samples"] = s.total.size();
  out["rounds"] = rounds.empty() ? 0 : rounds.front();
  out["rounds_constant"] =
      std::all_of(rounds.begin(), rounds.end(), [&](int r) { return r == rounds.front(); });
  out["rtt_p50_us"] = percentile(s.rtt, 0.5);
  out["rtt_p99_us"] = percentile(s.rtt, 0.99);
  out["negotiation_p50_us"] = percentile(s.total, 0.5);
  out["negotiation_p99_us"] = percentile(s.total, 0.99);
  out["per_round_p50_us"] = percentile(s.per_round, 0.5);
  out["per_round_p99_us"] = percentile(s.per_round, 0.99);
  out["negotiation_over_rtt_p50"] =
      out["negotiation_p50_us"].get<double>() / out["rtt_p50_us"].get<double>();
  return out;
}

std::string negotiation_bench_text(const nlohmann::ordered_json& out) {
  std::string text = fmt::format(
      "negotiation '{}': {} parties, {} rounds (a round = one call out and a reply from "
      "every party back)\n",
      out["script"].get<std::string>(), out["parties"].get<std::size_t>(),
      out["rounds"].get<int>());
  text += fmt::format("raw round trip     p50 {:9.1f} µs   p99 {:9.1f} µs\n",
                      out["rtt_p50_us"].get<double>(), out["rtt_p99_us"].get<double>());
  text +=
      fmt::format("negotiation        p50 {:9.1f} µs   p99 {:9.1f} µs   ({:.1f}× the round trip)\n",
                  out["negotiation_p50_us"].get<double>(), out["negotiation_p99_us"].get<double>(),
                  out["negotiation_over_rtt_p50"].get<double>());
  text += fmt::format("per round          p50 {:9.1f} µs   p99 {:9.1f} µs\n",
                      out["per_round_p50_us"].get<double>(), out["per_round_p99_us"].get<double>());
  return text;
}

}  // namespace trustalloc::bench
