// A hostile participant on the team's domain injects malformed and inconsistent samples while a
// team runs: wrong dimension, NaN, out of range, unknown agent, an outcome for someone else's
// task, duplicates and replays. Every one must be dropped and counted, and the team must make
// exactly the decisions it makes without them.
#include "team_process.hpp"

#include "trustalloc.h"
#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/core/simulation.hpp"
#include "trustallocPubSubTypes.h"

#include <gtest/gtest.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <chrono>
#include <cmath>
#include <functional>
#include <future>
#include <map>
#include <mutex>
#include <thread>

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;
using namespace trustalloc;

namespace {

const std::string kSource = TRUSTALLOC_SOURCE_DIR;
constexpr int kDomain = 124;

// Calls `on_sample` for every valid sample of type T.
template <typename T>
class Listener : public fdds::DataReaderListener {
 public:
  explicit Listener(std::function<void(const T&)> on_sample) : on_sample_(std::move(on_sample)) {}
  void on_data_available(fdds::DataReader* reader) override {
    T sample;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) on_sample_(sample);
    }
  }

 private:
  std::function<void(const T&)> on_sample_;
};

// A participant that speaks the team's topics with raw IDL types, bypassing libs/dds.
class Rogue {
 public:
  Rogue() {
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    factory->load_XML_profiles_file(kSource + "/config/qos/trustalloc.xml");
    participant_ = factory->create_participant(kDomain, fdds::PARTICIPANT_QOS_DEFAULT);
    publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  }
  ~Rogue() {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }

  template <typename PubSub>
  fdds::DataWriter* writer(const std::string& name) {
    return publisher_->create_datawriter_with_profile(topic<PubSub>(name), name);
  }

  template <typename PubSub, typename T>
  void read(const std::string& name, std::function<void(const T&)> on_sample) {
    listeners_.push_back(std::make_unique<Listener<T>>(std::move(on_sample)));
    subscriber_->create_datareader_with_profile(topic<PubSub>(name), name, listeners_.back().get());
  }

 private:
  template <typename PubSub>
  fdds::Topic* topic(const std::string& name) {
    const std::string full = "trustalloc/" + name;
    if (auto* existing = topics_[full]) return existing;
    fdds::TypeSupport type(new PubSub());
    type.register_type(participant_);
    return topics_[full] =
               participant_->create_topic(full, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  }

  fdds::DomainParticipant* participant_;
  fdds::Publisher* publisher_;
  fdds::Subscriber* subscriber_;
  std::map<std::string, fdds::Topic*> topics_;
  std::vector<std::unique_ptr<fdds::DataReaderListener>> listeners_;
};

int matched(fdds::DataWriter* w) {
  fdds::PublicationMatchedStatus s;
  w->get_publication_matched_status(s);
  return s.current_count;
}

// Claiming the team's own source: without DDS Security the id is only the request's word.
msg::TaskRequest task(std::uint64_t id, std::vector<double> requirements) {
  msg::TaskRequest t;
  t.task_id(id);
  t.source_id("task-source");
  t.requirements(std::move(requirements));
  return t;
}

msg::OutcomeBatch outcome(std::uint64_t id, const std::string& agent, bool success) {
  msg::OutcomeEntry e;
  e.task_id(id);
  e.success(success);
  msg::OutcomeBatch o;
  o.agent_id(agent);
  o.entries({e});
  return o;
}

}  // namespace

TEST(RoguePublisher, EveryBadSampleIsDroppedAndCountedAndTheTeamCarriesOn) {
  const std::string scenario_file = kSource + "/tests/system/data/team-artificial.yaml";
  Rogue rogue;
  std::mutex mutex;
  std::optional<msg::AssignmentEntry> first;
  std::map<std::uint64_t, msg::OutcomeBatch>
      outcomes_seen;                             // outcomes may arrive before assignments
  std::optional<msg::BeliefUpdate> old_beliefs;  // the first beliefs of arm we hear
  int newer_beliefs = 0;                         // arm's updates heard since, of later versions
  rogue.read<msg::AssignmentBatchPubSubType, msg::AssignmentBatch>(
      "assignments", [&](const msg::AssignmentBatch& a) {
        std::lock_guard<std::mutex> l(mutex);
        if (!first && !a.entries().empty()) first = a.entries().front();
      });
  rogue.read<msg::OutcomeBatchPubSubType, msg::OutcomeBatch>(
      "outcomes", [&](const msg::OutcomeBatch& o) {
        std::lock_guard<std::mutex> l(mutex);
        for (const auto& e : o.entries()) {
          msg::OutcomeBatch one = o;  // a replay of exactly this outcome
          one.entries({e});
          outcomes_seen.emplace(e.task_id(), one);
        }
      });
  rogue.read<msg::BeliefUpdatePubSubType, msg::BeliefUpdate>(
      "beliefs", [&](const msg::BeliefUpdate& b) {
        std::lock_guard<std::mutex> l(mutex);
        if (b.agent_id().to_string() != "arm") return;
        if (!old_beliefs) {
          old_beliefs = b;
        } else if (b.version() > old_beliefs->version()) {
          ++newer_beliefs;
        }
      });
  auto* tasks = rogue.writer<msg::TaskRequestPubSubType>("task_requests");
  auto* outcomes = rogue.writer<msg::OutcomeBatchPubSubType>("outcomes");
  auto* beliefs = rogue.writer<msg::BeliefUpdatePubSubType>("beliefs");
  auto* preferences = rogue.writer<msg::PreferencePubSubType>("preferences");
  ASSERT_TRUE(tasks && outcomes && beliefs && preferences);

  // 300 tasks at 25/s: 12 s, time enough for the rogue to be matched on a loaded machine (at
  // 100/s the team once finished before it was, under ctest -j2, and the test never started).
  auto team = std::async(std::launch::async, [&] {
    return test::run_team(scenario_file, kDomain, "rogue", "--rate 25");
  });

  // Wait until there is something to replay and the coordinator can hear us: our outcomes and
  // beliefs writers match the coordinator's reader and our own (a writer matches the readers of
  // its own participant too). Agents read no outcomes: they learn from the coordinator's results.
  constexpr int kOutcomeReaders = 2, kBeliefReaders = 2;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  auto ready = [&] {
    std::lock_guard<std::mutex> l(mutex);
    // Arm published two updates newer than the v we replay (one per belief period): the
    // coordinator, which decides without waiting for them, has heard the first by then.
    return first && outcomes_seen.count(first->task_id()) && old_beliefs && newer_beliefs >= 2 &&
           matched(tasks) >= 1 && matched(outcomes) >= kOutcomeReaders &&
           matched(beliefs) >= kBeliefReaders && matched(preferences) >= 1;
  };
  while (!ready() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(ready()) << "the team never got going";

  const Scenario scenario = config::load_scenario(scenario_file);
  const std::string assignee = first->assignee().to_string();
  const std::string other = assignee == "arm" ? "rover" : "arm";
  auto t1 = task(100000, {0.1, 0.2, 0.3});      // wrong dimension
  auto t2 = task(100001, {0.1, std::nan("")});  // not finite
  auto t3 = task(100002, {0.1, 1.5});           // out of range
  auto t4 = task(0, {0.1, 0.1});                // a second task 0: duplicate
  auto t5 = task(100003, {0.1, 0.1});           // a source nobody declared
  t5.source_id("rogue");
  auto o1 = outcome(first->task_id(), "mallory", true);  // unknown agent
  auto o2 = outcome(first->task_id(), other, true);      // someone else's task
  auto o3 = outcomes_seen.at(first->task_id());          // a replay: duplicate
  auto b1 = *old_beliefs;                                // a replay of older beliefs: stale
  msg::Preference p1;                                    // unknown agent
  p1.task_id(1);
  p1.agent_id("mallory");
  p1.preferred("arm");
  p1.expected_rewards(std::vector<double>(scenario.agents.size(), 0.1));
  for (auto* t : {&t1, &t2, &t3, &t4, &t5}) ASSERT_TRUE(tasks->write(t));
  for (auto* o : {&o1, &o2, &o3}) ASSERT_TRUE(outcomes->write(o));
  ASSERT_TRUE(beliefs->write(&b1));
  ASSERT_TRUE(preferences->write(&p1));

  const auto run = team.get();
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto& s = run.summary;
  const auto& rejected = s["rejected"];
  EXPECT_EQ(rejected["wrong_dimension"], 1) << rejected;
  EXPECT_EQ(rejected["not_finite"], 1) << rejected;
  EXPECT_EQ(rejected["out_of_range"], 1) << rejected;
  EXPECT_EQ(rejected["unknown_agent"], 2) << rejected;
  EXPECT_EQ(rejected["not_assignee"], 1) << rejected;
  EXPECT_EQ(rejected["duplicate"], 2) << rejected;
  EXPECT_EQ(rejected["stale"], 1) << rejected;
  EXPECT_EQ(rejected["unknown_source"], 1) << rejected;
  EXPECT_EQ(rejected["total"], 10) << rejected;
  for (const auto& [id, agent] : s["agents"].items()) {
    // The bad outcomes reach the coordinator only: no agent reads outcomes.
    EXPECT_EQ(agent["rejected_samples"], 0) << id;
  }

  // Unaffected: every task done once, and the same decisions as without the rogue.
  EXPECT_EQ(s["tasks_completed"], 300);
  EXPECT_EQ(s["tasks_lost"], 0);
  EXPECT_EQ(s["tasks_duplicated"], 0);
  Scenario central_scenario = scenario;
  central_scenario.methods = {MethodSpec::of("trust", MethodKind::Trust)};
  const auto central = simulate(central_scenario, 1, scenario.seed).methods[0].first_run;
  ASSERT_EQ(s["assignments"].size(), central.size());
  for (std::size_t t = 0; t < central.size(); ++t) {
    ASSERT_EQ(s["assignments"][t]["agent"], scenario.agents[central[t].agent].id) << "task " << t;
  }
}
