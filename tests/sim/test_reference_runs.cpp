// The four reference runs of ../shared/simspark/reference/*.csv (FACTS.md, "reference/"): type 0,
// PlayOn, after init's placement; every cycle every joint gets speed = k * (target - angle), the
// angle as the agent reads it (HJ, two decimals). The first row (t0) is the third perception
// after init, the bottom of the landing dip; the controller answers from that perception on. The outcome
// (stands / falls backwards) and the settled torso height must match the server's (1 mm).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "replay_runner.hpp"

namespace strider::sim::testing {
namespace {

struct RunResult {
  double final_z_m = 0.0;
  double final_up_z = 0.0;
  double final_forward_z = 0.0;  // z of the torso's forward axis: > 0 lying on its back
  double monitor_z_m = 0.0;      // z as the monitor's 0.005 update rule leaves it
  double first_z_m = 0.0;
};

// crouch_s: seconds of driving to the crouch before the target becomes zero.
RunResult run(double k, double crouch_s, double duration_s) {
  WorldOptions options;
  options.beam_noise = false;
  options.vision = false;
  World world(options);
  const RobotIndex r = world.add_robot(nao(0));
  world.step();
  world.step();  // the server's first perceptions, mid-air
  world.init_robot(r, protocol::TeamSide::Left, "Test", 1);
  world.set_play_mode(protocol::PlayMode::PlayOn);
  for (int i = 0; i < 3; ++i) world.step();  // the drop onto the feet: t0 is the third perception

  RunResult res;
  res.first_z_m = world.truth(r).body[0].world_p_m.z();
  res.monitor_z_m = res.first_z_m;
  const int cycles = static_cast<int>(std::lround((crouch_s + duration_s) / kCycle_s));
  for (int c = 0; c <= cycles; ++c) {
    const double t = c * kCycle_s - crouch_s;
    const auto& p = world.perception(r);
    protocol::EffectorCommand cmd;
    for (std::size_t j = 0; j < kJointCountNoToes; ++j) {
      const JointId id = joint_at(j);
      double target_deg = 0.0;
      if (t < 0.0) {
        if (id == JointId::LHipPitch || id == JointId::RHipPitch) target_deg = 30.0;
        if (id == JointId::LKnee || id == JointId::RKnee) target_deg = -60.0;
        if (id == JointId::LAnklePitch || id == JointId::RAnklePitch) target_deg = 30.0;
      }
      const double angle_deg = std::round(rad_to_deg(p.joint_angle_rad[j]) * 100.0) / 100.0;
      cmd.set_speed(id, k * deg_to_rad(target_deg - angle_deg));
    }
    world.set_command(r, cmd);
    world.step();
    const double z = world.truth(r).body[0].world_p_m.z();
    if (std::abs(z - res.monitor_z_m) > 0.005) res.monitor_z_m = z;
  }
  const auto& torso = world.truth(r).body[0];
  res.final_z_m = torso.world_p_m.z();
  res.final_up_z = torso.world_R_simspark(2, 2);
  res.final_forward_z = torso.world_R_simspark(2, 1);
  std::printf("k %.0f crouch %.1f s: first z %.5f, final z %.5f, up_z %.4f, forward_z %.4f, monitor z %.5f\n", k,
              crouch_s, res.first_z_m, res.final_z_m, res.final_up_z, res.final_forward_z, res.monitor_z_m);
  return res;
}

double last_z(const char* file) {
  Csv csv(strider::testing::simspark_dir() / "reference" / file);
  return csv.at(csv.size() - 1, "torso_z");
}
double first_z(const char* file) {
  Csv csv(strider::testing::simspark_dir() / "reference" / file);
  return csv.at(0, "torso_z");
}

TEST(ReferenceRuns, StandK20SyncSettlesAtTheServersHeight) {
  const RunResult r = run(20.0, 0.0, 10.0);
  EXPECT_NEAR(r.first_z_m, first_z("stand_k20_sync_plain_exact.csv"), 1e-3);
  EXPECT_GT(r.final_up_z, 0.999);
  EXPECT_NEAR(r.final_z_m, last_z("stand_k20_sync_plain_exact.csv"), 1e-3);
}

TEST(ReferenceRuns, StandK20RealtimeAsTheMonitorShowsIt) {
  // In real time the recorded pose comes from monitor updates (a matrix is resent only when an
  // element changed by more than 0.005), so the last height the monitor showed is compared.
  const RunResult r = run(20.0, 0.0, 10.0);
  EXPECT_GT(r.final_up_z, 0.999);
  EXPECT_NEAR(r.monitor_z_m, last_z("stand_k20_realtime.csv"), 1e-3);
}

TEST(ReferenceRuns, CrouchThenZeroK20HopsAndFallsBackwards) {
  const RunResult r = run(20.0, 1.5, 10.0);
  EXPECT_LT(r.final_up_z, 0.3);       // lying
  EXPECT_GT(r.final_forward_z, 0.7);  // on its back: the chest faces up
  EXPECT_NEAR(r.final_z_m, last_z("stand_k20_sync_crouch_then_zero_exact.csv"), 1e-3);
}

TEST(ReferenceRuns, CrouchThenZeroK5StandsUp) {
  const RunResult r = run(5.0, 1.5, 10.0);
  EXPECT_GT(r.final_up_z, 0.999);
  EXPECT_NEAR(r.final_z_m, last_z("stand_k5_sync_crouch_then_zero_exact.csv"), 1e-3);
}

}  // namespace
}  // namespace strider::sim::testing
