#include "strider/motion/motion_stage.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "strider/common/units.hpp"

namespace strider::motion {

std::string_view motion_name(MotionKind k) {
  switch (k) {
    case MotionKind::Walk: return "walk";
    case MotionKind::Fall: return "fall";
    case MotionKind::Fallen: return "fallen";
    case MotionKind::GetUp: return "get_up";
    case MotionKind::Kick: return "kick";
  }
  return "?";
}

LyingOn lying_after(FallDirection d) {
  switch (d) {
    case FallDirection::Front: return LyingOn::Front;
    case FallDirection::Back: return LyingOn::Back;
    case FallDirection::Left: return LyingOn::Left;
    case FallDirection::Right: return LyingOn::Right;
  }
  return LyingOn::None;
}

std::string_view lying_name(LyingOn l) {
  switch (l) {
    case LyingOn::None: return "none";
    case LyingOn::Front: return "front";
    case LyingOn::Back: return "back";
    case LyingOn::Left: return "left";
    case LyingOn::Right: return "right";
  }
  return "?";
}

// ---- Fall detector -------------------------------------------------------------------------

void FallDetector::update(const protocol::Perception& perception, double dt_s) {
  if (perception.has_accel && perception.accel_m_s2.allFinite() && perception.accel_m_s2.norm() > 1e-6) {
    const Eigen::Vector3d a = perception.accel_m_s2;
    if (!has_up_) {
      up_ = a;
      has_up_ = true;
    } else {
      const double k = std::clamp(dt_s / std::max(p_.accel_time_constant_s, dt_s), 0.0, 1.0);
      up_ += k * (a - up_);
    }
  }
  const bool still = perception.has_gyro && perception.gyro_rad_s.allFinite() &&
                     perception.gyro_rad_s.norm() < p_.settled_rate_rad_s;
  settled_s_ = still ? settled_s_ + dt_s : 0.0;
}

double FallDetector::tilt_rad() const {
  const double n = up_.norm();
  if (n < 1e-9) return 0.0;
  return std::acos(std::clamp(up_.z() / n, -1.0, 1.0));
}

LyingOn FallDetector::lying_on() const {
  if (!down()) return LyingOn::None;
  if (std::abs(up_.x()) >= std::abs(up_.y())) return up_.x() < 0.0 ? LyingOn::Front : LyingOn::Back;
  return up_.y() < 0.0 ? LyingOn::Left : LyingOn::Right;
}

// ---- Motions -------------------------------------------------------------------------------

MotionLibrary load_motion_library(const std::filesystem::path& params_dir, const robot::RobotModel& model,
                                 const JointArray<double>& stance) {
  const std::filesystem::path d = params_dir / "motion";
  MotionLibrary m;
  m.front = load_keyframe_motion(d / "getup_front.yaml", model, &stance);
  m.back = load_keyframe_motion(d / "getup_back.yaml", model, &stance);
  m.side = load_keyframe_motion(d / "getup_side.yaml", model, &stance);
  m.side_right = mirrored(m.side);
  m.falls[static_cast<std::size_t>(FallDirection::Front)] = load_keyframe_motion(d / "fall_front.yaml", model);
  m.falls[static_cast<std::size_t>(FallDirection::Back)] = load_keyframe_motion(d / "fall_back.yaml", model);
  m.falls[static_cast<std::size_t>(FallDirection::Left)] = load_keyframe_motion(d / "fall_left.yaml", model);
  m.falls[static_cast<std::size_t>(FallDirection::Right)] =
      mirrored(m.falls[static_cast<std::size_t>(FallDirection::Left)]);
  m.kicks[static_cast<std::size_t>(Side::Left)] = load_keyframe_motion(d / "kick.yaml", model, &stance);
  m.kicks[static_cast<std::size_t>(Side::Right)] = mirrored(m.kicks[static_cast<std::size_t>(Side::Left)]);
  return m;
}

// ---- The stage -----------------------------------------------------------------------------

MotionStage::MotionStage(const robot::RobotModel& model, MotionLibrary motions, const MotionParams& params,
                         const control::JointServoParams& servo)
    : motions_(std::move(motions)),
      params_(params),
      servo_(control::servo_limits(model), servo),
      detector_(params.fall) {}

void MotionStage::request_fall(FallDirection d) {
  fall_requested_ = true;
  fall_direction_ = d;
}

void MotionStage::request_kick(Side foot) {
  kick_requested_ = true;
  kick_foot_ = foot;
  kick_request_age_s_ = 0.0;
}

void MotionStage::begin(MotionKind k, const KeyframeMotion* m, const protocol::Perception& perception) {
  telemetry_.kind = k;
  telemetry_.in_kind_s = 0.0;
  if (m != nullptr) player_.start(*m, perception.joint_angle_rad);
}

bool MotionStage::decide(const protocol::Perception& perception, bool walk_idle) {
  detector_.update(perception, kCycle_s);
  idle_s_ = walk_idle && telemetry_.kind == MotionKind::Walk ? idle_s_ + kCycle_s : 0.0;
  kick_request_age_s_ += kCycle_s;
  // A kick is for a robot that walks or stands: a request lapses, or dies with any other motion.
  if (kick_request_age_s_ > params_.kick_request_s || telemetry_.kind != MotionKind::Walk) kick_requested_ = false;
  MotionTelemetry& t = telemetry_;
  t.tilt_rad = detector_.tilt_rad();
  t.lying = detector_.lying_on();
  t.in_kind_s += kCycle_s;
  if (counting_down_) down_since_s_ += kCycle_s;

  // Found down: lie still until settled, the clock of the time to stand runs.
  const auto fallen = [&] {
    ++t.falls;
    counting_down_ = true;
    down_since_s_ = 0.0;
    begin(MotionKind::Fallen, nullptr, perception);
  };
  // Up again: the walk restarts (decide returns true).
  const auto stood_up = [&] {
    counting_down_ = false;
    ++t.stood_up;
    t.last_get_up_s = down_since_s_;
    begin(MotionKind::Walk, nullptr, perception);
    return true;
  };
  switch (t.kind) {
    case MotionKind::Walk:
      if (detector_.down()) {
        fallen();
      } else if (fall_requested_) {
        fall_requested_ = false;
        begin(MotionKind::Fall, &motions_.falls[static_cast<std::size_t>(fall_direction_)], perception);
      } else if (kick_requested_ && idle_s_ >= params_.kick_settle_s) {
        kick_requested_ = false;
        ++t.kicks;
        begin(MotionKind::Kick, &motions_.kicks[static_cast<std::size_t>(kick_foot_)], perception);
      }
      return false;
    case MotionKind::Kick:
      if (detector_.down()) {
        fallen();
      } else if (player_.done(t.in_kind_s)) {
        begin(MotionKind::Walk, nullptr, perception);  // in the stance: the walk starts afresh
        return true;
      }
      return false;
    case MotionKind::Fall:
      fall_requested_ = false;
      if (detector_.down()) {
        fallen();
      } else if (player_.done(t.in_kind_s) && t.in_kind_s > player_.motion()->duration_s() + 2.0) {
        begin(MotionKind::Walk, nullptr, perception);  // it did not fall: the walk resumes
        return true;
      }
      return false;
    case MotionKind::Fallen:
      // It came to rest upright (e.g. it sat back on its feet).
      if (!detector_.down() && detector_.settled() && t.tilt_rad < params_.upright_tilt_rad) return stood_up();
      // Down, or at rest but leaning too far to walk (a crouch that tipped): the get-up for the
      // side it lies on, or for the way it leans when it is not down.
      if ((detector_.settled() && t.in_kind_s >= params_.min_lying_s) || t.in_kind_s >= params_.fallen_timeout_s) {
        ++t.get_ups;
        const LyingOn on = detector_.lying_on();
        const KeyframeMotion* m = on == LyingOn::Left    ? &motions_.side
                                  : on == LyingOn::Right ? &motions_.side_right
                                  : on == LyingOn::Back || (on == LyingOn::None && detector_.up().x() > 0.0)
                                      ? &motions_.back
                                      : &motions_.front;
        begin(MotionKind::GetUp, m, perception);
      }
      return false;
    case MotionKind::GetUp:
      if (!player_.done(t.in_kind_s)) return false;
      if (t.tilt_rad < params_.upright_tilt_rad) return stood_up();
      begin(MotionKind::Fallen, nullptr, perception);  // still down: settle and try again
      return false;
  }
  return false;
}

const protocol::EffectorCommand& MotionStage::play(const protocol::Perception& perception) {
  if (telemetry_.kind == MotionKind::Fallen)  // soft where it lies: each joint stops where it is
    return servo_.step(perception.joint_angle_rad, perception.joint_angle_rad, params_.limp_gain_per_s);
  targets_ = player_.targets(telemetry_.in_kind_s);
  if (telemetry_.kind == MotionKind::Kick && head_set_) {  // the head keeps watching the ball
    targets_[index(JointId::HeadYaw)] = head_yaw_rad_;
    targets_[index(JointId::HeadPitch)] = head_pitch_rad_;
  }
  return servo_.step(perception.joint_angle_rad, targets_, player_.motion()->servo_gain_per_s);
}

}  // namespace strider::motion
