#pragma once
// The scenarios of scenario.hpp as one table: each one's name, what RunOptions::episodes = 0
// stands for, and the function that runs it. scenario_names() and run_scenario() read it.

#include <span>
#include <string_view>

#include "strider/scenario/scenario.hpp"

namespace strider::scenario {

struct ScenarioEntry {
  std::string_view name;
  // RunOptions::episodes = 0 runs this many: episodes (push: impulse levels per direction, turn:
  // trials of all rates and speeds, models: max-speed episodes per model; omni and
  // controller-noise run once and read no episode count).
  int default_episodes = 0;
  // Runs the scenario for `episodes` (RunOptions::episodes, or default_episodes for 0) with the
  // options already checked.
  ScenarioResult (*run)(const WorldFactory& make_world, const RunOptions& options, int episodes) = nullptr;
};

// Every scenario, in the order of scenario_names().
std::span<const ScenarioEntry> scenario_registry();

// The entry called `name`; throws std::invalid_argument for an unknown name.
const ScenarioEntry& find_scenario(std::string_view name);

}  // namespace strider::scenario
