#pragma once
/// The `adversaries:` of a scenario in `trustalloc team run`: each is a `trustalloc rogue`
/// process started on schedule beside the team; afterwards, what the team accepted from it.
///
/// How "accepted" is measured, from the team's side: every team process writes at exit how many
/// samples of each topic it delivered to its logic from each other participant
/// (`--provenance`, dds::Bus::accepted_by_sender); a rogue reports the GUID prefixes it joined
/// with. What the team accepted from a rogue is the sum over the team of the samples from those
/// participants. `rogue_accepted` in the summary is that sum over every adversary: 0 for a
/// secured team, and well above 0 for the same rogues against a plain one.

#include "trustalloc/config/deployment.hpp"
#include "trustalloc/core/scenario.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace trustalloc::launch {

/// The process name of adversary `index` ("intruder-1", "impostor-2", ...): its log is
/// `<logs>/<name>.log`.
std::string adversary_name(const AdversarySpec& a, std::size_t index);

/// The `trustalloc rogue` arguments for adversary `index` (`common`: --scenario, --domain,
/// --transport as the team has them). Each forges task ids from its own range, far above the
/// scenario's.
std::vector<std::string> adversary_args(const AdversarySpec& a, std::size_t index,
                                        std::vector<std::string> common);

/// The summary's `adversaries` (one entry per adversary: who, when, what it tried and read — its
/// own report — and what the team accepted from it (`started_at_s`: seconds after the team
/// started, negative for one that never started: null), by topic and by team process), and the
/// totals `rogue_accepted` (over every adversary) and `intruder_received` (what adversaries
/// without credentials read; an impostor holds a member's keys and reads what that member may).
/// `team` names the team processes whose provenance files (`<logs>/<name>.provenance.json`) are
/// read; one that is missing (a process killed by a fault) is listed under `provenance_missing`. A
/// rogue without a report (it crashed) cannot be attributed: `rogue_accepted` is then null.
nlohmann::ordered_json adversaries_summary(const std::vector<AdversarySpec>& adversaries,
                                           const std::vector<double>& started_at_s,
                                           const std::filesystem::path& logs,
                                           const std::vector<std::string>& team);

/// A readable table of the summary's `adversaries` and `rogue_accepted` (`summary`: an object
/// holding them, e.g. report::TeamSummary::extra).
std::string adversaries_table(const nlohmann::ordered_json& summary);

}  // namespace trustalloc::launch
