#include "strider/walk/walk_engine.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>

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


bool stepping(const WalkPhase& p) { return p.state == WalkState::SingleSupport || p.state == WalkState::DoubleSupport; }
// A stop asked while stepping lets the walk step on until the smoothed command is within this
// part of each of its limits: a robot stopped from full speed in one step falls forward.
constexpr double kStopFraction = 0.15;
bool slow_enough_to_stop(const WalkCommand& c, const planning::FootstepParams& f) {
  return std::abs(c.step_length_m) <= kStopFraction * f.max_step_length_m &&
         std::abs(c.step_width_m) <= kStopFraction * f.max_step_width_m &&
         std::abs(c.step_angle_rad) <= kStopFraction * f.max_step_angle_rad;
}
// The first cycle of a step: the footstep planner places the swing foot, the LQGs restart.
bool starts_step(const WalkPhase& p) { return p.entered && p.state == WalkState::SingleSupport; }
// Time since the step began (its double support follows its single support).
double step_time_s(const WalkPhase& p, double single_support_s) {
  return p.state == WalkState::DoubleSupport ? single_support_s + p.time_s : p.time_s;
}

// A pose of the odometry frame in the plan frame whose origin is `plan_origin`, and back.
PlanFoot to_plan(const planning::FootPose& plan_origin, const planning::FootPose& f) {
  const planning::FootPose r = planning::relative(plan_origin, f);
  return {r.x_m, r.y_m, 0.0, r.theta_rad};
}
planning::FootPose to_odometry(const planning::FootPose& plan_origin, const PlanFoot& f) {
  const double c = std::cos(plan_origin.theta_rad), s = std::sin(plan_origin.theta_rad);
  return {plan_origin.x_m + c * f.x_m - s * f.y_m, plan_origin.y_m + s * f.x_m + c * f.y_m,
          wrap_angle(plan_origin.theta_rad + f.yaw_rad)};
}

// The robot's heading: the mean yaw of both soles in the attitude filter's world frame.
double measured_heading_rad(const Eigen::Matrix3d& world_R_torso, const std::array<Eigen::Matrix3d, 2>& torso_R_foot) {
  const auto yaw = [&](Side side) {
    const Eigen::Matrix3d r = world_R_torso * torso_R_foot[side_index(side)];
    return std::atan2(r(1, 0), r(0, 0));
  };
  const double left = yaw(Side::Left);
  return wrap_angle(left + 0.5 * wrap_angle(yaw(Side::Right) - left));
}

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

const WalkEngineConfig& validated(const WalkEngineConfig& c) {
  const auto fail = [](const std::string& what) { throw std::invalid_argument("WalkEngine: " + what); };
  if (!(c.machine.servo.gain_per_s > 0.0)) fail("walk_machine.joint_servo.gain_per_s must be > 0");
  const std::array<double, 9>& curve = c.walk.planners.footsteps.forward_speed_curve_m_s;
  const std::array<double, 2>& envelope = c.walk.planners.footsteps.speed_envelope_turn_rad_s;
  if (!(envelope[1] > envelope[0]))
    fail("walk.footstep.speed_envelope_turn_deg_s [" + std::to_string(rad_to_deg(envelope[0])) + ", " +
         std::to_string(rad_to_deg(envelope[1])) + "] must rise");
  const auto listed = [](std::span<const double> values) {
    std::string s;
    for (double v : values) s += (s.empty() ? "" : ", ") + std::to_string(v);
    return "[" + s + "]";
  };
  if (!speed_curve_rises(curve))
    fail("walk.footstep.forward_speed_curve_m_s " + listed(curve) + " must rise strictly, from below 0 m/s to above it");
  const std::array<double, 4>& side = c.walk.planners.footsteps.sideways_speed_curve_m_s;
  if (!speed_curve_rises(side))
    fail("walk.footstep.sideways_speed_curve_m_s " + listed(side) + " must rise strictly from above 0 m/s");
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

}  // namespace

WalkEngine::WalkEngine(const robot::RobotModel& model, const WalkEngineConfig& config, policy::ResidualPolicy policy)
    : config_(validated(config)),
      zmp_params_(planning::zmp_params(config.walk.planners)),
      swing_params_(planning::swing_params(config.walk.planners)),
      sinusoid_params_(planning::sinusoid_params(config.walk.planners)),
      kinematics_(robot::make_kinematic_model(model)),
      leg_ik_{robot::make_leg_ik_model(model, Side::Left), robot::make_leg_ik_model(model, Side::Right)},
      arms_(robot::make_arm_target_model(model)),
      dynamics_(config.walk.planners.model, standing_posture(kinematics_, leg_ik_, arms_, config_, sinusoid_params_).split,
                planning::com_motion(config.walk.planners)),
      hip_model_(planning::hip_model(dynamics_)),
      command_filter_(config.machine.command_time_constant_s, config.machine.command_reversing_time_constant_s),
      machine_(PhaseTimings{zmp_params_.single_support_s, zmp_params_.double_support_s,
                            whole_cycles_s(config.machine.initialize_s)},
               config.machine.emergency.limits),
      heading_(config.machine.heading),
      controller_{control::LqgController(dynamics_, config.walk.lqg), control::LqgController(dynamics_, config.walk.lqg)},
      policy_(std::move(policy)) {
  // The sole the footstep planner clears and the emergency trigger's support polygon stand on.
  config_.walk.planners.footsteps.sole_length_m = model.foot(Side::Left).sole_size_m.x();
  config_.walk.planners.footsteps.sole_width_m = model.foot(Side::Left).sole_size_m.y();
  const double d0 = config_.walk.planners.footsteps.nominal_foot_distance_m;
  planner_.feet.left = {{0.0, 0.5 * d0, 0.0}, planning::FootRole::Support};
  planner_.feet.right = {{0.0, -0.5 * d0, 0.0}, planning::FootRole::Swing};
  planner_.support_pose = planner_.feet.left.pose;
  // Standing on the left foot, the COM over the feet's midpoint at the walking height.
  WalkReference& r = previous_.reference;
  r.other_foot = r.polygon_foot = to_plan(planner_.support_pose, planner_.feet.right.pose);
  r.odometry_p_com_m = {0.0, 0.0, sinusoid_params_.com.height_m};
  r.nominal_com_height_m = sinusoid_params_.com.height_m;
  telemetry_.reference = r;
  const Stance stance = standing_posture(kinematics_, leg_ik_, arms_, config_, sinusoid_params_);
  targets_.angle_rad = stance.q_rad;
  stance_rad_ = stance.q_rad;
  robot::forward_kinematics(kinematics_, stance.q_rad, targets_.fk);
  telemetry_.targets.angle_rad = stance.q_rad;
}

void WalkEngine::set_command(const WalkCommand& command, bool walk) {
  command_target_ = command;
  walk_requested_ = walk;
}

// ---- The tick ------------------------------------------------------------------------------

const WalkOutput& WalkEngine::tick(const protocol::Perception& perception) {
  WalkTelemetry& t = telemetry_;
  const PreviousCycle& last = previous_;
  const bool starting = startup_elapsed_s_ < config_.machine.startup_s;  // no walk, the soft servo gain
  const bool recovering = last.reference.recovery_steps_left > 0;        // the steps in place after an Emergency

  // The estimator's input as the estimation stage builds it (absent or non-finite joints count
  // as 0, non-finite foot forces as no load), then the estimate.
  t.sensed = estimation::make_estimator_input(kinematics_, perception, fk_measured_);
  t.estimate = estimation::step(t.sensed, config_.machine.estimator, estimator_);
  const Eigen::Vector3d& gyro = t.sensed.torso_gyro_rad_s;
  // Asked to stand while stepping: the walk brakes (its command smoothed towards zero) and steps
  // on until slow enough. Standing, the filter follows the held command, which a start takes up.
  const bool braking = !walk_requested_ && stepping(last.phase);
  t.command = filter_command({braking ? WalkCommand{} : command_target_, recovering}, command_filter_);
  t.measured = measure({t.estimate, gyro, last.phase.support, last.reference.other_foot});
  const bool slowing = braking && !slow_enough_to_stop(t.command, config_.walk.planners.footsteps);
  const MachineInput machine_in =
      machine_input({(walk_requested_ || slowing) && !starting, t.command, t.estimate, gyro, t.measured, last});
  t.safety = machine_in.safety;
  t.phase = machine_.step(machine_in, kCycle_s);
  t.heading = track_heading({t.phase, t.command, t.estimate, t.sensed, recovering}, heading_);
  t.reference = plan({t.phase, t.command, t.heading.step_angle_rad, recovering, last}, planner_);
  if (t.phase.entered)  // a new step: the plan frame moved
    t.measured = measure({t.estimate, gyro, t.phase.support, t.reference.other_foot});
  t.control = control({t.phase, t.reference, t.measured}, controller_);
  t.targets = solve_targets({t.phase.support, t.reference, t.control}, targets_);
  t.policy = apply_policy({perception, t.command, t.targets, t.reference.nominal_com_height_m, last}, policy_);
  output_.target_rad = t.policy.joint_target_rad;
  output_.servo_gain_per_s = starting ? std::min(config_.machine.servo.gain_per_s, config_.machine.startup_servo_gain_per_s)
                                      : config_.machine.servo.gain_per_s;

  {  // The odometry of this cycle (WalkTelemetry::odometry_delta).
    const planning::FeetState& f = planner_.feet;
    const double yaw = f.left.pose.theta_rad + 0.5 * std::remainder(f.right.pose.theta_rad - f.left.pose.theta_rad, 2.0 * std::numbers::pi);
    const double last_yaw = previous_.odometry_yaw_rad;
    const Eigen::Vector2d d = t.reference.odometry_p_com_m.head<2>() - last.reference.odometry_p_com_m.head<2>();
    const double c = std::cos(last_yaw), sn = std::sin(last_yaw);
    t.odometry_delta = {c * d.x() + sn * d.y(), -sn * d.x() + c * d.y(), std::remainder(yaw - last_yaw, 2.0 * std::numbers::pi)};
    previous_.odometry_yaw_rad = yaw;
  }
  if (t.control.rejected) ++t.lqg_rejected;
  if (!t.targets.ik_exact) ++t.ik_clamped;
  ++t.ticks;
  if (starting) startup_elapsed_s_ += kCycle_s;
  // What the next cycle reads of this one.
  previous_.phase = t.phase;
  previous_.reference = t.reference;
  previous_.com_height_offset_m = t.policy.com_height_m - t.reference.nominal_com_height_m;
  previous_.controller_error_m = t.control.error_m;
  previous_.ik_exact = t.targets.ik_exact;
  previous_.joint_angle_rad = perception.joint_angle_rad;
  previous_.has_joint_angle = true;
  return output_;
}

// ---- Stages --------------------------------------------------------------------------------

WalkCommand WalkEngine::filter_command(const CommandInput& in, CommandFilter& filter) {
  const WalkCommand& smoothed = filter.step(in.target, kCycle_s);
  if (!in.recovering) return smoothed;
  // From the Emergency's entry to the second step after it. The crouch leaves the feet where
  // the fall caught them, often a step apart: the walk after an Emergency first steps in place
  // (zero command) to bring them back side by side, then the smoothed command rises from zero
  // as at the first start, not from the speed it fell at.
  filter.reset({});
  return {};
}

PlanMeasurement WalkEngine::measure(const MeasureInput& in) {
  const estimation::EstimatedState& est = in.estimate;
  Eigen::Vector3d p = est.support_p_com_m;
  Eigen::Vector3d v = est.support_v_com_m_s;
  if (est.support_side != in.plan_support) {
    // The estimator stands on the other foot: place its frame where that foot is planned.
    const PlanFoot& o = in.plan_other_foot;
    const Eigen::Matrix3d r = rot_z(o.yaw_rad);
    p = Eigen::Vector3d(o.x_m, o.y_m, 0.0) + r * p;
    v = r * v;
  }
  PlanMeasurement m;
  m.plan_p_com_m = p;
  m.plan_v_com_m_s = v;
  const Eigen::Matrix3d& r = est.support_R_torso;
  m.torso_lean_x_rad = std::atan2(r(0, 2), r(2, 2));
  m.torso_lean_y_rad = std::atan2(r(1, 2), r(2, 2));
  m.torso_lean_x_rate_rad_s = in.torso_gyro_rad_s.y();
  m.torso_lean_y_rate_rad_s = -in.torso_gyro_rad_s.x();
  return m;
}

MachineInput WalkEngine::machine_input(const SafetyInput& in) const {
  MachineInput m;
  m.walk_requested = in.walk_requested;
  const WalkCommand& c = in.command;
  // Moving or turning to the left: the left foot swings first, so the right one supports.
  const bool leftwards = c.step_width_m > 0.0 || (c.step_width_m == 0.0 && c.step_angle_rad > 0.0);
  m.first_support = leftwards ? Side::Right : Side::Left;

  SafetySignals& s = m.safety;
  s.torso_tilt_rad = std::acos(std::clamp(in.estimate.support_R_torso(2, 2), -1.0, 1.0));
  s.torso_rate_rad_s = in.torso_gyro_rad_s.norm();
  std::array<SoleRect, 2> soles{};
  const planning::FootstepParams& feet = config_.walk.planners.footsteps;
  soles[0] = {Eigen::Vector2d::Zero(), 0.0, feet.sole_length_m, feet.sole_width_m};
  const PlanFoot& o = in.previous.reference.polygon_foot;
  soles[1] = {Eigen::Vector2d(o.x_m, o.y_m), o.yaw_rad, feet.sole_length_m, feet.sole_width_m};
  s.com_outside_support_m = distance_outside_support(in.measured.plan_p_com_m.head<2>(), soles);
  s.controller_error_m = in.previous.controller_error_m;
  return m;
}

HeadingOutput WalkEngine::track_heading(const HeadingInput& in, HeadingTracker& tracker) const {
  HeadingOutput out;
  out.heading_rad = measured_heading_rad(in.estimate.world_R_torso, in.sensed.torso_R_foot);
  const double step_s = zmp_params_.step_period_s();
  if (stepping(in.phase))
    tracker.advance(planning::turn_rate_for_step_angle(in.command.step_angle_rad, step_s), out.heading_rad, kCycle_s);
  else
    tracker.hold(out.heading_rad, in.phase.state == WalkState::Emergency);
  // A new step turns as the tracker asks; the steps in place after an Emergency do not turn.
  out.step_angle_rad = starts_step(in.phase) && !in.recovering
                           ? tracker.step_angle(in.command.step_angle_rad, step_s, kCycle_s)
                           : in.command.step_angle_rad;
  out.reference_rad = tracker.reference_rad();
  return out;
}

void WalkEngine::begin_step(const PlanInput& in, PlannerState& s) const {
  if (in.recovering) --s.recovery_steps_left;  // this step plans with the zero command
  const planning::Side support = in.phase.support;
  const planning::Side swing = planning::other(support);
  s.feet.foot(support).role = planning::FootRole::Support;
  s.feet.foot(swing).role = planning::FootRole::Swing;
  s.step.swing_start = s.feet.foot(swing).pose;
  WalkCommand command = in.command;
  command.step_angle_rad = in.step_angle_rad;
  s.step.step_angle_rad = command.step_angle_rad;
  const planning::FootstepOutput out = planning::plan_footstep({s.feet, command}, config_.walk.planners.footsteps);
  s.step.target = out.target;
  s.feet = out.next;
  s.support_pose = out.support;
  s.step.com_offset_from_m = in.previous.reference.com_height_offset_m;
  s.step.com_offset_to_m = in.previous.com_height_offset_m;
  // x_0 of eq. (9): the previous step's x_f (its value at t_f, the instant this step starts), or
  // the COM reference where Initialize left it.
  const Eigen::Vector2d start = stepping(in.previous.phase) ? in.previous.reference.odometry_p_step_end_m
                                                            : in.previous.reference.odometry_p_com_m.head<2>();
  const PlanFoot x0 = to_plan(s.support_pose, {start.x(), start.y(), 0.0});
  s.step.plan_x0_m = {x0.x_m, x0.y_m};
}

WalkReference WalkEngine::plan(const PlanInput& in, PlannerState& s) const {
  const WalkPhase& phase = in.phase;
  const bool walking = stepping(phase);
  if (starts_step(phase)) begin_step(in, s);
  if (!walking) s.support_pose = s.feet.foot(phase.support).pose;

  WalkReference r;
  r.step_angle_rad = s.step.step_angle_rad;
  const planning::Side swing_side = planning::other(phase.support);
  const double t_step = step_time_s(phase, zmp_params_.single_support_s);
  if (walking) {
    // This cycle's share of the way: the step's last cycle reaches the setpoint.
    const double f = std::clamp((t_step + kCycle_s) / zmp_params_.single_support_s, 0.0, 1.0);
    r.com_height_offset_m = s.step.com_offset_from_m + f * (s.step.com_offset_to_m - s.step.com_offset_from_m);
  } else {
    r.com_height_offset_m = in.previous.com_height_offset_m;  // Idle/Initialize: rate-limited below
  }
  const planning::SinusoidOutput sinusoids =
      planning::plan_sinusoids({walking ? t_step : 0.0, swing_side, r.com_height_offset_m}, sinusoid_params_);
  r.nominal_com_height_m = sinusoids.com_height_m.value - r.com_height_offset_m;
  if (walking) {
    r.left_arm_swing_rad = sinusoids.left_arm_swing_rad;
    r.right_arm_swing_rad = sinusoids.right_arm_swing_rad;
  }

  const Eigen::Vector3d& previous_odometry_com = in.previous.reference.odometry_p_com_m;
  const Eigen::Vector3d previous_com = [&] {
    const PlanFoot c = to_plan(s.support_pose, {previous_odometry_com.x(), previous_odometry_com.y(), 0.0});
    return Eigen::Vector3d(c.x_m, c.y_m, previous_odometry_com.z());
  }();
  const double standing_height_m = sinusoid_params_.com.height_m + in.previous.com_height_offset_m;
  const double max_dz = kMaxIdleHeightRate_m_s * kCycle_s;
  const auto idle_height = [&] { return std::clamp(standing_height_m, previous_com.z() - max_dz, previous_com.z() + max_dz); };

  PlanFoot other;
  Eigen::Vector3d com = previous_com;
  double lean_x = sinusoid_params_.torso_lean_x_rad.offset;
  double lean_y = sinusoid_params_.torso_lean_y_rad.offset;
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();

  switch (phase.state) {
    case WalkState::Idle: {
      other = to_plan(s.support_pose, s.feet.foot(swing_side).pose);
      com = {0.5 * other.x_m, 0.5 * other.y_m, idle_height()};
      zmp = com.head<2>();
      break;
    }
    case WalkState::Initialize: {
      other = to_plan(s.support_pose, s.feet.foot(swing_side).pose);
      if (phase.entered) s.initialize_start_m = previous_com.head<2>();
      const Eigen::Vector2d mid(0.5 * other.x_m, 0.5 * other.y_m);
      const Eigen::Vector2d goal = (1.0 - config_.machine.initialize_shift_fraction) * mid;  // towards the support sole (origin)
      const double blend = smooth_blend(phase.time_s / phase.duration_s);
      com.head<2>() = s.initialize_start_m + blend * (goal - s.initialize_start_m);
      com.z() = idle_height();
      zmp = com.head<2>();
      break;
    }
    case WalkState::SingleSupport:
    case WalkState::DoubleSupport: {
      const PlanFoot start = to_plan(s.support_pose, s.step.swing_start);
      const PlanFoot target = to_plan(s.support_pose, s.step.target);
      const planning::Point2 r_zmp = planning::plan_zmp({t_step, {0.0, 0.0}, {target.x_m, target.y_m}}, zmp_params_);  // eq. (7)
      const planning::SwingOutput sw = planning::plan_swing(
          {t_step, {start.x_m, start.y_m, start.yaw_rad}, {target.x_m, target.y_m, target.yaw_rad}, 0.0, 0.0}, swing_params_);
      other = {sw.pose.x_m, sw.pose.y_m, sw.z_m, sw.pose.theta_rad};
      // eq. (9) per axis, with the single-support ZMP f_i (the plan frame's origin).
      const Eigen::Vector2d& x0 = s.step.plan_x0_m;
      const planning::HipAxisOutput hx = planning::plan_hip_axis(
          {t_step, x0.x(), 0.0, target.x_m, 0.0, sinusoid_params_.torso_lean_x_rad, swing_side}, hip_model_);
      const planning::HipAxisOutput hy = planning::plan_hip_axis(
          {t_step, x0.y(), 0.0, target.y_m, 0.0, sinusoid_params_.torso_lean_y_rad, swing_side}, hip_model_);
      const planning::FootPose end = to_odometry(s.support_pose, {hx.xf_m, hy.xf_m, 0.0, 0.0});
      r.odometry_p_step_end_m = {end.x_m, end.y_m};
      r.x = {hx.reference, hx.reference_input};
      r.y = {hy.reference, hy.reference_input};
      com = {hx.com_m, hy.com_m, sinusoids.com_height_m.value};
      lean_x = sinusoids.torso_lean_x_rad.value;
      lean_y = sinusoids.torso_lean_y_rad.value;
      zmp = {r_zmp.x_m, r_zmp.y_m};
      break;
    }
    case WalkState::Emergency: {
      EmergencyStart& e = s.emergency;
      if (phase.entered) {
        s.recovery_steps_left = kRecoverySteps;
        e.other_foot = in.previous.reference.other_foot;
        e.plan_p_com_m = previous_com;
        // The other foot stays where it is now, not where the interrupted step would have put it.
        s.feet.foot(swing_side).pose = to_odometry(s.support_pose, e.other_foot);
      }
      const double crouch_s = config_.machine.emergency.limits.crouch_time_s;
      const double blend = crouch_s > 0.0 ? smooth_blend(phase.time_s / crouch_s) : 1.0;
      other = e.other_foot;
      other.z_m = (1.0 - blend) * e.other_foot.z_m;
      const Eigen::Vector2d mid(0.5 * other.x_m, 0.5 * other.y_m);
      com.head<2>() = e.plan_p_com_m.head<2>() + blend * (mid - e.plan_p_com_m.head<2>());
      // The crouch goes no deeper than the legs reach: once the IK clamps a joint (a deep gait's
      // front ankle at its limit over a long stance), the COM rises at the Idle rate until the
      // legs reach it again and then stays there. A clamped crouch holds the torso tilted past
      // the settle bound, and the walk would never leave Emergency.
      if (phase.entered) {
        e.depth_m = 0.0;
        e.depth_capped = false;
      } else if (!in.previous.ik_exact) {
        e.depth_capped = true;
        e.depth_m -= max_dz;
      }
      if (!e.depth_capped) e.depth_m = blend * config_.machine.emergency.crouch_depth_m;
      com.z() = std::min(e.plan_p_com_m.z() - e.depth_m, standing_height_m);
      zmp = com.head<2>();
      break;
    }
  }

  r.recovery_steps_left = s.recovery_steps_left;
  r.other_foot = other;
  // The other sole of the support polygon: in single support where it lands (the walk's COM
  // passes between the feet at every step boundary, so the stance sole alone is no bound for it).
  r.polygon_foot = phase.state == WalkState::SingleSupport ? to_plan(s.support_pose, s.step.target) : other;
  r.plan_p_com_m = com;
  r.plan_p_zmp_m = zmp;
  r.torso_lean_x_rad = lean_x;
  r.torso_lean_y_rad = lean_y;
  const planning::FootPose odo = to_odometry(s.support_pose, {com.x(), com.y(), 0.0, 0.0});
  r.odometry_p_com_m = {odo.x_m, odo.y_m, com.z()};
  return r;
}

CorrectedTargets WalkEngine::control(const ControlInput& in, ControllerState& s) const {
  const WalkReference& ref = in.reference;
  CorrectedTargets out;
  out.plan_p_com_m = ref.plan_p_com_m;
  out.torso_lean_x_rad = ref.torso_lean_x_rad;
  out.torso_lean_y_rad = ref.torso_lean_y_rad;
  out.plan_p_zmp_m = ref.plan_p_zmp_m;
  if (!stepping(in.phase) || !config_.walk.lqg_enabled) {
    s.active = false;
    return out;
  }
  const int n = s.x.state_dim();
  const PlanMeasurement& m = in.measured;
  planning::StateVector mx(n), my(n);
  mx[0] = m.plan_p_com_m.x();
  mx[1] = m.plan_v_com_m_s.x();
  my[0] = m.plan_p_com_m.y();
  my[1] = m.plan_v_com_m_s.y();
  if (n == 4) {
    mx[2] = m.torso_lean_x_rad;
    mx[3] = m.torso_lean_x_rate_rad_s;
    my[2] = m.torso_lean_y_rad;
    my[3] = m.torso_lean_y_rate_rad_s;
  }
  if (!s.active || starts_step(in.phase)) {  // the plan frame changed: restart in the new frame
    s.x.reset(mx);
    s.y.reset(my);
    s.active = true;
  }
  const double t_step = step_time_s(in.phase, zmp_params_.single_support_s);
  const control::LqgOutput ox = s.x.step({t_step, mx, ref.x.state, ref.x.input});
  const control::LqgOutput oy = s.y.step({t_step, my, ref.y.state, ref.y.input});
  out.rejected = ox.status != control::LqgStatus::Ok || oy.status != control::LqgStatus::Ok;
  // The LQG's corrected state for the next cycle is what IK realises (lqg.hpp): the planned
  // next state (target - correction) plus the feedback correction, bounded.
  const auto bounded = [](const control::LqgOutput& o, int i, double bound) {
    return o.target[i] - o.correction[i] + std::clamp(o.correction[i], -bound, bound);
  };
  const double com_bound = config_.machine.max_com_correction_m;
  out.plan_p_com_m.x() = bounded(ox, 0, com_bound);
  out.plan_p_com_m.y() = bounded(oy, 0, com_bound);
  if (n == 4) {
    out.torso_lean_x_rad = bounded(ox, 2, config_.machine.max_lean_correction_rad);
    out.torso_lean_y_rad = bounded(oy, 2, config_.machine.max_lean_correction_rad);
  }
  out.plan_p_zmp_m = {ox.input[0], oy.input[0]};
  out.error_m = std::hypot(ox.estimate[0] - ref.x.state[0], oy.estimate[0] - ref.y.state[0]);
  out.active = true;
  return out;
}

JointTargets WalkEngine::solve_targets(const TargetsInput& in, TargetState& s) const {
  JointArray<double>& q = s.angle_rad;
  const PlanFoot& other = in.reference.other_foot;
  const Eigen::Matrix3d r = plan_R_torso(0.5 * other.yaw_rad, in.corrected.torso_lean_x_rad, in.corrected.torso_lean_y_rad);
  set_arms(arms_, config_.left_arm_posture, in.reference.left_arm_swing_rad, in.reference.right_arm_swing_rad, q);
  q[index(JointId::HeadYaw)] = 0.0;
  q[index(JointId::HeadPitch)] = 0.0;
  // The COM's offset in the torso depends on the posture being solved for: start from the FK of
  // the last targets, solve, and solve again with the offset of the new posture.
  bool exact = true;
  for (int pass = 0; pass < kComOffsetPasses; ++pass) {
    exact = solve_legs(leg_ik_, r, in.corrected.plan_p_com_m, s.fk.torso_p_com_m, in.support, other, q);
    robot::forward_kinematics(kinematics_, q, s.fk);
  }
  return {q, exact};
}

policy::PolicyOutput WalkEngine::apply_policy(const ResidualInput& in, policy::ResidualPolicy& policy) const {
  const protocol::Perception& p = in.perception;
  policy::PolicyInput pin;
  pin.turn_rate_rad_s = planning::turn_rate_for_step_angle(in.command.step_angle_rad, zmp_params_.step_period_s());
  pin.torso_gyro_rad_s = p.gyro_rad_s;
  pin.torso_accel_m_s2 = p.accel_m_s2;
  pin.joint_angle_rad = p.joint_angle_rad;
  for (std::size_t j = 0; j < kJointCount; ++j)
    pin.joint_speed_rad_s[j] =
        in.previous.has_joint_angle ? (p.joint_angle_rad[j] - in.previous.joint_angle_rad[j]) / kCycle_s : 0.0;
  pin.joint_target_rad = in.targets.angle_rad;
  pin.nominal_com_height_m = in.nominal_com_height_m;
  policy::PolicyOutput out;
  policy.step(pin, {config_.machine.min_com_height_m, config_.machine.max_com_height_m}, out);
  return out;
}

}  // namespace strider::walk
