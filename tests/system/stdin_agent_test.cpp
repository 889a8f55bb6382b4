// A person's agent that reads outcomes from another program: trust-agent --outcomes-from-stdin.
#include "team_process.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

namespace {

// Runs the team of `scenario_file` (tests/system/data) on `domain`: `person` reads `answers`
// (printf format) from its stdin (`mode`: --outcomes-from-stdin or --interactive), every agent
// in `others` is simulated, every process gets `extra` flags; returns the summary. The person's
// output is in `dir`/PERSON.log.
nlohmann::json run_with_answers(const std::string& scenario_file, int domain,
                                const std::string& person, const std::string& answers,
                                const std::vector<std::string>& others, const std::string& name,
                                const std::string& mode = "--outcomes-from-stdin",
                                std::filesystem::path* out_dir = nullptr,
                                const std::string& extra = "") {
  const std::string bin = TRUSTALLOC_BIN_DIR;
  const std::string scenario =
      std::string(TRUSTALLOC_SOURCE_DIR) + "/tests/system/data/" + scenario_file;
  const auto dir = trustalloc::test::scratch_dir(name);
  if (out_dir) *out_dir = dir;
  const auto summary = (dir / "summary.json").string();
  const std::string flags =
      " --scenario " + scenario + " --domain " + std::to_string(domain) + " " + extra;
  const std::string log = " >" + dir.string() + "/";
  // The agent's stdin is the pipe, kept on fd 3: a background job's stdin is /dev/null before
  // its own redirections apply.
  std::string command = "printf '" + answers + "' | sh -c 'exec 3<&0; " + bin + "/trust-agent" +
                        flags + " --agent " + person + " " + mode + " <&3" + log + person +
                        ".log 2>&1 & P=$!; ";
  for (const auto& other : others) {
    command += bin + "/trust-agent" + flags + " --agent " + other + " </dev/null" + log + other +
               ".log 2>&1 & P=\"$P $!\"; ";
  }
  command += bin + "/task-source" + flags + " </dev/null" + log + "source.log 2>&1 & T=$!; " +
             "timeout 60 " + bin + "/coordinator" + flags + " --summary " + summary +
             " </dev/null" + log + "coordinator.log 2>&1; kill -TERM $P $T; wait'";
  EXPECT_EQ(std::system(command.c_str()), 0);
  std::ifstream in(summary);
  if (!in) {
    ADD_FAILURE() << "no summary; see " << dir;
    return nlohmann::json::object();
  }
  return nlohmann::json::parse(in);
}

}  // namespace

TEST(StdinAgent, OutcomesComeFromTheInputInTaskOrder) {
  // A comment and a bad line are skipped.
  const auto s =
      run_with_answers("one-person.yaml", 125, "pat",
                       "# outcomes\\nsuccess\\nmaybe\\nf\\ns\\n1\\nfailure\\n", {}, "stdin-agent");
  EXPECT_EQ(s["tasks_completed"], 5);
  EXPECT_EQ(s["tasks_lost"], 0);
  const bool expected[] = {true, false, true, true, false};
  ASSERT_EQ(s["assignments"].size(), 5u);
  for (int t = 0; t < 5; ++t) {
    EXPECT_EQ(s["assignments"][t]["agent"], "pat");
    EXPECT_EQ(s["assignments"][t]["success"].get<bool>(), expected[t]) << "task " << t;
  }
  EXPECT_EQ(s["agents"]["pat"]["successes"], 3);
}

// A person refuses two of five tasks: the coordinator gives each to the robot, counts the
// refusals, and the person's other answers apply to the tasks after them, in order.
TEST(StdinAgent, ARefusedTaskGoesToTheRobotAndIsCounted) {
  const auto s = run_with_answers("person-and-robot.yaml", 126, "pat", "s\\nr\\nf\\nrefuse\\ns\\n",
                                  {"bot"}, "stdin-refusal");
  EXPECT_EQ(s["tasks_completed"], 5);
  EXPECT_EQ(s["tasks_lost"], 0);
  EXPECT_EQ(s["refusals"], 2);
  EXPECT_EQ(s["reallocations"], 0);
  const char* expected_agent[] = {"pat", "bot", "pat", "bot", "pat"};
  ASSERT_EQ(s["assignments"].size(), 5u);
  for (int t = 0; t < 5; ++t)
    EXPECT_EQ(s["assignments"][t]["agent"], expected_agent[t]) << "task " << t;
  EXPECT_EQ(s["assignments"][0]["success"], true);
  EXPECT_EQ(s["assignments"][2]["success"], false);
  EXPECT_EQ(s["assignments"][4]["success"], true);
  EXPECT_EQ(s["agents"]["pat"]["successes"], 2);
}

// At the terminal the person sees the scenario's names for the dimensions and what each task is.
TEST(StdinAgent, ThePromptNamesTheDimensionsAndTheTask) {
  std::filesystem::path dir;
  const auto s = run_with_answers("named-tasks.yaml", 134, "pat", "s\\nf\\ns\\n", {},
                                  "interactive-prompt", "--interactive", &dir);
  EXPECT_EQ(s["tasks_completed"], 3);
  std::ifstream in(dir / "pat.log");
  const std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(log.find("pat: task 0 (sort the returns) needs precision 0.20, reach 0.30"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("pat: task 1 (label the pallets) needs precision 0.40, reach 0.10"),
            std::string::npos);
  EXPECT_NE(log.find("pat: task 2 (sort the returns) needs"), std::string::npos);  // cycled
  EXPECT_NE(log.find("[r]efuse the task"), std::string::npos);
}

// Over a shift, a person says how long each task took them ("s 1.7": minutes) and how loaded they
// are ("load N"). The same answers with "load 1" and with "load 9": her capacity filter takes the
// reports in, her outcomes carry its estimate to the coordinator, and the coordinator, which
// prefers her while she is rested (she costs nothing), gives the robot the work once she says
// she is exhausted.
TEST(StdinAgent, APersonsSelfReportsReachTheCoordinatorAndMoveTheWork) {
  auto answers = [](int level) {
    std::string a;
    for (int t = 0; t < 40; ++t) a += "load " + std::to_string(level) + "\\ns 1.7\\n";
    return a;
  };
  auto people_tasks = [](const nlohmann::json& s) {
    int n = 0;
    for (const auto& a : s["assignments"]) n += a["agent"] == "pat";
    return n;
  };
  const auto rested =
      run_with_answers("person-on-shift.yaml", 208, "pat", answers(1), {"bot"}, "stdin-rested",
                       "--outcomes-from-stdin", nullptr, "--time-scale 120");
  const auto tired =
      run_with_answers("person-on-shift.yaml", 209, "pat", answers(9), {"bot"}, "stdin-tired",
                       "--outcomes-from-stdin", nullptr, "--time-scale 120");
  for (const auto* s : {&rested, &tired}) {
    EXPECT_EQ((*s)["tasks_lost"], 0);
    EXPECT_EQ((*s)["tasks_completed"], (*s)["tasks_published"]);
    EXPECT_EQ((*s)["assignments"][0]["agent"], "pat") << "the first task: she costs nothing";
  }
  const int all = static_cast<int>(rested["assignments"].size());
  EXPECT_EQ(people_tasks(rested), all) << "rested, she takes every task";
  EXPECT_LT(people_tasks(tired), all / 2) << "exhausted, the robot takes most";
  EXPECT_GT(tired["agents"]["pat"]["capacity"]["fatigue"].get<double>(),
            rested["agents"]["pat"]["capacity"]["fatigue"].get<double>());
}
