// libFuzzer target: what a DataReader of every team topic does with a received payload. Byte 0
// selects one of the 11 IDL types (samples.hpp); the rest is the CDR payload, handed to the
// generated <Type>PubSubType::deserialize; the sample then goes through
// trustalloc::dds::Converter::from_idl with a fixed team (config/scenarios/default.yaml), and every
// value it accepts is checked: dimensions and sizes of the team, finite values in [0,1] where the
// IDL says so, agent indices within the team, and — for a negotiation call — that the
// negotiation::Party an agent hands it to answers it without failing, with a well-formed reply.
//
// The type support is the bus's own: trustalloc::dds::detail::Guarded<PubSub>
// (libs/dds/src/guarded_type.hpp), whose deserialize() catches what Fast CDR throws and leaves a
// default sample. Any exception out of it, or an allocation past -malloc_limit_mb, is a crash. The
// sample is validated even when deserialize() returns false (Fast DDS 2.9.1 then does not deliver
// it, and the bus reports it as undecodable; validating it anyway costs nothing). Bit 7 of byte 0
// reads the payload into a sample that holds a valid one already (a reader reusing its sample).
//
// Two findings of this target, both fixed (README.md, "Findings"): F1 — exceptions other than
// NotEnoughMemoryException escaped the generated deserialize() and take_next_sample() (fixed by
// Guarded); F2 — the generated code resized sequence<string<64>> members to a length read from the
// payload (fixed in the IDL: sequence<string> is read by Fast CDR, which checks the bytes left).
#include "fuzz_support.hpp"
#include "samples.hpp"

#include "guarded_type.hpp"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>
#include <fastrtps/rtps/common/SerializedPayload.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <string>
#include <variant>

using namespace trustalloc;
using eprosima::fastrtps::rtps::SerializedPayload_t;

namespace {

std::size_t n() {
  return fuzz::team().agents.size();
}

// --- checks of accepted values ---------------------------------------------------------------

bool valid_point(const Vector& v) {
  if (v.size() != fuzz::team().dimensions) return false;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]) || v[i] < 0.0 || v[i] > 1.0) return false;
  }
  return true;
}

bool all_finite(const std::vector<double>& v) {
  for (double x : v) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

void check_beliefs(const std::vector<Bounds>& beliefs,
                   const std::vector<std::uint64_t>& observations) {
  FUZZ_CHECK(beliefs.size() == n() && observations.size() == n(), "a belief per team member");
  for (const Bounds& b : beliefs) {
    FUZZ_CHECK(valid_point(b.lower) && valid_point(b.upper), "bounds in [0,1]^n");
    FUZZ_CHECK(!check_bounds(b, fuzz::team().dimensions), "lower <= upper");
  }
}

void check_utilities(const std::vector<double>& u) {
  FUZZ_CHECK(u.size() == n() && all_finite(u), "finite utilities, one per team member");
}

void check(const TaskRequest& v, const msg::TaskRequest& in) {
  FUZZ_CHECK(v.task_id == in.task_id(), "task id kept");
  FUZZ_CHECK(valid_point(v.requirements), "requirements in [0,1]^n");
  FUZZ_CHECK(std::isfinite(v.arrival) && v.arrival >= 0, "an arrival within the shift");
  const auto& sources = fuzz::team().task_sources;
  FUZZ_CHECK(std::find(sources.begin(), sources.end(), v.source) != sources.end(),
             "a declared source");
}
void check(const TaskAnnouncement& v, const msg::TaskAnnouncement&) {
  FUZZ_CHECK(valid_point(v.requirements), "requirements in [0,1]^n");
  FUZZ_CHECK(std::isfinite(v.reward_success) && std::isfinite(v.reward_failure), "finite rewards");
}
void check(const Preference& v, const msg::Preference&) {
  FUZZ_CHECK(v.agent < n() && v.preferred < n(), "agents of the team");
  FUZZ_CHECK(v.expected_rewards.size() == n() && all_finite(v.expected_rewards),
             "finite E per member");
}
void check(const Assignment& v) {
  FUZZ_CHECK(v.assignee < n(), "an assignee of the team");
  FUZZ_CHECK(valid_point(v.requirements), "requirements in [0,1]^n");
  FUZZ_CHECK(std::isfinite(v.arrival) && v.arrival >= 0, "an arrival within the shift");
}
void check(const TaskResult& v) {
  check(v.decision);
  FUZZ_CHECK(!v.missed || !v.success, "a missed task failed");
}
void check(const Outcome& v) {
  FUZZ_CHECK(v.agent < n(), "an agent of the team");
  FUZZ_CHECK(!v.missed || (!v.success && !v.refused), "a missed task was neither done nor refused");
  FUZZ_CHECK(std::isfinite(v.finished) && v.finished >= 0, "a finish within the shift");
  if (v.capacity) {
    for (double x : {v.capacity->u, v.capacity->f, v.capacity->f_sd})
      FUZZ_CHECK(std::isfinite(x) && x >= 0 && x <= 1, "capacity in [0, 1]");
  }
}
void check(const BeliefUpdate& v, const msg::BeliefUpdate&) {
  FUZZ_CHECK(v.agent < n(), "an agent of the team");
  FUZZ_CHECK(v.full ? v.beliefs.size() == n() : v.beliefs.size() <= n(),
             "every member once, or a delta");
  FUZZ_CHECK(v.full || v.base_version <= v.version, "a delta follows an older version");
  std::vector<bool> seen(n(), false);
  for (const auto& b : v.beliefs) {
    FUZZ_CHECK(b.peer < n() && !seen[b.peer], "each member at most once");
    seen[b.peer] = true;
    FUZZ_CHECK(valid_point(b.bounds.lower) && valid_point(b.bounds.upper), "bounds in [0,1]^n");
    FUZZ_CHECK((b.bounds.lower.array() <= b.bounds.upper.array()).all(), "bounds ordered");
  }
}
void check(const AgentStatus& v, const msg::AgentStatus&) {
  FUZZ_CHECK(v.agent < n(), "an agent of the team");
  for (double x : {v.workload, v.fatigue, v.fatigue_sd})
    FUZZ_CHECK(std::isfinite(x) && x >= 0 && x <= 1, "capacity in [0, 1]");
  FUZZ_CHECK(std::isfinite(v.clock_reached), "a finite clock");
}
void check(const CoordinatorStatus& v, const msg::CoordinatorStatus&) {
  FUZZ_CHECK(v.coordinator_id.size() <= 64, "a bounded id");
  FUZZ_CHECK(std::isfinite(v.clock), "a finite clock");
  FUZZ_CHECK(v.latest_task.empty() || v.latest_task.size() == n(), "a task per agent, or none");
}

// An agent hands an accepted call to its negotiation::Party (AgentLogic::on_negotiation_call).
void answer_as_a_party(const negotiation::Call& call) {
  negotiation::Context context;
  for (const AgentSpec& a : fuzz::team().agents) context.kinds.push_back(a.kind);
  context.assigned.assign(n(), 0);
  context.tolerance = fuzz::team().tolerance;
  for (auto kind : {negotiation::StrategyKind::Zeuthen, negotiation::StrategyKind::Evidence}) {
    const auto strategy = negotiation::make_strategy(kind);
    for (AgentIndex self = 0; self < n(); ++self) {
      const std::vector<double> own = {0.2, 0.4, 0.3, 0.1};
      auto evaluate = [own](const std::vector<Bounds>& beliefs) {
        std::vector<double> u = own;
        for (std::size_t c = 0; c < u.size() && c < beliefs.size(); ++c) {
          if (beliefs[c].lower.size() > 0)
            u[c] = 0.5 * (beliefs[c].lower.mean() + beliefs[c].upper.mean());
        }
        return u;
      };
      const auto e = fuzz::detail::evidence(0.05);
      negotiation::Party party(self, context, *strategy, evaluate, e);
      const negotiation::Reply r = party.on_call(call);  // an exception here is a crash (below)
      FUZZ_CHECK(!negotiation::malformed(r, n()),
                 "a party answers a valid call with a well-formed reply");
    }
  }
}

void check(const negotiation::Call& v, const msg::NegotiationCall&) {
  FUZZ_CHECK(v.round >= 1, "round from 1");
  FUZZ_CHECK(valid_point(v.requirements), "requirements in [0,1]^n");
  FUZZ_CHECK(v.available.size() == n(), "availability per member");
  for (AgentIndex p : v.parties) FUZZ_CHECK(p < n(), "parties of the team");
  FUZZ_CHECK(v.positions.size() <= n() && v.evidence.size() <= n(), "at most one entry per member");
  FUZZ_CHECK(v.in_play.size() <= n() && std::is_sorted(v.in_play.begin(), v.in_play.end()),
             "candidates in play, ascending");
  for (AgentIndex c : v.in_play) FUZZ_CHECK(c < n(), "candidates of the team");
  FUZZ_CHECK(!v.conflict || v.slot(*v.conflict), "the conflict candidate is in play");
  FUZZ_CHECK(v.silent_gain.empty() || (v.silent_gain.size() == v.in_play.size() &&
                                       v.silent_members.size() == v.in_play.size()),
             "one product per candidate in play");
  for (const auto& g : v.silent_gain)
    FUZZ_CHECK(std::isfinite(g.log_abs) && g.below <= n() && g.level <= n(), "a finite product");
  FUZZ_CHECK(v.assigned.empty() || v.assigned.size() == n(), "a count per member, or none");
  for (int a : v.assigned) FUZZ_CHECK(a >= 0, "counts of tasks");
  for (const auto& pos : v.positions) {
    FUZZ_CHECK(pos.party < n() && pos.proposal < n(), "positions name team members");
    FUZZ_CHECK(v.slot(pos.proposal).has_value(), "every proposal in play");
    FUZZ_CHECK(pos.utilities.size() == v.in_play.size() && all_finite(pos.utilities),
               "a utility per candidate in play");
    for (AgentIndex c : pos.conceded) FUZZ_CHECK(c < n(), "conceded team members");
  }
  for (const auto& [party, e] : v.evidence) {
    FUZZ_CHECK(party < n(), "evidence of team members");
    FUZZ_CHECK(e.beliefs.size() == n() && e.observations.size() == n(), "a slot per team member");
    for (const Bounds& b : e.beliefs) {
      if (b.lower.size() == 0) continue;  // not held by this party
      FUZZ_CHECK(valid_point(b.lower) && valid_point(b.upper), "bounds in [0,1]^n");
      FUZZ_CHECK(!check_bounds(b, fuzz::team().dimensions), "lower <= upper");
    }
  }
  answer_as_a_party(v);
}
void check(const negotiation::Reply& v, const msg::NegotiationReply&) {
  FUZZ_CHECK(v.party < n(), "a party of the team");
  if (v.kind == negotiation::ReplyKind::Propose) {
    FUZZ_CHECK(v.proposal < n(), "a proposal of the team");
    check_utilities(v.utilities);
  }
  if (v.evidence) check_beliefs(v.evidence->beliefs, v.evidence->observations);
}
void check(const negotiation::Transcript& v, const msg::NegotiationTranscript& in) {
  FUZZ_CHECK(v.result && v.result->assignee < n(), "a transcript decides for a team member");
  FUZZ_CHECK(v.entries.size() == in.events().size(), "every event kept");
  for (const auto& e : v.entries) {
    FUZZ_CHECK(std::isfinite(e.time), "finite times");
    FUZZ_CHECK((!e.party || *e.party < n()) && (!e.candidate || *e.candidate < n()),
               "team members only");
  }
}

template <typename Core, typename Msg>
void check_checked(const trustalloc::dds::Checked<Core>& c, const Msg& in) {
  if (const Core* v = std::get_if<Core>(&c)) check(*v, in);
}

// A batch whose entries are checked each on its own (decisions, results): one answer per entry.
template <typename Core, typename Msg>
void check_checked(const std::vector<trustalloc::dds::Checked<Core>>& batch, const Msg& in) {
  FUZZ_CHECK(batch.size() == in.entries().size(), "one result per entry");
  for (const auto& c : batch) {
    if (const auto* v = std::get_if<Core>(&c)) check(*v);
  }
}

void check_checked(const std::vector<trustalloc::dds::Checked<Outcome>>& batch,
                   const msg::OutcomeBatch& in) {
  std::optional<AgentIndex> sender;
  for (const auto& c : batch) {
    if (const auto* v = std::get_if<Outcome>(&c)) {
      check(*v);
      FUZZ_CHECK(!sender || *sender == v->agent, "one sender per batch");
      sender = v->agent;
    }
  }
  if (sender) {
    FUZZ_CHECK(batch.size() == in.entries().size(), "a result per entry");
  } else {  // nothing accepted: an unknown sender, or every entry refused on its own
    FUZZ_CHECK(batch.size() <= 1 || batch.size() == in.entries().size(),
               "an unknown sender: one rejection (or an empty batch); else a result per entry");
  }
}

// --- the reader ------------------------------------------------------------------------------

template <typename Msg, typename PubSub>
void read(const std::uint8_t* data, std::size_t size, bool prefilled, int variant) {
  static trustalloc::dds::detail::Guarded<PubSub> type;
  Msg sample;
  if (prefilled) fuzz::valid_sample(sample, variant);
  SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  (void)type.deserialize(&payload, &sample);  // false or true: validated either way (see top)
  check_checked(fuzz::converter().from_idl(sample), sample);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)fuzz::converter();  // loads the team once, before the first input
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const auto type = static_cast<fuzz::Type>((data[0] & 0x7f) % fuzz::kTypes);
  const bool prefilled = data[0] & 0x80;
  const int variant = data[0] % 3;
  ++data;
  --size;
  try {
    switch (type) {
      case fuzz::Type::TaskRequest:
        read<msg::TaskRequest, msg::TaskRequestPubSubType>(data, size, prefilled, variant);
        break;
      case fuzz::Type::TaskAnnouncement:
        read<msg::TaskAnnouncement, msg::TaskAnnouncementPubSubType>(data, size, prefilled,
                                                                     variant);
        break;
      case fuzz::Type::Preference:
        read<msg::Preference, msg::PreferencePubSubType>(data, size, prefilled, variant);
        break;
      case fuzz::Type::AssignmentBatch:
        read<msg::AssignmentBatch, msg::AssignmentBatchPubSubType>(data, size, prefilled, variant);
        break;
      case fuzz::Type::OutcomeBatch:
        read<msg::OutcomeBatch, msg::OutcomeBatchPubSubType>(data, size, prefilled, variant);
        break;
      case fuzz::Type::BeliefSnapshot:
        read<msg::BeliefUpdate, msg::BeliefUpdatePubSubType>(data, size, prefilled, variant);
        break;
      case fuzz::Type::AgentStatus:
        read<msg::AgentStatus, msg::AgentStatusPubSubType>(data, size, prefilled, variant);
        break;
      case fuzz::Type::CoordinatorStatus:
        read<msg::CoordinatorStatus, msg::CoordinatorStatusPubSubType>(data, size, prefilled,
                                                                       variant);
        break;
      case fuzz::Type::NegotiationCall:
        read<msg::NegotiationCall, msg::NegotiationCallPubSubType>(data, size, prefilled, variant);
        break;
      case fuzz::Type::NegotiationReply:
        read<msg::NegotiationReply, msg::NegotiationReplyPubSubType>(data, size, prefilled,
                                                                     variant);
        break;
      case fuzz::Type::NegotiationTranscript:
        read<msg::NegotiationTranscript, msg::NegotiationTranscriptPubSubType>(data, size,
                                                                               prefilled, variant);
        break;
      case fuzz::Type::ResultBatch:
        read<msg::ResultBatch, msg::ResultBatchPubSubType>(data, size, prefilled, variant);
        break;
    }
  } catch (const eprosima::fastcdr::exception::Exception& e) {
    std::fprintf(stderr, "Fast CDR exception escaped reading a %s: %s\n", fuzz::name_of(type),
                 e.what());
    std::abort();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "exception escaped (%s): %s\n", fuzz::name_of(type), e.what());
    __builtin_trap();
  }
  return 0;
}
