#include "trustalloc/service/agent_service.hpp"

#include "trustalloc/launch/runtime.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <tuple>

namespace trustalloc::service {

bool DdsAgentPort::coordinator_ready(double now) {
  handshakes_.check(bus_, now, log_);
  // Our decisions come directly or on the broadcast (run_agent subscribes to one or both).
  const int decisions = bus_.matched_writers(dds::Topic::DirectAssignments) +
                        bus_.matched_writers(dds::Topic::Assignments);
  return bus_.matched_readers(dds::Topic::Outcomes) >= 1 &&
         bus_.matched_readers(dds::Topic::Beliefs) >= 1 && decisions >= 1 &&
         bus_.matched_writers(dds::Topic::Results) >= 1 && handshakes_.settled(bus_, now);
}

std::string DdsAgentPort::waiting_for() const {
  return fmt::format(
      "outcomes {} and beliefs {} readers, assignments {} (direct {}) and results {} writers "
      "matched",
      bus_.matched_readers(dds::Topic::Outcomes), bus_.matched_readers(dds::Topic::Beliefs),
      bus_.matched_writers(dds::Topic::Assignments),
      bus_.matched_writers(dds::Topic::DirectAssignments),
      bus_.matched_writers(dds::Topic::Results));
}

dds::RejectionHandler agent_rejections(EventLoop& loop, node::AgentNode* const& node) {
  return [&loop, &node](Rejection r, dds::Topic t, const std::string& sender) {
    loop.post([&node, r, t, sender] {
      if (node) node->on_rejected(r, dds::topic_name(t), sender);
    });
  };
}

namespace {

// The agent's event loop until it stops: inputs in bursts, the tick, the state snapshot.
void run_loop(EventLoop& loop, node::AgentNode& node) {
  EventLoop::Hooks hooks;
  // Until introduced the tick watches the assembly; then it times the status, so it comes once a
  // status period (an idle agent of a big team wakes for little else), or sooner when a task of
  // its queue starts or finishes (a scenario with time) or a held belief delta or outcomes are
  // due.
  const auto period = [&] {
    if (!node.introduced()) return;
    const double now = monotonic_seconds();
    const double s = std::min({node.status_period(), node.next_work_in(now),
                               node.next_beliefs_in(now), node.next_outcomes_in(now)});
    hooks.tick_period = std::chrono::milliseconds(std::max(1, static_cast<int>(s * 1000)));
  };
  hooks.tick = [&] {
    node.tick(monotonic_seconds());
    period();
  };
  hooks.after_jobs = [&] {
    node.after_inputs();  // every task of a burst in one sample
    period();
  };
  hooks.coalesced = [&] { node.publish_state(); };
  hooks.coalesce_gap = std::chrono::microseconds(1000);
  hooks.tick_period = std::chrono::milliseconds(100);
  loop.run(hooks);
}

}  // namespace

node::AgentOptions agent_options(const ServiceConfig& config, const Scenario& scenario) {
  node::AgentOptions options;
  options.state = config.state;
  options.liveliness_scale = dds::liveliness_scale(scenario.agents.size());
  options.belief_period *= options.liveliness_scale;  // a check, not on any decision's path
  options.time_scale = config.time_scale;
  options.clock = monotonic_seconds;
  return options;
}

void run_agent(dds::Bus& bus, EventLoop& loop, node::AgentNode& node, const Scenario& scenario,
               AgentIndex self, spdlog::logger& log,
               std::function<void(const Assignment&)> receipt) {
  bus.on_incompatible_qos([&log](dds::Topic, const std::string& what) { log.warn("{}", what); });
  // A late reader of our beliefs (a standby or restarted coordinator, `team status`) missed the
  // deltas so far: the next update carries every belief.
  bus.on_reader_matched(dds::Topic::Beliefs,
                        [&] { loop.post([&] { node.on_beliefs_reader_joined(); }); });
  for (auto t : {dds::Topic::Outcomes, dds::Topic::Beliefs, dds::Topic::Preferences,
                 dds::Topic::AgentStatus}) {
    bus.advertise(t);
  }
  if (scenario.team.negotiation.enabled) bus.advertise(dds::Topic::NegotiationReplies);
  // Inputs go to the event thread, which takes a burst of them at once: one outcome sample, one
  // belief update for the burst. (Handling a lone broadcast on the DDS thread instead saved ~10 %
  // CPU per task in a lockstep team of 100 but cost 20-45 % of the pipelined throughput of 10
  // agents: every sample then went out alone.) Our own decisions come to us alone: a simulated
  // task is done and its outcome sent from the DDS thread when the loop is idle
  // (EventLoop::run_or_post).
  const bool direct = bus.try_on_direct_assignment(self, [&, receipt](const Assignment& a) {
    if (receipt) receipt(a);
    loop.run_or_post([&node, a] { node.on_direct_assignment(a); });
  });
  if (!direct) {
    log.warn(
        "direct delivery of decisions is off: with DDS Security, credentials made before "
        "trustalloc/direct_assignments existed lack it; run `trustalloc security init` again");
  }
  // The broadcast of every decision: what others were given is learned from the results (each
  // carries its decision), so with direct delivery an agent of the predict protocol does not
  // read it — one delivery per agent per task fewer (docs/architecture.md, "Who reads what").
  // The ask protocol's answers count the tasks in flight, which only the broadcast tells.
  if (!direct || scenario.team.protocol == Protocol::Ask) {
    bus.on_assignment([&, receipt](const Assignment& a) {
      if (receipt) receipt(a);
      loop.post([&node, a] { node.on_assignment(a); });
    });
  }
  // What every task came to, from the coordinator's ledger (TRANSIENT_LOCAL): how this agent
  // learns its peers, from one writer instead of every teammate's (docs/architecture.md, "Who
  // reads what"); also the catch-up of an agent that starts, restarts or was cut off.
  // In a big team (above 25 agents) a result comes alone too, one per task, and a party or the
  // next assignee waits for it: handled on the DDS thread when the loop is idle.
  const bool big = dds::liveliness_scale(scenario.agents.size()) > 1.0;
  // A task with a result is final: the ask protocol's answer to it is withdrawn (unregistered),
  // so that the coordinator's reader of preferences forgets it (Bus::unregister_preference).
  const bool ask = scenario.team.protocol == Protocol::Ask;
  const std::string& id = scenario.agents[self].id;
  bus.on_result([&, big, ask](const TaskResult& r) {
    auto handle = [&node, &bus, &id, ask, r] {
      node.on_result(r);
      if (ask) bus.unregister_preference(r.decision.task_id, id);
    };
    if (big) {
      loop.run_or_post(handle);
    } else {
      loop.post(handle);
    }
  });
  bus.on_coordinator_status([&](const CoordinatorStatus& s) {
    loop.post([&node, s] { node.on_coordinator_status(s); });
  });
  if (scenario.team.negotiation.enabled) {
    // Rounds come to this agent alone when it is a party (a coordinator whose credentials lack
    // the direct topic broadcasts them instead).
    auto on_call = [&](const negotiation::Call& c) {
      loop.run_or_post([&node, c] { node.on_call(c); });  // to this party alone, as a decision
    };
    bus.on_negotiation_call(on_call);
    if (!bus.try_on_direct_call(self, on_call)) {
      log.warn(
          "negotiation rounds sent to this agent alone are off: with DDS Security, credentials "
          "made before trustalloc/direct_negotiation_calls existed lack it; run `trustalloc "
          "security init` again");
    }
  }
  if (scenario.team.protocol == Protocol::Ask) {  // predicted preferences need no announcements
    bus.on_announcement(
        [&](const TaskAnnouncement& a) { loop.post([&node, a] { node.on_announcement(a); }); });
  }
  run_loop(loop, node);
}

namespace {

enum class Verdict { Success, Failure, Refused };

// What the person said of a task, and (a script, over a shift) how many minutes it took them.
struct Answer {
  Verdict verdict = Verdict::Failure;
  std::optional<double> minutes;
};

// "s", "failure", "r", …, optionally followed by the minutes the task took ("s 1.5").
std::optional<Answer> parse_answer(const std::string& line) {
  std::istringstream in(line);
  std::string word;
  in >> word;
  Answer a;
  if (word == "s" || word == "success" || word == "1" || word == "y" || word == "yes") {
    a.verdict = Verdict::Success;
  } else if (word == "f" || word == "failure" || word == "0" || word == "n" || word == "no") {
    a.verdict = Verdict::Failure;
  } else if (word == "r" || word == "refuse" || word == "refused") {
    a.verdict = Verdict::Refused;
  } else {
    return {};
  }
  double minutes = 0;
  char extra = 0;
  if (in >> minutes) {
    if (!std::isfinite(minutes) || minutes < 0 || a.verdict == Verdict::Refused) return {};
    a.minutes = minutes;
  } else if (!in.eof()) {
    return {};
  }
  in.clear();
  if (in >> extra) return {};
  return a;
}

// "task 23 (lift the crate onto shelf B) needs precision 0.71, reach 0.02": the scenario's
// names for the dimensions (λ̄1, λ̄2, … without them) and, for a task of the scenario's list
// (task ids count the list's tasks, cycling), its description.
std::string task_line(const Scenario& scenario, const Assignment& task) {
  std::string line = "task " + std::to_string(task.task_id);
  const auto& d = scenario.task_descriptions;
  if (!d.empty() && !d[task.task_id % d.size()].empty())
    line += " (" + d[task.task_id % d.size()] + ")";
  line += " needs";
  for (Eigen::Index i = 0; i < task.requirements.size(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    line += (i ? ", " : " ") +
            (k < scenario.dimension_names.size() ? scenario.dimension_names[k]
                                                 : "λ̄" + std::to_string(i + 1)) +
            fmt::format(" {:.2f}", task.requirements[i]);
  }
  return line;
}

// A self-report line, "load N" or "report N" with N from 1 (rested) to 9 (exhausted).
std::optional<int> load_level(const std::string& line) {
  std::istringstream in(line);
  std::string word;
  int level = 0;
  char extra = 0;
  if (!(in >> word >> level) || (word != "load" && word != "report") || in >> extra) return {};
  if (level < 1 || level > 9) return {};
  return level;
}

// At the terminal, when the scenario's self-report period has passed: how loaded is the person?
std::optional<int> ask_load() {
  std::cout << "  how loaded are you now? 1 (rested) ... 9 (exhausted), Enter to skip: "
            << std::flush;
  std::string line;
  if (!std::getline(std::cin, line)) return {};
  try {
    const int level = std::stoi(line);
    if (level >= 1 && level <= 9) return level;
  } catch (const std::exception&) {
  }
  return {};
}

// One outcome for `task` from a person or a script; nullopt at the end of the input. A self-report
// line on the way ("load N") goes to `report`.
std::optional<Answer> read_answer(const Scenario& scenario, const Assignment& task,
                                  const std::string& self, bool prompt, bool ask_report,
                                  const std::function<void(int)>& report) {
  if (prompt) {
    std::cout << "\n" << self << ": " << task_line(scenario, task) << "\n";
    if (ask_report) {
      if (const auto level = ask_load()) report(*level);
    }
    std::cout << "  did it succeed? [s]uccess / [f]ailure / [r]efuse the task (or load 1-9): "
              << std::flush;
  }
  std::string line;
  while (std::getline(std::cin, line)) {
    for (auto& c : line) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (const auto answer = parse_answer(line)) return answer;
    if (line.empty() || line[0] == '#') continue;
    if (const auto level = load_level(line)) {
      report(*level);
      continue;
    }
    std::cerr << "  please answer s, f or r, or load 1-9 (got '" << line << "')\n";
  }
  return std::nullopt;
}

}  // namespace

PersonAnswers::PersonAnswers(EventLoop& loop, node::AgentNode*& node, const Scenario& scenario,
                             std::string self, bool prompt) {
  // The loop, the node and the scenario outlive every use: after a stop the thread touches
  // nothing.
  thread_ = std::thread([q = queue_, &loop, &node, &scenario, self = std::move(self), prompt] {
    auto report = [&loop, &node](int level) {
      loop.post([&node, level] {
        if (node) node->self_report(level, monotonic_seconds());
      });
    };
    for (;;) {
      Assignment task;
      bool ask_report = false;
      {
        std::unique_lock<std::mutex> lock(q->mutex);
        q->ready.wait(lock, [&] { return !q->tasks.empty() || launch::stop_requested(); });
        if (launch::stop_requested()) return;
        std::tie(task, ask_report) = q->tasks.front();
        q->tasks.pop_front();
      }
      const auto answer = read_answer(scenario, task, self, prompt, ask_report, report);
      if (launch::stop_requested()) return;
      if (!answer) {
        spdlog::warn("{}: no more outcomes on stdin; task {} stays unfinished", self, task.task_id);
        return;
      }
      loop.post([&node, task, a = *answer] {
        if (!node) return;
        if (a.verdict == Verdict::Refused) {
          node->refuse(task);
        } else {
          node->finish(task, a.verdict == Verdict::Success, a.minutes);
        }
      });
    }
  });
}

PersonAnswers::~PersonAnswers() {
  queue_->ready.notify_all();
  thread_.detach();  // it may sit in getline; it checks the stop flag before touching anything
}

void PersonAnswers::ask(const Assignment& task, bool ask_report) {
  std::lock_guard<std::mutex> lock(queue_->mutex);
  queue_->tasks.emplace_back(task, ask_report);
  queue_->ready.notify_one();
}

void Receipts::note(const Assignment& a) {
  if (file_.empty() || a.assignee != self_) return;
  const double at = monotonic_seconds();
  std::lock_guard<std::mutex> lock(mutex_);
  arrivals_.emplace_back(a.task_id, at);
}

void Receipts::write(spdlog::logger& log) const {
  if (file_.empty()) return;
  std::lock_guard<std::mutex> lock(mutex_);
  std::ofstream out(file_);
  for (const auto& [task, at] : arrivals_) out << task << ' ' << fmt::format("{:.9f}", at) << '\n';
  if (!out) log.error("cannot write the receipts to {}", file_);
}

}  // namespace trustalloc::service
