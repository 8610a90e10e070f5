#pragma once
// The motion stage: the one place that decides which motion drives the joints each cycle
// (DESIGN.md, "The player around the walk"), as B-Human's MotionCombinator does:
//
//   Walk      the walking engine's joint targets (walk/walk_engine.hpp), the head's replaced by
//             the head control's;
//   Fall      a deliberate fall in a chosen direction (the `fall` steering verb: get-up trials);
//   Fallen    the robot is down: joints relaxed towards a lying pose until it has settled;
//   GetUp     the get-up motion for the side it lies on; once it is over and the torso stands
//             upright, the walk restarts from Idle (its gentle start-up servo takes the robot
//             from the motion's last pose into its stance) and takes over;
//   Kick      a kick with the chosen foot (the `kick` steering verb, the soccer player's shot),
//             the head on the head control's target; it ends in the walk's stance and the walk
//             restarts from Idle, as after a get-up.
//
// Fall detection: the accelerometer, low-passed, gives the direction of "up" in the torso frame
// (Strider axes: x forward, y left, z up). The robot is down when that direction is more than
// fallen_tilt_deg from the torso's z axis; it lies on its front when up points along -x (the
// back faces the sky), on its back along +x, on a side along -+y. A robot on its side plays the
// side get-up, a roll onto its back (mirrored for the right side); lying on its back then, it
// gets the back get-up like any other robot on its back. A get-up that ends
// with the robot still down, or at rest on its feet but leaning more than upright_tilt_rad, is
// followed by another, for the way it then lies or leans, for as long as it takes.
//
// The stage owns the joint servo (control::JointServo): whichever motion runs gives targets and a
// gain, the one servo turns them into hinge speeds, so the speeds in flight it remembers are the
// ones that were sent, across every switch of motion.
//
// The tick allocates nothing: the motions are loaded at construction.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string_view>

#include <Eigen/Core>

#include "strider/control/joint_servo.hpp"
#include "strider/motion/keyframes.hpp"
#include "strider/protocol/effector_command.hpp"
#include "strider/protocol/perception.hpp"
#include "strider/robot/robot_model.hpp"
#include "strider/walk/walk_engine.hpp"

namespace strider::motion {

enum class MotionKind : std::uint8_t { Walk, Fall, Fallen, GetUp, Kick };
std::string_view motion_name(MotionKind k);

enum class LyingOn : std::uint8_t { None, Front, Back, Left, Right };
std::string_view lying_name(LyingOn l);

// The deliberate falls the `fall` steering verb asks for.
enum class FallDirection : std::uint8_t { Front, Back, Left, Right };
// How a fall that way leaves the robot lying.
LyingOn lying_after(FallDirection d);

struct FallDetectorParams {
  double accel_time_constant_s = 0.1;  // low-pass on the accelerometer
  double fallen_tilt_rad = 1.0;        // down: "up" this far from the torso's z axis (57 deg)
  double settled_rate_rad_s = 1.0;     // settled: gyro below this ...
  double settled_time_s = 0.3;         // ... for this long
};

// The accelerometer's low-passed "up" direction and what it says about the robot's posture.
class FallDetector {
 public:
  explicit FallDetector(const FallDetectorParams& p = {}) : p_(p) {}
  void reset() { has_up_ = false; settled_s_ = 0.0; }
  void update(const protocol::Perception& perception, double dt_s);
  double tilt_rad() const;          // angle between up and the torso's z axis
  bool down() const { return tilt_rad() > p_.fallen_tilt_rad; }
  bool settled() const { return settled_s_ >= p_.settled_time_s; }
  LyingOn lying_on() const;         // None unless down()
  const Eigen::Vector3d& up() const { return up_; }

 private:
  FallDetectorParams p_;
  Eigen::Vector3d up_ = Eigen::Vector3d::UnitZ();
  bool has_up_ = false;
  double settled_s_ = 0.0;
};

// Every keyframe motion the stage plays.
struct MotionLibrary {
  KeyframeMotion front;   // lying face down -> crouching on its feet
  KeyframeMotion back;    // lying face up -> crouching on its feet
  KeyframeMotion side;    // lying on the left side: a roll onto the back
  KeyframeMotion side_right;  // the same for the right side (side, mirrored)
  std::array<KeyframeMotion, 4> falls;  // indexed by FallDirection
  std::array<KeyframeMotion, 2> kicks;  // indexed by Side: the kicking foot (the right mirrors the left)
};

struct MotionParams {
  FallDetectorParams fall;
  double fallen_timeout_s = 2.0;    // start the get-up after this even if never settled
  double min_lying_s = 0.2;         // lie at least this long first
  double upright_tilt_rad = 0.35;   // after a get-up: upright enough to hand over to the walk
  double limp_gain_per_s = 5.0;     // the servo's gain while lying (each joint held where it is)
  double kick_request_s = 0.5;      // a kick request lapses this long after it was last made
  double kick_settle_s = 0.3;       // the walk stands this long before a kick begins
};

// Loads params_dir/motion/{getup_front,getup_back,getup_side,fall_front,fall_back,fall_left,kick}.yaml
// (the right side's get-up, fall and kick mirror the left's); `stance` is the walk's standing posture the get-ups
// and the kick end in
// (walk::WalkEngine::stance()). params::Error names a bad file.
MotionLibrary load_motion_library(const std::filesystem::path& params_dir, const robot::RobotModel& model,
                                 const JointArray<double>& stance);


struct MotionTelemetry {
  MotionKind kind = MotionKind::Walk;
  LyingOn lying = LyingOn::None;
  double tilt_rad = 0.0;
  double in_kind_s = 0.0;           // time since this kind began
  std::uint64_t falls = 0;          // times the robot was found down
  std::uint64_t get_ups = 0;        // get-up motions begun
  std::uint64_t stood_up = 0;       // hand-backs to the walk after a fall
  std::uint64_t kicks = 0;          // kicks begun
  double last_get_up_s = 0.0;       // duration of the last successful get-up (down -> walk)
};

class MotionStage {
 public:
  MotionStage(const robot::RobotModel& model, MotionLibrary motions, const MotionParams& params,
              const control::JointServoParams& servo);

  // Ask for a deliberate fall (takes effect while walking or standing).
  void request_fall(FallDirection d);
  // Ask for a kick with `foot`. It begins once the walk has stood (Idle) kick_settle_s, asked
  // for again within kick_request_s (the caller stops the walk while kick_pending()); a request
  // not taken within that time lapses.
  void request_kick(Side foot);
  bool kick_pending() const { return kick_requested_; }
  // The head's target while walking (head_control.hpp); without one the walk's (straight).
  void set_head(double yaw_rad, double pitch_rad) {
    head_set_ = true;
    head_yaw_rad_ = yaw_rad;
    head_pitch_rad_ = pitch_rad;
  }

  // One cycle: the walk runs (and is listened to) only while kind() is Walk; `restart_walk` is
  // called (once) when the walk must start afresh after a get-up.
  template <typename RestartWalk>
  const protocol::EffectorCommand& step(const protocol::Perception& perception, walk::WalkEngine& walk,
                                        RestartWalk&& restart_walk) {
    if (decide(perception, walk.telemetry().phase.state == walk::WalkState::Idle)) restart_walk();
    if (telemetry_.kind == MotionKind::Walk) {
      const walk::WalkOutput& w = walk.tick(perception);
      targets_ = w.target_rad;
      if (head_set_) {
        targets_[index(JointId::HeadYaw)] = head_yaw_rad_;
        targets_[index(JointId::HeadPitch)] = head_pitch_rad_;
      }
      return servo_.step(perception.joint_angle_rad, targets_, w.servo_gain_per_s);
    }
    return play(perception);
  }

  const MotionTelemetry& telemetry() const { return telemetry_; }
  const FallDetector& detector() const { return detector_; }

 private:
  // true: restart the walk now; walk_idle: the walk's state machine is in Idle.
  bool decide(const protocol::Perception& perception, bool walk_idle);
  const protocol::EffectorCommand& play(const protocol::Perception& perception);
  void begin(MotionKind k, const KeyframeMotion* m, const protocol::Perception& perception);

  MotionLibrary motions_;
  MotionParams params_;
  control::JointServo servo_;
  FallDetector detector_;
  KeyframePlayer player_;
  bool fall_requested_ = false;
  FallDirection fall_direction_ = FallDirection::Front;
  bool kick_requested_ = false;
  Side kick_foot_ = Side::Left;
  double kick_request_age_s_ = 0.0;
  double idle_s_ = 0.0;             // the walk has stood (Idle) this long
  double down_since_s_ = 0.0;       // time since the robot was found down (for last_get_up_s)
  bool counting_down_ = false;
  MotionTelemetry telemetry_;
  bool head_set_ = false;
  double head_yaw_rad_ = 0.0, head_pitch_rad_ = 0.0;
  JointArray<double> targets_{};   // this cycle's, before the servo
};

}  // namespace strider::motion
