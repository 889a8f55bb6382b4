#pragma once
/// The coordinator's process, without its transport: a Coordination (libs/core) plus the rules
/// that make it a service — the team's assembly before the first decision, resuming from the
/// ledger on disk (as a standby of itself until the team is back), the hot standby's take-over,
/// the ledger saved before what it decided is published, its status, and the run's summary.
/// Everything it sends goes through a CoordinatorPort: Fast DDS in the coordinator process
/// (services/common), a recorder in the tests.
///
/// Usage (inputs on one thread):
///   node::CoordinatorNode node(scenario, port, log, options);
///   node.on_beliefs(update, now);  node.on_task(request, now);
///   node.after_inputs(now);        // saved, then published
///   node.tick(now);                // assembly, take-over, liveliness, status, summary

#include "trustalloc/core/coordination.hpp"
#include "trustalloc/core/pacing.hpp"
#include "trustalloc/report/team_summary.hpp"

#include <spdlog/logger.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace trustalloc::store {
class LedgerStore;
}

namespace trustalloc::node {

/// What a coordinator node sends, and what it asks of its transport.
class CoordinatorPort {
 public:
  virtual ~CoordinatorPort() = default;
  virtual void publish(const TaskAnnouncement& announcement) = 0;
  virtual void publish(const negotiation::Call& call) = 0;  ///< to its parties
  virtual void publish(const negotiation::Transcript& transcript) = 0;
  virtual void publish(const std::vector<Assignment>& decisions) = 0;  ///< a burst's, to the team
  virtual void publish(const std::vector<TaskResult>& results) = 0;    ///< a burst's, in order
  virtual void publish(const CoordinatorStatus& status) = 0;
  /// The team's description, once this coordinator decides (docs/interop.md).
  virtual void publish_team(const std::string& coordinator_id) = 0;
  /// Says the process is alive to every reader of its decisions (over DDS: the MANUAL_BY_TOPIC
  /// writers' 1 s lease); called at least every 0.25 s.
  virtual void assert_liveliness() = 0;
  /// Agents' readers of the decisions matched (a tool's reader counts too).
  virtual int decision_readers() const = 0;
  /// While the team assembles (DDS Security: a stalled handshake makes the process rejoin).
  /// True when it rejoined: the task requests heard so far come again.
  virtual bool check_handshakes(double now) = 0;
  /// No handshake left open (always true without DDS Security).
  virtual bool handshakes_settled(double now) const = 0;
};

struct CoordinatorOptions {
  std::string id = "coordinator";  ///< its name on the bus and in the status
  std::uint64_t incarnation = 0;   ///< changes when the process restarts
  bool standby = false;  ///< a hot standby: follows the primary, takes over when it is lost
  std::string state;     ///< the ledger's SQLite database; empty: none
  std::string summary;   ///< where to write the run's summary (JSON); empty: nowhere
  double assemble_timeout = 30.0;  ///< decide anyway after this long without the whole team
  bool stay = false;               ///< keep running after the run's tasks are done
  std::function<void()> stop;      ///< called when the process should stop
  /// A standby takes over this long after it saw the primary's liveliness expire: the agents'
  /// readers release the primary's (EXCLUSIVE) instances when the same 1 s lease runs out for
  /// them, at about the same moment but not exactly; a sample published before an agent let
  /// go of the primary is dropped by that agent.
  double take_over_margin = 0.3;
  /// The bus's liveliness scale for this team (dds::liveliness_scale): the writers' 1 s lease
  /// and so the 0.25 s between assertions are that much longer.
  double liveliness_scale = 1.0;
  /// A scenario with time run in virtual time (Coordination::run_in_virtual_time): the clock
  /// goes out in the status as soon as it moves.
  bool virtual_time = false;
  /// A pipelined team's results wait up to this long (seconds) or a quarter of the staleness
  /// to go out together (pipelined_pacing); every other team's go at once.
  double results_period = 0.005;
};

class CoordinatorNode {
 public:
  /// `now`: the process's start (monotonic seconds). Resumes from `options.state` when it holds
  /// a ledger (throws store::StoreError when it cannot be used).
  CoordinatorNode(const Scenario& scenario, CoordinatorPort& port, spdlog::logger& log,
                  CoordinatorOptions options, double now);
  ~CoordinatorNode();
  CoordinatorNode(const CoordinatorNode&) = delete;
  CoordinatorNode& operator=(const CoordinatorNode&) = delete;

  // Inputs.
  void on_task(const TaskRequest& t, double now);
  void on_beliefs(const BeliefUpdate& b, double now);
  void on_preference(const Preference& p, double now);
  void on_outcome(const Outcome& o, double now);
  void on_reply(const negotiation::Reply& r, double now);
  void on_agent_status(const AgentStatus& s, double now);
  /// An agent status writer's liveliness expired (`agent`: whose, when it had been heard).
  void on_agent_lost(const std::string& writer, std::optional<AgentIndex> agent, double now);
  /// The agent's status writer is alive again: a lost agent is back (a cut healed).
  void on_agent_back(std::optional<AgentIndex> agent, double now);
  // A standby's inputs: the primary's decisions, results, status and liveliness.
  void on_decision(const Assignment& a, double now);
  void on_result(const TaskResult& r, double now);
  void on_primary_status(const CoordinatorStatus& s);
  void on_primary_lost(const std::string& writer, double now);
  /// A sample the transport dropped (a negotiation reply's is named in the transcript too).
  void on_rejected(Rejection r, const std::string& topic, const std::string& sender,
                   bool negotiation_reply, double now);

  // The event loop's hooks.
  void tick(double now);
  /// Saves what changed, then publishes what the burst decided (`now`: monotonic seconds).
  void after_inputs(double now);
  /// Seconds from `now` until held results are due (infinity: none held). The service ticks by
  /// then.
  double next_results_in(double now) const;

  /// The process stops (SIGINT/SIGTERM), its loop ended: an open-ended team's active coordinator
  /// publishes the results it holds, writes its summary (what it did so far; tasks not final
  /// are in flight, not lost) and its last status. A finite run's summary is written when its
  /// tasks are done, not here.
  void stop(double now);

  const Coordination& coordination() const { return coordination_; }
  bool started() const { return started_; }  ///< deciding (the team assembled)
  /// Something is timed by the tick: the assembly, a task not final (negotiation rounds,
  /// republishing, reallocation), or a standby watching the primary. Otherwise the tick only
  /// renews the liveliness and may write the summary: the service ticks less often.
  bool timing() const;
  bool summary_written() const { return summary_written_; }

 private:
  void check(std::optional<Rejection> r, const char* what, std::uint64_t id);
  void start_deciding(double now);
  void assemble(double now);
  void maybe_summarise(double now);
  void write_summary();
  report::TeamSummary summary() const;
  void publish_status(bool finished);
  // The agents whose beliefs it lacks: a gap, or nothing heard yet.
  std::vector<AgentIndex> beliefs_wanted() const;
  void maybe_publish_status(double now);
  bool all_heard() const;
  void publish_results(double now, bool force);

  const Scenario& scenario_;
  CoordinatorPort& port_;
  spdlog::logger& log_;
  CoordinatorOptions options_;
  std::unique_ptr<store::LedgerStore> db_;
  std::vector<LedgerRecord> saved_;  // the previous incarnation's ledger (until restored)
  bool resuming_ = false;
  Coordination coordination_;
  Coordination::Output out_;
  std::vector<report::AgentReport> reports_;
  std::vector<bool> heard_;
  std::vector<TaskRequest> early_;  // requests heard before the team assembled
  bool started_ = false;
  const double start_;
  std::optional<double> primary_lost_at_, took_over_at_;
  double last_status_ = 0, finished_at_ = 0, last_assert_ = -1e9, last_waiting_;
  double published_clock_ = -1;  // virtual time: the clock of the last status
  Pacing results_pacing_;
  std::vector<TaskResult> held_results_;  // to publish together (results_pacing_)
  bool summary_written_ = false;
  std::tuple<std::uint64_t, std::uint64_t, bool, std::vector<AgentIndex>, std::vector<AgentIndex>>
      last_progress_;
};

}  // namespace trustalloc::node
