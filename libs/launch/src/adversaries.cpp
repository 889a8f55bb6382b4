#include "trustalloc/launch/adversaries.hpp"

#include <fmt/format.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace trustalloc::launch {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr std::uint64_t kFirstForgedTask = 900000000;  // far above any scenario's task ids
constexpr std::uint64_t kForgedPerAdversary = 1000000;

std::string read_all(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The rogue's report: the last line of its log that is a JSON object (`rogue --json`).
std::optional<Json> rogue_report(const fs::path& log) {
  std::istringstream lines(read_all(log));
  std::optional<Json> last;
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line.front() != '{') continue;
    try {
      last = Json::parse(line);
    } catch (const Json::exception&) {
    }
  }
  return last;
}

}  // namespace

std::string adversary_name(const AdversarySpec& a, std::size_t index) {
  return fmt::format("{}-{}", a.kind == AdversarySpec::Kind::Intruder ? "intruder" : "impostor",
                     index + 1);
}

std::vector<std::string> adversary_args(const AdversarySpec& a, std::size_t index,
                                        std::vector<std::string> common) {
  std::vector<std::string> args = {"rogue"};
  args.insert(args.end(), common.begin(), common.end());
  args.insert(args.end(), {"--json", "--seconds", fmt::format("{}", a.duration), "--first-task",
                           std::to_string(kFirstForgedTask + index * kForgedPerAdversary)});
  if (a.kind == AdversarySpec::Kind::Intruder) {
    args.push_back("--no-credentials");
  } else {
    args.insert(args.end(), {"--as", a.as});
  }
  if (!a.victim.empty()) args.insert(args.end(), {"--victim", a.victim});
  return args;
}

Json adversaries_summary(const std::vector<AdversarySpec>& adversaries,
                         const std::vector<double>& started_at_s, const fs::path& logs,
                         const std::vector<std::string>& team) {
  // Who accepted what from whom: participant → (team process → topic → samples).
  std::map<std::string, std::map<std::string, std::map<std::string, std::uint64_t>>> heard;
  Json missing = Json::array();
  for (const auto& process : team) {
    const fs::path file = logs / (process + ".provenance.json");
    if (!fs::exists(file)) {
      missing.push_back(process);
      continue;
    }
    const Json p = Json::parse(read_all(file));
    for (const auto& sender : p.at("accepted_from")) {
      for (const auto& [topic, n] : sender.at("accepted").items()) {
        heard[sender.at("participant").get<std::string>()][process][topic] +=
            n.get<std::uint64_t>();
      }
    }
  }
  Json list = Json::array();
  std::uint64_t accepted_total = 0, received_total = 0;
  bool attributable = true;
  for (std::size_t i = 0; i < adversaries.size(); ++i) {
    const AdversarySpec& a = adversaries[i];
    const std::string name = adversary_name(a, i);
    Json entry = {
        {"name", name},
        {"kind", a.kind == AdversarySpec::Kind::Intruder ? "intruder" : "impostor"},
        {"as", a.kind == AdversarySpec::Kind::Impostor ? Json(a.as) : Json(nullptr)},
        {"started_at_s",
         i < started_at_s.size() && started_at_s[i] >= 0 ? Json(started_at_s[i]) : Json(nullptr)},
        {"for_s", a.duration}};
    const auto report = rogue_report(logs / (name + ".log"));
    if (!report) {
      attributable = false;
      entry["report"] = nullptr;
      entry["accepted_total"] = nullptr;
      list.push_back(entry);
      continue;
    }
    entry["victim"] = report->value("victim", "");
    entry["participants"] = report->value("participants", Json::array());
    if (!entry["participants"].is_array()) entry["participants"] = Json::array();
    std::map<std::string, std::uint64_t> by_topic, by_process;
    std::uint64_t total = 0;
    for (const auto& participant : entry["participants"]) {
      const auto it = heard.find(participant.get<std::string>());
      if (it == heard.end()) continue;
      for (const auto& [process, topics] : it->second) {
        for (const auto& [topic, n] : topics) {
          by_topic[topic] += n;
          by_process[process] += n;
          total += n;
        }
      }
    }
    std::uint64_t received = 0;
    const Json read = report->value("received", Json::object());
    for (const auto& [topic, n] : read.items()) received += n.get<std::uint64_t>();
    entry["accepted"] = by_topic;
    entry["accepted_by"] = by_process;
    entry["accepted_total"] = total;
    entry["received_total"] = received;
    entry["report"] = *report;
    accepted_total += total;
    if (a.kind == AdversarySpec::Kind::Intruder) received_total += received;
    list.push_back(entry);
  }
  return {{"adversaries", list},
          {"rogue_accepted", attributable ? Json(accepted_total) : Json(nullptr)},
          {"intruder_received", received_total},
          {"provenance_missing", missing}};
}

std::string adversaries_table(const Json& summary) {
  std::string out = fmt::format("{:<12} {:<9} {:<8} {:<7} {:>9} {:>9}  {}\n", "adversary", "kind",
                                "as", "victim", "accepted", "received", "accepted by topic");
  const Json adversaries = summary.value("adversaries", Json::array());
  for (const auto& a : adversaries) {
    std::string topics;
    const Json accepted = a.value("accepted", Json::object());
    for (const auto& [topic, n] : accepted.items()) {
      topics += fmt::format("{}{} {}", topics.empty() ? "" : ", ", topic, n.get<std::uint64_t>());
    }
    const auto number = [](const Json& j) { return j.is_null() ? std::string("?") : j.dump(); };
    out += fmt::format("{:<12} {:<9} {:<8} {:<7} {:>9} {:>9}  {}\n", a.value("name", ""),
                       a.value("kind", ""), a["as"].is_null() ? "-" : a["as"].get<std::string>(),
                       a.value("victim", "?"), number(a.value("accepted_total", Json(nullptr))),
                       number(a.value("received_total", Json(nullptr))),
                       topics.empty() ? "nothing" : topics);
  }
  out += fmt::format("rogue_accepted {}\n", summary["rogue_accepted"].is_null()
                                                ? "unknown (a rogue left no report)"
                                                : summary["rogue_accepted"].dump());
  return out;
}

}  // namespace trustalloc::launch
