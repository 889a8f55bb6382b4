#include "trustalloc/report/svg_plot.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <utility>

namespace trustalloc::report {
namespace {

std::size_t count(const std::string& haystack, std::string_view needle) {
  std::size_t n = 0;
  for (auto at = haystack.find(needle); at != std::string::npos;
       at = haystack.find(needle, at + needle.size())) {
    ++n;
  }
  return n;
}

bool starts_with(const std::string& s, std::string_view prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

bool ends_with(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

Vector point(double a, double b) {
  Vector v(2);
  v << a, b;
  return v;
}

AgentSpec agent(std::string id, AgentKind kind, Vector capabilities) {
  AgentSpec a;
  a.id = std::move(id);
  a.kind = kind;
  a.capabilities = std::move(capabilities);
  return a;
}

Scenario two_agent_scenario() {
  Scenario s;
  s.name = "demo";
  s.dimensions = 2;
  s.agents = {agent("alice", AgentKind::Human, point(0.3, 0.8)),
              agent("r2", AgentKind::Robot, point(0.9, 0.4))};
  return s;
}

// Three successes, two failures and one discarded task across both agents.
MethodResult hand_made_method(std::string name) {
  MethodResult m;
  m.name = std::move(name);
  m.first_run = {{point(0.1, 0.2), 0, true, false},   {point(0.2, 0.7), 0, true, false},
                 {point(0.8, 0.3), 1, true, false},   {point(0.5, 0.9), 0, false, false},
                 {point(0.95, 0.6), 1, false, false}, {point(0.99, 0.99), 1, false, true}};
  return m;
}

ConvergenceResult convergence_result(int tasks) {
  ConvergenceResult r;
  r.trustee = "r1";
  r.truth = point(0.55, 0.3);
  for (int t = 1; t <= tasks; ++t) {
    ConvergencePoint p;
    p.tasks = t;
    const double width = 1.0 / (t + 1);
    p.bounds.lower = point(std::max(0.0, 0.55 - width), std::max(0.0, 0.3 - width));
    p.bounds.upper = point(std::min(1.0, 0.55 + width), std::min(1.0, 0.3 + width));
    r.trajectory.push_back(p);
  }
  return r;
}

TEST(SvgAllocationMap, IsAWellFormedDocument) {
  const std::string svg = allocation_map_svg(two_agent_scenario(), hand_made_method("trust"));
  EXPECT_TRUE(starts_with(svg, "<svg")) << svg.substr(0, 40);
  EXPECT_TRUE(ends_with(svg, "</svg>"));
  EXPECT_EQ(count(svg, "<svg"), 1u);
  EXPECT_EQ(count(svg, "<g "), count(svg, "</g>"));
  EXPECT_EQ(count(svg, "<text"), count(svg, "</text>"));
  EXPECT_NE(svg.find("demo — trust (run 1)"), std::string::npos);
  EXPECT_NE(svg.find("λ̄1 requirement"), std::string::npos);
  EXPECT_NE(svg.find("λ̄2 requirement"), std::string::npos);
}

TEST(SvgAllocationMap, DrawsOneMarkerPerTask) {
  const std::string svg = allocation_map_svg(two_agent_scenario(), hand_made_method("trust"));
  EXPECT_EQ(count(svg, "class=\"task "), 6u);
  EXPECT_EQ(count(svg, "class=\"task success "), 3u);
  EXPECT_EQ(count(svg, "class=\"task failure "), 2u);
  EXPECT_EQ(count(svg, "class=\"task discarded "), 1u);
  EXPECT_EQ(count(svg, "class=\"task success agent-0\""), 2u);
  EXPECT_EQ(count(svg, "class=\"task success agent-1\""), 1u);
  // Successes are circles, failures crosses, the discarded task a hollow grey square.
  EXPECT_NE(svg.find("<circle class=\"task success agent-0\""), std::string::npos);
  EXPECT_NE(svg.find("<path class=\"task failure agent-1\""), std::string::npos);
  EXPECT_NE(svg.find("<rect class=\"task discarded agent-1\""), std::string::npos);
}

TEST(SvgAllocationMap, MarksAndListsEveryAgent) {
  const std::string svg = allocation_map_svg(two_agent_scenario(), hand_made_method("trust"));
  EXPECT_EQ(count(svg, "class=\"legend-entry agent-"), 2u);
  EXPECT_NE(svg.find("alice (human)"), std::string::npos);
  EXPECT_NE(svg.find("r2 (robot)"), std::string::npos);
  EXPECT_EQ(count(svg, "class=\"agent agent-"), 2u);
  for (const char* outcome : {"success", "failure", "discarded"}) {
    EXPECT_EQ(count(svg, std::string("class=\"legend-entry ") + outcome + "\""), 1u) << outcome;
  }
}

TEST(SvgAllocationMap, OneDimensionalScenarioHasNoYAxis) {
  Scenario s;
  s.name = "line";
  s.dimensions = 1;
  s.agents = {agent("solo", AgentKind::Robot, Vector::Constant(1, 0.5))};
  MethodResult m;
  m.name = "random";
  m.first_run = {{Vector::Constant(1, 0.25), 0, true, false}};
  const std::string svg = allocation_map_svg(s, m);
  EXPECT_NE(svg.find(">(none)</text>"), std::string::npos);
  EXPECT_EQ(svg.find("λ̄2 requirement"), std::string::npos);
  EXPECT_EQ(count(svg, "class=\"task success agent-0\""), 1u);
}

TEST(SvgAllocationMaps, DrawsOnePanelPerMethod) {
  SimulationResult result;
  result.methods = {hand_made_method("trust"), hand_made_method("random"),
                    hand_made_method("oracle")};
  const std::string svg = allocation_maps_svg(two_agent_scenario(), result);
  EXPECT_TRUE(starts_with(svg, "<svg"));
  EXPECT_TRUE(ends_with(svg, "</svg>"));
  EXPECT_EQ(count(svg, "class=\"panel\""), 3u);
  EXPECT_EQ(count(svg, "class=\"task "), 18u);
  for (const char* name : {"trust", "random", "oracle"}) {
    EXPECT_NE(svg.find(std::string("demo — ") + name + " (run 1)"), std::string::npos) << name;
  }
}

// Regret over time: a line and a band per method; the scale follows the methods other than
// random, which is cut at the frame and said to be off scale.
TEST(SvgRegret, DrawsEachMethodsMeanAndBandOnTheScaleOfTheNonRandomOnes) {
  SimulationResult result;
  auto method = [](const char* name, MethodKind kind, double per_task) {
    MethodResult m;
    m.name = name;
    m.kind = kind;
    for (int run = 0; run < 3; ++run) {
      RunMetrics r;
      for (int t = 1; t <= 50; ++t) r.cumulative_regret.push_back(per_task * t * (1 + 0.1 * run));
      m.runs.push_back(r);
    }
    return m;
  };
  result.methods = {method("trust", MethodKind::Trust, 0.02),
                    method("random", MethodKind::Random, 1.0),
                    method("oracle", MethodKind::Oracle, 0.0)};
  const std::string svg = regret_svg(result);
  EXPECT_TRUE(starts_with(svg, "<svg"));
  EXPECT_EQ(count(svg, "class=\"regret\""), 3u);
  EXPECT_EQ(count(svg, "class=\"band\""), 3u);
  EXPECT_NE(svg.find(">random (off scale)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">trust</text>"), std::string::npos);
  EXPECT_NE(svg.find(">2</text>"), std::string::npos) << "trust's 1.1 ± 0.1 on an axis to 2";
  const std::string both = simulation_svg(two_agent_scenario(), result);
  EXPECT_EQ(count(both, "class=\"panel\""), 3u);
  EXPECT_EQ(count(both, "class=\"regret\""), 3u);
}

TEST(SvgConvergence, DrawsBothBoundsAndTheTruthPerDimension) {
  const std::string svg = convergence_svg(convergence_result(150));
  EXPECT_TRUE(starts_with(svg, "<svg"));
  EXPECT_TRUE(ends_with(svg, "</svg>"));
  EXPECT_NE(svg.find("Bounds of r1 closing in on the true capabilities"), std::string::npos);
  EXPECT_EQ(count(svg, "<polyline"), 4u);
  for (const char* bound : {"lower", "upper"}) {
    for (int d = 0; d < 2; ++d) {
      const std::string cls =
          std::string("class=\"bound ") + bound + " dim-" + std::to_string(d) + "\"";
      EXPECT_EQ(count(svg, cls), 1u) << cls;
    }
  }
  EXPECT_EQ(count(svg, "class=\"truth dim-"), 2u);
  EXPECT_NE(svg.find("true λ = 0.550"), std::string::npos);
  EXPECT_NE(svg.find("true λ = 0.300"), std::string::npos);
  EXPECT_NE(svg.find("lower ℓ"), std::string::npos);
  EXPECT_NE(svg.find("upper u"), std::string::npos);
  // Log-scaled x axis: decades up to the trajectory's length, and no further.
  EXPECT_NE(svg.find(">100</text>"), std::string::npos);
  EXPECT_EQ(svg.find(">1000</text>"), std::string::npos);
}

TEST(SvgConvergence, EmptyTrajectoryStillHasAxes) {
  ConvergenceResult r;
  r.trustee = "nobody";
  const std::string svg = convergence_svg(r);
  EXPECT_TRUE(starts_with(svg, "<svg"));
  EXPECT_TRUE(ends_with(svg, "</svg>"));
  EXPECT_EQ(count(svg, "class=\"axes\""), 1u);
  EXPECT_EQ(count(svg, "<polyline"), 0u);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);
}

LogLogPlot cpu_per_task_plot() {
  LogLogPlot plot;
  plot.title = "CPU per task";
  plot.x_label = "agents";
  plot.y_label = "CPU s per task";
  plot.series = {{"measured", {{10, 0.004}, {20, 0.009}, {50, 0.03}, {100, 0.07}}, false},
                 {"linear in N", {{10, 0.004}, {100, 0.04}}, true}};
  return plot;
}

TEST(SvgLogLog, DrawsEverySeriesWithMarkersAndADashedReference) {
  const std::string svg = log_log_svg(cpu_per_task_plot());
  EXPECT_TRUE(starts_with(svg, "<svg"));
  EXPECT_TRUE(ends_with(svg, "</svg>"));
  EXPECT_EQ(count(svg, "<g "), count(svg, "</g>"));
  EXPECT_EQ(count(svg, "<text"), count(svg, "</text>"));
  EXPECT_EQ(count(svg, "<polyline"), 2u);
  EXPECT_EQ(count(svg, "class=\"point series-0\""), 4u);
  EXPECT_EQ(count(svg, "class=\"point series-1\""), 0u);  // a reference has no markers
  EXPECT_NE(svg.find("class=\"series series-1\""), std::string::npos);
  EXPECT_EQ(count(svg, "stroke-dasharray"), 2u);  // the reference line and its legend swatch
  EXPECT_NE(svg.find(">measured</text>"), std::string::npos);
  EXPECT_NE(svg.find(">linear in N</text>"), std::string::npos);
}

TEST(SvgLogLog, AxesRunFromStepToStepAroundTheData) {
  const std::string svg = log_log_svg(cpu_per_task_plot());
  // x: 10..100, ticked at 1, 2, 5; y: 0.004..0.07 lies in [0.002, 0.1].
  for (const char* tick : {">10</text>", ">20</text>", ">50</text>", ">100</text>", ">0.002</text>",
                           ">0.005</text>", ">0.01</text>", ">0.05</text>", ">0.1</text>"}) {
    EXPECT_NE(svg.find(tick), std::string::npos) << tick;
  }
  for (const char* tick : {">5</text>", ">200</text>", ">0.001</text>", ">0.2</text>"}) {
    EXPECT_EQ(svg.find(tick), std::string::npos) << tick;
  }
  // Equal steps on the page for equal ratios: 10 → 100 spans the whole plot's width.
  const auto x_of = [&](const std::string& label) {
    const auto at = svg.rfind("<text x=\"", svg.find(">" + label + "</text>"));
    return std::stod(svg.substr(at + 9));
  };
  EXPECT_NEAR(x_of("100") - x_of("10"), 380.0, 0.2);
  EXPECT_NEAR((x_of("20") - x_of("10")) / 380.0, std::log10(2.0), 1e-3);
}

TEST(SvgLogLog, LeavesOutPointsALogAxisCannotShow) {
  LogLogPlot plot = cpu_per_task_plot();
  plot.series[0].points.push_back({0, 1});
  plot.series[0].points.push_back({5, -1});
  plot.series[0].points.push_back({5, std::nan("")});
  const std::string svg = log_log_svg(plot);
  EXPECT_EQ(count(svg, "class=\"point series-0\""), 4u);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);
  // Three decades and more: ticks at powers of ten only.
  LogLogPlot wide;
  wide.series = {{"wide", {{1, 1}, {5000, 2}}, false}};
  const std::string many = log_log_svg(wide);
  EXPECT_NE(many.find(">1000</text>"), std::string::npos);
  EXPECT_EQ(many.find(">20</text>"), std::string::npos);
  EXPECT_EQ(many.find(">5000</text>"), std::string::npos);
  const std::string empty = log_log_svg(LogLogPlot{});
  EXPECT_TRUE(ends_with(empty, "</svg>"));
  EXPECT_EQ(count(empty, "class=\"axes\""), 1u);
  EXPECT_EQ(empty.find("nan"), std::string::npos);
}

TEST(SvgEscaping, EscapesXmlSpecialCharactersInData) {
  Scenario s = two_agent_scenario();
  s.name = "R&D";
  s.agents[0].id = "a<b>\"c\"&d";
  const std::string map = allocation_map_svg(s, hand_made_method("x<y"));
  EXPECT_NE(map.find("a&lt;b&gt;&quot;c&quot;&amp;d (human)"), std::string::npos);
  EXPECT_NE(map.find("R&amp;D — x&lt;y (run 1)"), std::string::npos);
  EXPECT_EQ(map.find("a<b"), std::string::npos);
  EXPECT_EQ(map.find("R&D"), std::string::npos);

  ConvergenceResult r = convergence_result(3);
  r.trustee = "<robot & co>";
  const std::string conv = convergence_svg(r);
  EXPECT_NE(conv.find("Bounds of &lt;robot &amp; co&gt; closing"), std::string::npos);
  EXPECT_EQ(conv.find("<robot"), std::string::npos);
}

}  // namespace
}  // namespace trustalloc::report
