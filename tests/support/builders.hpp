#pragma once
// Fixture builders for the tests: small, explicit values instead of copied set-up.

#include "trustalloc/core/scenario.hpp"

#include <initializer_list>

namespace trustalloc::test {

/// A vector from a list: make_vec({0.2, 0.4}).
inline Vector make_vec(std::initializer_list<double> values) {
  Vector v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

/// A task's requirements: make_task({0.2, 0.4}).
inline Vector make_task(std::initializer_list<double> values) {
  return make_vec(values);
}

/// Bounds from lower and upper lists.
inline Bounds make_bounds(std::initializer_list<double> lower,
                          std::initializer_list<double> upper) {
  return {make_vec(lower), make_vec(upper)};
}

/// An agent with a fixed belief and a cost of `cost_scale` × Σλ̄.
inline AgentSpec make_agent(std::string id, AgentKind kind, Vector capabilities, Bounds belief,
                            double cost_scale) {
  AgentSpec a;
  a.id = std::move(id);
  a.kind = kind;
  a.cost = LinearForm::sum(static_cast<int>(capabilities.size()), cost_scale);
  a.capabilities = std::move(capabilities);
  a.belief = std::move(belief);
  return a;
}

/// The [ATTA] dyad, case I, with the four methods.
inline Scenario make_dyad_scenario(int tasks = 200) {
  Scenario s;
  s.name = "dyad";
  s.dimensions = 2;
  s.tasks_per_run = tasks;
  s.tasks = TaskGenerator::half_normal(make_vec({0.40, 0.495}));
  s.outcome.eta = 0.02;
  s.reward.success = LinearForm::sum(2, 0.5);
  s.reward.failure = LinearForm::zero(2);
  s.agents.push_back(make_agent("human", AgentKind::Human, make_vec({0.55, 0.75}),
                                make_bounds({0.54, 0.74}, {0.56, 0.76}), 1.0 / 3.0));
  s.agents.push_back(make_agent("robot", AgentKind::Robot, make_vec({0.70, 0.40}),
                                make_bounds({0.69, 0.39}, {0.71, 0.41}), 1.0 / 8.0));
  for (auto [name, kind] : {std::pair{"trust", MethodKind::Trust},
                            {"random", MethodKind::Random},
                            {"threshold", MethodKind::Threshold},
                            {"oracle", MethodKind::Oracle}}) {
    s.methods.push_back(MethodSpec::of(name, kind));
  }
  return s;
}

}  // namespace trustalloc::test
