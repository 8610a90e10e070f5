#include "strider/motion/motion_config.hpp"

namespace strider::motion {

void declare_params(params::Block& root, MotionConfig& c) {
  using namespace strider::params;
  Block m = root.block("motion", "The motion stage: falls, get-ups and the head (motion/motion_stage.hpp).");
  Block f = m.block("fall_detector", "The low-passed accelerometer's up direction: down, and settled.");
  FallDetectorParams& d = c.stage.fall;
  f.real("accel_time_constant_s", d.accel_time_constant_s,
         {.unit = kSeconds, .def = 0.1, .min = 0.0, .max = 2.0, .doc = "Low-pass on the accelerometer."});
  f.real("fallen_tilt_deg", d.fallen_tilt_rad,
         {.unit = kDegrees, .def = 57.3, .min = 20, .max = 90,
          .doc = "Down: up this far from the torso's z axis."});
  f.real("settled_rate_deg_s", d.settled_rate_rad_s,
         {.unit = kDegPerSecond, .def = 57.3, .min = 1, .max = 500,
          .doc = "Settled: the gyro's rate below this ..."});
  f.real("settled_time_s", d.settled_time_s,
         {.unit = kSeconds, .def = 0.3, .min = 0.0, .max = 3.0, .doc = "... for this long."});
  Block g = m.block("get_up", "When a get-up starts and when it hands back to the walk.");
  g.real("fallen_timeout_s", c.stage.fallen_timeout_s,
         {.unit = kSeconds, .def = 2.0, .min = 0.1, .max = 10.0,
          .doc = "Start the get-up this long after the robot was found down even if it never settled."});
  g.real("min_lying_s", c.stage.min_lying_s,
         {.unit = kSeconds, .def = 0.2, .min = 0.0, .max = 3.0,
          .doc = "Lie at least this long before a get-up starts."});
  g.real("upright_tilt_deg", c.stage.upright_tilt_rad,
         {.unit = kDegrees, .def = 20, .min = 2, .max = 45,
          .doc = "After a get-up: upright enough to hand over to the walk."});
  g.real("limp_gain_per_s", c.stage.limp_gain_per_s,
         {.unit = kPerSecond, .def = 5.0, .min = 0.0, .max = 50.0,
          .doc = "The servo's gain while lying (each joint held where it is)."});
  Block k = m.block("kick", "The kick (kick.yaml): when a request is taken.");
  k.real("request_s", c.stage.kick_request_s,
         {.unit = kSeconds, .def = 0.5, .min = 0.02, .max = 10.0,
          .doc = "A kick request lapses this long after it was last made (the walk must stand first)."});
  k.real("settle_s", c.stage.kick_settle_s,
         {.unit = kSeconds, .def = 0.3, .min = 0.0, .max = 3.0,
          .doc = "The walk stands this long before a kick begins."});
  Block h = m.block("head", "The head (motion/head_control.hpp): scanning for landmarks, tracking the ball.");
  HeadParams& p = c.head;
  h.real("scan_amplitude_deg", p.scan_amplitude_rad,
         {.unit = kDegrees, .def = 90, .min = 0, .max = 119, .doc = "Yaw sweep, either side."});
  h.real("scan_period_s", p.scan_period_s,
         {.unit = kSeconds, .def = 4.0, .min = 0.5, .max = 30, .doc = "One sweep left-right-left."});
  h.real("scan_pitch_deg", p.scan_pitch_rad,
         {.unit = kDegrees, .def = -8.6, .min = -45, .max = 30, .doc = "Pitch while scanning (negative: down)."});
  h.real("scan_every_s", p.scan_every_s,
         {.unit = kSeconds, .def = 6.0, .min = 0.5, .max = 60,
          .doc = "With a ball: a sweep this often (the first scan_period_s of each stretch)."});
  h.real("unsure_sd_m", p.unsure_sd_m,
         {.unit = kMeters, .def = 0.3, .min = 0.01, .max = 10,
          .doc = "Scan instead of tracking while the position's SD is above this."});
  h.real("max_yaw_deg", p.max_yaw_rad,
         {.unit = kDegrees, .def = 109, .min = 0, .max = 119, .doc = "Tracking the ball stays within this yaw."});
  h.real("camera_height_m", p.camera_height_m,
         {.unit = kMeters, .def = 0.5, .min = 0.1, .max = 1.0, .doc = "For the pitch towards the ball."});
}

MotionConfig load_motion_config(const std::filesystem::path& params_dir) {
  return params::load<MotionConfig>(params_dir / "motion" / "motion.yaml");
}

}  // namespace strider::motion
