#include "trustalloc/report/svg_plot.hpp"

#include "trustalloc/core/statistics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

namespace trustalloc::report {
namespace {

// Okabe–Ito colours stay distinguishable under the common colour-vision deficiencies; their
// yellow is left out because it vanishes on white.
constexpr const char* kPalette[] = {"#0072B2", "#E69F00", "#009E73", "#D55E00",
                                    "#CC79A7", "#56B4E9", "#000000"};
constexpr const char* kInk = "#333333";   // axes, text, neutral legend markers
constexpr const char* kGrey = "#999999";  // discarded tasks belong to no one's colour
constexpr double kLegendRow = 18;
// A white outline keeps labels readable where they cross markers or lines.
constexpr const char* kHalo = "stroke=\"white\" stroke-width=\"3\" paint-order=\"stroke\"";

const char* agent_colour(std::size_t agent) {
  return kPalette[agent % std::size(kPalette)];
}

std::string escape(std::string_view raw) {
  std::string out;
  out.reserve(raw.size());
  for (char c : raw) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// All visible strings go through here, so data (ids, names) is escaped in exactly one place.
// Attributes are built from constants and numbers only and need no escaping.
std::string text(double x, double y, std::string_view content, std::string_view attributes = {}) {
  return fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\"{}{}>{}</text>\n", x, y,
                     attributes.empty() ? "" : " ", attributes, escape(content));
}

std::string line(double x1, double y1, double x2, double y2, std::string_view colour,
                 std::string_view attributes = {}) {
  return fmt::format(
      "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\"{}{}/>\n", x1, y1,
      x2, y2, colour, attributes.empty() ? "" : " ", attributes);
}

// Starts with "<svg" (no XML prolog) so the text can also be inlined into HTML.
std::string document(double width, double height, const std::string& body) {
  return fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
      "viewBox=\"0 0 {0:.0f} {1:.0f}\" font-family=\"sans-serif\" font-size=\"11\" "
      "fill=\"{2}\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n{3}</svg>",
      width, height, kInk, body);
}

// A plot area in pixels. Data arrives as fractions of the axis ranges (0 = lower left) and is
// clamped, so a stray value lands on the frame rather than over a neighbouring panel.
struct Frame {
  double left = 0, top = 0, width = 0, height = 0;
  double px(double fraction) const { return left + std::clamp(fraction, 0.0, 1.0) * width; }
  double py(double fraction) const { return top + (1.0 - std::clamp(fraction, 0.0, 1.0)) * height; }
};

struct Tick {
  double at = 0;  // fraction of the axis
  std::string label;
};

std::vector<Tick> unit_ticks() {
  std::vector<Tick> ticks;
  for (int i = 0; i <= 5; ++i) ticks.push_back({i / 5.0, fmt::format("{:g}", i / 5.0)});
  return ticks;
}

// Powers of ten up to `last`, placed on a log10 axis that spans [1, last].
std::vector<Tick> log_ticks(long last) {
  std::vector<Tick> ticks;
  const double span = std::log10(static_cast<double>(last));
  for (long p = 1; p <= last; p *= 10) {
    ticks.push_back({std::log10(static_cast<double>(p)) / span, fmt::format("{}", p)});
  }
  return ticks;
}

// `y_label_gap`: from the frame to the y label, room for the tick labels.
std::string axes(const Frame& f, const std::vector<Tick>& x_ticks, const std::vector<Tick>& y_ticks,
                 std::string_view x_label, std::string_view y_label, double y_label_gap = 38) {
  std::string out = fmt::format(
      "<g class=\"axes\">\n<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" "
      "fill=\"none\" stroke=\"{}\"/>\n",
      f.left, f.top, f.width, f.height, kInk);
  const double bottom = f.py(0);
  for (const Tick& t : x_ticks) {
    out += line(f.px(t.at), bottom, f.px(t.at), bottom + 4, kInk);
    out += text(f.px(t.at), bottom + 16, t.label, "text-anchor=\"middle\"");
  }
  for (const Tick& t : y_ticks) {
    out += line(f.left - 4, f.py(t.at), f.left, f.py(t.at), kInk);
    out += text(f.left - 7, f.py(t.at) + 4, t.label, "text-anchor=\"end\"");
  }
  out += text(f.px(0.5), bottom + 34, x_label, "text-anchor=\"middle\"");
  const double label_x = f.left - y_label_gap;
  out += text(label_x, f.py(0.5), y_label,
              fmt::format("text-anchor=\"middle\" transform=\"rotate(-90 {:.1f} {:.1f})\"", label_x,
                          f.py(0.5)));
  return out + "</g>\n";
}

// Markers take their class from the caller: the same shapes serve as data points (counted by
// class) and as legend swatches.
std::string success_marker(double x, double y, std::string_view colour, std::string_view cls) {
  return fmt::format("<circle class=\"{}\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\" fill=\"{}\"/>\n",
                     cls, x, y, colour);
}

std::string failure_marker(double x, double y, std::string_view colour, std::string_view cls) {
  return fmt::format(
      "<path class=\"{}\" d=\"M{:.1f} {:.1f}l6 6m0 -6l-6 6\" fill=\"none\" stroke=\"{}\" "
      "stroke-width=\"1.5\"/>\n",
      cls, x - 3, y - 3, colour);
}

std::string discarded_marker(double x, double y, std::string_view cls) {
  return fmt::format(
      "<rect class=\"{}\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"6\" height=\"6\" fill=\"none\" "
      "stroke=\"{}\"/>\n",
      cls, x - 3, y - 3, kGrey);
}

std::string diamond_marker(double x, double y, double radius, std::string_view colour,
                           std::string_view cls) {
  return fmt::format(
      "<path class=\"{0}\" d=\"M{1:.1f} {2:.1f}l{3} {3}l-{3} {3}l-{3} -{3}z\" fill=\"{4}\" "
      "stroke=\"black\"/>\n",
      cls, x, y - radius, radius, colour);
}

std::string task_marker(const TaskRecord& task, double x, double y) {
  const char* outcome = task.discarded ? "discarded" : task.success ? "success" : "failure";
  const std::string cls = fmt::format("task {} agent-{}", outcome, task.agent);
  if (task.discarded) return discarded_marker(x, y, cls);
  const char* colour = agent_colour(task.agent);
  return task.success ? success_marker(x, y, colour, cls) : failure_marker(x, y, colour, cls);
}

// The swatch is drawn centred on (x, y) by the caller; the label goes to its right.
std::string legend_entry(double x, double y, std::string_view cls, const std::string& swatch,
                         std::string_view label) {
  return fmt::format("<g class=\"legend-entry {}\">\n{}{}</g>\n", cls, swatch,
                     text(x + 12, y + 4, label));
}

// Where a point sits on the map: its first two dimensions; a one-dimensional point lies on the
// middle line.
std::pair<double, double> map_position(const Vector& point) {
  return {point.size() > 0 ? point[0] : 0.5, point.size() > 1 ? point[1] : 0.5};
}

// Allocation panel geometry: a square plot with room for the title, labels and the legend.
constexpr double kMapSide = 300;
constexpr double kMapLeft = 60;
constexpr double kMapTop = 50;
constexpr double kMapWidth = 560;
constexpr double kMapHeight = 410;

std::string allocation_legend(const Scenario& scenario, double x, double y) {
  std::string out = "<g class=\"legend\">\n";
  for (std::size_t a = 0; a < scenario.agents.size(); ++a, y += kLegendRow) {
    const AgentSpec& agent = scenario.agents[a];
    out += legend_entry(x, y, fmt::format("agent-{}", a),
                        diamond_marker(x, y, 5, agent_colour(a), "swatch"),
                        fmt::format("{} ({})", agent.id, to_string(agent.kind)));
  }
  y += kLegendRow / 2;  // set the outcome markers apart from the agents
  out += legend_entry(x, y, "success", success_marker(x, y, kInk, "swatch"), "success");
  y += kLegendRow;
  out += legend_entry(x, y, "failure", failure_marker(x, y, kInk, "swatch"), "failure");
  y += kLegendRow;
  out += legend_entry(x, y, "discarded", discarded_marker(x, y, "swatch"), "discarded");
  return out + "</g>\n";
}

std::string allocation_panel(const Scenario& scenario, const MethodResult& method,
                             double x_offset) {
  const Frame f{kMapLeft, kMapTop, kMapSide, kMapSide};
  const bool has_y = scenario.dimensions >= 2;
  std::string out =
      fmt::format("<g class=\"panel\" transform=\"translate({:.1f} 0)\">\n", x_offset);
  out += text(f.px(0.5), 28, fmt::format("{} — {} (run 1)", scenario.name, method.name),
              "text-anchor=\"middle\" font-size=\"13\"");
  out += axes(f, unit_ticks(), has_y ? unit_ticks() : std::vector<Tick>{}, "λ̄1 requirement",
              has_y ? "λ̄2 requirement" : "(none)");
  out += "<g class=\"tasks\">\n";
  for (const TaskRecord& task : method.first_run) {
    const auto [u, v] = map_position(task.requirements);
    out += task_marker(task, f.px(u), f.py(v));
  }
  // Agents come after the tasks so their markers stay visible on a crowded map.
  out += "</g>\n<g class=\"agents\">\n";
  for (std::size_t a = 0; a < scenario.agents.size(); ++a) {
    const auto [u, v] = map_position(scenario.agents[a].capabilities);
    out += diamond_marker(f.px(u), f.py(v), 7, agent_colour(a), fmt::format("agent agent-{}", a));
    out += text(f.px(u) + 9, f.py(v) - 7, scenario.agents[a].id,
                fmt::format("font-weight=\"bold\" {}", kHalo));
  }
  out += "</g>\n";
  out += allocation_legend(scenario, f.left + f.width + 24, f.top + 6);
  return out + "</g>\n";
}

// Convergence panel geometry: wide plots stacked with room for each one's tick and axis labels.
constexpr double kConvLeft = 60;
constexpr double kConvTop = 50;
constexpr double kConvPlotWidth = 480;
constexpr double kConvPlotHeight = 180;
constexpr double kConvPanelStep = 250;
constexpr double kConvWidth = 690;
constexpr const char* kLowerColour = "#0072B2";
constexpr const char* kUpperColour = "#D55E00";
constexpr const char* kDashes = "stroke-dasharray=\"6 4\"";

std::string bound_polyline(const std::vector<ConvergencePoint>& trajectory, const Frame& f,
                           long last, int dim, Vector Bounds::*side, std::string_view colour,
                           std::string_view cls) {
  const double span = std::log10(static_cast<double>(last));
  std::string points;
  for (const ConvergencePoint& p : trajectory) {
    const Vector& values = p.bounds.*side;
    if (dim >= values.size()) continue;
    // Before the first observation there is nothing to put on a log axis; show it at x = 1.
    const double x = std::log10(static_cast<double>(std::max(p.tasks, 1))) / span;
    points += fmt::format("{}{:.1f},{:.1f}", points.empty() ? "" : " ", f.px(x), f.py(values[dim]));
  }
  return fmt::format(
      "<polyline class=\"{}\" points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\"/>\n",
      cls, points, colour);
}

std::string convergence_panel(const ConvergenceResult& result, int dim, double top, long last) {
  const Frame f{kConvLeft, top, kConvPlotWidth, kConvPlotHeight};
  std::string out = fmt::format("<g class=\"panel dim-{}\">\n", dim);
  out += axes(f, log_ticks(last), unit_ticks(), "observed tasks (log scale)",
              fmt::format("bounds on λ{}", dim + 1));
  if (!result.trajectory.empty()) {
    out += bound_polyline(result.trajectory, f, last, dim, &Bounds::lower, kLowerColour,
                          fmt::format("bound lower dim-{}", dim));
    out += bound_polyline(result.trajectory, f, last, dim, &Bounds::upper, kUpperColour,
                          fmt::format("bound upper dim-{}", dim));
  }
  if (dim < result.truth.size()) {
    const double truth = result.truth[dim];
    out += line(f.left, f.py(truth), f.left + f.width, f.py(truth), kInk,
                fmt::format("class=\"truth dim-{}\" {}", dim, kDashes));
    // At the left end: there the bounds are still wide apart, at the right they hug the line.
    out += text(f.left + 6, f.py(truth) - 5, fmt::format("true λ = {:.3f}", truth), kHalo);
  }
  return out + "</g>\n";
}

std::string convergence_legend(double x, double y) {
  std::string out = "<g class=\"legend\">\n";
  out += legend_entry(x, y, "lower", line(x - 8, y, x + 8, y, kLowerColour, "stroke-width=\"1.5\""),
                      "lower ℓ");
  y += kLegendRow;
  out += legend_entry(x, y, "upper", line(x - 8, y, x + 8, y, kUpperColour, "stroke-width=\"1.5\""),
                      "upper u");
  y += kLegendRow;
  out += legend_entry(x, y, "truth", line(x - 8, y, x + 8, y, kInk, kDashes), "true λ");
  return out + "</g>\n";
}

// Log–log plot geometry.
constexpr double kLogLeft = 80;
constexpr double kLogTop = 50;
constexpr double kLogPlotWidth = 380;
constexpr double kLogPlotHeight = 300;
constexpr double kLogWidth = 780;
constexpr double kLogHeight = 410;

bool plottable(const std::pair<double, double>& p) {
  return std::isfinite(p.first) && std::isfinite(p.second) && p.first > 0 && p.second > 0;
}

// The steps of a log axis: 1, 2 and 5 in every decade.
constexpr double kMantissas[] = {1, 2, 5};

// The largest step at or below `v` (`up`: the smallest at or above it), as its log10.
double log_step(double v, bool up) {
  const double decade = std::floor(std::log10(v));
  const double m = v / std::pow(10.0, decade);  // in [1, 10)
  if (up) {
    for (double step : kMantissas) {
      if (step >= m * (1 - 1e-9)) return std::log10(step) + decade;
    }
    return decade + 1;
  }
  double below = 1;
  for (double step : kMantissas) {
    if (step <= m * (1 + 1e-9)) below = step;
  }
  return std::log10(below) + decade;
}

// A log10 axis from the step at or below the smallest value to the one at or above the largest.
struct LogAxis {
  double lo = 0, hi = 1;
  explicit LogAxis(const std::vector<double>& values) {
    if (values.empty()) return;
    const auto [min, max] = std::minmax_element(values.begin(), values.end());
    lo = log_step(*min, false);
    hi = log_step(*max, true);
    if (hi - lo < 0.1) hi = log_step(std::pow(10.0, hi) * 1.01, true);  // one value: one step wide
  }
  double fraction(double value) const { return (std::log10(value) - lo) / (hi - lo); }
  // Every step when the axis spans at most two decades, powers of ten otherwise.
  std::vector<Tick> ticks() const {
    const bool dense = hi - lo <= 2 + 1e-9;
    std::vector<Tick> out;
    for (double e = std::floor(lo); e <= hi; ++e) {
      for (double m : kMantissas) {
        if (!dense && m != 1) continue;
        const double value = m * std::pow(10.0, e);
        const double at = fraction(value);
        if (at >= -1e-9 && at <= 1 + 1e-9) out.push_back({at, fmt::format("{:g}", value)});
      }
    }
    return out;
  }
};

std::string log_log_series(const PlotSeries& series, std::size_t index, const Frame& f,
                           const LogAxis& x, const LogAxis& y) {
  const char* colour = agent_colour(index);
  std::string points, markers;
  for (const auto& p : series.points) {
    if (!plottable(p)) continue;
    const double px = f.px(x.fraction(p.first)), py = f.py(y.fraction(p.second));
    points += fmt::format("{}{:.1f},{:.1f}", points.empty() ? "" : " ", px, py);
    if (!series.dashed)
      markers += success_marker(px, py, colour, fmt::format("point series-{}", index));
  }
  return fmt::format(
      "<polyline class=\"series series-{}\" points=\"{}\" fill=\"none\" stroke=\"{}\" "
      "stroke-width=\"1.5\"{}{}/>\n{}",
      index, points, colour, series.dashed ? " " : "", series.dashed ? kDashes : "", markers);
}

}  // namespace

std::string log_log_svg(const LogLogPlot& plot) {
  std::vector<double> xs, ys;
  for (const auto& series : plot.series) {
    for (const auto& p : series.points) {
      if (!plottable(p)) continue;
      xs.push_back(p.first);
      ys.push_back(p.second);
    }
  }
  const LogAxis x(xs), y(ys);
  const Frame f{kLogLeft, kLogTop, kLogPlotWidth, kLogPlotHeight};
  std::string body = text(f.px(0.5), 28, plot.title, "text-anchor=\"middle\" font-size=\"13\"");
  body += axes(f, x.ticks(), y.ticks(), plot.x_label, plot.y_label, 52);
  std::string legend = "<g class=\"legend\">\n";
  double ly = f.top + 6;
  const double lx = f.left + f.width + 24;
  for (std::size_t i = 0; i < plot.series.size(); ++i, ly += kLegendRow) {
    const PlotSeries& series = plot.series[i];
    body += log_log_series(series, i, f, x, y);
    const char* colour = agent_colour(i);
    legend += legend_entry(lx, ly, fmt::format("series-{}", i),
                           line(lx - 8, ly, lx + 8, ly, colour,
                                series.dashed ? fmt::format("stroke-width=\"1.5\" {}", kDashes)
                                              : "stroke-width=\"1.5\""),
                           series.name);
  }
  return document(kLogWidth, kLogHeight, body + legend + "</g>\n");
}

namespace {

// Capacity plot geometry: a column per method (kCapColumn wide), a row per person (kCapRow
// high), then the quarters; workload in the palette's blue, fatigue in its vermilion.
constexpr double kCapLeft = 70, kCapTop = 50, kCapPlotWidth = 360, kCapPlotHeight = 150;
constexpr double kCapRow = 210, kCapColumn = 470;
const char* const kUColour = kPalette[0];
const char* const kFColour = kPalette[3];

std::vector<Tick> minute_ticks(double shift) {
  std::vector<Tick> ticks;
  const double step = shift > 240 ? 60 : shift > 60 ? 30 : 10;
  for (double m = 0; m <= shift + 1e-9; m += step)
    ticks.push_back({m / shift, fmt::format("{:g}", m)});
  return ticks;
}

std::string capacity_line(const std::vector<CapacityPoint>& trace, const Frame& f, double shift,
                          double CapacityPoint::*value, std::string_view colour,
                          std::string_view cls, bool dashed) {
  std::string points;
  for (const CapacityPoint& p : trace) {
    if (!std::isfinite(p.*value) || p.minute > shift) continue;
    points += fmt::format("{}{:.1f},{:.1f}", points.empty() ? "" : " ", f.px(p.minute / shift),
                          f.py(p.*value));
  }
  if (points.empty()) return {};
  return fmt::format(
      "<polyline class=\"{}\" points=\"{}\" fill=\"none\" stroke=\"{}\" "
      "stroke-width=\"1.2\"{}{}/>\n",
      cls, points, colour, dashed ? " " : "", dashed ? kDashes : "");
}

std::string person_panel(const std::string& who, const std::vector<CapacityPoint>& trace,
                         const Frame& f, double shift) {
  std::string out = "<g class=\"panel person\">\n";
  out += axes(f, minute_ticks(shift), unit_ticks(), "minute of the shift", "U, F");
  out += text(f.left + 6, f.top + 14, who, kHalo);
  out += capacity_line(trace, f, shift, &CapacityPoint::u, kUColour, "workload", false);
  out += capacity_line(trace, f, shift, &CapacityPoint::f, kFColour, "fatigue", false);
  out += capacity_line(trace, f, shift, &CapacityPoint::f_hat, kFColour, "estimate", true);
  return out + "</g>\n";
}

std::string quarter_panel(const ShiftMethodResult& m, const Frame& f) {
  std::string out = "<g class=\"panel quarters\">\n";
  std::vector<Tick> x;
  for (int q = 0; q < 4; ++q) x.push_back({(q + 0.5) / 4.0, fmt::format("Q{}", q + 1)});
  out += axes(f, x, unit_ticks(), "quarter of the shift (run 1)", "people's success");
  if (m.runs.empty()) return out + "</g>\n";
  for (int q = 0; q < 4; ++q) {
    const double rate = m.runs[0].human_success_by_quarter[q] / 100.0;
    if (!std::isfinite(rate)) continue;
    const double x0 = f.px((q + 0.2) / 4.0), x1 = f.px((q + 0.8) / 4.0);
    out += fmt::format(
        "<rect class=\"quarter\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" "
        "fill=\"{}\"/>\n",
        x0, f.py(rate), x1 - x0, f.py(0) - f.py(rate), kPalette[2]);
    out += text((x0 + x1) / 2, f.py(rate) - 4, fmt::format("{:.0f} %", 100 * rate),
                "text-anchor=\"middle\"");
  }
  return out + "</g>\n";
}

const ShiftMethodResult& method_named(const ShiftResult& result, const std::string& name) {
  for (const auto& m : result.methods) {
    if (m.name == name) return m;
  }
  throw std::invalid_argument("no method '" + name + "' in the results");
}

std::string capacity_column(const Scenario& scenario, const ShiftMethodResult& m, double left,
                            double shift) {
  std::string out = text(left + kCapPlotWidth / 2, kCapTop - 16, m.name,
                         "text-anchor=\"middle\" font-size=\"13\"");
  double top = kCapTop;
  const std::vector<CapacityPoint> none;
  for (std::size_t a = 0; a < scenario.agents.size(); ++a) {
    if (scenario.agents[a].kind != AgentKind::Human) continue;
    const auto& trace = a < m.first_run_trace.size() ? m.first_run_trace[a] : none;
    out += person_panel(scenario.agents[a].id, trace, {left, top, kCapPlotWidth, kCapPlotHeight},
                        shift);
    top += kCapRow;
  }
  return out + quarter_panel(m, {left, top, kCapPlotWidth, kCapPlotHeight});
}

}  // namespace

std::string capacity_svg(const Scenario& scenario, const ShiftResult& result,
                         const std::string& blind, const std::string& aware) {
  const double shift = scenario.time ? scenario.time->shift_minutes() : 1.0;
  int people = 0;
  for (const auto& a : scenario.agents) people += a.kind == AgentKind::Human;
  std::string body = capacity_column(scenario, method_named(result, blind), kCapLeft, shift);
  body += capacity_column(scenario, method_named(result, aware), kCapLeft + kCapColumn, shift);
  const double legend_y = kCapTop + (people + 1) * kCapRow + 10;
  struct Entry {
    const char* colour;
    bool dashed;
    const char* label;
  };
  double x = kCapLeft;
  for (const Entry& e :
       {Entry{kUColour, false, "workload U"}, Entry{kFColour, false, "fatigue F (true)"},
        Entry{kFColour, true, "F̂ (the method's estimate)"}}) {
    body += line(x, legend_y, x + 24, legend_y, e.colour, e.dashed ? kDashes : "");
    body += text(x + 30, legend_y + 4, e.label);
    x += 200;
  }
  return document(kCapLeft + 2 * kCapColumn, legend_y + 20, body);
}

std::string allocation_map_svg(const Scenario& scenario, const MethodResult& method) {
  return document(kMapWidth, kMapHeight, allocation_panel(scenario, method, 0));
}

std::string allocation_maps_svg(const Scenario& scenario, const SimulationResult& result) {
  std::string body;
  for (std::size_t m = 0; m < result.methods.size(); ++m) {
    body += allocation_panel(scenario, result.methods[m], static_cast<double>(m) * kMapWidth);
  }
  const auto panels = static_cast<double>(std::max<std::size_t>(result.methods.size(), 1));
  return document(panels * kMapWidth, kMapHeight, body);
}

namespace {

constexpr double kRegretLeft = 70, kRegretTop = 50, kRegretPlotWidth = 520, kRegretPlotHeight = 300,
                 kRegretWidth = 820, kRegretHeight = 410;

// Per task: the mean and sd over the runs of a method's cumulative regret.
void regret_moments(const MethodResult& m, std::vector<double>& mean, std::vector<double>& sd) {
  std::size_t tasks = 0;
  for (const auto& run : m.runs) tasks = std::max(tasks, run.cumulative_regret.size());
  mean.assign(tasks, 0.0);
  sd.assign(tasks, 0.0);
  for (std::size_t t = 0; t < tasks; ++t) {
    std::vector<double> v;
    for (const auto& run : m.runs) {
      if (t < run.cumulative_regret.size()) v.push_back(run.cumulative_regret[t]);
    }
    const Summary s = summarize(v);
    mean[t] = s.mean;
    sd[t] = v.size() > 1 ? s.sd : 0.0;
  }
}

// A "nice" axis maximum: 1, 2 or 5 × 10^k at or above x.
double nice_ceiling(double x) {
  if (!(x > 0)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double step : {1.0, 2.0, 5.0, 10.0}) {
    if (step * p >= x) return step * p;
  }
  return 10.0 * p;
}

std::string regret_panel(const SimulationResult& result, double top) {
  std::vector<std::vector<double>> means(result.methods.size()), sds(result.methods.size());
  std::size_t tasks = 1;
  double top_value = 0;
  for (std::size_t m = 0; m < result.methods.size(); ++m) {
    regret_moments(result.methods[m], means[m], sds[m]);
    tasks = std::max(tasks, means[m].size());
    if (result.methods[m].kind == MethodKind::Random || means[m].empty()) continue;
    for (std::size_t t = 0; t < means[m].size(); ++t)
      top_value = std::max(top_value, means[m][t] + sds[m][t]);
  }
  const double y_max = nice_ceiling(top_value);
  const Frame f{kRegretLeft, top + kRegretTop, kRegretPlotWidth, kRegretPlotHeight};
  std::string body = text(f.px(0.5), top + 28, "Regret over the tasks of a run (mean, ±1 sd)",
                          "text-anchor=\"middle\" font-size=\"13\"");
  std::vector<Tick> x_ticks, y_ticks;
  for (int i = 0; i <= 5; ++i) {
    x_ticks.push_back({i / 5.0, fmt::format("{:g}", std::round(i * tasks / 5.0))});
    y_ticks.push_back({i / 5.0, fmt::format("{:g}", i * y_max / 5.0)});
  }
  body += axes(f, x_ticks, y_ticks, "tasks", "cumulative regret", 46);
  std::string legend = "<g class=\"legend\">\n";
  for (std::size_t m = 0; m < result.methods.size(); ++m) {
    const auto& mean = means[m];
    const auto& sd = sds[m];
    const char* colour = kPalette[m % std::size(kPalette)];
    auto x_of = [&](std::size_t t) { return f.px((t + 1.0) / static_cast<double>(tasks)); };
    std::string upper, lower, centre;
    for (std::size_t t = 0; t < mean.size(); ++t) {
      upper += fmt::format("{:.1f},{:.1f} ", x_of(t), f.py((mean[t] + sd[t]) / y_max));
      centre += fmt::format("{:.1f},{:.1f} ", x_of(t), f.py(mean[t] / y_max));
    }
    for (std::size_t t = mean.size(); t-- > 0;)
      lower += fmt::format("{:.1f},{:.1f} ", x_of(t), f.py((mean[t] - sd[t]) / y_max));
    body += fmt::format(
        "<polygon class=\"band\" points=\"{}{}\" fill=\"{}\" fill-opacity=\"0.15\" "
        "stroke=\"none\"/>\n",
        upper, lower, colour);
    body += fmt::format(
        "<polyline class=\"regret\" points=\"{}\" fill=\"none\" stroke=\"{}\" "
        "stroke-width=\"1.5\"/>\n",
        centre, colour);
    const double ly = f.top + 6 + static_cast<double>(m) * kLegendRow;
    const double lx = f.left + f.width + 24;
    const bool off = !mean.empty() && mean.back() > y_max;
    legend += line(lx, ly, lx + 18, ly, colour, "stroke-width=\"2\"");
    legend += text(lx + 24, ly + 4, result.methods[m].name + (off ? " (off scale)" : ""));
  }
  return body + legend + "</g>\n";
}

}  // namespace

std::string regret_svg(const SimulationResult& result) {
  return document(kRegretWidth, kRegretHeight, regret_panel(result, 0));
}

std::string simulation_svg(const Scenario& scenario, const SimulationResult& result) {
  std::string body;
  for (std::size_t m = 0; m < result.methods.size(); ++m) {
    body += allocation_panel(scenario, result.methods[m], static_cast<double>(m) * kMapWidth);
  }
  body += regret_panel(result, kMapHeight);
  const auto panels = static_cast<double>(std::max<std::size_t>(result.methods.size(), 1));
  return document(std::max(panels * kMapWidth, kRegretWidth), kMapHeight + kRegretHeight, body);
}

std::string convergence_svg(const ConvergenceResult& result) {
  const auto& trajectory = result.trajectory;
  // At least one decade, so a short (or empty) run still gets a usable axis.
  long last = 10;
  if (!trajectory.empty()) {
    last = std::max(
        {last, static_cast<long>(trajectory.size()), static_cast<long>(trajectory.back().tasks)});
  }
  // One panel per dimension; an empty result still shows one set of axes.
  const int traced = trajectory.empty() ? 0 : trajectory.front().bounds.dimensions();
  const int dims = std::max({1, static_cast<int>(result.truth.size()), traced});

  std::string body =
      text(kConvLeft + kConvPlotWidth / 2, 28,
           fmt::format("Bounds of {} closing in on the true capabilities", result.trustee),
           "text-anchor=\"middle\" font-size=\"13\"");
  for (int d = 0; d < dims; ++d) {
    body += convergence_panel(result, d, kConvTop + d * kConvPanelStep, last);
  }
  body += convergence_legend(kConvLeft + kConvPlotWidth + 24, kConvTop + 6);
  return document(kConvWidth, kConvTop + dims * kConvPanelStep, body);
}

}  // namespace trustalloc::report
