#include "trustalloc/config/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <filesystem>

using namespace trustalloc;
using trustalloc::config::ConfigError;
using trustalloc::config::load_scenario;

namespace {

const std::string kData = TRUSTALLOC_TEST_DATA;

struct BadScenario {
  const char* file;     // in data/bad/
  int line;             // 1-based line the message must point at
  const char* key;      // dotted key path
  const char* message;  // part of the message
};

// One file per kind of error, each differing from data/good.yaml in one place.
const BadScenario kBadScenarios[] = {
    {"wrong-dimension.yaml", 12, "agents[0].capabilities",
     "expected a list of 2 finite numbers in [0, 1], got a list of 3 items"},
    {"out-of-range.yaml", 15, "agents[1].capabilities[1]",
     "expected a finite number in [0, 1], got '1.75'"},
    {"nan.yaml", 4, "outcome.eta", "expected a finite number"},
    {"missing-key.yaml", 1, "outcome", "got nothing (the key is missing)"},
    {"unknown-key.yaml", 12, "agents[0].speed", "got unknown key 'speed'"},
    {"bad-yaml.yaml", 7, "", "expected valid YAML"},
    {"wrong-type.yaml", 3, "tasks.count", "expected an integer in [1, 10000000], got 'twenty'"},
    {"unknown-agent.yaml", 20, "methods.threshold-high.offsets.h2",
     "expected an agent id of this scenario, got 'h2'"},
    {"duplicate-id.yaml", 13, "agents[1].id", "expected an id not used by another agent"},
    {"bad-choice.yaml", 14, "agents[1].kind", "expected one of human | robot, got 'cyborg'"},
    {"bad-strategy.yaml", 10, "team.negotiation.strategy",
     "expected one of zeuthen | evidence, got 'haggle'"},
    {"unknown-observed.yaml", 16, "agents[1].observes[1]",
     "expected an agent id of this scenario, got 'r3'"},
    {"fault-unknown-agent.yaml", 23, "faults[1].kill",
     "expected an agent id of this scenario (or coordinator for kill), got 'r9'"},
    {"fault-negative-time.yaml", 22, "faults[0].at",
     "expected a finite number in [0, 86400], got '-1.5'"},
    {"fault-kill-and-cut.yaml", 22, "faults[0]",
     "expected one of kill or cut in a fault, got both"},
    {"fault-unknown-key.yaml", 22, "faults[0].restart_after", "got unknown key 'restart_after'"},
    {"fault-cut-without-for.yaml", 22, "faults[0].for", "got nothing (the key is missing)"},
    {"fault-kill-while-dead.yaml", 23, "faults[1].at",
     "expected a time after r1 restarts from its earlier kill (at 6 s)"},
    {"fault-coordinator-restart.yaml", 22, "faults[0].restart_after",
     "expected no restart_after for the coordinator"},
    {"adversary-bad-kind.yaml", 22, "adversaries[0].kind",
     "expected intruder or impostor, got 'spy'"},
    {"adversary-intruder-as.yaml", 22, "adversaries[0].as", "expected no as: for an intruder"},
    {"adversary-impostor-without-as.yaml", 22, "adversaries[0].as",
     "got nothing (the key is missing)"},
    {"adversary-victim-is-self.yaml", 22, "adversaries[0].victim",
     "expected a victim other than the impostor's own identity, got 'h1'"},
    {"adversary-unknown-victim.yaml", 22, "adversaries[0].victim", "got 'h7'"},
    {"adversary-zero-duration.yaml", 22, "adversaries[0].for",
     "expected a finite number in [0.1, 86400], got '0'"},
    {"security-unknown-key.yaml", 21, "security.credential", "got unknown key 'credential'"},
    {"security-not-a-map.yaml", 21, "security", "expected a map"},
    {"time-capacity-without-time.yaml", 20, "methods.capacity",
     "expected a time block for method 'capacity', got a scenario without time"},
    {"time-unknown-key.yaml", 24, "time.shiftminutes", "got unknown key 'shiftminutes'"},
    {"time-robot-person.yaml", 16, "agents[1].person", "expected person traits for a human only"},
    {"time-ask-with-capacity.yaml", 25, "team.protocol",
     "expected protocol predict with time (or time.team_allocation: blind)"},
    {"time-bad-team-allocation.yaml", 23, "time.team_allocation",
     "expected one of capacity | blind, got 'greedy'"},
};

class BadScenarioTest : public ::testing::TestWithParam<BadScenario> {};

}  // namespace

TEST_P(BadScenarioTest, FailsNamingFileLineAndKey) {
  const BadScenario& bad = GetParam();
  const std::string path = kData + "/bad/" + bad.file;
  try {
    load_scenario(path);
    FAIL() << bad.file << " was accepted";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), bad.line) << what;
    EXPECT_EQ(e.key(), bad.key) << what;
    EXPECT_NE(what.find(path + ":" + std::to_string(bad.line) + ":"), std::string::npos) << what;
    EXPECT_NE(what.find(bad.message), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryKindOfError, BadScenarioTest, ::testing::ValuesIn(kBadScenarios),
                         [](const auto& p) {
                           std::string name = p.param.file;
                           name = name.substr(0, name.find('.'));
                           for (char& c : name) {
                             if (c == '-') c = '_';
                           }
                           return name;
                         });

TEST(ScenarioLoader, ABadTaskListNamesTheListFileAndLine) {
  try {
    load_scenario(kData + "/bad/bad-task-list.yaml");
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), kData + "/bad/tasks-out-of-range.csv");
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("component 1 = 1.2"), std::string::npos) << e.what();
  }
}

TEST(ScenarioLoader, AMissingFileIsAConfigError) {
  EXPECT_THROW(load_scenario(kData + "/no-such-file.yaml"), ConfigError);
}

TEST(ScenarioLoader, ReadsEveryPartOfAGoodScenario) {
  const Scenario s = load_scenario(kData + "/good.yaml");
  EXPECT_EQ(s.name, "good");
  EXPECT_EQ(s.tasks_per_run, 20);
  ASSERT_EQ(s.tasks.kind(), TaskGenerator::Kind::List);
  ASSERT_EQ(s.tasks.tasks().size(), 3u);
  EXPECT_DOUBLE_EQ(s.tasks.tasks()[2][1], 0.05);
  ASSERT_EQ(s.agents.size(), 2u);
  // r1 takes its kind's cost, a scalar weight repeated per dimension.
  EXPECT_DOUBLE_EQ(s.agents[0].cost.weights[1], 0.125);
  EXPECT_DOUBLE_EQ(s.agents[1].cost.bias, 0.01);
  EXPECT_EQ(s.agents[1].kind, AgentKind::Human);
  EXPECT_EQ(s.agents[1].model.form, TrustForm::Natural);
  EXPECT_EQ(s.agents[1].model.update, UpdateRule::Natural);
  EXPECT_DOUBLE_EQ(s.agents[1].model.natural.beta[1], 40.0);
  EXPECT_DOUBLE_EQ(s.agents[1].model.natural.zeta[1], 2.0);
  EXPECT_EQ(s.agents[1].belief.upper, Vector::Ones(2));  // uninformed by default
  ASSERT_EQ(s.methods.size(), 2u);
  EXPECT_EQ(s.methods[1].kind, MethodKind::Threshold);
  EXPECT_DOUBLE_EQ(s.methods[1].threshold_offset[1][0], 0.1);
  EXPECT_DOUBLE_EQ(s.methods[1].threshold_offset[0][0], 0.0);
}

TEST(ScenarioLoader, ReadsFaultsInFileOrder) {
  const std::string text = R"(name: f
dimensions: 2
tasks: {count: 10, distribution: uniform}
outcome: {model: logistic}
reward: {success: {weights: [0.5, 0.5]}}
kinds: {robot: {cost: {weights: 0.125}}}
agents:
  - {id: r1, kind: robot, capabilities: [0.5, 0.5]}
  - {id: r2, kind: robot, capabilities: [0.5, 0.5]}
team: {standby_coordinator: true}
faults:
  - {kill: r1, at: 5.0, restart_after: 3.0}
  - {kill: coordinator, at: 8}
  - {cut: r2, at: 12.0, for: 10.0}
  - {kill: r1, at: 20.0}
)";
  const auto file = trustalloc::config::parse_scenario_file(text, "f.yaml");
  EXPECT_TRUE(file.scenario.team.standby_coordinator);
  const Deployment& s = file.deployment;
  ASSERT_EQ(s.faults.size(), 4u);
  EXPECT_EQ(s.faults[0].kind, FaultSpec::Kind::KillAgent);
  EXPECT_EQ(s.faults[0].target, "r1");
  EXPECT_DOUBLE_EQ(s.faults[0].at, 5.0);
  ASSERT_TRUE(s.faults[0].restart_after);
  EXPECT_DOUBLE_EQ(*s.faults[0].restart_after, 3.0);
  EXPECT_EQ(s.faults[0].line, 12);
  EXPECT_EQ(s.faults[1].kind, FaultSpec::Kind::KillCoordinator);
  EXPECT_EQ(s.faults[1].target, "coordinator");
  EXPECT_EQ(s.faults[2].kind, FaultSpec::Kind::CutLink);
  EXPECT_EQ(s.faults[2].target, "r2");
  EXPECT_DOUBLE_EQ(s.faults[2].duration, 10.0);
  EXPECT_FALSE(s.faults[3].restart_after);
  // No faults: nothing injected, no standby.
  const auto none = trustalloc::config::load_scenario_file(kData + "/good.yaml");
  EXPECT_TRUE(none.deployment.faults.empty());
  EXPECT_FALSE(none.scenario.team.standby_coordinator);
}

TEST(ScenarioLoader, ReadsAdversariesWithTheirDefaults) {
  const std::string text = R"(name: a
dimensions: 2
tasks: {count: 10, distribution: uniform}
outcome: {model: logistic}
reward: {success: {weights: [0.5, 0.5]}}
kinds: {robot: {cost: {weights: 0.125}}}
agents:
  - {id: r1, kind: robot, capabilities: [0.5, 0.5]}
  - {id: r2, kind: robot, capabilities: [0.5, 0.5]}
adversaries:
  - {kind: intruder}
  - {kind: impostor, as: r1, victim: r2, at: 2.5, for: 6}
)";
  const Deployment s = trustalloc::config::parse_scenario_file(text, "a.yaml").deployment;
  ASSERT_EQ(s.adversaries.size(), 2u);
  EXPECT_EQ(s.adversaries[0].kind, AdversarySpec::Kind::Intruder);
  EXPECT_TRUE(s.adversaries[0].as.empty());
  EXPECT_TRUE(s.adversaries[0].victim.empty());  // the rogue picks the first agent it is not
  EXPECT_DOUBLE_EQ(s.adversaries[0].at, 1.0);
  EXPECT_DOUBLE_EQ(s.adversaries[0].duration, 4.0);
  EXPECT_EQ(s.adversaries[0].line, 11);
  EXPECT_EQ(s.adversaries[1].kind, AdversarySpec::Kind::Impostor);
  EXPECT_EQ(s.adversaries[1].as, "r1");
  EXPECT_EQ(s.adversaries[1].victim, "r2");
  EXPECT_DOUBLE_EQ(s.adversaries[1].at, 2.5);
  EXPECT_DOUBLE_EQ(s.adversaries[1].duration, 6.0);
  EXPECT_TRUE(
      trustalloc::config::load_scenario_file(kData + "/good.yaml").deployment.adversaries.empty());
}

// The smallest scenario: one robot in one dimension.
const std::string kOneRobot = R"(name: s
dimensions: 1
tasks: {count: 10, distribution: uniform}
outcome: {model: logistic}
reward: {success: {weights: 0.5}}
kinds: {robot: {cost: {weights: 0.125}}}
agents: [{id: r1, kind: robot, capabilities: [0.5]}]
)";

TEST(ScenarioLoader, ReadsSecurityRelativeToTheScenarioFile) {
  const std::string head = kOneRobot;
  using trustalloc::config::parse_scenario_file;
  const Deployment relative = parse_scenario_file(head + "security: {credentials: ../creds/team}\n",
                                                  "s.yaml", "/etc/trustalloc/teams")
                                  .deployment;
  ASSERT_TRUE(relative.security);
  EXPECT_EQ(relative.security->credentials, "/etc/trustalloc/creds/team");
  const Deployment absolute =
      parse_scenario_file(head + "security: {credentials: /srv/creds}\n", "s.yaml", "/x")
          .deployment;
  EXPECT_EQ(absolute.security->credentials, "/srv/creds");
  EXPECT_FALSE(parse_scenario_file(head, "s.yaml").deployment.security);
  EXPECT_THROW(trustalloc::config::parse_scenario(head + "security: {}\n", "s.yaml"), ConfigError);
}

TEST(ScenarioLoader, ShippedScenariosAllLoad) {
  const std::string dir = std::string(TRUSTALLOC_SOURCE_DIR) + "/config/scenarios";
  int loaded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(load_scenario(entry.path().string())) << entry.path();
    ++loaded;
  }
  EXPECT_GE(loaded, 4);
}

TEST(ScenarioLoader, CaseTwoLearnsTheHumanAndOffsetsTheThreshold) {
  const Scenario s =
      load_scenario(std::string(TRUSTALLOC_SOURCE_DIR) + "/config/scenarios/scirep-case2.yaml");
  EXPECT_EQ(s.agents[0].model.update, UpdateRule::Fit);
  EXPECT_EQ(s.agents[0].model.bins, 25);
  EXPECT_EQ(s.agents[1].model.update, UpdateRule::None);
  ASSERT_EQ(s.methods.size(), 15u);
  EXPECT_EQ(s.methods[1].exploration, ExplorationRule::Thompson);
  EXPECT_EQ(s.methods[2].exploration, ExplorationRule::Voi);
  EXPECT_EQ(s.methods[3].exploration, ExplorationRule::Opportunistic);
  ASSERT_TRUE(s.methods[3].exploration_spec);
  EXPECT_FALSE(s.methods[3].exploration_spec->binned);
  EXPECT_EQ(s.methods[3].exploration_spec->sweeps, 2);
  EXPECT_FALSE(s.methods[2].exploration_spec) << "the scenario's parameters";
  EXPECT_EQ(s.methods[4].exploration, ExplorationRule::BayesUcb);
  ASSERT_TRUE(s.methods[4].exploration_spec);
  EXPECT_DOUBLE_EQ(s.methods[4].exploration_spec->quantile, 0.8);
  EXPECT_EQ(s.methods[4].exploration_spec->patience, 10);
  EXPECT_FALSE(s.methods[4].exploration_spec->known_predictive);
  ASSERT_EQ(s.methods[12].name, "trust-ucb-known");
  ASSERT_TRUE(s.methods[12].exploration_spec);
  EXPECT_TRUE(s.methods[12].exploration_spec->known_predictive);
  EXPECT_DOUBLE_EQ(s.methods[12].exploration_spec->quantile, 0.8);
  EXPECT_EQ(s.methods[6].kind, MethodKind::Beta);
  EXPECT_EQ(s.methods[7].kind, MethodKind::Logistic);
  EXPECT_EQ(s.methods[8].kind, MethodKind::LogisticTs);
  EXPECT_FALSE(s.methods[0].learning);
  EXPECT_EQ(s.methods[5].learning, UpdateRule::Adam);
  EXPECT_DOUBLE_EQ(s.agents[0].model.adam.learning_rate, 0.001);
  EXPECT_EQ(s.agents[0].model.adam.max_iterations, 2200);
  EXPECT_DOUBLE_EQ(s.methods[10].threshold_offset[0][1], 0.1);
  EXPECT_DOUBLE_EQ(s.methods[11].threshold_offset[0][1], -0.1);
  EXPECT_TRUE(s.methods[13].full_information);
}

TEST(ScenarioLoader, ReadsTheExplorationRuleOfTheAllocationAndOfAMethod) {
  const std::string head = kOneRobot;
  const Scenario plain = trustalloc::config::parse_scenario(head, "x.yaml");
  EXPECT_EQ(plain.exploration.rule, ExplorationRule::None) << "greedy unless asked";
  const Scenario s = trustalloc::config::parse_scenario(
      head + "allocation: {exploration: {rule: value-of-information, future: 20, cells: 40}}\n" +
          "methods: {trust: {}, trust-ts: {kind: trust, exploration: thompson}}\n",
      "x.yaml");
  EXPECT_EQ(s.exploration.rule, ExplorationRule::Voi);
  EXPECT_EQ(s.exploration.future, 20);
  EXPECT_EQ(s.exploration.cells, 40);
  EXPECT_FALSE(s.methods[0].exploration);
  EXPECT_EQ(s.methods[1].exploration, ExplorationRule::Thompson);
  // A method's own parameters: the scenario's for those it does not give.
  const Scenario own = trustalloc::config::parse_scenario(
      head + "allocation: {exploration: {rule: value-of-information, future: 20}}\n" +
          "methods: {x: {kind: trust, exploration: {rule: opportunistic, sweeps: 2, " +
          "window: 64, binned: false, patience: 4, trials: 8}}}\n",
      "x.yaml");
  EXPECT_EQ(own.exploration.rule, ExplorationRule::Voi);
  EXPECT_EQ(own.exploration.window, 256) << "EP's default window";
  EXPECT_EQ(own.methods[0].exploration_spec->window, 64);
  EXPECT_EQ(own.methods[0].exploration, ExplorationRule::Opportunistic);
  ASSERT_TRUE(own.methods[0].exploration_spec);
  EXPECT_EQ(own.methods[0].exploration_spec->rule, ExplorationRule::Opportunistic);
  EXPECT_EQ(own.methods[0].exploration_spec->future, 20);
  EXPECT_EQ(own.methods[0].exploration_spec->sweeps, 2);
  EXPECT_FALSE(own.methods[0].exploration_spec->binned);
  const Scenario ucb = trustalloc::config::parse_scenario(
      head + "allocation: {exploration: {rule: bayes-ucb, quantile: 0, log_power: 1}}\n" +
          "methods: {x: {kind: trust, exploration: {rule: ids, samples: 50}}}\n",
      "x.yaml");
  EXPECT_EQ(ucb.exploration.rule, ExplorationRule::BayesUcb);
  EXPECT_EQ(ucb.exploration.quantile, 0.0) << "Kaufmann's schedule";
  EXPECT_EQ(ucb.exploration.log_power, 1.0);
  ASSERT_TRUE(ucb.methods[0].exploration_spec);
  EXPECT_EQ(ucb.methods[0].exploration, ExplorationRule::Ids);
  EXPECT_EQ(ucb.methods[0].exploration_spec->samples, 50);
  EXPECT_FALSE(ucb.methods[0].full_information);
  EXPECT_FALSE(ucb.exploration.known_predictive) << "a known agent judged by its trust";
  const Scenario known = trustalloc::config::parse_scenario(
      head + "allocation: {exploration: {rule: bayes-ucb, known: predictive}}\n", "x.yaml");
  EXPECT_TRUE(known.exploration.known_predictive);
  EXPECT_EQ(known.exploration.rollout.horizon, 0) << "no rollout unless asked for";
  const Scenario rolled = trustalloc::config::parse_scenario(
      head + "allocation: {exploration: {rule: bayes-ucb, rollout: {horizon: 80, samples: 64, " +
          "margin: 1.5, start: 20, tasks: 100, veto: true, base: greedy}}}\n",
      "x.yaml");
  EXPECT_EQ(rolled.exploration.rollout.horizon, 80);
  EXPECT_EQ(rolled.exploration.rollout.samples, 64);
  EXPECT_EQ(rolled.exploration.rollout.margin, 1.5);
  EXPECT_EQ(rolled.exploration.rollout.start, 20);
  EXPECT_EQ(rolled.exploration.rollout.tasks, 100);
  EXPECT_TRUE(rolled.exploration.rollout.veto);
  EXPECT_TRUE(rolled.exploration.rollout.greedy);
  EXPECT_THROW(
      trustalloc::config::parse_scenario(
          head + "allocation: {exploration: {rule: bayes-ucb, rollout: {samples: 8}}}\n", "x.yaml"),
      ConfigError)
      << "a rollout needs its horizon";
  EXPECT_FALSE(trustalloc::config::parse_scenario(
                   head + "allocation: {exploration: {rule: bayes-ucb, known: trust}}\n", "x.yaml")
                   .exploration.known_predictive);
  EXPECT_THROW(trustalloc::config::parse_scenario(
                   head + "allocation: {exploration: {rule: bayes-ucb, known: yes}}\n", "x.yaml"),
               ConfigError);
  const Scenario full = trustalloc::config::parse_scenario(
      head + "methods: {x: {kind: trust, exploration: bayes-ucb, information: full}}\n", "x.yaml");
  EXPECT_TRUE(full.methods[0].full_information);
  EXPECT_THROW(trustalloc::config::parse_scenario(
                   head + "methods: {x: {kind: trust, information: full}}\n", "x.yaml"),
               ConfigError)
      << "only for an exploring method";
  EXPECT_EQ(own.methods[0].exploration_spec->patience, 4);
  EXPECT_EQ(own.methods[0].exploration_spec->trials, 8);
  EXPECT_EQ(own.exploration.sweeps, 0) << "the scenario's are its own";
  EXPECT_THROW(
      trustalloc::config::parse_scenario(head + "allocation: {exploration: curious}\n", "x.yaml"),
      ConfigError);
  EXPECT_THROW(trustalloc::config::parse_scenario(
                   head + "methods: {random: {exploration: thompson}}\n", "x.yaml"),
               ConfigError);
}

TEST(ScenarioLoader, ReadsTheTimePriceOfTheShiftAndOfAQueueAwareMethod) {
  const std::string head = kOneRobot;
  const std::string time = "time: {shift_minutes: 60, time_price: 0.3}\n";
  const Scenario s = trustalloc::config::parse_scenario(
      head + time + "methods: {trust: {}, capacity: {time_price: 0.2}, oracle: {}}\n", "x.yaml");
  EXPECT_EQ(s.time->time_price, 0.3);
  EXPECT_FALSE(s.methods[0].time_price);
  EXPECT_EQ(s.methods[1].time_price, 0.2);
  EXPECT_FALSE(s.methods[2].time_price) << "the shift's price";
  EXPECT_EQ(trustalloc::config::parse_scenario(head + "time: {shift_minutes: 60}\n", "x.yaml")
                .time->time_price,
            0.0)
      << "myopic unless asked";
  try {  // the blind rule knows no time to price
    trustalloc::config::parse_scenario(head + time + "methods: {trust: {time_price: 0.2}}\n",
                                       "x.yaml");
    ADD_FAILURE() << "accepted a time price for a trust method";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("time_price only for a queue, capacity or oracle method"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(trustalloc::config::parse_scenario(
                   head + "time: {shift_minutes: 60, time_price: -1}\n", "x.yaml"),
               ConfigError);
}

TEST(ScenarioLoader, ReadsTheTaskSourcesTheCoordinatorTakesRequestsFrom) {
  const std::string head = kOneRobot;
  EXPECT_EQ(trustalloc::config::parse_scenario(head, "x.yaml").task_sources,
            std::vector<std::string>{"task-source"})
      << "the team's own source unless told";
  EXPECT_EQ(
      trustalloc::config::parse_scenario(head + "sources: [task-source, ward-terminal]\n", "x.yaml")
          .task_sources,
      (std::vector<std::string>{"task-source", "ward-terminal"}));
  for (const char* bad : {"sources: []\n", "sources: [a, a]\n", "sources: ['']\n"})
    EXPECT_THROW(trustalloc::config::parse_scenario(head + bad, "x.yaml"), ConfigError) << bad;
}

TEST(ScenarioLoader, ReadsDimensionNamesAndWhatEachListedTaskIs) {
  const std::string text = R"(name: named
dimensions: 2
dimension_names: [precision, strength]
tasks: {count: 3, distribution: list, file: described-tasks.csv}
outcome: {model: logistic}
reward: {success: {weights: 0.5}}
agents:
  - {id: r1, kind: robot, capabilities: [0.5, 0.5], cost: {weights: 0.1}}
)";
  const Scenario s = trustalloc::config::parse_scenario(text, "named.yaml", kData);
  ASSERT_EQ(s.dimension_names.size(), 2u);
  EXPECT_EQ(s.dimension_names[1], "strength");
  ASSERT_EQ(s.task_descriptions.size(), 3u);
  EXPECT_EQ(s.task_descriptions[0], "lift the crate onto shelf B");
  EXPECT_EQ(s.task_descriptions[1], "");
  EXPECT_EQ(s.task_descriptions[2], "weld the frame");
  ASSERT_EQ(s.tasks.tasks().size(), 3u);
  EXPECT_DOUBLE_EQ(s.tasks.tasks()[2][1], 0.9);
  // One name too few, and a name twice.
  const std::string head = text.substr(0, text.find("dimension_names"));
  const std::string tail = text.substr(text.find("tasks:"));
  EXPECT_THROW(trustalloc::config::parse_scenario(head + "dimension_names: [precision]\n" + tail,
                                                  "named.yaml", kData),
               ConfigError);
  EXPECT_THROW(trustalloc::config::parse_scenario(head + "dimension_names: [a, a]\n" + tail,
                                                  "named.yaml", kData),
               ConfigError);
}

TEST(ScenarioLoader, ReadsWhetherTheCoordinatorReplicatesTheBeliefs) {
  const std::string head = kOneRobot;
  using trustalloc::config::parse_scenario;
  EXPECT_TRUE(parse_scenario(head, "x.yaml").team.replicate_beliefs) << "replicated unless told";
  EXPECT_FALSE(
      parse_scenario(head + "team: {beliefs: published}\n", "x.yaml").team.replicate_beliefs);
  EXPECT_TRUE(parse_scenario(head, "x.yaml").team.negotiation.delegates);
  EXPECT_FALSE(parse_scenario(head + "team: {negotiation: {delegates: false}}\n", "x.yaml")
                   .team.negotiation.delegates);
  try {
    parse_scenario(head + "team: {beliefs: mirrored}\n", "x.yaml");
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "team.beliefs");
    EXPECT_NE(std::string(e.what()).find("expected one of replicated | published"),
              std::string::npos)
        << e.what();
  }
}

// Without tasks.count a scenario is open-ended: the team takes tasks until it is stopped.
const std::string kOpenEnded = R"(name: s
dimensions: 1
tasks: {distribution: uniform}
outcome: {model: logistic}
reward: {success: {weights: 0.5}}
kinds: {robot: {cost: {weights: 0.125}}}
agents: [{id: r1, kind: robot, capabilities: [0.5]}]
)";

TEST(ScenarioLoader, ATasksMapWithoutACountIsOpenEnded) {
  const Scenario s = trustalloc::config::parse_scenario(kOpenEnded, "s.yaml");
  EXPECT_TRUE(s.open_ended());
  EXPECT_EQ(s.tasks_per_run, 0);
  EXPECT_FALSE(trustalloc::config::parse_scenario(kOneRobot, "s.yaml").open_ended());
  const Scenario shipped =
      load_scenario(std::string(TRUSTALLOC_SOURCE_DIR) + "/config/scenarios/open-ended.yaml");
  EXPECT_TRUE(shipped.open_ended());
  EXPECT_EQ(shipped.task_sources, (std::vector<std::string>{"task-source", "cyclone-client"}));
}

TEST(ScenarioLoader, AnOpenEndedScenarioRefusesWhatNeedsACount) {
  auto refused = [](const std::string& text, const std::string& key, const std::string& part) {
    try {
      trustalloc::config::parse_scenario(text, "s.yaml");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_GT(e.line(), 0) << e.what();
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  // A shift has its number of tasks; value of information looks ahead over the tasks left.
  refused(kOpenEnded + "time: {shift_minutes: 60}\n", "tasks", "a count with time");
  refused(kOpenEnded + "allocation: {exploration: value-of-information}\n",
          "allocation.exploration", "a horizon");
  const Scenario with_horizon = trustalloc::config::parse_scenario(
      kOpenEnded + "allocation: {exploration: {rule: value-of-information, horizon: 50}}\n",
      "s.yaml");
  EXPECT_TRUE(with_horizon.open_ended());
}

TEST(ScenarioLoader, ACommandThatRunsAFiniteNumberOfTasksRefusesAnOpenEndedScenario) {
  const std::string file = std::string(TRUSTALLOC_SOURCE_DIR) + "/config/scenarios/open-ended.yaml";
  try {
    trustalloc::config::load_finite_scenario(file, "simulate");
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_GT(e.line(), 0);
    EXPECT_EQ(e.key(), "tasks");
    EXPECT_NE(std::string(e.what()).find("`simulate` runs a finite number of tasks"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(trustalloc::config::load_finite_scenario(
                std::string(TRUSTALLOC_SOURCE_DIR) + "/config/scenarios/interop.yaml", "simulate")
                .tasks_per_run,
            20);
}
