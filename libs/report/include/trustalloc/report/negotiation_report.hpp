#pragma once
/// Negotiation transcripts for people (one line per event) and programs (JSON).

#include "trustalloc/core/negotiation.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace trustalloc::report {

/// {"task", "result": {assignee, agreed, rounds, reason}, "transcript": [{time, round, party,
/// event, candidate, detail}]}; agents named by `ids` (team order).
nlohmann::ordered_json transcript_json(const negotiation::Transcript& t,
                                       const std::vector<std::string>& ids);

/// One line per event, then the result.
std::string transcript_text(const negotiation::Transcript& t, const std::vector<std::string>& ids);

}  // namespace trustalloc::report
