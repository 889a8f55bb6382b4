#pragma once
/// One team member's process, without its transport: an AgentLogic (libs/core) plus the rules
/// that make it a service — when to introduce itself, what it resumes from its database, that a
/// burst is saved before its outcomes are published, what it says again to a restarted
/// coordinator, when its beliefs and status go out. Everything it sends goes through an
/// AgentPort: Fast DDS in the trust-agent process (services/common), a recorder in the tests.
///
/// Usage (inputs on one thread, e.g. a service::EventLoop's):
///   node::AgentNode node(scenario, self, incarnation, port, log, options);
///   node.on_direct_assignment(a);   // simulated: executed at once, its outcome queued
///   node.after_inputs();            // saved, then published, in one sample
///   node.publish_state();           // beliefs (what changed) and status, when they changed
///   node.tick(now);                 // introduction, periodic status

#include "trustalloc/core/agent_logic.hpp"
#include "trustalloc/core/agent_work.hpp"
#include "trustalloc/core/messages.hpp"
#include "trustalloc/core/pacing.hpp"
#include "trustalloc/core/scenario.hpp"

#include <spdlog/logger.h>

#include <functional>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace trustalloc::store {
class AgentStore;
}

namespace trustalloc::node {

/// What an agent node sends, and the one thing it asks of its transport.
class AgentPort {
 public:
  virtual ~AgentPort() = default;
  virtual void publish(const std::vector<Outcome>& outcomes) = 0;  ///< one sample, a burst's
  virtual void publish(const BeliefUpdate& update) = 0;
  virtual void publish(const Preference& preference) = 0;
  virtual void publish(const negotiation::Reply& reply) = 0;
  virtual void publish(const AgentStatus& status) = 0;
  /// Tells the team this agent is alive without a sample (over DDS: the status writer's
  /// MANUAL_BY_TOPIC liveliness, one heartbeat to each reader and no acknowledgement).
  virtual void assert_liveliness() = 0;
  /// True once the coordinator hears this agent and it hears the coordinator (over DDS: the
  /// coordinator's readers of outcomes and beliefs and its writers of assignments and results
  /// matched, and no DDS Security handshake left open). Asked on every tick until then.
  virtual bool coordinator_ready(double now) = 0;
  /// What is still missing, for the log while the node waits.
  virtual std::string waiting_for() const = 0;
};

struct AgentOptions {
  std::string state;  ///< SQLite database (store::AgentStore); empty: none
  /// How a task gets done: empty, simulated at once (the outcome model's draw); otherwise
  /// handed to this function, which reports back through AgentNode::finish (a person, later).
  std::function<void(const Assignment&)> execute;
  double introduction_timeout = 30.0;  ///< introduce itself anyway after this long (seconds)
  /// The status, or when it has not changed a liveliness assertion, at least this often (the
  /// status writer's lease is 2 s).
  double status_period = 0.45;
  /// The bus's liveliness scale for this team (dds::liveliness_scale): the status writer's lease
  /// and so status_period are that much longer.
  double liveliness_scale = 1.0;
  /// A scenario with time: shift seconds per real second (480: an 8-hour shift in a minute).
  /// A simulated agent then executes its tasks from a FIFO queue (ExecutionQueue) as the shift
  /// goes by: each takes its duration, one waiting past max_wait is missed. 0: virtual time, the
  /// coordinator's clock (CoordinatorStatus::clock; a person in the loop needs a time scale).
  double time_scale = 0.0;
  /// A team whose coordinator replicates the beliefs (replicates_beliefs): a belief delta at
  /// most this often (seconds). No decision waits for it; it checks the coordinator's replica.
  /// Every belief, when asked for, goes at once. Needs `clock`.
  double belief_period = 0.2;
  /// A pipelined team (pipelined_pacing): a delta waits up to this long (seconds) or a quarter
  /// of the staleness in outcomes learned. Needs `clock`.
  double pipelined_belief_period = 0.005;
  /// A pipelined team: its outcomes wait up to this long (seconds) or a quarter of the
  /// staleness, to go in one sample (each held one keeps a slot of max_in_flight). Needs `clock`.
  double pipelined_outcome_period = 0.002;
  /// Seconds on a steady clock: when a task reached the agent (the shift's clock starts at the
  /// first, from its arrival).
  std::function<double()> clock;
};

class AgentNode {
 public:
  /// Resumes from `options.state` when it holds a previous incarnation (throws
  /// store::StoreError when that database cannot be used).
  AgentNode(const Scenario& scenario, AgentIndex self, std::uint64_t incarnation, AgentPort& port,
            spdlog::logger& log, AgentOptions options);
  ~AgentNode();
  AgentNode(const AgentNode&) = delete;
  AgentNode& operator=(const AgentNode&) = delete;

  // Inputs.
  void on_assignment(const Assignment& a);         ///< a decision, broadcast
  void on_direct_assignment(const Assignment& a);  ///< a decision sent to this agent alone
  void on_result(const TaskResult& r);  ///< a task's final state: how it learns its peers
  void on_coordinator_status(const CoordinatorStatus& s);
  void on_call(const negotiation::Call& c);         ///< a negotiation round
  void on_announcement(const TaskAnnouncement& a);  ///< the Ask protocol's question
  void on_beliefs_reader_joined();                  ///< a late reader missed the deltas so far
  /// A sample the transport dropped before it got here (undecodable, an impostor, ...).
  void on_rejected(Rejection r, const std::string& topic, const std::string& sender);
  /// A task handed to options.execute is done; not reported when it was reallocated meanwhile.
  /// Over a shift, a person's task took from its start to now, or `minutes` when given.
  void finish(const Assignment& task, bool success, std::optional<double> minutes = {});
  /// The person refused `task` (AgentOptions::execute): the refusal goes to the coordinator,
  /// which gives the task to someone else.
  void refuse(const Assignment& task);
  /// A person in the loop over a shift says how loaded they are, 1 (rested) to 9 (exhausted):
  /// their capacity filter takes it in, and their next outcome carries it to the coordinator.
  void self_report(int level, double now);
  /// Whether the scenario's self-report period has passed since their last report.
  bool self_report_due(double now) const;

  // The event loop's hooks.
  /// Introduction while not introduced; every status_period the status, or a liveliness
  /// assertion when it is the one published last; with time, the queue's tasks that finished or
  /// were missed by now (saved and published at once).
  void tick(double now);
  /// With time: seconds from `now` until the queue's next start or finish (infinity: nothing
  /// to do). The service ticks by then.
  double next_work_in(double now) const;
  /// Seconds from `now` until a belief delta held back (belief_period, or a pipelined team's
  /// pacing) is due (infinity: none). The service ticks by then.
  double next_beliefs_in(double now) const;
  /// Seconds from `now` until held outcomes (a pipelined team's pacing) are due (infinity:
  /// none). The service ticks by then.
  double next_outcomes_in(double now) const;
  void after_inputs();   ///< saves the burst (one transaction), then publishes its outcomes
  void publish_state();  ///< beliefs (what changed, or all when asked) and status, if changed

  bool introduced() const { return introduced_; }

  /// Seconds between two statuses (or renewals of an unchanged one): status_period times the
  /// liveliness scale. The service times its tick by it once introduced.
  double status_period() const { return options_.status_period * options_.liveliness_scale; }
  const AgentLogic& logic() const { return agent_; }
  std::size_t resumed_tasks() const { return resumed_.to_execute.size(); }  ///< held at resume

 private:
  void check(std::optional<Rejection> r, const char* what, std::uint64_t task_id);
  void flush();  // acts on out_: publishes answers, executes tasks
  void journal(AgentLogic::Output& o);
  AgentStatus current_status() const;
  void publish_status();
  void publish_outcomes();  // what is held, when due (outcome_pacing_)

  const Scenario& scenario_;
  const AgentIndex self_;
  const std::uint64_t incarnation_;
  AgentPort& port_;
  spdlog::logger& log_;
  AgentOptions options_;
  AgentLogic agent_;
  AgentLogic::Output out_;
  std::unique_ptr<store::AgentStore> db_;
  std::vector<Assignment> accepted_;     // to save with the next burst
  std::vector<LearnedOutcome> learned_;  // to save with the next burst
  std::vector<Outcome> outcomes_;        // to publish at the end of the burst
  std::vector<Outcome> to_republish_;    // saved by the previous incarnation, perhaps unpublished
  AgentLogic::Output resumed_;           // the previous incarnation's tasks in hand
  std::unordered_map<std::string, std::uint64_t> coordinators_;  // id → incarnation
  bool introduced_ = false;
  bool beliefs_dirty_ = false, status_dirty_ = false, beliefs_full_ = false;
  Pacing belief_pacing_;               // when a delta goes: belief_period, pipelined, or at once
  bool awaited_ = false;               // ... at once when the coordinator waits for our beliefs
  std::uint64_t beliefs_sent_at_ = 0;  // outcomes processed when the last update went out
  Pacing outcome_pacing_;              // when held outcomes go: pipelined, or at once
  double started_ = -1.0, last_status_ = -1e9, last_waiting_ = -1.0;
  std::optional<AgentStatus> published_status_;  // the last one published
  // With time: the simulated agent's work with a person's estimate of their own fatigue (the
  // `capacity` method's filter, docs/capacity.md), and the steady-clock second of shift minute 0.
  std::optional<AgentWork> work_;
  std::optional<ObservedWork> observed_;  // a person in the loop instead (options.execute)
  std::optional<double> shift_origin_;
  // Virtual time: the coordinator's clock and the latest task it says it gave us (1 + its id),
  // the latest we received, the minute our work reached, and the outcomes published (what our
  // status says).
  bool virtual_time_ = false;
  double clock_ = -1, clock_reached_ = -1;
  std::uint64_t given_ = 0, received_ = 0, outcomes_published_ = 0;
  void anchor_shift(double arrival);
  /// Virtual time: the work up to the coordinator's clock once every task it gave us is here.
  void follow_clock();
  /// The queue's finished and missed tasks up to `minute`, as outcomes; true if there were any.
  bool advance_work(double minute);
  double shift_minute(double now) const;
  double real_time(double minute) const;
  void work_until(double now);
};

}  // namespace trustalloc::node
