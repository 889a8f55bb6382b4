#include "trustalloc/launch/fault_injection.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>

namespace trustalloc::launch {
namespace {

using Json = nlohmann::ordered_json;

const char* kind_name(FaultSpec::Kind k) {
  switch (k) {
    case FaultSpec::Kind::KillAgent:
      return "kill_agent";
    case FaultSpec::Kind::KillCoordinator:
      return "kill_coordinator";
    case FaultSpec::Kind::CutLink:
      return "cut_link";
  }
  return "?";
}

// Seconds after the end time of a fault in which a loss is still put down to it: the liveliness
// lease (2 s) and then some.
constexpr double kLossWindow = 5.0;

Json rounded(double v) {
  return std::round(v * 1e4) / 1e4;
}
Json maybe(const std::optional<double>& v) {
  return v ? rounded(*v) : Json(nullptr);
}

}  // namespace

double monotonic_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

FaultPlan::FaultPlan(const std::vector<FaultSpec>& faults, double zero, FaultActions actions)
    : actions_(std::move(actions)), zero_(zero) {
  for (const auto& f : faults) {
    FaultRecord r;
    r.spec = f;
    records_.push_back(r);
  }
}

void FaultPlan::tick(double now) {
  for (auto& r : records_) {
    const FaultSpec& f = r.spec;
    if (!r.injected_at && r.note.empty() && now >= zero_ + f.at) {
      const double at = monotonic_now();  // the signal or the cut, not the reaping after it
      switch (f.kind) {
        case FaultSpec::Kind::KillAgent:
          r.pid = actions_.kill_agent(f.target);
          if (r.pid < 0) r.note = "the agent was not running";
          break;
        case FaultSpec::Kind::KillCoordinator:
          r.pid = actions_.kill_coordinator();
          if (r.pid < 0) r.note = "the primary coordinator was not running";
          break;
        case FaultSpec::Kind::CutLink:
          r.host = actions_.host_of(f.target);
          if (static_cast<int>(cuts_per_host_.size()) <= r.host)
            cuts_per_host_.resize(r.host + 1, 0);
          if (cuts_per_host_[r.host]++ == 0) actions_.cut(r.host);
          break;
      }
      if (r.note.empty()) r.injected_at = at;
      continue;
    }
    if (!r.injected_at || r.ended_at) continue;
    if (f.kind == FaultSpec::Kind::KillAgent && f.restart_after &&
        now >= *r.injected_at + *f.restart_after) {
      r.ended_at = monotonic_now();
      actions_.restart_agent(f.target);
    } else if (f.kind == FaultSpec::Kind::CutLink && now >= *r.injected_at + f.duration) {
      r.ended_at = monotonic_now();
      if (--cuts_per_host_[r.host] == 0) actions_.restore(r.host);
    }
  }
}

void FaultPlan::finish() {
  // Nothing new now (no kill or restart while the team stops): cut links come back.
  for (auto& r : records_) {
    if (!r.injected_at) {
      if (r.note.empty()) r.note = "not injected: the run ended first";
      continue;
    }
    if (r.ended_at) continue;
    if (r.spec.kind == FaultSpec::Kind::CutLink) {
      if (--cuts_per_host_[r.host] == 0) actions_.restore(r.host);
      r.note = "the run ended before the link was due back";
    } else if (r.spec.kind == FaultSpec::Kind::KillAgent && r.spec.restart_after) {
      r.note = "the run ended before the restart";
    }
  }
}

std::vector<pid_t> FaultPlan::killed() const {
  std::vector<pid_t> pids;
  for (const auto& r : records_) {
    if (r.pid > 0) pids.push_back(r.pid);
  }
  return pids;
}

namespace {

// The coordinator's losses (summary "faults"), on the absolute clock; each is put down to one
// fault at most.
class Losses {
 public:
  struct Loss {
    std::string agent;
    double lost_at;
    const report::FaultSummary* entry;
    bool claimed = false;
  };
  Losses(const report::TeamSummary& summary, double zero)
      : started_(summary.started_at_monotonic_s), zero_(zero) {
    for (const auto& e : summary.faults) losses_.push_back({e.agent, started_ + e.lost_at_s, &e});
  }
  // The first unclaimed loss of `agent` in [from, to].
  const Loss* claim(const std::string& agent, double from, double to) {
    for (auto& l : losses_) {
      if (!l.claimed && l.agent == agent && l.lost_at >= from - 0.01 && l.lost_at <= to) {
        l.claimed = true;
        return &l;
      }
    }
    return nullptr;
  }
  // What the coordinator saw of a loss caused at `cause`.
  Json seen(const Loss* l, double cause) const {
    Json j = Json::object();
    j["declared_lost"] = l != nullptr;
    if (!l) return j;
    const report::FaultSummary& e = *l->entry;
    j["lost_at_s"] = rounded(l->lost_at - zero_);
    j["detected_after_s"] = rounded(l->lost_at - cause);
    j["reallocated"] = e.reallocated;
    j["reallocation_after_s"] =
        e.reallocation_after_s ? Json(*e.reallocation_after_s) : Json(nullptr);
    j["back_at_s"] = e.back_at_s ? rounded(started_ + *e.back_at_s - zero_) : Json(nullptr);
    return j;
  }

 private:
  double started_, zero_;
  std::vector<Loss> losses_;
};

// A coordinator kill: when the standby took over, from the summary's "failover".
void failover_effect(const report::TeamSummary& summary, double zero, double injected, Json& j) {
  if (!summary.failover) {
    j["failover_after_s"] = nullptr;
    j["note"] = "the summary records no failover: no standby took over";
    return;
  }
  const double started = summary.started_at_monotonic_s;
  const double over = started + summary.failover->took_over_at_s;
  const double lost = started + summary.failover->primary_lost_at_s;
  j["primary_lost_at_s"] = rounded(lost - zero);
  j["detected_after_s"] = rounded(lost - injected);
  j["took_over_at_s"] = rounded(over - zero);
  j["failover_after_s"] = rounded(over - injected);
}

// One fault as injected, with what the coordinator saw of it.
Json fault_effect(const FaultRecord& r, const report::TeamSummary& summary, double zero,
                  const std::vector<std::pair<std::string, int>>& placement, Losses& losses) {
  auto rel = [&](const std::optional<double>& t) {
    return t ? std::optional<double>(*t - zero) : std::nullopt;
  };
  const FaultSpec& f = r.spec;
  Json j = {{"kind", kind_name(f.kind)}, {"target", f.target}, {"at_s", f.at}};
  j["injected_at_s"] = maybe(rel(r.injected_at));
  if (!r.note.empty()) j["note"] = r.note;
  const double inf = std::numeric_limits<double>::infinity();
  switch (f.kind) {
    case FaultSpec::Kind::KillAgent: {
      j["restart_after_s"] = f.restart_after ? Json(*f.restart_after) : Json(nullptr);
      j["restarted_at_s"] = maybe(rel(r.ended_at));
      if (!r.injected_at) break;
      const auto* l =
          losses.claim(f.target, *r.injected_at, r.ended_at.value_or(inf) + kLossWindow);
      const Json seen = losses.seen(l, *r.injected_at);
      for (const auto& [k, v] : seen.items()) j[k] = v;
      break;
    }
    case FaultSpec::Kind::KillCoordinator:
      if (r.injected_at) failover_effect(summary, zero, *r.injected_at, j);
      break;
    case FaultSpec::Kind::CutLink: {
      j["for_s"] = f.duration;
      j["host"] = r.host;
      j["restored_at_s"] = maybe(rel(r.ended_at));
      if (!r.injected_at) break;
      Json saw = Json::object();
      for (const auto& [agent, host] : placement) {
        if (host != r.host) continue;
        const auto* l = losses.claim(agent, *r.injected_at, r.ended_at.value_or(inf) + kLossWindow);
        saw[agent] = losses.seen(l, *r.injected_at);
      }
      j["coordinator_saw"] = saw;
      break;
    }
  }
  return j;
}

}  // namespace

Json faults_injected(const FaultPlan& plan, const report::TeamSummary& summary,
                     const std::vector<std::pair<std::string, int>>& placement) {
  Losses losses(summary, plan.zero());
  // Losses are claimed in the order the faults happened.
  std::vector<const FaultRecord*> order;
  for (const auto& r : plan.records()) order.push_back(&r);
  std::stable_sort(order.begin(), order.end(), [](const FaultRecord* a, const FaultRecord* b) {
    const double inf = std::numeric_limits<double>::infinity();
    return a->injected_at.value_or(inf) < b->injected_at.value_or(inf);
  });
  std::map<const FaultRecord*, Json> out;
  for (const FaultRecord* r : order)
    out[r] = fault_effect(*r, summary, plan.zero(), placement, losses);
  Json list = Json::array();
  for (const auto& r : plan.records()) list.push_back(out[&r]);
  return list;
}

std::string faults_table(const Json& faults) {
  std::string s = fmt::format("{:<17} {:<12} {:>7} {:>9}  {}\n", "fault", "target", "at s",
                              "done at", "effect");
  auto num = [](const Json& j, const char* key) -> std::string {
    return j.contains(key) && j[key].is_number() ? fmt::format("{:.2f}", j[key].get<double>())
                                                 : "-";
  };
  for (const auto& f : faults) {
    std::string effect;
    const std::string kind = f.value("kind", "");
    if (kind == "kill_agent") {
      effect =
          f.value("declared_lost", false)
              ? fmt::format("lost after {} s, {} reallocated, restarted at {} s",
                            num(f, "detected_after_s"),
                            f.value("reallocated", Json::array()).size(), num(f, "restarted_at_s"))
              : fmt::format("not declared lost; restarted at {} s", num(f, "restarted_at_s"));
    } else if (kind == "kill_coordinator") {
      effect = fmt::format("standby took over after {} s", num(f, "failover_after_s"));
    } else {
      effect = fmt::format("host {} cut, restored at {} s;", f.value("host", -1),
                           num(f, "restored_at_s"));
      if (f.contains("coordinator_saw")) {
        for (const auto& [agent, saw] : f["coordinator_saw"].items()) {
          effect += saw.value("declared_lost", false)
                        ? fmt::format(" {} lost after {} s", agent, num(saw, "detected_after_s"))
                        : fmt::format(" {} not lost", agent);
        }
      }
    }
    if (f.contains("note")) effect += " (" + f["note"].get<std::string>() + ")";
    s += fmt::format("{:<17} {:<12} {:>7.2f} {:>9}  {}\n", kind, f.value("target", ""),
                     f.value("at_s", 0.0), num(f, "injected_at_s"), effect);
  }
  return s;
}

}  // namespace trustalloc::launch
