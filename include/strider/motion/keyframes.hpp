#pragma once
// Keyframe motions (get-up, deliberate falls): a list of frames, each a set of joint targets
// reached over the frame's duration, played through the joint servo.
//
// A frame names only the joints it moves; the others keep the target they had. Between frames a
// joint's target moves from the previous frame's value to the new one along a cosine blend
// (zero speed at both ends); the first frame starts from the angles measured when the motion
// begins. A frame with `mirror: true` sets each right-side joint from its left twin (hip
// yaw-pitch, shoulder pitch and knee-like joints keep the sign, roll and yaw joints flip it).
//
// File (params/motion/*.yaml), degrees in the file, radians inside:
//   motion:
//     servo_gain_per_s: 20
//     frames:
//       - {duration_s: 0.3, mirror: true, joints_deg: {LShoulderPitch: -90, LHipPitch: 100}}
// A frame with `stance: true` (and no joints_deg) moves every joint to the walk's standing
// posture, given at load: a get-up ends there, so that the walk takes over without a jump.
// Joint names are kJointNames' labels; every target must lie within the joint's limits
// (robot::RobotModel); a bad file throws params::Error naming the file, the key and the range.
// Playing allocates nothing.

#include <bitset>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "strider/common/joints.hpp"
#include "strider/robot/robot_model.hpp"

namespace strider::motion {

struct Keyframe {
  double duration_s = 0.0;
  JointArray<double> target_rad{};
  std::bitset<kJointCount> sets;  // the joints this frame moves
};

struct KeyframeMotion {
  std::string name;
  double servo_gain_per_s = 20.0;
  std::vector<Keyframe> frames;
  double duration_s() const;
};

// Loads and checks a motion file against the robot's joint limits; `stance` (may be null: then a
// stance frame is an error) is the walk's standing posture for stance frames.
KeyframeMotion load_keyframe_motion(const std::filesystem::path& file, const robot::RobotModel& model,
                                    const JointArray<double>* stance = nullptr);
// The same from YAML text; `source` names it in errors.
KeyframeMotion parse_keyframe_motion(const std::string& yaml, const std::string& source, const robot::RobotModel& model,
                                     const JointArray<double>* stance = nullptr);

// The mirror image of a motion (left and right joints swapped, roll and yaw signs flipped).
KeyframeMotion mirrored(const KeyframeMotion& m);

// Plays one motion: start() with the measured angles, then targets(elapsed) each cycle.
class KeyframePlayer {
 public:
  void start(const KeyframeMotion& motion, const JointArray<double>& angle_rad);
  // The joint targets `elapsed_s` after start(); the last frame's targets once it is over.
  const JointArray<double>& targets(double elapsed_s);
  bool done(double elapsed_s) const;
  const KeyframeMotion* motion() const { return motion_; }

 private:
  const KeyframeMotion* motion_ = nullptr;
  JointArray<double> start_rad_{};
  JointArray<double> target_rad_{};
};

}  // namespace strider::motion
