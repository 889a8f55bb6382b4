# The pure core: Eigen and nothing else. No I/O, no clock, no logging.
add_library(trustalloc_core
  src/adam_fit.cpp
  src/agent_logic.cpp
  src/agent_work.cpp
  src/allocation.cpp
  src/belief_replica.cpp
  src/bound_fit.cpp
  src/capacity.cpp
  src/capability_ep.cpp
  src/capability_posterior.cpp
  src/capacity_filter.cpp
  src/execution_queue.cpp
  src/exploration.cpp
  src/coordination.cpp
  src/convergence.cpp
  src/messages.cpp
  src/natural_update.cpp
  src/negotiation.cpp
  src/negotiation_mediator.cpp
  src/negotiation_party.cpp
  src/negotiation_script.cpp
  src/outcome_bins.cpp
  src/outcome_model.cpp
  src/peer_learners.cpp
  src/random.cpp
  src/rollout.cpp
  src/shift_simulation.cpp
  src/simulation.cpp
  src/statistics.cpp
  src/task_generator.cpp
  src/team_beliefs.cpp
  src/team_simulation.cpp
  src/trust.cpp
  src/trial_values.cpp
  src/trustee_model.cpp
  src/types.cpp
  src/work_forecast.cpp
)
add_library(trustalloc::core ALIAS trustalloc_core)
target_include_directories(trustalloc_core PUBLIC include)
target_link_libraries(trustalloc_core PUBLIC Eigen3::Eigen PRIVATE trustalloc_warnings)
