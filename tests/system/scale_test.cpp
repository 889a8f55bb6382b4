// A team of 30 agent processes: what a task costs grows with the team, not with its square.
// Counted, not timed: every process's provenance (the samples it accepted, by topic) and the
// coordinator's belief counters, from one lockstep run that negotiates.
#include "team_process.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

namespace {

constexpr int kAgents = 30;
constexpr int kTasks = 40;
constexpr int kDomain = 207;  // its own: TeamRun uses 121

// 6 humans learned from scratch, 24 robots of three models with datasheet priors.
std::string write_team(const std::filesystem::path& dir) {
  std::string yaml = fmt::format(
      "name: scale-30\ndimensions: 2\nseed: 5\n"
      "tasks: {{count: {}, distribution: half_normal, sigma: [0.40, 0.495]}}\n"
      "outcome: {{model: logistic, eta: 0.02}}\n"
      "reward: {{success: {{weights: 0.5}}}}\n"
      "kinds:\n  human: {{cost: {{weights: 0.25}}, trust: {{update: fit, bins: 25}}}}\n"
      "  robot: {{cost: {{weights: 0.125}}, trust: {{update: fit, bins: 25}}}}\n"
      "team:\n  negotiation: {{strategy: evidence, max_rounds: 6, round_timeout: 0.5, deadline: "
      "3.0}}\n"
      "agents:\n",
      kTasks);
  const double models[3][2] = {{0.6, 0.3}, {0.3, 0.6}, {0.5, 0.5}};
  for (int a = 0; a < kAgents; ++a) {
    if (a % 5 == 0) {
      yaml += fmt::format("  - {{id: op{}, kind: human, capabilities: [{:.2f}, {:.2f}]}}\n", a,
                          0.5 + 0.04 * (a % 7), 0.8 - 0.05 * (a % 5));
    } else {
      const auto& m = models[a % 3];
      yaml += fmt::format(
          "  - {{id: r{}, kind: robot, capabilities: [{}, {}], belief: {{lower: [{}, {}], upper: "
          "[{}, {}]}}}}\n",
          a, m[0], m[1], m[0] - 0.05, m[1] - 0.05, m[0] + 0.05, m[1] + 0.05);
    }
  }
  const auto file = dir / "scale-30.yaml";
  std::ofstream(file) << yaml;
  return file.string();
}

// Samples accepted by every process of the run, by topic.
std::map<std::string, std::uint64_t> deliveries(const std::filesystem::path& logs) {
  std::map<std::string, std::uint64_t> by_topic;
  for (const auto& entry : std::filesystem::directory_iterator(logs)) {
    const std::string name = entry.path().filename().string();
    if (name.size() < 16 || name.substr(name.size() - 16) != ".provenance.json") continue;
    std::ifstream in(entry.path());
    const auto p = nlohmann::json::parse(in);
    for (const auto& from : p["accepted_from"]) {
      for (const auto& [topic, n] : from["accepted"].items())
        by_topic[topic] += n.get<std::uint64_t>();
    }
  }
  return by_topic;
}

}  // namespace

TEST(Scale, ThirtyAgentsCostLinearlyPerTaskAndNoneIsLost) {
  const auto dir = trustalloc::test::scratch_dir("scale-30-team");
  const std::string scenario = write_team(dir);
  const auto run = trustalloc::test::run_team(scenario, kDomain, "scale-30",
                                              "--logs " + (dir / "logs").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto& s = run.summary;
  EXPECT_EQ(s["tasks_completed"], kTasks);
  EXPECT_EQ(s["tasks_lost"], 0);
  EXPECT_EQ(s["tasks_duplicated"], 0);
  EXPECT_EQ(s["agents_lost"], 0) << "a live agent was declared lost";
  EXPECT_GT(s["negotiations"].get<int>(), 0) << "the run was meant to negotiate";

  // A belief delta carries the beliefs that changed since the agent's previous one, not the
  // team's: an outcome changes one belief of each agent, so the team's deltas carry at most N
  // beliefs per task (N² when every update carried every belief). The coordinator learned them
  // itself (lockstep) and every belief it could check agreed.
  const auto& b = s["belief_updates"];
  ASSERT_GT(b["deltas"].get<double>(), 0);
  EXPECT_LE(b["delta_entries"].get<double>() / kTasks, 1.0 * kAgents)
      << "belief deltas carry " << b["delta_entries"] << " beliefs in " << b["deltas"]
      << " samples";
  EXPECT_EQ(b["gaps"], 0);
  EXPECT_TRUE(b["replicated"].get<bool>());
  EXPECT_GT(b["checked"].get<int>(), kAgents) << "every agent's introduction, at least";
  EXPECT_EQ(b["divergences"], 0);

  // Deliveries per task, over every process: each topic a task touches reaches each agent at
  // most a few times (assignment, outcome, beliefs, the rounds it is a party to). A topic whose
  // deliveries grew with N² would pass 900 per task here.
  const auto by_topic = deliveries(dir / "logs");
  std::uint64_t total = 0;
  std::string table;
  for (const auto& [topic, n] : by_topic) {
    total += n;
    table += fmt::format("  {:<28} {:>8} ({:.1f} per task)\n", topic, n,
                         static_cast<double>(n) / kTasks);
  }
  const double per_task = static_cast<double>(total) / kTasks;
  EXPECT_LE(per_task, 8.0 * kAgents) << "deliveries per task:\n" << table;
  for (const auto& [topic, n] : by_topic) {
    EXPECT_LE(static_cast<double>(n) / kTasks, 2.5 * kAgents) << topic << "\n" << table;
  }
  // An agent hears its own decisions directly and the others' in their results: the broadcast of
  // decisions reaches the tools only, not the team.
  const auto broadcast = by_topic.find("assignments");
  const double per_task_broadcast =
      broadcast == by_topic.end() ? 0.0 : static_cast<double>(broadcast->second) / kTasks;
  EXPECT_LT(per_task_broadcast, 2.0) << table;
  ASSERT_TRUE(by_topic.count("direct_assignments")) << table;
  EXPECT_NEAR(static_cast<double>(by_topic.at("direct_assignments")) / kTasks, 1.0, 0.2)
      << "each decision to its assignee once\n"
      << table;
}
