#include "strider/walk/walk_engine.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>
#include <variant>

#include "strider/common/units.hpp"
#include "strider/planning/walk_params.hpp"
#include "strider/robot/two_mass.hpp"
#include "strider/walk/support_polygon.hpp"

namespace strider::walk {

namespace {

// Idle/Initialize: the COM height reference moves at most this fast (after an Emergency crouch
// or a change of the policy's height).
constexpr double kMaxIdleHeightRate_m_s = 0.05;
// Steps in place after an Emergency, each swing foot to its place beside the other.
constexpr int kRecoverySteps = 2;
// IK passes per cycle: the COM offset of the new posture replaces that of the last one.
constexpr int kComOffsetPasses = 2;

std::size_t side_index(Side s) { return s == Side::Left ? 0 : 1; }

Eigen::Matrix3d rot_x(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d rot_y(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); }
Eigen::Matrix3d rot_z(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

// 0 -> 1 with zero slope at both ends.
double smooth_blend(double s) { return 0.5 - 0.5 * std::cos(kPi * std::clamp(s, 0.0, 1.0)); }

double wrap_angle(double a) { return std::remainder(a, 2.0 * kPi); }

// The torso orientation in the plan frame: yaw, then the sagittal lean (pitch), then the frontal
// lean to the left (minus the roll), see sinusoid_planner.hpp.
Eigen::Matrix3d plan_R_torso(double yaw_rad, double lean_x_rad, double lean_y_rad) {
  return rot_z(yaw_rad) * rot_y(lean_x_rad) * rot_x(-lean_y_rad);
}

// Leg IK for both legs: the support sole at the plan frame's origin, the other sole at `other`,
// the torso placed so that the COM (torso_p_com from the FK of the targets) lands on plan_p_com.
// Returns true when both solutions are exact.
bool solve_legs(const std::array<robot::LegIkModel, 2>& legs, const Eigen::Matrix3d& r_torso,
                const Eigen::Vector3d& plan_p_com_m, const Eigen::Vector3d& torso_p_com_m, Side support,
                const PlanFoot& other, JointArray<double>& q_rad) {
  const Eigen::Vector3d plan_p_torso = plan_p_com_m - r_torso * torso_p_com_m;
  bool exact = true;
  for (const Side side : {Side::Left, Side::Right}) {
    const bool is_support = side == support;
    const Eigen::Vector3d plan_p_sole = is_support ? Eigen::Vector3d::Zero() : Eigen::Vector3d(other.x_m, other.y_m, other.z_m);
    const Eigen::Matrix3d plan_R_foot = is_support ? Eigen::Matrix3d::Identity() : rot_z(other.yaw_rad);
    const robot::LegIkResult r = robot::solve_leg_ik(legs[side_index(side)], r_torso.transpose() * plan_R_foot,
                                                     r_torso.transpose() * (plan_p_sole - plan_p_torso));
    robot::write_leg_angles(side, r.angles_rad, q_rad);
    exact = exact && r.status.exact();
  }
  return exact;
}

void set_arms(const robot::ArmTargetModel& arms, const robot::ArmAngles& left_posture, double left_swing_rad,
              double right_swing_rad, JointArray<double>& q_rad) {
  robot::ArmAngles left = left_posture;
  robot::ArmAngles right = robot::mirrored(left_posture);
  left.shoulder_pitch_rad += left_swing_rad;
  right.shoulder_pitch_rad += right_swing_rad;
  robot::set_arm_targets(arms, Side::Left, left, q_rad);
  robot::set_arm_targets(arms, Side::Right, right, q_rad);
}

control::JointServoLimits servo_limits_of(const robot::RobotModel& model) {
  control::JointServoLimits l;
  l.joint_count = model.joint_count();
  for (std::size_t j = 0; j < model.joint_count(); ++j) {
    const robot::Hinge& h = model.hinge(joint_at(j));
    l.lower_rad[j] = h.lower_rad;
    l.upper_rad[j] = h.upper_rad;
    l.max_speed_rad_s[j] = h.max_speed_rad_s;
  }
  return l;
}

const WalkEngineConfig& validated(const WalkEngineConfig& c) {
  const auto fail = [](const std::string& what) { throw std::invalid_argument("WalkEngine: " + what); };
  if (!(c.machine.servo.gain_per_s > 0.0)) fail("walk_machine.joint_servo.gain_per_s must be > 0");
  if (!(c.walk.lqg.cycle_s > 0.0) || std::abs(c.walk.lqg.cycle_s - kCycle_s) > 1e-12)
    fail("lqg.cycle_s must be the cycle, " + std::to_string(kCycle_s) + " s");
  const double z0 = c.walk.planners.com_height_m, az = std::abs(c.walk.planners.com_amplitude_m);
  if (c.machine.min_com_height_m > z0 - az || c.machine.max_com_height_m < z0 + az)
    fail("the planned COM height " + std::to_string(z0) + " +- " + std::to_string(az) + " m is outside the policy bounds [" +
         std::to_string(c.machine.min_com_height_m) + ", " + std::to_string(c.machine.max_com_height_m) + "] m");
  return c;
}

}  // namespace

WalkEngineConfig default_walk_engine_config() {
  WalkEngineConfig c;
  c.walk = params::defaults<control::WalkParams>();
  c.machine = params::defaults<WalkMachineParams>();
  // Arms by the sides: shoulder pitch -90 deg (0 points forward), slightly out and bent.
  c.left_arm_posture = {deg_to_rad(-90.0), deg_to_rad(8.0), 0.0, deg_to_rad(-15.0)};
  return c;
}

WalkEngineConfig load_walk_engine_config(const std::filesystem::path& params_dir,
                                         const std::optional<std::filesystem::path>& walk_file) {
  WalkEngineConfig c = default_walk_engine_config();
  c.walk = params::load<control::WalkParams>(walk_file ? *walk_file : params_dir / "walk.yaml");
  c.machine = params::load<WalkMachineParams>(params_dir / "walk_machine.yaml");
  return c;
}

std::filesystem::path walk_file_for_type(const std::filesystem::path& params_dir, int robot_type) {
  const std::filesystem::path own = params_dir / ("walk_type" + std::to_string(robot_type) + ".yaml");
  return std::filesystem::exists(own) ? own : params_dir / "walk.yaml";
}

namespace {

// The standing posture: both soles flat, the feet d_0 apart, the COM over their midpoint at the
// walking height z_0; FK and IK iterated until the COM offset settles. Also the robot's two-mass
// split at that posture (eq. 4's masses and lengths).
struct Stance {
  JointArray<double> q_rad{};
  planning::TwoMassSplit split;
};

Stance standing_posture(const robot::KinematicModel& kin, const std::array<robot::LegIkModel, 2>& legs,
                        const robot::ArmTargetModel& arms, const WalkEngineConfig& c, const planning::SinusoidParams& sin) {
  Stance s;
  robot::FkResult fk;
  const double d0 = c.walk.planners.footsteps.nominal_foot_distance_m;
  const PlanFoot right{0.0, -d0, 0.0, 0.0};  // plan frame = the left sole
  const Eigen::Vector3d com(0.0, -0.5 * d0, sin.com.height_m);
  const Eigen::Matrix3d r = plan_R_torso(0.0, sin.torso_lean_x_rad.offset, sin.torso_lean_y_rad.offset);
  set_arms(arms, c.left_arm_posture, 0.0, 0.0, s.q_rad);
  bool exact = false;
  for (int i = 0; i < 6; ++i) {
    robot::forward_kinematics(kin, s.q_rad, fk);
    exact = solve_legs(legs, r, com, fk.torso_p_com_m, Side::Left, right, s.q_rad);
  }
  if (!exact)
    throw std::invalid_argument("WalkEngine: the standing posture (COM height " + std::to_string(com.z()) +
                                " m, feet " + std::to_string(d0) + " m apart) is out of the legs' reach or limits");
  robot::forward_kinematics(kin, s.q_rad, fk);
  const robot::TwoMassModel tm = robot::two_mass_model(kin, fk, Side::Left);
  s.split = {tm.lower_body_mass_kg, tm.torso_mass_kg, tm.torso_length_m, tm.z_c_m, tm.z_to_m};
  return s;
}

const robot::BoxShape& foot_box(const robot::RobotModel& model) {
  for (const robot::Collider& c : model.colliders)
    if (c.body == robot::BodyId::LFoot)
      if (const auto* box = std::get_if<robot::BoxShape>(&c.shape)) return *box;
  throw std::invalid_argument("WalkEngine: the robot model has no box collider on the left foot (the sole)");
}

}  // namespace

WalkEngine::WalkEngine(const robot::RobotModel& model, const WalkEngineConfig& config, policy::ResidualPolicy policy)
    : config_(validated(config)),
      zmp_params_(planning::zmp_params(config.walk.planners)),
      swing_params_(planning::swing_params(config.walk.planners)),
      sinusoid_params_(planning::sinusoid_params(config.walk.planners)),
      kinematics_(robot::make_kinematic_model(model)),
      leg_ik_{robot::make_leg_ik_model(model, Side::Left), robot::make_leg_ik_model(model, Side::Right)},
      arms_(robot::make_arm_target_model(model)),
      servo_limits_(servo_limits_of(model)),
      dynamics_(config.walk.planners.model, standing_posture(kinematics_, leg_ik_, arms_, config_, sinusoid_params_).split,
                planning::com_motion(config.walk.planners)),
      hip_model_(planning::hip_model(dynamics_)),
      sole_length_m_(foot_box(model).size_m.x()),
      sole_width_m_(foot_box(model).size_m.y()),
      command_filter_(config.machine.command_time_constant_s),
      heading_(config.machine.heading),
      machine_(PhaseTimings{zmp_params_.single_support_s, zmp_params_.double_support_s, config.machine.initialize_s},
               config.machine.emergency.limits),
      lqg_x_(dynamics_, config.walk.lqg),
      lqg_y_(dynamics_, config.walk.lqg),
      policy_(std::move(policy)) {
  config_.walk.planners.footsteps.sole_length_m = sole_length_m_;
  config_.walk.planners.footsteps.sole_width_m = sole_width_m_;
  const double d0 = config_.walk.planners.footsteps.nominal_foot_distance_m;
  feet_.left = {{0.0, 0.5 * d0, 0.0}, planning::FootRole::Support};
  feet_.right = {{0.0, -0.5 * d0, 0.0}, planning::FootRole::Swing};
  support_pose_ = feet_.left.pose;
  odometry_p_com_reference_m_ = {0.0, 0.0, sinusoid_params_.com.height_m};
  telemetry_.other_foot = to_plan(feet_.right.pose);
  const Stance stance = standing_posture(kinematics_, leg_ik_, arms_, config_, sinusoid_params_);
  telemetry_.analytical_target_rad = stance.q_rad;
  robot::forward_kinematics(kinematics_, stance.q_rad, fk_target_);
  ref_x_ = {planning::StateVector::Zero(lqg_x_.state_dim()), planning::InputVector::Zero(lqg_x_.input_dim())};
  ref_y_ = ref_x_;
  nominal_com_height_m_ = sinusoid_params_.com.height_m;
}

void WalkEngine::set_command(const WalkCommand& command, bool walk) {
  command_target_ = command;
  walk_requested_ = walk;
}

// ---- The tick ------------------------------------------------------------------------------

const protocol::EffectorCommand& WalkEngine::tick(const protocol::Perception& perception) {
  perceive(perception);                                            // Perception -> estimator input (FK, IMU, loads)
  telemetry_.estimate = estimation::step(estimator_in_, config_.machine.estimator, estimator_ws_);  // estimate
  telemetry_.command = command_filter_.step(command_target_, kCycle_s);                       // walk command, smoothed
  if (recovery_steps_left_ > 0) {
    // From the Emergency's entry to the second step after it. The crouch leaves the feet where
    // the fall caught them, often a step apart: the walk after an Emergency first steps in place
    // (zero command) to bring them back side by side, then the smoothed command rises from zero
    // as at the first start, not from the speed it fell at.
    command_filter_.reset({});
    telemetry_.command = {};
  }
  measure_in_plan_frame();                                         // COM and torso lean in the plan frame
  const WalkPhase& phase = machine_.step(machine_input(), kCycle_s);  // state machine
  telemetry_.heading_rad = measured_heading_rad();
  if (phase.state == WalkState::SingleSupport || phase.state == WalkState::DoubleSupport)
    heading_.advance(planning::turn_rate_for_step_angle(telemetry_.command.step_angle_rad, zmp_params_.step_period_s()),
                     telemetry_.heading_rad, kCycle_s);
  else
    heading_.hold(telemetry_.heading_rad, phase.state == WalkState::Emergency);
  plan(phase);                                                     // footstep -> ZMP -> swing -> sinusoids -> hip
  if (phase.entered) measure_in_plan_frame();                      // a new step: the plan frame moved
  control(phase);                                                  // LQG
  solve_targets();                                                 // leg IK + arm targets
  apply_policy(perception);                                        // residual policy
  servo(perception);                                               // joint servo -> EffectorCommand
  telemetry_.phase = phase;
  telemetry_.heading_reference_rad = heading_.reference_rad();
  ++telemetry_.ticks;
  return command_;
}

// ---- Stages --------------------------------------------------------------------------------

void WalkEngine::perceive(const protocol::Perception& p) {
  // The estimator's input, as the estimation stage builds it (absent or non-finite joints count
  // as 0, non-finite foot forces as no load); fk_measured_ keeps every body's measured pose.
  estimator_in_ = estimation::make_estimator_input(kinematics_, p, fk_measured_);
}

void WalkEngine::measure_in_plan_frame() {
  const estimation::EstimatedState& est = telemetry_.estimate;
  Eigen::Vector3d p = est.support_p_com_m;
  Eigen::Vector3d v = est.support_v_com_m_s;
  if (est.support_side != machine_.phase().support) {
    // The estimator stands on the other foot: place its frame where that foot is planned.
    const PlanFoot& o = telemetry_.other_foot;
    const Eigen::Matrix3d r = rot_z(o.yaw_rad);
    p = Eigen::Vector3d(o.x_m, o.y_m, 0.0) + r * p;
    v = r * v;
  }
  telemetry_.plan_p_com_measured_m = p;
  plan_v_com_measured_m_s_ = v;
  const Eigen::Matrix3d& r = est.support_R_torso;
  measured_lean_x_rad_ = std::atan2(r(0, 2), r(2, 2));
  measured_lean_y_rad_ = std::atan2(r(1, 2), r(2, 2));
  measured_lean_x_rate_rad_s_ = estimator_in_.torso_gyro_rad_s.y();
  measured_lean_y_rate_rad_s_ = -estimator_in_.torso_gyro_rad_s.x();
}

MachineInput WalkEngine::machine_input() {
  MachineInput in;
  in.walk_requested = walk_requested_ && startup_elapsed_s_ >= config_.machine.startup_s;
  const WalkCommand& c = telemetry_.command;
  // Moving or turning to the left: the left foot swings first, so the right one supports.
  const bool leftwards = c.step_width_m > 0.0 || (c.step_width_m == 0.0 && c.step_angle_rad > 0.0);
  in.first_support = leftwards ? Side::Right : Side::Left;

  const estimation::EstimatedState& est = telemetry_.estimate;
  SafetySignals& s = in.safety;
  s.torso_tilt_rad = std::acos(std::clamp(est.support_R_torso(2, 2), -1.0, 1.0));
  s.torso_rate_rad_s = estimator_in_.torso_gyro_rad_s.norm();
  std::array<SoleRect, 2> soles{};
  soles[0] = {Eigen::Vector2d::Zero(), 0.0, sole_length_m_, sole_width_m_};
  // The other sole: where it is, or in single support where it lands (the walk's COM passes
  // between the feet at every step boundary, so the stance sole alone is no bound for it).
  const PlanFoot o = machine_.phase().state == WalkState::SingleSupport ? to_plan(step_target_) : telemetry_.other_foot;
  soles[1] = {Eigen::Vector2d(o.x_m, o.y_m), o.yaw_rad, sole_length_m_, sole_width_m_};
  s.com_outside_support_m = distance_outside_support(telemetry_.plan_p_com_measured_m.head<2>(), soles);
  s.controller_error_m = controller_error_m_;
  telemetry_.safety = s;
  return in;
}

void WalkEngine::begin_step(const WalkPhase& phase) {
  const bool recovering = recovery_steps_left_ > 0;
  if (recovering) --recovery_steps_left_;  // this step plans with the zero command
  const planning::Side support = phase.support;
  const planning::Side swing = planning::other(support);
  feet_.foot(support).role = planning::FootRole::Support;
  feet_.foot(swing).role = planning::FootRole::Swing;
  step_swing_start_ = feet_.foot(swing).pose;
  // The steps in place after an Emergency plan with the zero command; the others turn as the
  // heading tracker asks.
  WalkCommand command = telemetry_.command;
  if (!recovering)
    command.step_angle_rad = heading_.step_angle(command.step_angle_rad, zmp_params_.step_period_s(), kCycle_s);
  telemetry_.step_angle_rad = command.step_angle_rad;
  const planning::FootstepOutput out = planning::plan_footstep({feet_, command}, config_.walk.planners.footsteps);
  step_support_ = out.support;
  step_target_ = out.target;
  feet_ = out.next;
  support_pose_ = step_support_;
  step_offset_from_m_ = applied_com_height_offset_m_;
  step_offset_to_m_ = com_height_offset_m_;
  // x_0 of eq. (9): the previous step's x_f (its value at t_f, the instant this step starts), or
  // the COM reference where Initialize left it.
  const Eigen::Vector2d start = step_end_valid_ ? odometry_step_end_m_ : odometry_p_com_reference_m_.head<2>();
  const PlanFoot x0 = to_plan({start.x(), start.y(), 0.0});
  step_x0_m_ = {x0.x_m, x0.y_m};
  lqg_active_ = false;  // the plan frame changed: restart the LQGs in the new frame
}

void WalkEngine::plan(const WalkPhase& phase) {
  const bool walking = phase.state == WalkState::SingleSupport || phase.state == WalkState::DoubleSupport;
  if (phase.entered && phase.state == WalkState::SingleSupport) begin_step(phase);
  if (!walking) {
    support_pose_ = feet_.foot(phase.support).pose;
    step_end_valid_ = false;
  } else {
    step_end_valid_ = true;  // set below from this step's x_f
  }

  const planning::Side swing_side = planning::other(phase.support);
  const double t_step = phase.state == WalkState::DoubleSupport ? zmp_params_.single_support_s + phase.time_s : phase.time_s;
  if (walking) {
    // This cycle's share of the way: the step's last cycle reaches the setpoint.
    const double f = std::clamp((t_step + kCycle_s) / zmp_params_.single_support_s, 0.0, 1.0);
    applied_com_height_offset_m_ = step_offset_from_m_ + f * (step_offset_to_m_ - step_offset_from_m_);
  } else {
    applied_com_height_offset_m_ = com_height_offset_m_;  // Idle/Initialize: rate-limited below
  }
  sinusoids_ = planning::plan_sinusoids({walking ? t_step : 0.0, swing_side, applied_com_height_offset_m_}, sinusoid_params_);
  nominal_com_height_m_ = sinusoids_.com_height_m.value - applied_com_height_offset_m_;

  const Eigen::Vector3d previous_com = [&] {
    const PlanFoot c = to_plan({odometry_p_com_reference_m_.x(), odometry_p_com_reference_m_.y(), 0.0});
    return Eigen::Vector3d(c.x_m, c.y_m, odometry_p_com_reference_m_.z());
  }();
  const double standing_height_m = sinusoid_params_.com.height_m + com_height_offset_m_;
  const double max_dz = kMaxIdleHeightRate_m_s * kCycle_s;
  const auto idle_height = [&] { return std::clamp(standing_height_m, previous_com.z() - max_dz, previous_com.z() + max_dz); };

  PlanFoot other;
  Eigen::Vector3d com = previous_com;
  double lean_x = sinusoid_params_.torso_lean_x_rad.offset;
  double lean_y = sinusoid_params_.torso_lean_y_rad.offset;
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();

  switch (phase.state) {
    case WalkState::Idle: {
      other = to_plan(feet_.foot(swing_side).pose);
      com = {0.5 * other.x_m, 0.5 * other.y_m, idle_height()};
      zmp = com.head<2>();
      break;
    }
    case WalkState::Initialize: {
      other = to_plan(feet_.foot(swing_side).pose);
      if (phase.entered) initialize_start_m_ = previous_com.head<2>();
      const Eigen::Vector2d mid(0.5 * other.x_m, 0.5 * other.y_m);
      const Eigen::Vector2d goal = (1.0 - config_.machine.initialize_shift_fraction) * mid;  // towards the support sole (origin)
      const double s = smooth_blend(phase.time_s / phase.duration_s);
      com.head<2>() = initialize_start_m_ + s * (goal - initialize_start_m_);
      com.z() = idle_height();
      zmp = com.head<2>();
      break;
    }
    case WalkState::SingleSupport:
    case WalkState::DoubleSupport: {
      const PlanFoot start = to_plan(step_swing_start_);
      const PlanFoot target = to_plan(step_target_);
      const planning::Point2 r_zmp = planning::plan_zmp({t_step, {0.0, 0.0}, {target.x_m, target.y_m}}, zmp_params_);  // eq. (7)
      const planning::SwingOutput sw = planning::plan_swing(
          {t_step, {start.x_m, start.y_m, start.yaw_rad}, {target.x_m, target.y_m, target.yaw_rad}, 0.0, 0.0}, swing_params_);
      other = {sw.pose.x_m, sw.pose.y_m, sw.z_m, sw.pose.theta_rad};
      // eq. (9) per axis, with the single-support ZMP f_i (the plan frame's origin).
      const planning::HipAxisOutput hx = planning::plan_hip_axis(
          {t_step, step_x0_m_.x(), 0.0, target.x_m, 0.0, sinusoid_params_.torso_lean_x_rad, swing_side}, hip_model_);
      const planning::HipAxisOutput hy = planning::plan_hip_axis(
          {t_step, step_x0_m_.y(), 0.0, target.y_m, 0.0, sinusoid_params_.torso_lean_y_rad, swing_side}, hip_model_);
      const planning::FootPose end = to_odometry({hx.xf_m, hy.xf_m, 0.0, 0.0});
      odometry_step_end_m_ = {end.x_m, end.y_m};
      ref_x_ = {hx.reference, hx.reference_input};
      ref_y_ = {hy.reference, hy.reference_input};
      com = {hx.com_m, hy.com_m, sinusoids_.com_height_m.value};
      lean_x = sinusoids_.torso_lean_x_rad.value;
      lean_y = sinusoids_.torso_lean_y_rad.value;
      zmp = {r_zmp.x_m, r_zmp.y_m};
      break;
    }
    case WalkState::Emergency: {
      if (phase.entered) {
        recovery_steps_left_ = kRecoverySteps;
        emergency_other_start_ = telemetry_.other_foot;
        emergency_com_start_m_ = previous_com;
        // The other foot stays where it is now, not where the interrupted step would have put it.
        feet_.foot(swing_side).pose = to_odometry(emergency_other_start_);
      }
      const double crouch_s = config_.machine.emergency.limits.crouch_time_s;
      const double s = crouch_s > 0.0 ? smooth_blend(phase.time_s / crouch_s) : 1.0;
      other = emergency_other_start_;
      other.z_m = (1.0 - s) * emergency_other_start_.z_m;
      const Eigen::Vector2d mid(0.5 * other.x_m, 0.5 * other.y_m);
      com.head<2>() = emergency_com_start_m_.head<2>() + s * (mid - emergency_com_start_m_.head<2>());
      // The crouch goes no deeper than the legs reach: once the IK clamps a joint (a deep gait's
      // front ankle at its limit over a long stance), the COM rises at the Idle rate until the
      // legs reach it again and then stays there. A clamped crouch holds the torso tilted past
      // the settle bound, and the walk would never leave Emergency.
      if (phase.entered) {
        emergency_depth_m_ = 0.0;
        emergency_depth_capped_ = false;
      } else if (!telemetry_.ik_exact) {
        emergency_depth_capped_ = true;
        emergency_depth_m_ -= max_dz;
      }
      if (!emergency_depth_capped_) emergency_depth_m_ = s * config_.machine.emergency.crouch_depth_m;
      com.z() = std::min(emergency_com_start_m_.z() - emergency_depth_m_, standing_height_m);
      zmp = com.head<2>();
      break;
    }
  }

  telemetry_.other_foot = other;
  telemetry_.plan_p_com_reference_m = com;
  telemetry_.plan_p_zmp_reference_m = zmp;
  telemetry_.torso_lean_x_rad = lean_x;
  telemetry_.torso_lean_y_rad = lean_y;
  const planning::FootPose odo = to_odometry({com.x(), com.y(), 0.0, 0.0});
  odometry_p_com_reference_m_ = {odo.x_m, odo.y_m, com.z()};
  telemetry_.odometry_p_com_reference_m = odometry_p_com_reference_m_;
}

void WalkEngine::control(const WalkPhase& phase) {
  telemetry_.plan_p_com_target_m = telemetry_.plan_p_com_reference_m;
  telemetry_.plan_p_zmp_commanded_m = telemetry_.plan_p_zmp_reference_m;
  const bool walking = phase.state == WalkState::SingleSupport || phase.state == WalkState::DoubleSupport;
  if (!walking || !config_.machine.lqg_enabled) {
    lqg_active_ = false;
    controller_error_m_ = 0.0;
    telemetry_.lqg_active = false;
    return;
  }
  const int n = lqg_x_.state_dim();
  planning::StateVector mx(n), my(n);
  const Eigen::Vector3d& p = telemetry_.plan_p_com_measured_m;
  mx[0] = p.x();
  mx[1] = plan_v_com_measured_m_s_.x();
  my[0] = p.y();
  my[1] = plan_v_com_measured_m_s_.y();
  if (n == 4) {
    mx[2] = measured_lean_x_rad_;
    mx[3] = measured_lean_x_rate_rad_s_;
    my[2] = measured_lean_y_rad_;
    my[3] = measured_lean_y_rate_rad_s_;
  }
  if (!lqg_active_) {
    lqg_x_.reset(mx);
    lqg_y_.reset(my);
    lqg_active_ = true;
  }
  const double t_step = phase.state == WalkState::DoubleSupport ? zmp_params_.single_support_s + phase.time_s : phase.time_s;
  const control::LqgOutput ox = lqg_x_.step({t_step, mx, ref_x_.state, ref_x_.input});
  const control::LqgOutput oy = lqg_y_.step({t_step, my, ref_y_.state, ref_y_.input});
  if (ox.status != control::LqgStatus::Ok || oy.status != control::LqgStatus::Ok) ++telemetry_.lqg_rejected;
  // The LQG's corrected state for the next cycle is what IK realises (lqg.hpp): the planned
  // next state (target - correction) plus the feedback correction, bounded.
  const auto bounded = [](const control::LqgOutput& o, int i, double bound) {
    return o.target[i] - o.correction[i] + std::clamp(o.correction[i], -bound, bound);
  };
  const double com_bound = config_.machine.max_com_correction_m;
  telemetry_.plan_p_com_target_m.x() = bounded(ox, 0, com_bound);
  telemetry_.plan_p_com_target_m.y() = bounded(oy, 0, com_bound);
  if (n == 4) {
    telemetry_.torso_lean_x_rad = bounded(ox, 2, config_.machine.max_lean_correction_rad);
    telemetry_.torso_lean_y_rad = bounded(oy, 2, config_.machine.max_lean_correction_rad);
  }
  telemetry_.plan_p_zmp_commanded_m = {ox.input[0], oy.input[0]};
  controller_error_m_ = std::hypot(ox.estimate[0] - ref_x_.state[0], oy.estimate[0] - ref_y_.state[0]);
  telemetry_.lqg_active = true;
}

void WalkEngine::solve_targets() {
  JointArray<double>& q = telemetry_.analytical_target_rad;
  const PlanFoot& other = telemetry_.other_foot;
  const Eigen::Matrix3d r = plan_R_torso(0.5 * other.yaw_rad, telemetry_.torso_lean_x_rad, telemetry_.torso_lean_y_rad);
  const bool walking = machine_.phase().state == WalkState::SingleSupport || machine_.phase().state == WalkState::DoubleSupport;
  set_arms(arms_, config_.left_arm_posture, walking ? sinusoids_.left_arm_swing_rad : 0.0,
           walking ? sinusoids_.right_arm_swing_rad : 0.0, q);
  q[index(JointId::HeadYaw)] = 0.0;
  q[index(JointId::HeadPitch)] = 0.0;
  // The COM's offset in the torso depends on the posture being solved for: start from the FK of
  // the last targets, solve, and solve again with the offset of the new posture.
  bool exact = true;
  for (int pass = 0; pass < kComOffsetPasses; ++pass) {
    exact = solve_legs(leg_ik_, r, telemetry_.plan_p_com_target_m, fk_target_.torso_p_com_m, machine_.phase().support, other, q);
    robot::forward_kinematics(kinematics_, q, fk_target_);
  }
  telemetry_.ik_exact = exact;
  if (!exact) ++telemetry_.ik_clamped;
}

void WalkEngine::apply_policy(const protocol::Perception& p) {
  policy::PolicyInput& in = policy_in_;
  in.turn_rate_rad_s =
      planning::turn_rate_for_step_angle(telemetry_.command.step_angle_rad, zmp_params_.step_period_s());
  in.torso_gyro_rad_s = p.gyro_rad_s;
  in.torso_accel_m_s2 = p.accel_m_s2;
  in.joint_angle_rad = p.joint_angle_rad;
  for (std::size_t j = 0; j < kJointCount; ++j)
    in.joint_speed_rad_s[j] = has_previous_angle_ ? (p.joint_angle_rad[j] - previous_angle_rad_[j]) / kCycle_s : 0.0;
  previous_angle_rad_ = p.joint_angle_rad;
  has_previous_angle_ = true;
  in.joint_target_rad = telemetry_.analytical_target_rad;
  in.nominal_com_height_m = nominal_com_height_m_;
  policy_.step(in, {config_.machine.min_com_height_m, config_.machine.max_com_height_m}, policy_out_);
  telemetry_.joint_target_rad = policy_out_.joint_target_rad;
  telemetry_.policy_com_height_m = policy_out_.com_height_m;
  com_height_offset_m_ = policy_out_.com_height_m - nominal_com_height_m_;  // read by the planners next cycle
}

void WalkEngine::servo(const protocol::Perception& p) {
  servo_in_.angle_rad = p.joint_angle_rad;
  servo_in_.target_rad = policy_out_.joint_target_rad;
  servo_in_.previous_speed_rad_s = command_.hinge_speed_rad_s;  // last cycle's, still acting
  control::JointServoParams servo = config_.machine.servo;
  if (startup_elapsed_s_ < config_.machine.startup_s) {
    startup_elapsed_s_ += kCycle_s;
    servo.gain_per_s = std::min(servo.gain_per_s, config_.machine.startup_servo_gain_per_s);
  }
  const control::JointServoOutput out = control::servo_step(servo_in_, servo_limits_, servo);
  for (std::size_t j = 0; j < servo_limits_.joint_count; ++j) command_.set_speed(joint_at(j), out.speed_rad_s[j]);
}

double WalkEngine::measured_heading_rad() const {
  const Eigen::Matrix3d& world_R_torso = telemetry_.estimate.world_R_torso;
  const auto yaw = [&](Side side) {
    const Eigen::Matrix3d r = world_R_torso * fk_measured_.sole(side).torso_R_body;
    return std::atan2(r(1, 0), r(0, 0));
  };
  const double left = yaw(Side::Left);
  return wrap_angle(left + 0.5 * wrap_angle(yaw(Side::Right) - left));
}

// ---- Frames --------------------------------------------------------------------------------

PlanFoot WalkEngine::to_plan(const planning::FootPose& f) const {
  const double c = std::cos(support_pose_.theta_rad), s = std::sin(support_pose_.theta_rad);
  const double dx = f.x_m - support_pose_.x_m, dy = f.y_m - support_pose_.y_m;
  return {c * dx + s * dy, -s * dx + c * dy, 0.0, wrap_angle(f.theta_rad - support_pose_.theta_rad)};
}

planning::FootPose WalkEngine::to_odometry(const PlanFoot& f) const {
  const double c = std::cos(support_pose_.theta_rad), s = std::sin(support_pose_.theta_rad);
  return {support_pose_.x_m + c * f.x_m - s * f.y_m, support_pose_.y_m + s * f.x_m + c * f.y_m,
          wrap_angle(support_pose_.theta_rad + f.yaw_rad)};
}

}  // namespace strider::walk
