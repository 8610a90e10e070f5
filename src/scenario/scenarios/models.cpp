// models: max-speed for each of the three dynamics models (per-model parameters of
// RunOptions::models, else the common ones with the model switched), as one table.
#include "scenarios/scenarios.hpp"

#include "scenarios/runner.hpp"

namespace strider::scenario::detail {

ScenarioResult run_models(const WorldFactory& make_world, const RunOptions& o, int episodes) {
  ScenarioResult res;
  res.name = "models";
  res.summary.push_back("model           params                   reached  falls  time (s)        speed (m/s)     "
                        "lat. dev (m)  eq. (10) fitness");
  bool first = true;
  for (const planning::DynamicsModelKind kind :
       {planning::DynamicsModelKind::Lipm, planning::DynamicsModelKind::LipmVerticalCom,
        planning::DynamicsModelKind::TwoMass}) {
    RunOptions mo = o;
    std::string source = "common, model switched";
    mo.walk.walk.planners.model = kind;
    for (const ModelConfig& m : o.models)
      if (m.model == kind) {
        mo.walk = m.walk;
        mo.walk.walk.planners.model = kind;
        source = m.source;
      }
    ScenarioRun<MaxSpeedFigures> r = run_max_speed(make_world, mo, episodes);
    const MaxSpeedFigures& f = r.figures;
    const std::string name(planning::dynamics_model_name(kind));
    for (const Metric& m : f.outcome_metrics()) res.metrics.push_back({name + "_" + m.key, m.value, m.unit});
    if (first) {
      res.metrics.push_back({"episodes", static_cast<double>(f.episodes), ""});
      res.metrics.push_back({"distance", f.distance_m, "m"});
    }
    res.summary.push_back(line("%-15s %-24.24s %3d/%-3d %5d  %6.2f +- %-5.2f %6.3f +- %-6.3f %8.3f    %8.3f +- %.3f",
                               name.c_str(), source.c_str(), f.reached, f.episodes, f.falls, f.time_s.mean,
                               f.time_s.sd, f.speed_m_s.mean, f.speed_m_s.sd, f.lateral_deviation_m.mean,
                               f.fitness.mean, f.fitness.sd));
    if (kind == planning::DynamicsModelKind::TwoMass || first) res.log = std::move(r.result.log);
    first = false;
  }
  return res;
}

}  // namespace strider::scenario::detail
