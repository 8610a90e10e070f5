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
                     net::UdpCommandListener* steering)
    : engine_(model, config, std::move(policy)),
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
  engine_.set_command(request_.command, request_.walk && allowed_);
  return engine_.tick(perception);
}

}  // namespace strider::agent
