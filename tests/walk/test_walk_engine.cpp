// The walk tick, closed around a kinematic plant: the joints follow the commanded hinge speeds
// exactly (within their limits), the torso is upright unless a test tilts it, and the lower foot
// carries the weight. Checks: no heap allocation in the tick after start-up (through every
// state, the emergency included, with and without a policy network); the leg targets realise
// the planned swing foot and COM (FK of the targets, an independent computation); the emergency
// response; a zero policy changes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <array>

#include "allocation_counter.hpp"
#include "strider/policy/policy_file.hpp"
#include "strider/robot/kinematics.hpp"
#include "strider/walk/walk_engine.hpp"
#include "strider_test_paths.hpp"

namespace strider::walk {
namespace {

const robot::RobotModel& nao() {
  static const robot::RobotModel model =
      robot::load_robot_model(strider::testing::source_dir() / "config/robots/nao.yaml", 0);
  return model;
}

// Joints integrate the commanded speeds; torso attitude set by the test; loads from the FK.
class KinematicPlant {
 public:
  explicit KinematicPlant(const robot::RobotModel& model) : model_(model), kin_(robot::make_kinematic_model(model)) {
    perception_.has_gyro = true;
    perception_.has_accel = true;
    perception_.has_time = true;
    for (std::size_t j = 0; j < model.joint_count(); ++j) perception_.joint_present[j] = true;
    set_attitude(0.0, 0.0);
    update_loads();
  }

  const protocol::Perception& perception() const { return perception_; }

  // The walk's cycle on this perception, through the plant's joint servo (the walk's margin).
  const protocol::EffectorCommand& command(WalkEngine& walk) {
    if (!servo_) servo_.emplace(control::servo_limits(model_), walk.config().machine.servo);
    return tick_alone(walk, *servo_, perception_);
  }
  // ... and the joints moved by it.
  void step(WalkEngine& walk) { apply(command(walk)); }

  // Tilt the torso to `roll_rad` about x, reporting the rate it took to get there.
  void set_attitude(double roll_rad, double roll_rate_rad_s) {
    const Eigen::Matrix3d world_R_torso = Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
    perception_.accel_m_s2 = world_R_torso.transpose() * Eigen::Vector3d(0, 0, kGravity_m_s2);
    perception_.gyro_rad_s = {roll_rate_rad_s, 0.0, 0.0};
  }

  void apply(const protocol::EffectorCommand& cmd) {
    for (std::size_t j = 0; j < model_.joint_count(); ++j) {
      if (!cmd.send_hinge[j]) continue;
      const robot::Hinge& h = model_.hinge(joint_at(j));
      const double speed = std::clamp(cmd.hinge_speed_rad_s[j], -h.max_speed_rad_s, h.max_speed_rad_s);
      perception_.joint_angle_rad[j] = std::clamp(perception_.joint_angle_rad[j] + speed * kCycle_s, h.lower_rad, h.upper_rad);
    }
    perception_.sim_time_s += kCycle_s;
    update_loads();
  }

 private:
  void update_loads() {
    robot::forward_kinematics(kin_, perception_.joint_angle_rad, fk_);
    const double zl = fk_.sole(Side::Left).torso_p_body_m.z(), zr = fk_.sole(Side::Right).torso_p_body_m.z();
    auto& lf = perception_.foot_contact(protocol::FootSensor::LeftFoot);
    auto& rf = perception_.foot_contact(protocol::FootSensor::RightFoot);
    const double weight = model_.total_mass_kg * kGravity_m_s2;
    const double dz = zl - zr;  // > 0: the left sole is higher
    lf.contact = dz < 0.005;
    rf.contact = dz > -0.005;
    const double share_left = lf.contact && rf.contact ? 0.5 - dz / 0.01 : (lf.contact ? 1.0 : 0.0);
    lf.force_n = {0, 0, lf.contact ? weight * share_left : 0.0};
    rf.force_n = {0, 0, rf.contact ? weight * (1.0 - share_left) : 0.0};
  }

  const robot::RobotModel& model_;
  robot::KinematicModel kin_;
  robot::FkResult fk_;
  protocol::Perception perception_;
  std::optional<control::JointServo> servo_;
};

// The kinematic plant has no inverted-pendulum dynamics (the COM goes where the joints put it),
// so the LQG's model-based estimate drifts from it: the controller-error trigger is disabled
// here (its logic is tested in test_state_machine.cpp); a stiff servo keeps the plant close to
// the targets.
WalkEngineConfig test_config() {
  WalkEngineConfig c = default_walk_engine_config();
  c.machine.command_time_constant_s = 0.1;
  c.machine.emergency.limits.max_controller_error_m = 1.0;
  c.machine.servo.gain_per_s = 30.0;
  c.machine.startup_s = 0.0;  // the kinematic plant starts in the stance: no gentle start-up
  return c;
}

policy::ResidualPolicy random_policy() {
  policy::Mlp z = policy::Mlp::zeros(policy::kObservationSize, {64, 64}, policy::kActionSize);
  std::vector<policy::DenseLayer> layers = z.layers();
  for (policy::DenseLayer& l : layers)
    for (Eigen::Index i = 0; i < l.weight.size(); ++i) l.weight.data()[i] = 0.05 * std::sin(0.7 * static_cast<double>(i));
  policy::MlpScaling s = z.scaling();
  s.output_min = Eigen::VectorXd::Constant(9, -0.05);
  s.output_max = Eigen::VectorXd::Constant(9, 0.05);
  s.output_min[8] = -0.01;
  s.output_max[8] = 0.01;
  return policy::ResidualPolicy(policy::Mlp(layers, policy::Activation::Tanh, s));
}

// A script through every state: stand, walk (forward, turning), an emergency tilt, recovery,
// walk again, stop.
struct Script {
  int stand = 10, walk = 60, tilt = 15, hold = 10, settle = 60, walk_again = 30, stop = 40;
  int total() const { return stand + walk + tilt + hold + settle + walk_again + stop; }
};

void drive(WalkEngine& engine, KinematicPlant& plant, const Script& s, int k) {
  int t = k;
  const WalkCommand forward_turning{0.04, 0.0, 0.1};
  if (t < s.stand) { engine.set_command({}, false); return; }
  t -= s.stand;
  if (t < s.walk) { engine.set_command(forward_turning, true); return; }
  t -= s.walk;
  const double rate = 3.0;  // rad/s, over `tilt` cycles: 0.9 rad
  if (t < s.tilt) { plant.set_attitude(rate * kCycle_s * (t + 1), rate); return; }
  t -= s.tilt;
  if (t < s.hold) { plant.set_attitude(rate * kCycle_s * s.tilt, 0.0); return; }
  t -= s.hold;
  if (t < s.settle) {
    const double back = std::max(0.0, rate * kCycle_s * (s.tilt - t - 1));
    plant.set_attitude(back, back > 0.0 ? -rate : 0.0);
    return;
  }
  t -= s.settle;
  if (t < s.walk_again) { engine.set_command(forward_turning, true); return; }
  engine.set_command({}, false);
}

TEST(WalkEngine, NoHeapAllocationInTheTickAfterStartUp) {
  for (const bool with_policy : {false, true}) {
    KinematicPlant plant(nao());
    WalkEngine engine(nao(), test_config(), with_policy ? random_policy() : policy::ResidualPolicy());
    plant.command(engine);  // the first cycle initialises the filters
    const Script script;
    std::array<bool, 5> seen{};  // by WalkState
    strider::testing::AllocationCounter counter;
    for (int k = 0; k < script.total(); ++k) {
      drive(engine, plant, script, k);
      plant.step(engine);
      seen[static_cast<std::size_t>(engine.telemetry().phase.state)] = true;
    }
    EXPECT_EQ(counter.count(), 0u) << (with_policy ? "with" : "without") << " a policy";
    // The run went through every state, so every path of the tick was measured.
    for (const WalkState st : {WalkState::Idle, WalkState::Initialize, WalkState::SingleSupport, WalkState::Emergency})
      EXPECT_TRUE(seen[static_cast<std::size_t>(st)]) << state_name(st);
  }
}

TEST(WalkEngine, DoubleSupportPathDoesNotAllocateEither) {
  WalkEngineConfig c = test_config();
  c.walk.planners.double_support_s = 0.04;
  KinematicPlant plant(nao());
  WalkEngine engine(nao(), c);
  plant.command(engine);
  strider::testing::AllocationCounter counter;
  bool double_support = false;
  engine.set_command({0.03, 0.0, 0.0}, true);
  for (int k = 0; k < 80; ++k) {
    plant.step(engine);
    double_support = double_support || engine.telemetry().phase.state == WalkState::DoubleSupport;
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(double_support);
}

TEST(WalkEngine, LegTargetsRealiseThePlannedSwingFootAndCom) {
  // Open loop (the LQG's feedback off): the targets are the planners' references.
  WalkEngineConfig c = test_config();
  c.walk.lqg_enabled = false;
  KinematicPlant plant(nao());
  WalkEngine engine(nao(), c);
  const robot::KinematicModel kin = robot::make_kinematic_model(nao());
  robot::FkResult fk;
  engine.set_command({0.04, 0.0, 0.0}, true);
  double apex = 0.0;
  int single_support_cycles = 0, exact_cycles = 0;
  for (int k = 0; k < 120; ++k) {
    plant.step(engine);
    const WalkTelemetry& t = engine.telemetry();
    if (t.phase.state != WalkState::SingleSupport) continue;
    ++single_support_cycles;
    if (!t.targets.ik_exact) continue;  // a clamped solution is not the requested pose (counted below)
    ++exact_cycles;
    // FK of the commanded (analytical) targets: the other sole relative to the support sole.
    robot::forward_kinematics(kin, t.targets.angle_rad, fk);
    const Side support = t.phase.support;
    const Side swing = other(support);
    const robot::BodyPose& s = fk.sole(support);
    const Eigen::Vector3d support_p_other = s.torso_R_body.transpose() * (fk.sole(swing).torso_p_body_m - s.torso_p_body_m);
    EXPECT_NEAR(support_p_other.z(), t.reference.other_foot.z_m, 1e-6) << "cycle " << k;
    EXPECT_NEAR(support_p_other.x(), t.reference.other_foot.x_m, 1e-6) << "cycle " << k;
    EXPECT_NEAR(support_p_other.y(), t.reference.other_foot.y_m, 1e-6) << "cycle " << k;
    apex = std::max(apex, support_p_other.z());
    // The COM of the targets sits on the COM target (two IK passes: the COM offset of the new
    // posture, within what one pass changes).
    const Eigen::Vector3d support_p_com = s.torso_R_body.transpose() * (fk.torso_p_com_m - s.torso_p_body_m);
    EXPECT_NEAR(support_p_com.z(), t.control.plan_p_com_m.z(), 2e-3) << "cycle " << k;
    EXPECT_NEAR(support_p_com.x(), t.control.plan_p_com_m.x(), 2e-3) << "cycle " << k;
    EXPECT_NEAR(support_p_com.y(), t.control.plan_p_com_m.y(), 2e-3) << "cycle " << k;
  }
  EXPECT_GT(single_support_cycles, 40);
  EXPECT_GT(exact_cycles, single_support_cycles * 9 / 10);
  EXPECT_NEAR(apex, c.walk.planners.swing_height_m, 2e-3);  // the spline's apex height (a sample lands near it)
  // The robot went forward: the feet advanced by about the commanded step.
  EXPECT_GT(std::min(engine.feet().left.pose.x_m, engine.feet().right.pose.x_m), 0.04);
}

TEST(WalkEngine, ComReferenceIsContinuousAcrossStepsAndStates) {
  // Open loop, forward and turning: the planned COM (odometry frame) never jumps, in particular
  // not where a step hands over to the next (x_0 of eq. (9) = the previous step's x_f).
  WalkEngineConfig c = test_config();
  c.walk.lqg_enabled = false;
  KinematicPlant plant(nao());
  WalkEngine engine(nao(), c);
  engine.set_command({0.05, 0.0, 0.15}, true);
  Eigen::Vector3d last = engine.telemetry().reference.odometry_p_com_m;
  double largest = 0.0, previous_jump = 0.0;
  int boundaries = 0;
  for (int k = 0; k < 150; ++k) {
    if (k == 120) engine.set_command({}, false);
    plant.step(engine);
    const WalkTelemetry& t = engine.telemetry();
    const double jump = (t.reference.odometry_p_com_m - last).head<2>().norm();
    if (k > 0) largest = std::max(largest, jump);
    if (t.phase.entered && t.phase.state == WalkState::SingleSupport && t.phase.steps > 1) {
      // The COM moves fastest at the hand-over (LIPM); the cycle across it moves it as far as the
      // cycle before it, neither repeating a sample (0) nor skipping one (2x).
      ++boundaries;
      EXPECT_GT(jump, 0.7 * previous_jump) << "step boundary at cycle " << k;
      EXPECT_LT(jump, 1.3 * previous_jump) << "step boundary at cycle " << k;
    }
    previous_jump = jump;
    last = t.reference.odometry_p_com_m;
  }
  EXPECT_GT(boundaries, 5);
  EXPECT_LT(largest, 0.01);  // < 0.5 m/s anywhere
}

// A network whose only output is a COM height offset (its output bias).
policy::ResidualPolicy com_offset_policy(double offset_m) {
  policy::Mlp z = policy::Mlp::zeros(policy::kObservationSize, {8}, policy::kActionSize);
  std::vector<policy::DenseLayer> layers = z.layers();
  layers.back().bias[static_cast<Eigen::Index>(policy::index(policy::ActionSlot::ComHeightOffset))] = offset_m;
  return policy::ResidualPolicy(policy::Mlp(layers, policy::Activation::Tanh, z.scaling()));
}

TEST(WalkEngine, PolicyComHeightIsTheSetpointOfEachStep) {
  // Two engines walk the same plant; one gets a policy asking for +1 cm in the middle of a step.
  // Its planned COM height keeps the step's setpoint to the end of that step, then approaches
  // the new one linearly over the next single support, then holds it.
  const WalkEngineConfig c = test_config();
  constexpr double kOffset_m = 0.01;
  KinematicPlant plant_a(nao()), plant_b(nao());
  WalkEngine a(nao(), c), b(nao(), c);
  const WalkCommand forward{0.04, 0.0, 0.0};
  a.set_command(forward, true);
  b.set_command(forward, true);
  const double t_ss = c.walk.planners.single_support_s;
  long long changed_at_step = -1;
  int checked = 0;
  for (int k = 0; k < 200; ++k) {
    plant_a.step(a);
    plant_b.step(b);
    const WalkTelemetry &ta = a.telemetry(), &tb = b.telemetry();
    ASSERT_EQ(ta.phase.state, tb.phase.state) << "cycle " << k;
    if (changed_at_step < 0 && ta.phase.state == WalkState::SingleSupport && ta.phase.steps == 3 &&
        ta.phase.time_s > 0.4 * t_ss) {
      b.policy() = com_offset_policy(kOffset_m);
      changed_at_step = static_cast<long long>(ta.phase.steps);
      continue;
    }
    if (changed_at_step < 0 || ta.phase.state != WalkState::SingleSupport) continue;
    const double dz = tb.reference.plan_p_com_m.z() - ta.reference.plan_p_com_m.z();
    const long long step = static_cast<long long>(ta.phase.steps) - changed_at_step;  // 0: the step of the change
    const double ramp = std::min((ta.phase.time_s + kCycle_s) / t_ss, 1.0);
    const double expected = step == 0 ? 0.0 : step == 1 ? kOffset_m * ramp : kOffset_m;
    EXPECT_NEAR(dz, expected, 1e-9) << "cycle " << k << ", step " << step << ", t " << ta.phase.time_s;
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

// Initialize and the steps last whole cycles, so every step starts on a cycle: the walk's plan is
// sampled at the same times in each step, whatever initialize_s and T_ss say off the cycle.
TEST(WalkEngine, EveryStepStartsOnACycleWhateverTheTimingsSay) {
  for (const double initialize_s : {0.4, 0.41, 0.387}) {
    WalkEngineConfig c = test_config();
    c.machine.initialize_s = initialize_s;
    c.walk.planners.step_timing = planning::StepTiming::WholeCycles;
    c.walk.planners.single_support_s = 0.1913;  // with T_ds 0: 0.2 s, ten cycles
    c.walk.planners.double_support_s = 0.0;
    WalkEngine engine(nao(), c);
    KinematicPlant plant(nao());
    engine.set_command({0.04, 0.0, 0.0}, true);
    int starts = 0;
    for (int k = 0; k < 120; ++k) {
      plant.step(engine);
      const WalkPhase& p = engine.telemetry().phase;
      if (!(p.entered && p.state == WalkState::SingleSupport)) continue;
      ++starts;
      EXPECT_NEAR(p.time_s, 0.0, 1e-9) << "initialize_s " << initialize_s << ", step " << p.steps;
      EXPECT_NEAR(p.duration_s, 0.2, 1e-12);
    }
    EXPECT_GE(starts, 4) << initialize_s;
  }
}

// Walks 0.04 m steps for 40 cycles (into a single support), then rolls the torso at rate_rad_s
// until the walk enters Emergency, for at most 30 cycles; returns the cycles rolled.
int roll_into_emergency(WalkEngine& engine, KinematicPlant& plant, double rate_rad_s) {
  engine.set_command({0.04, 0.0, 0.0}, true);
  for (int k = 0; k < 40; ++k) plant.step(engine);
  EXPECT_EQ(engine.telemetry().phase.state, WalkState::SingleSupport);
  int k = 0;
  for (; k < 30 && engine.telemetry().phase.state != WalkState::Emergency; ++k) {
    plant.set_attitude(rate_rad_s * kCycle_s * (k + 1), rate_rad_s);
    plant.step(engine);
  }
  return k;
}

TEST(WalkEngine, RollingAwayFromTheLandingFootLeavesTheSupportPolygon) {
  WalkEngineConfig c = test_config();
  c.machine.emergency.limits.max_com_outside_support_m = 0.01;
  KinematicPlant plant(nao());
  WalkEngine engine(nao(), c);
  // The opposite roll of the test below swings the COM (2.6 cm inside the stance sole's centre,
  // towards the other foot) out over the stance sole's outer edge: 0.26 sin(roll) passes 2.6 cm
  // + half the sole's width (4 cm) + a 1 cm margin near 24 deg, before the 30 deg tilt bound.
  roll_into_emergency(engine, plant, -3.0);
  ASSERT_EQ(engine.telemetry().phase.state, WalkState::Emergency);
  EXPECT_EQ(engine.telemetry().phase.cause, EmergencyCause::ComOutsideSupport);
  EXPECT_LT(engine.telemetry().safety.torso_tilt_rad, c.machine.emergency.limits.max_torso_tilt_rad);
}

TEST(WalkEngine, EmergencyStopsSteppingCrouchesAndReturnsToIdle) {
  const WalkEngineConfig c = test_config();
  KinematicPlant plant(nao());
  WalkEngine engine(nao(), c);
  // Tilt the torso beyond the bound (30 deg) at 3 rad/s.
  const int k = roll_into_emergency(engine, plant, 3.0);
  ASSERT_EQ(engine.telemetry().phase.state, WalkState::Emergency);
  const double height_before = engine.telemetry().reference.plan_p_com_m.z();  // where the crouch starts
  // Rolling the torso swings the estimated COM (about 0.26 m up) sideways by 0.26 sin(roll),
  // towards the landing place of the swing foot here, so it stays inside the support polygon
  // (the hull of both soles) and the tilt bound trips first, on the first cycle past 30 deg.
  EXPECT_EQ(engine.telemetry().phase.cause, EmergencyCause::TorsoTilt);
  EXPECT_GT(engine.telemetry().safety.torso_tilt_rad, c.machine.emergency.limits.max_torso_tilt_rad);
  EXPECT_LT(engine.telemetry().safety.torso_tilt_rad, c.machine.emergency.limits.max_torso_tilt_rad + 3.0 * kCycle_s + 0.01);
  const double tilt = 3.0 * kCycle_s * k;
  plant.set_attitude(tilt, 0.0);
  const int crouch_cycles = static_cast<int>(std::lround(c.machine.emergency.limits.crouch_time_s / kCycle_s));
  for (int i = 0; i < crouch_cycles + 2; ++i) plant.step(engine);
  const WalkTelemetry& t = engine.telemetry();
  EXPECT_EQ(t.phase.state, WalkState::Emergency);  // still tilted: not settled
  EXPECT_NEAR(t.reference.other_foot.z_m, 0.0, 1e-12);  // the other foot is down
  EXPECT_NEAR(t.reference.plan_p_com_m.z(), height_before - c.machine.emergency.crouch_depth_m, 0.01);
  EXPECT_NEAR(t.reference.plan_p_com_m.x(), 0.5 * t.reference.other_foot.x_m, 1e-9);  // COM between the feet
  EXPECT_NEAR(t.reference.plan_p_com_m.y(), 0.5 * t.reference.other_foot.y_m, 1e-9);
  EXPECT_FALSE(t.control.active);
  // Back upright: settled for settle_time_s -> Idle; the walk request still stands -> Initialize.
  plant.set_attitude(0.0, 0.0);
  bool idle = false;
  for (int i = 0; i < 200 && !idle; ++i) {
    plant.step(engine);
    idle = engine.telemetry().phase.state == WalkState::Idle;
  }
  EXPECT_TRUE(idle);
  plant.step(engine);
  EXPECT_EQ(engine.telemetry().phase.state, WalkState::Initialize);
  // The walk after the Emergency first steps in place twice (zero command), then its smoothed
  // command rises from zero, not from the 0.04 m it fell at.
  EXPECT_EQ(engine.telemetry().command.step_length_m, 0.0);
  int steps = 0, ramp_cycles = 0;
  for (int i = 0; i < 200 && steps < 3; ++i) {
    plant.step(engine);
    const WalkTelemetry& w = engine.telemetry();
    if (w.phase.entered && w.phase.state == WalkState::SingleSupport) ++steps;
    if (steps < 2) {
      EXPECT_EQ(w.command.step_length_m, 0.0) << "step " << steps;
    }
    if (steps == 2) ++ramp_cycles;  // from the second step on, the lag runs from zero
  }
  ASSERT_EQ(steps, 3);
  // The two steps in place left the feet side by side, the nominal distance apart.
  const PlanFoot& o = engine.telemetry().reference.other_foot;
  EXPECT_NEAR(o.x_m, 0.0, 1e-9);
  EXPECT_NEAR(std::abs(o.y_m), c.walk.planners.footsteps.nominal_foot_distance_m, 1e-9);
  EXPECT_NEAR(o.yaw_rad, 0.0, 1e-9);
  // The third step plans with the lag's output after the second step's cycles.
  const double tau = c.machine.command_time_constant_s;
  EXPECT_NEAR(engine.telemetry().command.step_length_m, 0.04 * (1.0 - std::exp(-ramp_cycles * kCycle_s / tau)),
              1e-12);
}

TEST(WalkEngine, EmergencyCrouchesNoDeeperThanTheLegsReach) {
  // A crouch of 0.1 m from the walk's COM height folds the legs past their joint limits.
  WalkEngineConfig c = test_config();
  c.machine.emergency.crouch_depth_m = 0.1;
  KinematicPlant plant(nao());
  WalkEngine engine(nao(), c);
  roll_into_emergency(engine, plant, 3.0);
  ASSERT_EQ(engine.telemetry().phase.state, WalkState::Emergency);
  const double height_before = engine.telemetry().reference.plan_p_com_m.z();  // where the crouch starts
  plant.set_attitude(0.0, 0.0);
  const std::uint64_t clamped_before = engine.telemetry().ik_clamped;
  double lowest = height_before;
  for (int i = 0; i < 100; ++i) {
    plant.step(engine);
    lowest = std::min(lowest, engine.telemetry().reference.plan_p_com_m.z());
  }
  // The crouch went down until the IK clamped, then came back up to where the legs reach it.
  EXPECT_GT(engine.telemetry().ik_clamped, clamped_before);
  EXPECT_LT(lowest, height_before - 0.02);
  EXPECT_GT(lowest, height_before - c.machine.emergency.crouch_depth_m + 0.01);
  EXPECT_TRUE(engine.telemetry().targets.ik_exact);
  // Upright and still over a reachable crouch: settled, back to Idle, then a new Initialize.
  EXPECT_NE(engine.telemetry().phase.state, WalkState::Emergency);
}

TEST(WalkEngine, ZeroPolicyFileChangesNothing) {
  const WalkEngineConfig c = test_config();
  KinematicPlant plant_a(nao()), plant_b(nao());
  WalkEngine a(nao(), c);
  WalkEngine b(nao(), c, policy::ResidualPolicy::from_file(strider::testing::source_dir() / "params/policy/zero.policy"));
  a.set_command({0.04, 0.02, 0.1}, true);
  b.set_command({0.04, 0.02, 0.1}, true);
  for (int k = 0; k < 80; ++k) {
    const protocol::EffectorCommand& ca = plant_a.command(a);
    const protocol::EffectorCommand& cb = plant_b.command(b);
    ASSERT_EQ(ca.hinge_speed_rad_s, cb.hinge_speed_rad_s) << "cycle " << k;
    plant_a.apply(ca);
    plant_b.apply(cb);
  }
}

TEST(WalkEngine, StopEndsInIdleAndEveryJointIsCommanded) {
  KinematicPlant plant(nao());
  WalkEngine engine(nao(), test_config());
  engine.set_command({0.03, 0.0, 0.0}, true);
  for (int k = 0; k < 50; ++k) plant.step(engine);
  engine.set_command({}, false);
  for (int k = 0; k < 20; ++k) plant.step(engine);
  EXPECT_EQ(engine.telemetry().phase.state, WalkState::Idle);
  const protocol::EffectorCommand& cmd = plant.command(engine);
  for (std::size_t j = 0; j < nao().joint_count(); ++j) EXPECT_TRUE(cmd.send_hinge[j]) << names(joint_at(j)).label;
}

// A stop asked at full speed: the walk steps on while the smoothed step is above 15 % of the
// largest (the lag's closed form says for how many cycles), then stands.
TEST(WalkEngine, AStopAtFullSpeedStepsOnUntilTheStepIsShort) {
  KinematicPlant plant(nao());
  WalkEngineConfig c = test_config();
  c.machine.command_time_constant_s = 0.3;  // the shipped lag: a few steps from full speed to 15 %
  WalkEngine engine(nao(), c);
  const double full = c.walk.planners.footsteps.max_step_length_m;
  engine.set_command({full, 0.0, 0.0}, true);
  for (int k = 0; k < 60; ++k) plant.step(engine);
  const double x0 = engine.telemetry().command.step_length_m;
  ASSERT_GT(x0, 0.9 * full);
  const double tau = c.machine.command_time_constant_s;
  const int short_after = static_cast<int>(std::ceil(tau * std::log(x0 / (0.15 * full)) / kCycle_s));
  engine.set_command({}, false);
  int idle_at = -1, steps_after_stop = 0;
  for (int k = 1; k <= 80 && idle_at < 0; ++k) {
    plant.step(engine);
    const WalkTelemetry& t = engine.telemetry();
    if (t.phase.entered && t.phase.state == WalkState::SingleSupport) ++steps_after_stop;
    if (t.phase.state == WalkState::Idle) idle_at = k;
  }
  ASSERT_GT(idle_at, 0) << "never stood";
  EXPECT_GE(idle_at, short_after);
  EXPECT_GE(steps_after_stop, 2);
  EXPECT_LE(std::abs(engine.telemetry().command.step_length_m), 0.15 * full);
}

TEST(WalkEngine, RejectsBadServoGainAndComHeightOutsideThePolicyBounds) {
  WalkEngineConfig c = test_config();
  c.machine.servo.gain_per_s = 0.0;
  EXPECT_THROW(WalkEngine(nao(), c), std::invalid_argument);
  c = test_config();
  c.machine.max_com_height_m = c.walk.planners.com_height_m - 0.01;
  EXPECT_THROW(WalkEngine(nao(), c), std::invalid_argument);
}

TEST(WalkEngine, ShippedParameterFilesLoad) {
  const WalkEngineConfig c = load_walk_engine_config(strider::testing::source_dir() / "params");
  KinematicPlant plant(nao());
  WalkEngine engine(nao(), c);
  engine.set_command({0.02, 0.0, 0.0}, true);
  for (int k = 0; k < 30; ++k) plant.step(engine);
  EXPECT_EQ(engine.telemetry().ticks, 30u);
}

// The estimate reads the perception as the estimation stage does: a joint the message lacks,
// or one that is not a number, counts as 0 for the kinematics, so the estimate stays finite.
TEST(WalkEngine, AnAbsentOrNonFiniteJointLeavesTheEstimateFinite) {
  KinematicPlant plant(nao());
  WalkEngine engine(nao(), load_walk_engine_config(strider::testing::source_dir() / "params"));
  for (int k = 0; k < 10; ++k) plant.step(engine);
  protocol::Perception p = plant.perception();
  p.joint_angle_rad[index(JointId::LKnee)] = std::numeric_limits<double>::quiet_NaN();
  p.joint_present[index(JointId::RAnklePitch)] = false;
  p.joint_angle_rad[index(JointId::RAnklePitch)] = std::numeric_limits<double>::infinity();
  (void)engine.tick(p);
  const estimation::EstimatedState& e = engine.telemetry().estimate;
  EXPECT_TRUE(e.support_p_com_m.allFinite());
  EXPECT_TRUE(e.torso_p_com_m.allFinite());
  EXPECT_TRUE(std::isfinite(engine.telemetry().heading.heading_rad));
}

}  // namespace
}  // namespace strider::walk
