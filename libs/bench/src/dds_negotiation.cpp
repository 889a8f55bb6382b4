#include "trustalloc/bench/dds_negotiation.hpp"

#include "trustalloc/dds/bus.hpp"

#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <variant>

namespace trustalloc::bench {
namespace {

using Clock = std::chrono::steady_clock;
using namespace negotiation;

// The script's team as a scenario: the ids, kinds and dimensions the bus checks samples against.
Scenario team_of(const Script& script) {
  Scenario s;
  s.name = script.name;
  s.dimensions = static_cast<int>(script.requirements.size());
  for (const auto& a : script.agents) {
    AgentSpec spec;
    spec.id = a.id;
    spec.kind = a.kind;
    spec.capabilities = Vector::Zero(s.dimensions);
    spec.belief = Bounds::uninformed(s.dimensions);
    s.agents.push_back(spec);
  }
  return s;
}

// What the DDS threads hand to the main thread.
struct Inbox {
  struct ToParty {
    AgentIndex party;
    Call call;
  };
  struct Dropped {
    std::string what;
    std::string sender;  // the writer's GUID
  };
  using Item = std::variant<ToParty, Reply, Dropped>;
  std::mutex mutex;
  std::condition_variable ready;
  std::deque<Item> items;
  void push(Item item) {
    {
      std::lock_guard<std::mutex> l(mutex);
      items.push_back(std::move(item));
    }
    ready.notify_one();
  }
  std::deque<Item> take(std::chrono::milliseconds wait) {
    std::unique_lock<std::mutex> l(mutex);
    ready.wait_for(l, wait, [&] { return !items.empty(); });
    std::deque<Item> out;
    out.swap(items);
    return out;
  }
};

}  // namespace

struct DdsNegotiation::Impl {
  Impl(const Script& s, int domain)
      : script(s), team(team_of(s)), strategy(make_strategy(s.settings.strategy)) {
    const std::size_t n = script.agents.size();
    dds::BusOptions options;
    options.domain = domain;
    options.participant_name = "negotiate-mediator";
    mediator_bus = std::make_unique<dds::Bus>(
        team, options, [this](Rejection r, dds::Topic t, const std::string& sender) {
          inbox.push(Inbox::Dropped{std::string("dropped by validation (") + rejection_key(r) +
                                        ") on " + dds::topic_name(t),
                                    sender});
        });
    mediator_bus->advertise(dds::Topic::NegotiationCalls);
    mediator_bus->on_negotiation_reply([this](const Reply& r) { inbox.push(r); });
    for (AgentIndex a = 0; a < n; ++a) {
      dds::BusOptions o = options;
      o.participant_name = "negotiate-" + script.agents[a].id;
      buses.push_back(std::make_unique<dds::Bus>(team, o, nullptr));
      buses.back()->advertise(dds::Topic::NegotiationReplies);
      buses.back()->on_negotiation_call([this, a](const Call& c) {
        inbox.push(Inbox::ToParty{a, c});
      });
    }
    // Everyone must hear everyone before round 1, or the first call is lost to discovery.
    const auto assembled = [&] {
      if (mediator_bus->matched_readers(dds::Topic::NegotiationCalls) < static_cast<int>(n))
        return false;
      if (mediator_bus->matched_writers(dds::Topic::NegotiationReplies) < static_cast<int>(n))
        return false;
      for (const auto& b : buses) {
        if (b->matched_readers(dds::Topic::NegotiationReplies) < 1) return false;
      }
      return true;
    };
    const auto give_up = Clock::now() + std::chrono::seconds(30);
    while (!assembled()) {
      if (Clock::now() > give_up)
        throw std::runtime_error(
            "the negotiation's participants did not discover each other in 30 s");
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }

  Transcript run(std::uint64_t task_id) {
    const std::size_t n = script.agents.size();
    std::vector<ScriptedParty> parties;  // fresh: no memory of a previous negotiation
    for (AgentIndex a = 0; a < n; ++a) parties.emplace_back(script, a, *strategy);
    const Settings& settings = script.settings;
    Mediator mediator = mediator_of(script, task_id);
    const auto start = Clock::now();
    const auto seconds = [&] {
      return std::chrono::duration<double>(Clock::now() - start).count();
    };

    std::multimap<double, std::pair<AgentIndex, Reply>> scheduled;  // delayed sends, by due time
    Mediator::Output out;
    const auto flush = [&] {
      for (const auto& call : out.calls) mediator_bus->publish(call);
      out.calls.clear();
    };
    const auto handle = [&](Inbox::Item& item) {
      if (auto* to = std::get_if<Inbox::ToParty>(&item)) {
        if (to->call.task_id != task_id) return;
        ScriptedParty& party = parties[to->party];
        if (party.crashed_at(to->call.round)) {
          buses[to->party].reset();  // the process is gone: its participant leaves the domain
          return;
        }
        if (!buses[to->party]) return;
        for (auto& sent : party.on_call(to->call)) {
          scheduled.emplace(seconds() + sent.delay, std::make_pair(to->party, sent.reply));
        }
      } else if (auto* reply = std::get_if<Reply>(&item)) {
        mediator.on_reply(*reply, seconds(), out);
      } else if (auto* dropped = std::get_if<Inbox::Dropped>(&item)) {
        mediator.on_malformed(sender_of(dropped->sender), dropped->what, seconds());
      }
    };
    mediator.start(seconds(), out);
    flush();
    std::optional<double> finished_at;
    const double limit = settings.deadline + 30.0;
    for (;;) {
      for (auto& item : inbox.take(std::chrono::milliseconds(1))) handle(item);
      const double now = seconds();
      while (!scheduled.empty() && scheduled.begin()->first <= now) {
        const auto [party, reply] = scheduled.begin()->second;
        scheduled.erase(scheduled.begin());
        if (buses[party]) buses[party]->publish(reply);
      }
      mediator.on_tick(now, out);
      flush();
      if (mediator.finished() && !finished_at) finished_at = now;
      // After the decision: deliver what is still scheduled, then wait for it to land.
      if (finished_at && scheduled.empty() && now - *finished_at > late_grace) {
        auto rest = inbox.take(std::chrono::milliseconds(late_grace > 0 ? 200 : 0));
        for (auto& item : rest) handle(item);
        if (rest.empty()) break;
        finished_at = seconds();
      }
      if (now > limit) break;
    }
    return mediator.transcript();
  }

  // The party whose participant wrote a sample (GUID prefix, then the writer's entity id).
  std::optional<AgentIndex> sender_of(const std::string& guid) const {
    for (AgentIndex a = 0; a < buses.size(); ++a) {
      if (buses[a] && guid.rfind(buses[a]->guid(), 0) == 0) return a;
    }
    return std::nullopt;
  }

  const Script& script;
  Scenario team;
  std::unique_ptr<Strategy> strategy;
  Inbox inbox;
  std::unique_ptr<dds::Bus> mediator_bus;
  std::vector<std::unique_ptr<dds::Bus>> buses;
  double late_grace = 0.3;  // seconds after the decision to wait for late replies
};

DdsNegotiation::DdsNegotiation(const Script& script, int domain)
    : impl_(std::make_unique<Impl>(script, domain)) {}
DdsNegotiation::~DdsNegotiation() = default;
Transcript DdsNegotiation::run(std::uint64_t task_id) {
  return impl_->run(task_id);
}
void DdsNegotiation::set_late_grace(double seconds) {
  impl_->late_grace = seconds;
}

Transcript run_script_over_dds(const Script& script, int domain) {
  DdsNegotiation rig(script, domain);
  return rig.run(1);
}

}  // namespace trustalloc::bench
