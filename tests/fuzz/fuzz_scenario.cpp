// libFuzzer target: scenario YAML text → config::parse_scenario. A ConfigError is the expected
// answer to bad input; any other exception, a crash, a hang or a sanitizer report is a bug. A
// scenario the loader accepts must hold what docs/scenarios.md promises (checked below) and its
// task generator must draw valid tasks in reasonable time.
//
// Files: a `tasks: {distribution: list, file: F}` scenario makes the loader read F, relative to
// the base dir. The base dir is a fresh temporary directory holding two small task lists
// (tasks.csv and tasks-out-of-range.csv, as in tests/unit/data) and nothing else, and inputs
// that could name a file outside it are skipped: a path leaving the directory needs a '/', which
// YAML text can only produce literally or through a backslash escape ("\x2f"), and the key `file`
// can only be spelt literally or with an escape. So an input is skipped when it contains a
// backslash, or both "file" and '/'. (Otherwise the fuzzer could name /dev/zero or /dev/stdin
// and hang.) A name without '/' stays inside the directory ("..", "." are directories: empty).
#include "fuzz_support.hpp"
#include "loader_fuzz.hpp"

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/core/outcome_bins.hpp"
#include "trustalloc/core/random.hpp"

#include <unistd.h>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

using namespace trustalloc;

namespace {

std::string base_dir;

void remove_base_dir() {
  std::error_code ec;
  std::filesystem::remove_all(base_dir, ec);
}

bool could_name_an_outside_file(const std::string& text) {
  return text.find('\\') != std::string::npos ||
         (text.find("file") != std::string::npos && text.find('/') != std::string::npos);
}

void check_accepted(const Scenario& s) {
  const int n = s.dimensions;
  FUZZ_CHECK(n >= 1 && n <= 64, "1 to 64 dimensions");
  FUZZ_CHECK(!s.agents.empty() && s.agents.size() <= 128, "1 to 128 agents");
  // (no tasks.count: an open-ended scenario, 0 tasks per run)
  FUZZ_CHECK(s.tasks_per_run >= 0 && s.runs >= 1, "tasks and runs");
  FUZZ_CHECK(s.tolerance >= 0 && s.tolerance <= 1e9, "tolerance in range");
  FUZZ_CHECK(s.reward.success.weights.size() == n && s.reward.failure.weights.size() == n,
             "reward forms of the scenario's dimension");
  FUZZ_CHECK(s.reward.success.weights.allFinite() && s.reward.failure.weights.allFinite(),
             "finite reward weights");
  std::set<std::string> ids;
  for (const AgentSpec& a : s.agents) {
    FUZZ_CHECK(a.id.size() <= 63, "ids fit the DDS messages");
    FUZZ_CHECK(ids.insert(a.id).second, "unique ids");
    FUZZ_CHECK(!check_point(a.capabilities, n), "capabilities in [0,1]^n");
    FUZZ_CHECK(!a.threshold_capabilities || !check_point(*a.threshold_capabilities, n),
               "threshold capabilities in [0,1]^n");
    FUZZ_CHECK(!check_bounds(a.belief, n), "a valid initial belief");
    FUZZ_CHECK(a.cost.weights.size() == n && a.cost.weights.allFinite(),
               "a cost form of dimension n");
    for (const TrustModelSpec* m : {&a.model, a.judgement ? &*a.judgement : nullptr}) {
      if (!m || (m->update != UpdateRule::Fit && m->update != UpdateRule::Adam)) continue;
      OutcomeBins bins(n, m->bins);  // an accepted bin grid can be built (throws otherwise)
      bins.add(Vector::Constant(n, 0.5), true);
    }
    if (a.observes) {
      for (const auto& id : *a.observes)
        FUZZ_CHECK(s.agent_index(id) < s.agents.size(), "observes team members");
    }
  }
  for (const MethodSpec& m : s.methods) {
    for (const Vector& o : m.threshold_offset) FUZZ_CHECK(o.size() == n, "offsets of dimension n");
  }
  if (s.convergence)
    FUZZ_CHECK(s.convergence->trustee < s.agents.size(), "a convergence trustee of the team");
  FUZZ_CHECK(s.tasks.dimensions() == n, "tasks of the scenario's dimension");
  // The generator draws valid tasks (a generator that never returns is a timeout).
  TaskGenerator tasks = s.tasks;
  Rng rng(s.seed);
  for (int k = 0; k < 3; ++k)
    FUZZ_CHECK(!check_point(tasks.next(rng), n), "drawn tasks in [0,1]^n");
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/trustalloc-fuzz-XXXXXX";
  if (!mkdtemp(pattern.data())) {
    std::perror("mkdtemp");
    std::abort();
  }
  base_dir = pattern;
  std::ofstream(base_dir + "/tasks.csv")
      << "# requirements, one task a line\n0.1, 0.2\n0.5 0.5\n0.9,0.05\n";
  std::ofstream(base_dir + "/tasks-out-of-range.csv") << "0.1, 0.2\n0.5, 1.2\n";
  std::atexit(remove_base_dir);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (could_name_an_outside_file(text)) return -1;  // -1: not added to the corpus
  fuzz::expect_only_config_errors(
      [&] { check_accepted(config::parse_scenario(text, "fuzz.yaml", base_dir)); });
  return 0;
}
