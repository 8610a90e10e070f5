#include "agent_tick.hpp"

#include <utility>

#include "strider/planning/walk_params.hpp"
#include "strider/walk/command.hpp"

namespace strider::agent {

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
                     net::UdpCommandListener* steering, motion::GetUpMotions motions,
                     const motion::MotionParams& motion_params)
    : engine_(model, config, std::move(policy)),
      initial_engine_(engine_),
      motion_(model, std::move(motions), motion_params, config.machine.servo),
      footstep_limits_(config.walk.planners.footsteps),
      step_period_s_(planning::step_period_s(config.walk.planners)),
      fixed_(fixed),
      listener_(steering) {
  update_request();
  engine_.set_command(request_.command, false);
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
}

void AgentTick::update_request() {
  const std::optional<walk::SteeringMessage>& steered = inbox_.latest();
  if (const std::optional<walk::SteeringMessage>& m = steered ? steered : fixed_) {
    request_.command = walk::command_from_steering(*m, footstep_limits_, step_period_s_);
    request_.walk = m->verb == walk::SteeringVerb::Walk;
  } else {
    request_ = {};
  }
}

const protocol::EffectorCommand& AgentTick::step(const protocol::Perception& perception, PlayMode mode) {
  drain_steering();
  update_request();
  allowed_ = walk_allowed(mode);
  const bool walk = request_.walk && allowed_;
  engine_.set_command(request_.command, walk);
  return motion_.step(perception, engine_, [&] {
    engine_ = initial_engine_;
    engine_.set_command(request_.command, walk);
  });
}

}  // namespace strider::agent
