#include "strider/motion/keyframes.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "strider/common/params.hpp"

namespace strider::motion {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& what) {
  throw params::Error(source + ": " + key + " " + what);
}

std::string text_of(const YAML::Node& n) {
  std::ostringstream s;
  s << n;
  return s.str();
}

double real_at(const YAML::Node& n, const std::string& source, const std::string& key, double min, double max,
               const char* unit) {
  if (!n || !n.IsScalar()) fail(source, key, "is missing or not a number");
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(source, key, "= " + text_of(n) + " is not a number");
  }
  if (!std::isfinite(v) || v < min || v > max) {
    std::ostringstream s;
    s << "= " << text_of(n) << " is outside [" << min << ", " << max << "] " << unit;
    fail(source, key, s.str());
  }
  return v;
}

// An optional true/false key (false when absent).
bool bool_at(const YAML::Node& n, const std::string& source, const std::string& key) {
  if (!n) return false;
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(source, key, "= " + text_of(n) + " is not true or false");
  }
}

void only_keys(const YAML::Node& map, std::initializer_list<const char*> allowed, const std::string& source,
               const std::string& where) {
  for (const auto& kv : map) {
    const std::string k = kv.first.as<std::string>();
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return k == a; }))
      fail(source, where + k, "is not a known key");
  }
}

}  // namespace

double KeyframeMotion::duration_s() const {
  double t = 0.0;
  for (const Keyframe& f : frames) t += f.duration_s;
  return t;
}

KeyframeMotion parse_keyframe_motion(const std::string& yaml, const std::string& source, const robot::RobotModel& model,
                                     const JointArray<double>* stance) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    fail(source, "", std::string("is not valid YAML: ") + e.what());
  }
  if (!root.IsMap() || !root["motion"] || !root["motion"].IsMap()) fail(source, "motion", "is missing (a map)");
  only_keys(root, {"motion"}, source, "");
  const YAML::Node m = root["motion"];
  only_keys(m, {"servo_gain_per_s", "frames"}, source, "motion.");
  KeyframeMotion out;
  out.name = std::filesystem::path(source).stem().string();
  out.servo_gain_per_s = real_at(m["servo_gain_per_s"], source, "motion.servo_gain_per_s", 1.0, 50.0, "1/s");
  const YAML::Node frames = m["frames"];
  if (!frames || !frames.IsSequence() || frames.size() == 0) fail(source, "motion.frames", "is missing (a list of frames)");
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::string where = "motion.frames[" + std::to_string(i) + "].";
    const YAML::Node f = frames[i];
    if (!f.IsMap()) fail(source, where.substr(0, where.size() - 1), "is not a map");
    only_keys(f, {"duration_s", "mirror", "joints_deg", "stance"}, source, where);
    Keyframe k;
    k.duration_s = real_at(f["duration_s"], source, where + "duration_s", 0.02, 5.0, "s");
    if (bool_at(f["stance"], source, where + "stance")) {
      if (f["joints_deg"]) fail(source, where + "joints_deg", "is not allowed in a stance frame");
      if (stance == nullptr) fail(source, where + "stance", "needs the walk's standing posture (none was given)");
      for (std::size_t j = 0; j < model.hinges.size(); ++j) {
        k.target_rad[j] = std::clamp((*stance)[j], model.hinges[j].lower_rad, model.hinges[j].upper_rad);
        k.sets.set(j);
      }
      out.frames.push_back(k);
      continue;
    }
    const bool mirrored = bool_at(f["mirror"], source, where + "mirror");
    const YAML::Node joints = f["joints_deg"];
    if (!joints || !joints.IsMap()) fail(source, where + "joints_deg", "is missing (a map from joint name to degrees)");
    for (const auto& kv : joints) {
      const std::string name = kv.first.as<std::string>();
      const auto it = std::find_if(kJointNames.begin(), kJointNames.end(), [&](const JointNames& n) { return n.label == name; });
      if (it == kJointNames.end()) fail(source, where + "joints_deg." + name, "is not a joint (LHipPitch, RKnee, ...)");
      const JointId j = joint_at(static_cast<std::size_t>(it - kJointNames.begin()));
      auto set = [&](JointId target, double deg) {
        const robot::Hinge& h = model.hinge(target);
        const double lo = h.lower_rad / kDeg, hi = h.upper_rad / kDeg;
        if (deg < lo - 1e-9 || deg > hi + 1e-9) {
          std::ostringstream s;
          s << "= " << deg << " is outside " << names(target).label << "'s range [" << lo << ", " << hi << "] deg";
          fail(source, where + "joints_deg." + name, s.str());
        }
        k.target_rad[index(target)] = deg * kDeg;
        k.sets.set(index(target));
      };
      const double deg = real_at(kv.second, source, where + "joints_deg." + name, -360.0, 360.0, "deg");
      if (index(j) >= model.hinges.size()) continue;  // toes on a robot without them
      set(j, deg);
      if (mirrored && mirror(j) != j && index(mirror(j)) < model.hinges.size()) set(mirror(j), mirror_sign(j) * deg);
    }
    out.frames.push_back(k);
  }
  return out;
}

KeyframeMotion load_keyframe_motion(const std::filesystem::path& file, const robot::RobotModel& model,
                                    const JointArray<double>* stance) {
  std::ifstream in(file);
  if (!in) throw params::Error(file.string() + ": cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_keyframe_motion(s.str(), file.string(), model, stance);
}

KeyframeMotion mirrored(const KeyframeMotion& m) {
  KeyframeMotion out = m;
  out.name = m.name + "_mirrored";
  for (Keyframe& f : out.frames) {
    const Keyframe src = f;
    for (std::size_t i = 0; i < kJointCount; ++i) {
      const JointId j = joint_at(i);
      const JointId twin = mirror(j);
      const double sign = mirror_sign(j);
      f.sets[index(twin)] = src.sets[i];
      f.target_rad[index(twin)] = sign * src.target_rad[i];
    }
  }
  return out;
}

void KeyframePlayer::start(const KeyframeMotion& motion, const JointArray<double>& angle_rad) {
  motion_ = &motion;
  start_rad_ = angle_rad;
  target_rad_ = angle_rad;
}

bool KeyframePlayer::done(double elapsed_s) const {
  return motion_ == nullptr || elapsed_s >= motion_->duration_s();
}

const JointArray<double>& KeyframePlayer::targets(double elapsed_s) {
  if (motion_ == nullptr) return target_rad_;
  JointArray<double> from = start_rad_;  // each joint's target at the start of the current frame
  double t0 = 0.0;
  for (const Keyframe& f : motion_->frames) {
    const double t1 = t0 + f.duration_s;
    if (elapsed_s < t1) {
      const double s = 0.5 - 0.5 * std::cos(std::numbers::pi * std::clamp((elapsed_s - t0) / f.duration_s, 0.0, 1.0));
      for (std::size_t j = 0; j < kJointCount; ++j)
        target_rad_[j] = f.sets[j] ? from[j] + s * (f.target_rad[j] - from[j]) : from[j];
      return target_rad_;
    }
    for (std::size_t j = 0; j < kJointCount; ++j)
      if (f.sets[j]) from[j] = f.target_rad[j];
    t0 = t1;
  }
  target_rad_ = from;
  return target_rad_;
}

}  // namespace strider::motion
