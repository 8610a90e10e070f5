// Kinematics and the estimator against the embedded simulator's ground truth (strider::sim):
//  - whole-body COM from FK (robot/kinematics.hpp at the simulator's exact hinge angles, placed
//    by the simulator's torso pose) against the mass-weighted positions of the simulated bodies,
//    in five postures (standing, crouched, one leg lifted, arms up, leaning), to 1 mm once held
//    (to 2 mm while moving into them);
//  - the estimator fed the simulator's wire perceptions (two decimals, through the protocol
//    decoder, as an agent gets them) against the truth: standing, swaying and the stepping
//    pattern (the recorded command files replayed open loop): attitude error < 1 deg, COM
//    position relative to the support foot < 5 mm.
#include <gtest/gtest.h>

#include "strider/common/units.hpp"
#include "strider/estimation/state_estimator.hpp"
#include "strider/protocol/perception_decoder.hpp"
#include "strider/robot/kinematics.hpp"
#include "strider/robot/robot_model.hpp"
#include "strider/sim/world.hpp"
#include "strider_test_paths.hpp"

#include <Eigen/Geometry>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace strider::estimation {
namespace {

using robot::BodyId;

robot::RobotModel nao(int type) {
  return robot::load_robot_model(strider::testing::source_dir() / "config/robots/nao.yaml", type);
}

// The truth: mass-weighted body centres (the simulator's bodies, the model's masses).
Eigen::Vector3d truth_com(const robot::RobotModel& model, const sim::RobotTruth& truth) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (const robot::Body& b : model.bodies) {
    sum += b.mass_kg * truth.body[robot::index(b.id)].world_p_m;
    mass += b.mass_kg;
  }
  return sum / mass;
}

Eigen::Vector3d truth_com_velocity(const robot::RobotModel& model, const sim::RobotTruth& truth) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (const robot::Body& b : model.bodies) {
    sum += b.mass_kg * truth.body[robot::index(b.id)].world_v_m_s;
    mass += b.mass_kg;
  }
  return sum / mass;
}

// P control of every joint towards target_deg (speed = k (target - angle)), as the recordings do.
protocol::EffectorCommand servo(const protocol::Perception& p, const JointArray<double>& target_deg,
                                std::size_t joint_count, double k_per_s) {
  protocol::EffectorCommand c;
  for (std::size_t j = 0; j < joint_count; ++j)
    c.set_speed(joint_at(j), k_per_s * (deg_to_rad(target_deg[j]) - p.joint_angle_rad[j]));
  return c;
}

struct Posture {
  const char* name;
  std::vector<std::pair<JointId, double>> target_deg;
};

TEST(ComVsSim, WholeBodyComFromFkMatchesTheSimulatedBodiesInFivePostures) {
  const std::vector<Posture> postures{
      {"standing", {}},
      {"crouched", {{JointId::LHipPitch, 40}, {JointId::LKnee, -80}, {JointId::LAnklePitch, 40},
                    {JointId::RHipPitch, 40}, {JointId::RKnee, -80}, {JointId::RAnklePitch, 40}}},
      {"left leg lifted", {{JointId::LHipPitch, 50}, {JointId::LKnee, -90}, {JointId::LAnklePitch, 30},
                           {JointId::RHipRoll, 8}, {JointId::RAnkleRoll, -8}}},
      {"arms up", {{JointId::LShoulderPitch, 110}, {JointId::RShoulderPitch, 110},
                   {JointId::LShoulderRoll, 20}, {JointId::RShoulderRoll, -20}, {JointId::LElbowRoll, -60},
                   {JointId::RElbowRoll, 60}}},
      {"leaning", {{JointId::LHipPitch, 30}, {JointId::RHipPitch, 30}, {JointId::LHipRoll, 10},
                   {JointId::RHipRoll, 10}, {JointId::LHipYawPitch, -20}, {JointId::RHipYawPitch, -20},
                   {JointId::HeadYaw, 40}, {JointId::HeadPitch, -30}}},
  };
  for (const int type : {0, 4}) {
    const robot::RobotModel model = nao(type);
    const robot::KinematicModel kin = robot::make_kinematic_model(model);
    robot::FkResult fk;
    for (const Posture& posture : postures) {
      sim::World world(sim::WorldOptions{.beam_noise = false, .vision_noise = false, .vision = false});
      const sim::RobotIndex r = world.add_robot(model);
      world.reset_zero_pose(r, Eigen::Vector3d(0, 0, 0.40), 0.0);
      JointArray<double> target{};
      target.fill(0.0);
      for (const auto& [j, deg] : posture.target_deg) target[index(j)] = deg;
      double worst_m = 0.0, worst_sim_com_m = 0.0, final_error_m = 0.0;
      for (int k = 0; k < 100; ++k) {
        world.set_command(r, servo(world.perception(r), target, model.joint_count(), 8.0));
        world.step();
        const sim::RobotTruth& truth = world.truth(r);
        robot::forward_kinematics(kin, truth.joint_angle_rad, fk);
        const auto& torso = truth.body[robot::index(BodyId::Torso)];
        const Eigen::Vector3d fk_com = torso.world_p_m + torso.world_R_body * fk.torso_p_com_m;
        final_error_m = (fk_com - truth_com(model, truth)).norm();
        worst_m = std::max(worst_m, final_error_m);
        worst_sim_com_m = std::max(worst_sim_com_m, (truth.world_p_com_m - truth_com(model, truth)).norm());
      }
      // The posture was reached (within 2 deg on the targeted joints).
      for (const auto& [j, deg] : posture.target_deg)
        EXPECT_NEAR(rad_to_deg(world.truth(r).joint_angle_rad[index(j)]), deg, 2.0) << posture.name << " " << names(j).label;
      std::printf("type %d %-16s COM from FK vs simulated bodies: final %.4f mm, worst over the motion %.4f mm\n", type,
                  posture.name, 1e3 * final_error_m, 1e3 * worst_m);
      // The held posture to 1 mm; while the joints move at up to 4 rad/s, ODE's joint constraint
      // error (it separates the bodies at the hinges slightly) adds below a millimetre.
      EXPECT_LT(final_error_m, 1e-3) << posture.name;
      EXPECT_LT(worst_m, 2e-3) << posture.name;
      EXPECT_LT(worst_sim_com_m, 1e-9) << posture.name;  // the World's own COM is the same weighting
    }
  }
}

// ---- The estimator against the simulator --------------------------------------------------

std::vector<std::string> read_commands(const std::string& name) {
  std::ifstream in(strider::testing::simspark_dir() / "reference/dynamic" / (name + ".commands.txt"));
  EXPECT_TRUE(in) << name;
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) out.push_back(line.substr(line.find('\t') + 1));
  return out;
}

struct Errors {
  double tilt_deg = 0.0;
  double rotation_deg = 0.0;  // yaw aligned once, at the start
  double com_m = 0.0;
  double com_rms_m = 0.0;
  double velocity_m_s = 0.0;
  int cycles = 0;
  int support_switches = 0;
};

// Runs the estimator on the World's wire perceptions; the commands are one string per cycle
// (empty: none). Starts from the replay state of the recordings' README.
Errors run(const robot::RobotModel& model, const std::vector<std::string>& commands, std::size_t skip) {
  sim::World world(sim::WorldOptions{.beam_noise = false, .vision_noise = false, .vision = false});
  const sim::RobotIndex r = world.add_robot(model);
  world.init_robot(r, protocol::TeamSide::Left, "Test", 1);
  world.step();
  world.set_play_mode(protocol::PlayMode::PlayOn);
  world.reset_zero_pose(r, Eigen::Vector3d(-5.0, 0.0, 0.40), 0.0);
  world.set_game_time(1.00);
  world.set_cycle(50);

  const robot::KinematicModel kin = robot::make_kinematic_model(model);
  robot::FkResult fk;
  const EstimatorParams params = params::defaults<EstimatorParams>();
  EstimatorWorkspace ws;
  protocol::PerceptionDecoder decoder;
  protocol::Perception perception;
  Errors e;
  double yaw_offset = 0.0;
  bool aligned = false;
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < commands.size(); ++i) {
    if (!commands[i].empty()) world.set_command_text(r, commands[i]);
    world.step();
    EXPECT_FALSE(decoder.decode(world.perception_text(r), perception));
    const EstimatedState out = step(make_estimator_input(kin, perception, fk), params, ws);
    const sim::RobotTruth& truth = world.truth(r);
    const auto& torso = truth.body[robot::index(BodyId::Torso)];
    if (!out.attitude_initialised || i < skip) continue;  // the drop onto the feet at the start
    if (!aligned) {
      const Eigen::Matrix3d d = torso.world_R_body * out.world_R_torso.transpose();
      yaw_offset = std::atan2(d(1, 0), d(0, 0));
      aligned = true;
    }
    ++e.cycles;
    e.support_switches += out.support_switched ? 1 : 0;
    e.tilt_deg = std::max(e.tilt_deg, rad_to_deg(tilt_error_rad(out.world_R_torso, torso.world_R_body)));
    const Eigen::Matrix3d aligned_R = Eigen::AngleAxisd(yaw_offset, Eigen::Vector3d::UnitZ()) * out.world_R_torso;
    e.rotation_deg = std::max(e.rotation_deg, rad_to_deg(Eigen::AngleAxisd(aligned_R.transpose() * torso.world_R_body).angle()));

    // The truth in the documented support frame of the estimator's support foot.
    const BodyId foot = out.support_side == Side::Left ? BodyId::LFoot : BodyId::RFoot;
    const auto& fb = truth.body[robot::index(foot)];
    const Eigen::Vector3d world_p_sole = fb.world_p_m + fb.world_R_body * model.foot(out.support_side).foot_p_sole_m;
    const Eigen::Matrix3d support_R_world =
        Eigen::AngleAxisd(-std::atan2(fb.world_R_body(1, 0), fb.world_R_body(0, 0)), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d support_p_com = support_R_world * (truth_com(model, truth) - world_p_sole);
    const double err = (out.support_p_com_m - support_p_com).norm();
    e.com_m = std::max(e.com_m, err);
    sum_sq += err * err;
    // The sole itself moves little; the COM velocity relative to it is the world's.
    const Eigen::Vector3d support_v_com = support_R_world * (truth_com_velocity(model, truth) - fb.world_v_m_s);
    e.velocity_m_s = std::max(e.velocity_m_s, (out.support_v_com_m_s - support_v_com).norm());
  }
  e.com_rms_m = e.cycles ? std::sqrt(sum_sq / e.cycles) : 0.0;
  return e;
}

void report(const char* what, const Errors& e) {
  std::printf("%s: %d cycles, tilt error max %.4f deg, rotation error max %.4f deg, COM relative to the support "
              "foot: max %.3f mm (rms %.3f mm), COM velocity error max %.1f mm/s, %d support switches\n",
              what, e.cycles, e.tilt_deg, e.rotation_deg, 1e3 * e.com_m, 1e3 * e.com_rms_m, 1e3 * e.velocity_m_s,
              e.support_switches);
}

TEST(EstimatorVsSim, Standing) {
  const std::vector<std::string> idle(500, std::string{});
  const Errors e = run(nao(0), idle, 25);
  report("standing (type 0, 10 s)", e);
  EXPECT_GT(e.cycles, 400);
  EXPECT_LT(e.tilt_deg, 1.0);
  EXPECT_LT(e.rotation_deg, 1.0);
  EXPECT_LT(e.com_m, 0.005);
}

TEST(EstimatorVsSim, RockedByItsJoints) {
  for (const auto& [name, type] : std::vector<std::pair<std::string, int>>{
           {"sway_type0_k10", 0}, {"step_gait_type0_k10", 0}, {"squat_type4_k10", 4}, {"arms_type0_k10", 0}}) {
    const Errors e = run(nao(type), read_commands(name), 25);
    report(name.c_str(), e);
    EXPECT_GT(e.cycles, 500) << name;
    EXPECT_LT(e.tilt_deg, 1.0) << name;
    EXPECT_LT(e.rotation_deg, 1.0) << name;
    EXPECT_LT(e.com_m, 0.005) << name;
  }
}

}  // namespace
}  // namespace strider::estimation
