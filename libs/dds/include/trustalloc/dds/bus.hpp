#pragma once
/// The team's DDS bus: one participant, the topics of idl/trustalloc.idl, core values in and out.
/// Nothing here exposes Fast DDS or generated types. Every received sample is validated
/// (dimension, range, finiteness, known ids) before a handler sees it; a bad one is dropped and
/// reported to the rejection handler with its sender.
///
/// Usage:
///   trustalloc::dds::Bus bus(scenario, {.domain = 7}, on_reject);
///   bus.on_assignment([](const Assignment& a) { ... });   // handlers run on DDS threads
///   bus.publish(TaskRequest{1, task});

#include "trustalloc/core/messages.hpp"
#include "trustalloc/core/negotiation.hpp"
#include "trustalloc/core/scenario.hpp"
#include "trustalloc/dds/topics.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace trustalloc::dds {

/// What a bus let through from one other participant: the samples of each topic (indexed by
/// Topic) that passed validation (and, when secured, the per-agent partition check) and reached
/// a handler. The process's logic may still refuse one (a duplicate, an outcome of someone
/// else's task); this counts what got past the middleware and the bus.
struct SenderCounts {
  std::string participant;                            ///< its GUID prefix, as Bus::guid() prints it
  std::array<std::uint64_t, kTopicCount> accepted{};  ///< by topic
};

/// Which transports the participant uses.
enum class Transport {
  Default,  ///< the QoS file's: config/qos/trustalloc.xml has UDPv4 only, data sharing off (no
            ///< shared memory: it does not survive a SIGKILL, docs/reliability.md)
  Udp,      ///< UDPv4 only, data sharing off, whatever the QoS file says
};

/// DDS Security of a bus (docs/security.md): PKI-DH authentication, Access-Permissions,
/// AES-GCM-GMAC encryption, with the files `trustalloc security init` writes.
struct SecurityOptions {
  /// That directory; empty: no DDS Security (the services take the scenario file's
  /// `security.credentials` when no other is given: config::Deployment).
  std::string credentials;
  /// Join without security even when the team has it (a rogue participant, in tests).
  bool none = false;
  /// Whose credentials (DIR/<identity>/); empty: the participant name ("trustalloc-status" is
  /// `status`).
  std::string identity;
  /// Tests and `trustalloc rogue` only: publish agent topics in this agent's partition instead
  /// of the identity's own (which access control then refuses).
  std::string partition_of;
};

/// How to build the bus.
struct BusOptions {
  int domain = 0;        ///< DDS domain id
  std::string qos_file;  ///< XML profiles; empty: the installed config/qos/trustalloc.xml
  std::string participant_name = "trustalloc";  ///< shows in discovery tools
  Transport transport = Transport::Default;     ///< see Transport
  /// "IPv4:PORT" of a Fast DDS discovery server (e.g. `fast-discovery-server -i 0 -l IP -p PORT`):
  /// the participant becomes its CLIENT and discovers only through it. Empty: multicast
  /// (simple) discovery.
  std::string discovery_server;
  /// Multicast (simple) discovery only: whether this participant listens to the announcements
  /// on the domain's multicast group. A participant that does not still announces itself there,
  /// and hears only the participants that heard it, each of which answers it directly: agents
  /// (trust-agent) do not, so an agent discovers its coordinators and the tools that listen,
  /// never its fellow agents, and a team's discovery traffic is linear in its size instead of
  /// quadratic (docs/architecture.md, "Discovery"). A participant that does not listen finds one
  /// started after it only when that one hears its next periodic announcement.
  bool hears_multicast = true;
  /// Strength of this participant's writers on topics with EXCLUSIVE ownership (what the
  /// coordinator publishes): readers take the strongest live writer. The primary coordinator's
  /// is above the hot standby's.
  int ownership_strength = 0;
  /// This process's incarnation (it changes when the process restarts): every sample written
  /// whose type has an incarnation field carries it.
  std::uint64_t incarnation = 0;
  SecurityOptions security;  ///< see SecurityOptions
};

/// Called for every dropped sample: why, on which topic, and the writer's GUID.
/// How much longer than in the QoS profiles the liveliness leases and assertion periods of a
/// team of `team_size` agents are: 1 up to 25 agents, team size / 25 above. Every writer's
/// assertions reach each of its readers, so an idle team's liveliness traffic grows with the
/// team; scaled, each process hears about as many assertions a second whatever the team's size,
/// and a loaded machine does not starve a live process's lease. Every process of a team derives
/// the same factor from the same team, so readers and writers agree.
double liveliness_scale(std::size_t team_size);

using RejectionHandler = std::function<void(Rejection, Topic, const std::string& sender)>;

/// The team's description as a reader hears it on `trustalloc/team` (docs/interop.md): who wrote
/// it, and the team it describes — dimensions and their names, members with their kinds and
/// costs, rewards, sources, `tasks_per_run` (0: open-ended). The rest of `team` is Scenario's
/// defaults (beliefs uninformed): enough for a Bus of that team to read its topics.
struct HeardTeam {
  std::string coordinator_id;
  std::uint32_t protocol_version = 0;
  Scenario team;
};

/// One participant with typed publish and subscribe.
class Bus {
 public:
  /// Joins the domain. `team` (referenced, must outlive the bus) gives the dimensions and agent
  /// ids that received samples are checked against. Throws std::runtime_error when the
  /// participant or a QoS profile cannot be created.
  Bus(const Scenario& team, BusOptions options, RejectionHandler on_reject);
  ~Bus();
  Bus(const Bus&) = delete;
  Bus& operator=(const Bus&) = delete;

  /// Creates the writer of `t` now, so that readers can match before the first sample.
  void advertise(Topic t);
  /// As advertise, but a writer the middleware refuses (DDS Security: credentials whose
  /// permissions predate the topic) is no error: false.
  bool try_advertise(Topic t);
  /// `handler` runs (on a middleware thread) each time this bus's writer of `t` matches one more
  /// reader: how an agent knows to send its full beliefs to a reader that joined late. Not for
  /// Topic::DirectAssignments.
  void on_reader_matched(Topic t, std::function<void()> handler);
  /// Publishes; false when the middleware refused the sample.
  bool publish(const TaskRequest& m);
  bool publish(const TaskAnnouncement& m);  ///< @copydoc publish(const TaskRequest&)
  /// A task source is done with a task (its result is out): its instance is unregistered (and
  /// disposed), so that, once every reader has it, it leaves this writer's durable history and
  /// the readers free it (Fast DDS 2.9 frees a reader's instance only when it is not alive).
  /// What an open-ended team's sources do, or their histories and the coordinator's reader grow
  /// with every task. False when the middleware refused.
  bool unregister_task(std::uint64_t task_id);
  /// The coordinator is done with a task's announcement (the task is final), or an agent with
  /// its preference: unregistered, as unregister_task, so that the agents' readers of
  /// announcements and the coordinator's of preferences forget the task (else one instance per
  /// task each, alive for good, and at 100,000 the reader refuses every new one). False when
  /// the middleware refused, or when this bus never wrote that instance.
  bool unregister_announcement(std::uint64_t task_id);
  bool unregister_preference(std::uint64_t task_id,
                             const std::string& agent_id);  ///< @copydoc unregister_announcement
  bool publish(const Preference& m);    ///< @copydoc publish(const TaskRequest&)
  bool publish(const Assignment& m);    ///< @copydoc publish(const TaskRequest&)
  bool publish(const Outcome& m);       ///< @copydoc publish(const TaskRequest&)
  bool publish(const BeliefUpdate& m);  ///< @copydoc publish(const TaskRequest&)
  /// Decisions in order, as few samples as the IDL bound allows.
  bool publish(const std::vector<Assignment>& batch);
  /// Outcomes of one agent, as few samples as the IDL bound allows.
  bool publish(const std::vector<Outcome>& batch);
  bool publish(const AgentStatus& m);              ///< @copydoc publish(const TaskRequest&)
  bool publish(const CoordinatorStatus& m);        ///< @copydoc publish(const TaskRequest&)
  bool publish(const negotiation::Call& m);        ///< @copydoc publish(const TaskRequest&)
  bool publish(const negotiation::Reply& m);       ///< @copydoc publish(const TaskRequest&)
  bool publish(const negotiation::Transcript& m);  ///< @copydoc publish(const TaskRequest&)
  /// Results in the ledger's order, one sample per 64 (a burst's in one).
  bool publish(const std::vector<TaskResult>& batch);
  bool publish(const TaskResult& m);  ///< one result, one sample
  /// The team's description (its scenario's dimensions, members, rewards and costs, sources),
  /// written by `coordinator_id`: all a client needs besides the domain id (docs/interop.md).
  bool publish_team(const std::string& coordinator_id);
  /// Decisions that all go to agent `assignee`, on Topic::DirectAssignments: only that agent's
  /// reader (partition "to.<id>") receives them. Its writer is created on first use.
  bool publish_direct(AgentIndex assignee, const std::vector<Assignment>& batch);
  /// A negotiation round for party `party` alone, on Topic::DirectCalls (as publish_direct).
  bool publish_direct(AgentIndex party, const negotiation::Call& call);

  /// Subscribes; `handler` runs on a middleware thread for every valid sample from another
  /// participant (own samples are not delivered back).
  void on_task_request(std::function<void(const TaskRequest&)> handler);
  void on_announcement(
      std::function<void(const TaskAnnouncement&)> handler);           ///< @copydoc on_task_request
  void on_preference(std::function<void(const Preference&)> handler);  ///< @copydoc on_task_request
  void on_assignment(std::function<void(const Assignment&)> handler);  ///< @copydoc on_task_request
  void on_outcome(std::function<void(const Outcome&)> handler);        ///< @copydoc on_task_request
  void on_beliefs(std::function<void(const BeliefUpdate&)> handler);   ///< @copydoc on_task_request
  void on_agent_status(
      std::function<void(const AgentStatus&)> handler);  ///< @copydoc on_task_request
  /// The team's description (a bus of any team hears any team's: it is checked on its own).
  void on_team(std::function<void(const HeardTeam&)> handler);
  void on_coordinator_status(
      std::function<void(const CoordinatorStatus&)> handler);  ///< @copydoc on_task_request
  void on_negotiation_call(
      std::function<void(const negotiation::Call&)> handler);  ///< @copydoc on_task_request
  void on_negotiation_reply(
      std::function<void(const negotiation::Reply&)> handler);  ///< @copydoc on_task_request
  void on_negotiation_transcript(
      std::function<void(const negotiation::Transcript&)> handler);  ///< @copydoc on_task_request
  void on_result(std::function<void(const TaskResult&)> handler);    ///< @copydoc on_task_request
  /// The decisions sent directly to agent `self` (publish_direct to it).
  void on_direct_assignment(AgentIndex self, std::function<void(const Assignment&)> handler);
  /// The negotiation rounds sent directly to agent `self` (publish_direct to it).
  void on_direct_call(AgentIndex self, std::function<void(const negotiation::Call&)> handler);
  /// As on_direct_assignment and on_direct_call, but a reader the middleware refuses (DDS
  /// Security: credentials whose permissions predate the topic) is no error: false, and the bus
  /// is as if it had never tried.
  bool try_on_direct_assignment(AgentIndex self, std::function<void(const Assignment&)> handler);
  bool try_on_direct_call(AgentIndex self, std::function<void(const negotiation::Call&)> handler);
  /// Deletes the reader of `t` (its handler is called no more; its writers stop sending to
  /// this process), so that the topic can be subscribed to again later. Nothing when not
  /// subscribed. Not from a handler.
  void unsubscribe(Topic t);
  /// Called when an agent's status writer loses liveliness (its process died or hung), with the
  /// agent whose status that writer published, when one was heard.
  void on_agent_lost(
      std::function<void(const std::string& writer, std::optional<AgentIndex> agent)> handler);
  /// Called when an agent's status writer is alive again (its lease renewed by a sample or a
  /// liveliness assertion): after a loss, the agent is back (a cut healed); also when the writer
  /// first becomes alive. With the agent whose status that writer published, when one was heard.
  void on_agent_back(
      std::function<void(const std::string& writer, std::optional<AgentIndex> agent)> handler);
  /// Called when a coordinator's status writer loses liveliness (subscribe to coordinator
  /// status first: on_coordinator_status).
  void on_coordinator_lost(std::function<void(const std::string& writer)> handler);
  /// Asserts the liveliness of every MANUAL_BY_TOPIC writer created so far. The coordinator's
  /// writers have a 1 s lease (config/qos/trustalloc.xml) times liveliness_scale: call it well
  /// within that.
  void assert_liveliness();

  /// Readers matched with this bus's writer of `t` (0 when not advertised); for the direct
  /// topics, summed over the writers to every agent.
  int matched_readers(Topic t) const;
  /// A direct topic: the agents whose writer has at least one reader matched. Two readers in
  /// one agent's partition (a tool, or an impostor without DDS Security) count once.
  int agents_reached(Topic t) const;
  /// Writers matched with this bus's reader of `t` (0 when not subscribed).
  int matched_writers(Topic t) const;
  /// Whether this bus's reader of `t` (TaskRequests, Announcements or Preferences, whose
  /// instances are tasks; a preference's is also its agent's) still holds the instance of
  /// `task_id`: until its writer unregisters it and the unregistration is taken (what keeps a
  /// long-running team's memory flat). False without a reader.
  bool holds_instance(Topic t, std::uint64_t task_id, const std::string& agent_id = {}) const;
  /// Remote readers and writers of `t` that asked for or offered QoS this bus's endpoint cannot
  /// match (a SHARED reader of an EXCLUSIVE topic, a volatile or best-effort writer of a
  /// transient-local, reliable topic, ...): Fast DDS matches them with nothing, so nothing flows.
  /// (Fast DDS 2.9 does not compare data representations: an XCDR2-only foreign endpoint is
  /// refused by its own DDS, and is not counted here.)
  int incompatible_endpoints(Topic t) const;
  /// Where each such endpoint is told, with a sentence naming topic and policy (default: spdlog's
  /// default logger, as a warning). Called on a DDS thread.
  void on_incompatible_qos(std::function<void(Topic, const std::string& what)> handler);
  /// This participant's GUID prefix, as printed in rejection logs.
  std::string guid() const;
  /// Who this bus heard: every other participant that a sample was delivered from, in the order
  /// first heard (SenderCounts).
  std::vector<SenderCounts> accepted_by_sender() const;

  /// DDS Security only (0 otherwise): how many participants were discovered at least
  /// `patience_s` seconds ago and have neither passed nor failed authentication. With Fast DDS
  /// 2.9 a handshake whose messages were lost (several participants starting at once on a busy
  /// machine) is never completed: the pair stays unauthenticated for good (docs/security.md).
  /// `only_smaller`: count only peers whose GUID prefix is below this participant's, so that of
  /// two participants that both see their handshake stalled, one acts first.
  std::size_t stalled_handshakes(double patience_s, bool only_smaller = false) const;
  /// The other participants of the domain this one has discovered (and not lost since).
  std::size_t discovered_participants() const;
  /// Leaves the domain and joins it again as a new participant (a new GUID), with the same
  /// writers, readers and handlers; every handshake starts afresh. Samples the old writers had
  /// not delivered are lost: call it only before the process has started its work (while its
  /// team assembles). Not from a handler.
  void rejoin();
  /// How many times rejoin() ran.
  int rejoins() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace trustalloc::dds
