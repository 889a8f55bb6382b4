#include "trustalloc/report/negotiation_report.hpp"

#include <fmt/format.h>

namespace trustalloc::report {
namespace {

std::string name_of(std::optional<AgentIndex> a, const std::vector<std::string>& ids) {
  if (!a) return "";
  return *a < ids.size() ? ids[*a] : "#" + std::to_string(*a);
}

}  // namespace

nlohmann::ordered_json transcript_json(const negotiation::Transcript& t,
                                       const std::vector<std::string>& ids) {
  nlohmann::ordered_json entries = nlohmann::ordered_json::array();
  for (const auto& e : t.entries) {
    entries.push_back({{"time", e.time},
                       {"round", e.round},
                       {"party", name_of(e.party, ids)},
                       {"event", negotiation::to_string(e.event)},
                       {"candidate", name_of(e.candidate, ids)},
                       {"detail", e.detail}});
  }
  nlohmann::ordered_json result = nullptr;
  if (t.result) {
    result = {{"assignee", name_of(t.result->assignee, ids)},
              {"agreed", t.result->agreed},
              {"rounds", t.result->rounds},
              {"reason", t.result->reason},
              {"conflict", name_of(t.result->conflict, ids)}};
  }
  return {{"task", t.task_id}, {"result", result}, {"transcript", entries}};
}

std::string transcript_text(const negotiation::Transcript& t, const std::vector<std::string>& ids) {
  std::string out;
  for (const auto& e : t.entries) {
    std::string what = negotiation::to_string(e.event);
    if (e.candidate) what += " → " + name_of(e.candidate, ids);
    out += fmt::format("  {:7.3f} s  round {:<2} {:<10} {:<22} {}\n", e.time, e.round,
                       name_of(e.party, ids), what, e.detail);
  }
  if (t.result) {
    out += fmt::format("result: task {} → {}, {} after {} round{}\n", t.task_id,
                       name_of(t.result->assignee, ids),
                       t.result->agreed ? "agreed" : "fallback (" + t.result->reason + ")",
                       t.result->rounds, t.result->rounds == 1 ? "" : "s");
  } else {
    out += "result: none\n";
  }
  return out;
}

}  // namespace trustalloc::report
