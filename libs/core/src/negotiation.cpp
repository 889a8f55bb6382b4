#include "trustalloc/core/negotiation.hpp"

#include "trustalloc/core/allocation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>

namespace trustalloc::negotiation {

const char* to_string(StrategyKind s) {
  return s == StrategyKind::Zeuthen ? "zeuthen" : "evidence";
}

const char* to_string(Event e) {
  switch (e) {
    case Event::Started:
      return "started";
    case Event::Proposal:
      return "proposal";
    case Event::Concession:
      return "concession";
    case Event::Reevaluation:
      return "reevaluation";
    case Event::Refusal:
      return "refusal";
    case Event::Missing:
      return "missing";
    case Event::Dropped:
      return "dropped";
    case Event::Late:
      return "late";
    case Event::Duplicate:
      return "duplicate";
    case Event::Malformed:
      return "malformed";
    case Event::Retraction:
      return "retraction";
    case Event::Agreement:
      return "agreement";
    case Event::Fallback:
      return "fallback";
    case Event::Override:
      return "override";
    case Event::Predicted:
      return "predicted";
  }
  return "?";
}

std::optional<Event> event_from(const std::string& name) {
  for (int e = 0; e <= static_cast<int>(Event::Predicted); ++e) {
    if (name == to_string(static_cast<Event>(e))) return static_cast<Event>(e);
  }
  return std::nullopt;
}

std::optional<std::size_t> Call::slot(AgentIndex candidate) const {
  const auto it = std::lower_bound(in_play.begin(), in_play.end(), candidate);
  if (it == in_play.end() || *it != candidate) return std::nullopt;
  return static_cast<std::size_t>(it - in_play.begin());
}

void NashProduct::add(double gain) {
  if (gain < 0) {
    ++below;
  } else if (gain == 0) {
    ++level;
    return;
  }
  log_abs += std::log(std::abs(gain));
}

void NashProduct::add(const NashProduct& other) {
  below += other.below;
  level += other.level;
  log_abs += other.log_abs;
}

int compare(const NashProduct& a, const NashProduct& b) {
  if (a.below != b.below) return a.below > b.below ? -1 : 1;
  // |product|: zero when some member gains nothing.
  int magnitude = 0;
  if (a.level > 0 || b.level > 0) {
    magnitude = (a.level > 0) == (b.level > 0) ? 0 : (a.level > 0 ? -1 : 1);
  } else if (std::abs(a.log_abs - b.log_abs) > 1e-9) {
    magnitude = a.log_abs < b.log_abs ? -1 : 1;
  }
  // Nobody below: the larger product is worth more. Some below (the product is a loss for them):
  // the larger the magnitude, the more the proposal asks of them, as Zeuthen's risk compares.
  return a.below == 0 ? magnitude : -magnitude;
}

AgentIndex best_candidate(const std::vector<double>& utilities, const std::vector<bool>& available,
                          const Context& context) {
  // allocate() over the available candidates only, mapped back to team indices.
  std::vector<Candidate> candidates;
  std::vector<AgentIndex> index;
  for (AgentIndex c = 0; c < utilities.size(); ++c) {
    if (!available[c]) continue;
    candidates.push_back({utilities[c], context.assigned[c], context.kinds[c]});
    index.push_back(c);
  }
  if (candidates.empty()) throw std::invalid_argument("best_candidate: no candidate available");
  return index[allocate(candidates, context.tolerance).agent];
}

AgentIndex fallback_choice(const std::vector<const std::vector<double>*>& views,
                           const std::vector<bool>& available, const Context& context) {
  const std::size_t n = context.size();
  std::vector<double> mean(n, 0.0);
  for (const auto* v : views) {
    for (std::size_t c = 0; c < n; ++c) mean[c] += (*v)[c];
  }
  if (!views.empty()) {
    for (double& m : mean) m /= static_cast<double>(views.size());
  }
  return best_candidate(mean, available, context);
}

std::optional<std::string> malformed(const Reply& reply, std::size_t team_size) {
  if (reply.party >= team_size) return "unknown party";
  if (reply.round < 1) return "round " + std::to_string(reply.round);
  if (reply.kind == ReplyKind::Refuse) return std::nullopt;
  if (reply.proposal >= team_size) return "proposes an unknown candidate";
  if (reply.utilities.size() != team_size) {
    return "utilities for " + std::to_string(reply.utilities.size()) + " candidates, expected " +
           std::to_string(team_size);
  }
  for (double u : reply.utilities) {
    if (!std::isfinite(u)) return "utility not finite";
  }
  if (reply.evidence) {
    const auto& e = *reply.evidence;
    if (e.beliefs.size() != team_size || e.observations.size() != team_size)
      return "evidence of the wrong size";
    for (const auto& b : e.beliefs) {
      if (check_bounds(b, b.dimensions())) return "evidence with invalid bounds";
    }
  }
  return std::nullopt;
}

}  // namespace trustalloc::negotiation
