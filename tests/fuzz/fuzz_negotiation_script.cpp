// libFuzzer target: negotiation script YAML text → config::parse_negotiation_script. A
// ConfigError is the expected answer to bad input; any other exception, a crash or a sanitizer
// report is a bug. A script the loader accepts is then run as `trustalloc negotiate --transport
// core` runs it (negotiation::run_in_memory) when it is small enough to be quick (a deadline and
// late delays of at most 2 s on the 1 ms virtual clock, at most 16 agents): it must end in a
// decision for one of its agents, within max_rounds. (Scripts read no other files.)
#include "fuzz_support.hpp"
#include "loader_fuzz.hpp"

#include "trustalloc/config/negotiation_script_loader.hpp"

#include <cstdlib>
#include <exception>
#include <string>

using namespace trustalloc;
using namespace trustalloc::negotiation;

namespace {

void check_accepted(const Script& s) {
  const std::size_t n = s.agents.size();
  FUZZ_CHECK(n >= 1 && n <= 64, "1 to 64 agents");
  FUZZ_CHECK(s.requirements.size() >= 1 && s.requirements.size() <= 64, "1 to 64 requirements");
  FUZZ_CHECK(!check_point(s.requirements, static_cast<int>(s.requirements.size())),
             "requirements in [0,1]");
  FUZZ_CHECK(s.settings.max_rounds >= 1 && s.settings.drop_after >= 1, "positive bounds");
  for (const ScriptAgent& a : s.agents) {
    FUZZ_CHECK(a.id.size() <= 63, "ids fit the DDS messages");
    FUZZ_CHECK(a.utilities.empty() != !a.evidence.has_value(), "utilities or evidence");
    if (!a.utilities.empty()) FUZZ_CHECK(a.utilities.size() == n, "a utility per agent");
    if (a.evidence) {
      FUZZ_CHECK(a.evidence->beliefs.size() == n && a.evidence->observations.size() == n,
                 "evidence per agent");
      for (const Bounds& b : a.evidence->beliefs) {
        FUZZ_CHECK(!check_bounds(b, static_cast<int>(s.requirements.size())),
                   "valid evidence bounds");
      }
    }
  }

  double longest = s.settings.deadline;
  for (const ScriptAgent& a : s.agents) longest = std::max(longest, a.behaviour.delay);
  if (n > 16 || longest > 2.0) return;
  const Transcript t = run_in_memory(s);
  FUZZ_CHECK(t.result.has_value(), "an in-memory run always decides");
  FUZZ_CHECK(t.result->assignee < n, "the assignee is one of the script's agents");
  FUZZ_CHECK(t.result->rounds >= 1 && t.result->rounds <= s.settings.max_rounds,
             "rounds within max_rounds");
  (void)differences(s, t);  // the comparison `trustalloc negotiate` prints must not fail either
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expect_only_config_errors(
      [&] { check_accepted(config::parse_negotiation_script(text, "fuzz.yaml")); });
  return 0;
}
