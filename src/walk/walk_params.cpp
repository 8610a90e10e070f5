#include "strider/walk/walk_params.hpp"

namespace strider::walk {

void declare_params(params::Block& root, WalkMachineParams& p) {
  using namespace strider::params;
  Block m = root.block("walk_machine", "The walk's state machine, command filter and residual policy.");
  m.real("startup_s", p.startup_s,
         {.unit = kSeconds, .def = 1.0, .min = 0.0, .max = 5.0,
          .doc = "Start-up: for this long after the first tick the servo uses startup_servo_gain_per_s and no step is taken (a robot spawned in the zero pose settles into the stance)."});
  m.real("startup_servo_gain_per_s", p.startup_servo_gain_per_s,
         {.unit = kPerSecond, .def = 5.0, .min = 0.1, .max = 50.0,
          .doc = "The joint servo's gain during start-up."});
  m.real("initialize_s", p.initialize_s,
         {.unit = kSeconds, .def = 0.4, .min = 0.02, .max = 3.0,
          .doc = "Initialize state: time to shift the COM over the first support foot (rounded to whole 20 ms cycles: the first step starts on a cycle)."});
  m.real("initialize_shift_fraction", p.initialize_shift_fraction,
         {.def = 0.5, .min = 0, .max = 1,
          .doc = "Initialize moves the COM this part of the way from the feet's midpoint to the first support foot."});

  Block e = m.block("emergency", "Emergency trigger (any bound exceeded) and recovery (all settle bounds met).");
  EmergencyLimits& l = p.emergency.limits;
  e.boolean("enabled", l.enabled,
            {.def = true, .doc = "Check the trigger every cycle; false: the walk never enters Emergency."});
  e.real("max_torso_tilt_deg", l.max_torso_tilt_rad,
         {.unit = kDegrees, .def = 30, .min = 5, .max = 90,
          .doc = "Trigger: estimated torso tilt from vertical above this."});
  e.real("max_com_outside_support_m", l.max_com_outside_support_m,
         {.unit = kMeters, .def = 0.03, .min = 0, .max = 0.3,
          .doc = "Trigger: estimated COM ground projection this far outside the support polygon."});
  e.real("max_controller_error_m", l.max_controller_error_m,
         {.unit = kMeters, .def = 0.1, .min = 0.001, .max = 1,
          .doc = "Trigger: norm of the LQG's estimated COM minus its reference (x, y) above this."});
  e.real("settle_tilt_deg", l.settle_tilt_rad,
         {.unit = kDegrees, .def = 8, .min = 0.5, .max = 45,
          .doc = "Settled: torso tilt below this (must be below max_torso_tilt_deg)."});
  e.real("settle_rate_deg_s", l.settle_rate_rad_s,
         {.unit = kDegPerSecond, .def = 30, .min = 1, .max = 500,
          .doc = "Settled: torso angular speed below this."});
  e.real("settle_time_s", l.settle_time_s,
         {.unit = kSeconds, .def = 0.5, .min = 0, .max = 5,
          .doc = "Settled without a break this long before returning to Idle."});
  e.real("crouch_time_s", l.crouch_time_s,
         {.unit = kSeconds, .def = 0.4, .min = 0, .max = 3,
          .doc = "Time to lower into the crouch; the shortest Emergency."});
  e.real("crouch_depth_m", p.emergency.crouch_depth_m,
         {.unit = kMeters, .def = 0.03, .min = 0, .max = 0.1,
          .doc = "How far the COM is lowered in Emergency."});

  Block c = m.block("command", "Walk command smoothing.");
  c.real("time_constant_s", p.command_time_constant_s,
         {.unit = kSeconds, .def = 0.3, .min = 0, .max = 5,
          .doc = "First-order lag on (X, Y, alpha); 0 passes the command through."});
  c.real("reversing_time_constant_s", p.command_reversing_time_constant_s,
         {.unit = kSeconds, .def = 0.8, .min = 0, .max = 5,
          .doc = "The lag of a component asked to reverse, until it crosses zero (a full reversal within a few steps falls)."});
  Block h = m.block("heading", "Closed-loop turning: the step angle corrected from the IMU's heading (walk/heading_tracker.hpp).");
  declare_block(h, p.heading);

  Block lqg = m.block("lqg_output", "Bounds on the LQG's correction of the planned targets (per axis), where the walk has it on (walk.lqg.enabled).");
  lqg.real("max_com_correction_m", p.max_com_correction_m,
           {.unit = kMeters, .def = 0.02, .min = 0, .max = 0.2,
            .doc = "Largest feedback shift of the COM target from the planned COM."});
  lqg.real("max_lean_correction_deg", p.max_lean_correction_rad,
           {.unit = kDegrees, .def = 5, .min = 0, .max = 30,
            .doc = "Largest feedback change of the torso lean target (two-mass model)."});

  Block servo = m.block("joint_servo", "Joint servo: IK targets -> hinge speeds (control/joint_servo.hpp).");
  control::declare_block(servo, p.servo);
  estimation::declare_params(m, p.estimator);  // walk_machine.estimator

  Block pol = m.block("policy", "Residual policy (arm residuals and COM height).");
  pol.text("file", p.policy_file,
           {.def = "", .doc = "Weights file (format in policy/policy_file.hpp); empty: zero residuals.",
            .allow_empty = true});
  pol.real("min_com_height_m", p.min_com_height_m,
           {.unit = kMeters, .def = 0.15, .min = 0.05, .max = 0.5,
            .doc = "Lowest COM height the policy may set (the planners' next cycle)."});
  pol.real("max_com_height_m", p.max_com_height_m,
           {.unit = kMeters, .def = 0.35, .min = 0.05, .max = 0.5,
            .doc = "Highest COM height the policy may set."});
}

std::optional<std::filesystem::path> resolve_policy_path(const std::string& file,
                                                         const std::filesystem::path& params_dir) {
  namespace fs = std::filesystem;
  if (file.empty()) return std::nullopt;
  if (fs::path(file).is_absolute()) return fs::path(file);
  fs::path dir = fs::absolute(params_dir).lexically_normal();
  if (!dir.has_filename()) dir = dir.parent_path();  // a trailing separator
  return dir.parent_path() / file;
}

}  // namespace strider::walk
