#include "strider/agent/agent_tick.hpp"

#include <numbers>
#include <utility>

#include "strider/common/units.hpp"
#include "strider/planning/walk_params.hpp"
#include "strider/walk/command.hpp"

namespace strider::agent {

namespace {
// A `kick` datagram is asked for this long at most (the walk finishes its step and stands first).
constexpr double kSteeredKickWait_s = 2.0;

// The behaviours ask for backward moves at the speed per metre of their forward ones: VX < 0 is
// a fraction of the walk's fastest backward speed, VX > 0 of its fastest forward one.
double backward_vx_scale(const planning::FootstepParams& f) {
  return f.forward_speed_curve_m_s.front() < 0.0 ? f.forward_speed_curve_m_s.back() / -f.forward_speed_curve_m_s.front() : 1.0;
}

behaviour::GoToPoseParams follower_params(const planning::FootstepParams& f) {
  behaviour::GoToPoseParams p;
  p.backward_vx_scale = backward_vx_scale(f);
  return p;
}

behaviour::SoccerParams soccer_params(const planning::FootstepParams& f) {
  behaviour::SoccerParams p;
  p.backward_vx_scale = backward_vx_scale(f);
  return p;
}
}  // namespace

using protocol::PlayMode;

bool walk_allowed(PlayMode mode) {
  switch (mode) {
    case PlayMode::Unknown:
    case PlayMode::BeforeKickOff:
    case PlayMode::GameOver:
    case PlayMode::GoalLeft:
    case PlayMode::GoalRight:
      return false;
    default:
      return true;
  }
}

AgentTick::AgentTick(const robot::RobotModel& model, const walk::WalkEngineConfig& config,
                     policy::ResidualPolicy policy, std::optional<walk::SteeringMessage> fixed,
                     net::UdpCommandListener* steering, const std::filesystem::path& params_dir)
    : engine_(model, config, std::move(policy)),
      initial_engine_(engine_),
      motion_config_(motion::load_motion_config(params_dir)),
      motion_(model, motion::load_motion_library(params_dir, model, engine_.stance()), motion_config_.stage,
              config.machine.servo),
      world_(model),
      follower_(follower_params(config.walk.planners.footsteps)),
      player_(soccer_params(config.walk.planners.footsteps)),
      footstep_limits_(config.walk.planners.footsteps),
      step_period_s_(planning::step_period_s(config.walk.planners)),
      fixed_(fixed),
      listener_(steering) {
  update_request(nullptr, PlayMode::Unknown);
  engine_.set_command(request_.command, false);
}

void AgentTick::set_team(std::string_view name, int unum) {
  world_.set_team(name, unum);
  team_.assign(name);
  unum_ = unum;
}

void AgentTick::drain_steering() {
  if (listener_ == nullptr) return;
  while (const std::optional<net::SteeringDatagram> d = listener_->poll()) {
    if (d->truncated) {
      ++oversized_;
      continue;
    }
    inbox_.receive(d->text);
  }
  if (const std::optional<walk::FallSide> f = inbox_.take_fall())
    motion_.request_fall(static_cast<motion::FallDirection>(static_cast<int>(*f)));
  if (const std::optional<Side> k = inbox_.take_kick()) {
    steered_kick_ = k;
    steered_kick_s_ = kSteeredKickWait_s;
  }
}

void AgentTick::update_request(const protocol::Perception* perception, PlayMode mode) {
  const std::optional<walk::SteeringMessage>& steered = inbox_.latest();
  std::optional<walk::SteeringMessage> m = steered ? steered : fixed_;
  decision_.say.reset();
  if (!m && play_ && perception != nullptr) {
    if (perception->has_game_state) game_time_s_ = perception->game.game_time_s;
    for (std::size_t i = 0; i < perception->heard_count; ++i) player_.hear(perception->heard[i], team_.view(), time_s_);
    behaviour::SoccerInput in;
    in.world = &world_.state();
    in.mode = mode;
    in.side = side_;
    in.unum = unum_;
    in.game_time_s = game_time_s_;
    const motion::MotionKind k = motion_.telemetry().kind;
    in.down = k != motion::MotionKind::Walk && k != motion::MotionKind::Kick;
    decision_ = player_.step(in, time_s_);
    m = decision_.message;
    if (decision_.dive) motion_.request_fall(static_cast<motion::FallDirection>(static_cast<int>(*decision_.dive)));
  }
  if (!m && formation_ && formation_target_) {
    const behaviour::GoToPose g = follower_.step(world_.state(), *formation_target_);
    m = g.message;
  }
  if (m) {
    request_.command = walk::command_from_steering(*m, footstep_limits_, step_period_s_);
    request_.walk = m->verb == walk::SteeringVerb::Walk;
  } else {
    request_ = {};
  }
}

const protocol::EffectorCommand& AgentTick::step(const protocol::Perception& perception, PlayMode mode) {
  drain_steering();
  update_request(&perception, mode);
  allowed_ = walk_allowed(mode);
  // A kick: asked for each cycle until the stage takes it; the walk stops meanwhile.
  const bool kicking = motion_.telemetry().kind == motion::MotionKind::Kick;
  if (steered_kick_ && (kicking || (steered_kick_s_ -= kCycle_s) <= 0.0)) steered_kick_.reset();
  const std::optional<Side> kick = steered_kick_ ? steered_kick_ : decision_.kick;
  if (kick && allowed_ && !kicking) motion_.request_kick(*kick);
  const bool walk = request_.walk && allowed_ && !motion_.kick_pending();
  engine_.set_command(request_.command, walk);
  head_ = motion::head_target(world_.state(), time_s_, motion_config_.head);
  motion_.set_head(head_.yaw_rad, head_.pitch_rad);
  bool restarted = false;
  const protocol::EffectorCommand& out = motion_.step(perception, engine_, [&] {
    engine_ = initial_engine_;
    engine_.set_command(request_.command, walk);
    restarted = true;
  });
  world::WorldModel::Input in;
  in.perception = &perception;
  in.world_R_torso = engine_.telemetry().estimate.world_R_torso;
  in.down = motion_.telemetry().kind != motion::MotionKind::Walk;
  // The walk ran this cycle: its odometry (none in a cycle that restarted it or did not run it).
  if (!in.down && !restarted) in.odometry_m = engine_.telemetry().odometry_delta;
  world_.update(in);
  time_s_ += kCycle_s;
  return out;
}

void AgentTick::note_beam(double x_m, double y_m, double rot_rad, bool right_team) {
  const world::Pose2 p = right_team ? world::Pose2{-x_m, -y_m, rot_rad + std::numbers::pi} : world::Pose2{x_m, y_m, rot_rad};
  world_.reset(p, 0.1, 0.05);
  formation_target_ = p;
}

}  // namespace strider::agent
