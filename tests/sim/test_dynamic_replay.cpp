// The heart of the simulator's fidelity: the server's cycle-exact recordings replayed open-loop
// (../shared/simspark/reference/dynamic/README.md). Bounds over every cycle of a recording:
// torso position 2 mm, torso orientation 0.5 deg, joint angles 0.5 deg, the same feet in contact
// in at least 98 % of the cycles. The worst figures are printed.
#include <gtest/gtest.h>

#include "replay_runner.hpp"

namespace strider::sim::testing {
namespace {

struct Case {
  const char* name;
  int robot_type;
};

class DynamicReplay : public ::testing::TestWithParam<Case> {};

TEST_P(DynamicReplay, FollowsTheServer) {
  const Case c = GetParam();
  const Recording rec = load_recording(c.name, c.robot_type);
  const ReplayStats s = replay(rec);
  print(c.name, s);
  EXPECT_GT(s.rows, 500u);
  EXPECT_LE(s.worst_position_mm, 2.0) << "at t " << s.worst_position_t;
  EXPECT_LE(s.worst_orientation_deg, 0.5) << "at t " << s.worst_orientation_t;
  EXPECT_LE(s.worst_joint_deg, 0.5) << s.worst_joint << " at t " << s.worst_joint_t;
  EXPECT_GE(s.contact_agreement_pct(), 98.0);
}

INSTANTIATE_TEST_SUITE_P(Recordings, DynamicReplay,
                         ::testing::Values(Case{"squat_type0_k10", 0}, Case{"sway_type0_k10", 0},
                                           Case{"arms_type0_k10", 0}, Case{"step_gait_type0_k10", 0},
                                           Case{"squat_type4_k10", 4}, Case{"sway_type2_k10", 2}),
                         [](const ::testing::TestParamInfo<Case>& param) { return std::string(param.param.name); });

}  // namespace
}  // namespace strider::sim::testing
