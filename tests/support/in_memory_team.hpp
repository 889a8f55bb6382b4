#pragma once
// The in-memory team lives in core now (trustalloc::TeamSimulation); tests keep their name for it.

#include "trustalloc/core/simulation.hpp"
#include "trustalloc/core/team_simulation.hpp"

namespace trustalloc::test {
using InMemoryTeam = TeamSimulation;
}  // namespace trustalloc::test
