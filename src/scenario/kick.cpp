#include "strider/scenario/kick.hpp"

#include <algorithm>
#include <cmath>

#include "strider/common/units.hpp"

namespace strider::scenario {

namespace {

constexpr double kBallRadius_m = 0.042;

}  // namespace

KickOutcome run_kick_trial(ScenarioWorld& world, const walk::WalkEngine& walk, const motion::MotionLibrary& motions,
                           const motion::MotionParams& params, const control::JointServoParams& servo,
                           const KickTrial& trial) {
  walk::WalkEngine engine = walk;
  motion::MotionStage stage(world.model(), motions, params, servo);
  world.place(trial.x_m, trial.y_m, trial.yaw_rad);
  world.set_play_mode(protocol::PlayMode::PlayOn);
  // Out of the way while the robot starts up.
  world.place_ball(Eigen::Vector3d(trial.x_m - 3.0 * std::cos(trial.yaw_rad), trial.y_m - 3.0 * std::sin(trial.yaw_rad),
                                   kBallRadius_m));
  planning::WalkCommand forward = planning::forward_command(engine.config().walk.planners);
  forward.step_length_m *= trial.walk_vx;
  bool walking = false;
  const auto cycle = [&] {
    engine.set_command(walking ? forward : planning::WalkCommand{}, walking);
    world.step(stage.step(world.perception(), engine, [&] { engine = walk; }));
  };
  for (double t = 0.0; t < engine.config().machine.startup_s + trial.before_s; t += kCycle_s) cycle();
  if (trial.walk_s > 0.0) {
    walking = true;
    for (double t = 0.0; t < trial.walk_s; t += kCycle_s) cycle();
    walking = false;
    for (int c = 0; c < 100 && engine.telemetry().phase.state != walk::WalkState::Idle; ++c) cycle();
  }

  // The ball before the kicking foot, in the heading frame at this moment.
  KickOutcome out;
  const GroundTruth& g = world.truth();
  const double yaw = g.yaw_rad();
  const Eigen::Vector2d fwd(std::cos(yaw), std::sin(yaw)), left(-std::sin(yaw), std::cos(yaw));
  const robot::BodyId foot_body = trial.foot == Side::Left ? robot::BodyId::LFoot : robot::BodyId::RFoot;
  const Eigen::Vector2d foot =
      g.body_count > 0 ? Eigen::Vector2d(g.world_p_body_m[index(foot_body)].head<2>()) : Eigen::Vector2d(g.world_p_torso_m.head<2>());
  const double inside = trial.foot == Side::Left ? -trial.ball_inside_m : trial.ball_inside_m;
  const Eigen::Vector2d ball0 = foot + trial.ball_ahead_m * fwd + inside * left;
  world.place_ball(Eigen::Vector3d(ball0.x(), ball0.y(), kBallRadius_m));
  cycle();

  const std::uint64_t falls0 = stage.telemetry().falls;
  Eigen::Vector2d last = ball0;
  bool handed_back = false;
  double after = 0.0, still_s = 0.0;
  for (double t = 0.0; t < 15.0; t += kCycle_s) {
    if (stage.telemetry().kicks == 0 && t < 2.0) stage.request_kick(trial.foot);
    cycle();
    const motion::MotionTelemetry& m = stage.telemetry();
    out.kicked = out.kicked || m.kicks > 0;
    if (m.falls > falls0) out.fell = true;
    if (g.has_ball) {
      const Eigen::Vector2d b = g.world_p_ball_m.head<2>();
      out.max_speed_m_s = std::max(out.max_speed_m_s, (b - last).norm() / kCycle_s);
      still_s = (b - last).norm() < 0.002 ? still_s + kCycle_s : 0.0;
      last = b;
    }
    if (!handed_back && m.kind == motion::MotionKind::Walk && out.kicked) {
      handed_back = true;
      out.duration_s = t;
    }
    if (handed_back || out.fell) after += kCycle_s;
    if (after >= trial.after_s && still_s >= 0.2) break;
  }
  out.stood = handed_back && !out.fell && g.upright();
  const Eigen::Vector2d d = last - ball0;
  out.distance_m = d.norm();
  out.forward_m = d.dot(fwd);
  out.direction_rad = out.distance_m > 1e-6 ? std::atan2(d.dot(left), d.dot(fwd)) : 0.0;
  return out;
}

}  // namespace strider::scenario
