// The table of scenarios, and run_scenario / scenario_names over it.
#include "strider/scenario/registry.hpp"

#include <array>
#include <stdexcept>
#include <string>

#include "scenarios/scenarios.hpp"

namespace strider::scenario {

namespace {

// A scenario with figures (scenarios.hpp), run for its result alone.
template <auto run>
ScenarioResult result_of(const WorldFactory& make_world, const RunOptions& options, int episodes) {
  return run(make_world, options, episodes).result;
}

constexpr std::array<ScenarioEntry, 12> kScenarios{{
    {"omni", 1, detail::run_omni},
    {"max-speed", 3, result_of<detail::run_max_speed>},
    {"stability", 4, result_of<detail::run_stability>},
    {"straight", 3, result_of<detail::run_straight>},
    {"turn", detail::kTurnTrials, detail::run_turn},
    {"command-tracking", 10, detail::run_command_tracking},
    {"command-changes", 20, detail::run_command_changes},
    {"controller-noise", 1, detail::run_controller_noise},
    {"push", 12, detail::run_push},
    {"models", 3, detail::run_models},
    {"get-up", 50, detail::run_get_up},
    {"kick", 50, detail::run_kick},
}};

}  // namespace

std::span<const ScenarioEntry> scenario_registry() { return kScenarios; }

const ScenarioEntry& find_scenario(std::string_view name) {
  for (const ScenarioEntry& s : kScenarios)
    if (s.name == name) return s;
  throw std::invalid_argument("unknown scenario " + std::string(name));
}

int detail::checked_episodes(std::string_view name, const RunOptions& options) {
  if (!(options.time_scale > 0.0 && options.time_scale <= 1.0))
    throw std::invalid_argument("time_scale must be in (0, 1]");
  const ScenarioEntry& s = find_scenario(name);
  return options.episodes > 0 ? options.episodes : s.default_episodes;
}

std::vector<std::string> scenario_names() {
  std::vector<std::string> names;
  for (const ScenarioEntry& s : kScenarios) names.emplace_back(s.name);
  return names;
}

ScenarioResult run_scenario(std::string_view name, const WorldFactory& make_world, const RunOptions& options) {
  const int episodes = detail::checked_episodes(name, options);
  return find_scenario(name).run(make_world, options, episodes);
}

}  // namespace strider::scenario
