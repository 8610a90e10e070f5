#include "strider/scenario/get_up.hpp"

#include <algorithm>
#include <cmath>

#include "strider/common/units.hpp"
#include "strider/planning/walk_params.hpp"

namespace strider::scenario {

namespace {

// Heights of the COM and the torso in the walk's stance (type 0), the progress measure's 1.
constexpr double kStandingCom_m = 0.26;
constexpr double kStandingTorso_m = 0.32;

Eigen::Vector3d push_of(motion::FallDirection d, double impulse_n_s, double yaw_rad) {
  const Eigen::Vector3d fwd(std::cos(yaw_rad), std::sin(yaw_rad), 0.0), left(-std::sin(yaw_rad), std::cos(yaw_rad), 0.0);
  switch (d) {
    case motion::FallDirection::Front: return impulse_n_s * fwd;
    case motion::FallDirection::Back: return -impulse_n_s * fwd;
    case motion::FallDirection::Left: return impulse_n_s * left;
    case motion::FallDirection::Right: return -impulse_n_s * left;
  }
  return Eigen::Vector3d::Zero();
}

}  // namespace

GetUpOutcome run_get_up_trial(ScenarioWorld& world, const walk::WalkEngine& walk, const motion::MotionLibrary& motions,
                              const motion::MotionParams& params, const control::JointServoParams& servo,
                              const GetUpTrial& trial) {
  walk::WalkEngine engine = walk;
  motion::MotionStage stage(world.model(), motions, params, servo);
  const planning::WalkCommand forward =
      trial.walking ? planning::forward_command(engine.config().walk.planners) : planning::WalkCommand{};
  world.place(trial.x_m, trial.y_m, trial.yaw_rad);
  world.set_play_mode(protocol::PlayMode::PlayOn);
  const auto cycle = [&](bool walk_on) {
    engine.set_command(forward, walk_on);
    world.step(stage.step(world.perception(), engine, [&] { engine = walk; }));
  };
  // The walk's start-up (standing), then the time before the knock.
  for (double t = 0.0; t < engine.config().machine.startup_s + trial.before_s; t += kCycle_s) cycle(trial.walking);

  GetUpOutcome out;
  if (trial.push)
    world.push_torso(push_of(trial.direction, trial.impulse_n_s, world.truth().yaw_rad()));
  else
    stage.request_fall(trial.direction);
  double up_for_s = 0.0;
  for (double t = 0.0; t < trial.timeout_s; t += kCycle_s) {
    const bool walking = stage.telemetry().kind == motion::MotionKind::Walk;
    cycle(trial.walking && walking);
    const motion::MotionTelemetry& m = stage.telemetry();
    const GroundTruth& g = world.truth();
    if (g.frozen_joints > 0) ++out.frozen_cycles;
    if (!out.fell && m.falls > 0) {
      out.fell = true;
      out.lying = m.lying;
      if (trial.want != motion::LyingOn::None && out.lying != trial.want && out.lying != trial.or_want) break;
    }
    if (!out.fell) continue;
    // Progress: the COM's height (the torso's where the world knows no COM) over the walk's,
    // counted while a get-up motion plays and the torso points upwards.
    const double up_z = g.world_R_torso(2, 2);
    const double height = g.has_com ? g.world_p_com_m.z() / kStandingCom_m : g.world_p_torso_m.z() / kStandingTorso_m;
    if (m.kind == motion::MotionKind::GetUp && up_z > 0.3) out.progress = std::max(out.progress, std::clamp(height, 0.0, 1.0));
    out.get_ups = m.get_ups;
    if (m.stood_up == 0) continue;
    if (!out.stood) {
      out.stood = true;
      out.time_to_stand_s = m.last_get_up_s;
    }
    if (!g.upright() || m.kind != motion::MotionKind::Walk) break;  // down again
    up_for_s += kCycle_s;
    if (up_for_s >= trial.after_s) {
      out.stayed_up = true;
      break;
    }
  }
  return out;
}

KnockedOver run_get_up_on_side(const WorldFactory& make_world, std::uint64_t seed, int attempts,
                               const std::function<GetUpTrial(int)>& trial_of, const walk::WalkEngine& walk,
                               const motion::MotionLibrary& motions, const motion::MotionParams& params,
                               const control::JointServoParams& servo) {
  KnockedOver r;
  for (int k = 0; k < attempts; ++k) {
    const GetUpTrial t = trial_of(k);
    const auto world = make_world(seed + 7919ULL * static_cast<std::uint64_t>(k));
    ++r.knocks;
    r.outcome = run_get_up_trial(*world, walk, motions, params, servo, t);
    if (r.outcome.fell && (r.outcome.lying == t.want || r.outcome.lying == t.or_want)) break;
  }
  return r;
}

}  // namespace strider::scenario
