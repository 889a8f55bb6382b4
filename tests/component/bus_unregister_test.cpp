// The task-request writer unregisters each task once its result is in (an open-ended task
// source). Fast DDS 2.9.1 (to 2.13 at least) walks the writer's history backwards in
// StatefulWriter::check_acked_status and, for an acknowledged unregistration, removes every change
// of that instance from inside the walk (DataWriterHistory::remove_instance_changes). With more
// than one change per instance in the history (KEEP_ALL: the sample and its unregistration) the
// walk's iterator is left on shifted elements and can spin for good at the history's first
// change, holding the writer's mutex. The task-request profile is KEEP_LAST 1: an unregistration
// replaces the instance's sample when it is written, so the walk only ever removes the change it
// is at. Domain 213.
//
// The ask protocol's announcements and preferences go the same way (domain 211).

#include "bus_fixture.hpp"

#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

namespace trustalloc::test {
namespace {

// A bus on UDP only, as a process of the team has.
dds::BusOptions udp(int domain, const char* name) {
  auto o = bus_options(domain, name);
  o.transport = dds::Transport::Udp;
  return o;
}

TaskRequest request(std::uint64_t id) {
  TaskRequest t;
  t.task_id = id;
  t.requirements = Vector::Constant(2, 0.5);
  return t;
}

TEST(BusUnregister, AWriterUnregisteringTasksDoneBeforeTheyWereAcknowledgedKeepsWriting) {
  constexpr int kDomain = 213;
  // Two buses of one process, as two processes: within a process Fast DDS hands each sample to
  // a local reader at once (acknowledged as written), which never batches acknowledgements.
  eprosima::fastrtps::LibrarySettingsAttributes library;
  library.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(library);
  std::atomic<std::uint64_t> heard{0};
  Inbox<TaskRequest> last;
  RejectionLog rejections;
  dds::Bus coordinator(default_team(), udp(kDomain, "coordinator"), rejections.rejection_handler());
  dds::Bus source(default_team(), udp(kDomain, "source"), rejections.rejection_handler());
  constexpr std::uint64_t kRounds = 10;
  coordinator.on_task_request([&](const TaskRequest& t) {
    ++heard;
    if (t.task_id == 2 * kRounds) last.push(t);
  });
  source.advertise(dds::Topic::TaskRequests);
  ASSERT_TRUE(wait_matched(source, coordinator, dds::Topic::TaskRequests));

  // What provoked it in an hour's soak: a task done before its sample was acknowledged (its
  // sample and its unregistration in one acknowledgement, with the next task's sample), from a
  // history that held nothing acknowledged before. Each round writes that, lets it be
  // acknowledged (a heartbeat period, 50 ms), then unregisters the next task too and lets the
  // history empty.
  for (std::uint64_t round = 0; round < kRounds; ++round) {
    const std::uint64_t a = 2 * round, b = a + 1;
    ASSERT_TRUE(source.publish(request(a))) << "round " << round;
    ASSERT_TRUE(source.unregister_task(a)) << "round " << round;
    ASSERT_TRUE(source.publish(request(b))) << "round " << round;
    std::this_thread::sleep_for(std::chrono::milliseconds(120));
    ASSERT_TRUE(source.unregister_task(b)) << "round " << round;
    std::this_thread::sleep_for(std::chrono::milliseconds(120));
  }
  ASSERT_TRUE(source.publish(request(2 * kRounds)))
      << "the writer was blocked after " << heard << " tasks";
  EXPECT_TRUE(last.pop().has_value()) << "the last task did not arrive; " << heard << " did";
  EXPECT_EQ(heard.load(), 2 * kRounds + 1);
  // And the reader forgot every unregistered task, and holds the one still registered.
  EXPECT_TRUE(coordinator.holds_instance(dds::Topic::TaskRequests, 2 * kRounds));
  for (std::uint64_t id = 0; id < 2 * kRounds; ++id)
    EXPECT_TRUE(
        eventually([&] { return !coordinator.holds_instance(dds::Topic::TaskRequests, id); },
                   kDeliveryTimeout))
        << "task " << id;
  EXPECT_EQ(rejections.size(), 0u);
}

// The ask protocol's topics are keyed by task too: the coordinator unregisters a final task's
// announcement and each agent its preference (the services do, on the result). Their readers
// then forget the task; alive, each would hold one instance per task for good, and refuse every
// task past their 100,000 instances. Domain 211.
TEST(BusUnregister, AFinalTasksAnnouncementAndPreferencesLeaveTheirReaders) {
  constexpr int kDomain = 211;
  constexpr std::uint64_t kTasks = 20;
  Inbox<TaskAnnouncement> announced;
  Inbox<Preference> preferred;
  RejectionLog rejections;
  dds::Bus coordinator(default_team(), udp(kDomain, "coordinator"), rejections.rejection_handler());
  dds::Bus agent(default_team(), udp(kDomain, "alice"), rejections.rejection_handler());
  coordinator.on_preference(preferred.handler());
  agent.on_announcement(announced.handler());
  coordinator.advertise(dds::Topic::Announcements);
  agent.advertise(dds::Topic::Preferences);
  ASSERT_TRUE(wait_matched(coordinator, agent, dds::Topic::Announcements));
  ASSERT_TRUE(wait_matched(agent, coordinator, dds::Topic::Preferences));

  const std::string alice = default_team().agents[0].id;
  for (std::uint64_t id = 0; id < kTasks; ++id) {
    TaskAnnouncement a;
    a.task_id = id;
    a.requirements = Vector::Constant(2, 0.5);
    a.reward_success = 0.5;
    a.ask = true;
    ASSERT_TRUE(coordinator.publish(a));
    ASSERT_TRUE(announced.pop().has_value()) << "task " << id;
    Preference p;
    p.task_id = id;
    p.agent = 0;  // alice
    p.preferred = 2;
    p.expected_rewards = {0.125, -0.25, 0.375, 0.4375};
    ASSERT_TRUE(agent.publish(p));
    ASSERT_TRUE(preferred.pop().has_value()) << "task " << id;
  }
  EXPECT_TRUE(agent.holds_instance(dds::Topic::Announcements, 0));
  EXPECT_TRUE(coordinator.holds_instance(dds::Topic::Preferences, 0, alice));
  for (std::uint64_t id = 0; id + 1 < kTasks; ++id) {  // the last one still in flight
    EXPECT_TRUE(coordinator.unregister_announcement(id)) << "task " << id;
    EXPECT_TRUE(agent.unregister_preference(id, alice)) << "task " << id;
  }
  EXPECT_FALSE(agent.unregister_preference(kTasks + 5, alice)) << "never written";
  for (std::uint64_t id = 0; id + 1 < kTasks; ++id) {
    EXPECT_TRUE(eventually([&] { return !agent.holds_instance(dds::Topic::Announcements, id); },
                           kDeliveryTimeout))
        << "task " << id;
    EXPECT_TRUE(
        eventually([&] { return !coordinator.holds_instance(dds::Topic::Preferences, id, alice); },
                   kDeliveryTimeout))
        << "task " << id;
  }
  EXPECT_TRUE(agent.holds_instance(dds::Topic::Announcements, kTasks - 1));
  EXPECT_TRUE(coordinator.holds_instance(dds::Topic::Preferences, kTasks - 1, alice));
  EXPECT_EQ(rejections.size(), 0u);
}

}  // namespace
}  // namespace trustalloc::test
