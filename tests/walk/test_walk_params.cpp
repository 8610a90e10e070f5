// The walk stage's parameter file: the shipped file loads, the defaults round-trip, a bad value
// names the file and key, and the values reach the state machine in SI units.
#include <gtest/gtest.h>

#include <cmath>

#include "strider/walk/walk_engine.hpp"
#include "strider/walk/walk_params.hpp"
#include "strider_test_paths.hpp"

namespace strider::walk {
namespace {

// A robot type's own walk file where the folder has one (params/: types 1-3), else walk.yaml.
TEST(WalkFiles, ATypeWalksItsOwnFileWhereThereIsOne) {
  const std::filesystem::path dir = strider::testing::source_dir() / "params";
  for (const int type : {1, 2, 3})
    EXPECT_EQ(walk_file_for_type(dir, type), dir / ("walk_type" + std::to_string(type) + ".yaml")) << type;
  for (const int type : {0, 4}) EXPECT_EQ(walk_file_for_type(dir, type), dir / "walk.yaml") << type;
  EXPECT_EQ(walk_file_for_type("/nonexistent", 2), std::filesystem::path("/nonexistent") / "walk.yaml");
}

TEST(WalkMachineParams, ShippedFileLoads) {
  const auto p = params::load<WalkMachineParams>(strider::testing::source_dir() / "params/walk_machine.yaml");
  EXPECT_GT(p.initialize_s, 0.0);
  EXPECT_LT(p.emergency.limits.settle_tilt_rad, p.emergency.limits.max_torso_tilt_rad);
  // The state machine accepts them.
  EXPECT_NO_THROW(WalkStateMachine(PhaseTimings{0.2, 0.0, p.initialize_s}, p.emergency.limits));
}

TEST(WalkMachineParams, DefaultsRoundTripAndDegreesBecomeRadians) {
  const std::string yaml = params::default_yaml<WalkMachineParams>();
  const auto p = params::load_string<WalkMachineParams>(yaml, "defaults");
  EXPECT_NEAR(p.emergency.limits.max_torso_tilt_rad, 30.0 * std::acos(-1.0) / 180.0, 1e-15);
  EXPECT_NEAR(p.emergency.limits.settle_rate_rad_s, 30.0 * std::acos(-1.0) / 180.0, 1e-15);
  EXPECT_EQ(p.command_time_constant_s, 0.3);
  EXPECT_EQ(p.policy_file, "");
}

TEST(WalkMachineParams, OutOfRangeNamesFileAndKey) {
  std::string yaml = params::default_yaml<WalkMachineParams>();
  const std::string key = "time_constant_s: 0.3";
  const auto at = yaml.find(key);
  ASSERT_NE(at, std::string::npos) << yaml;
  yaml.replace(at, key.size(), "time_constant_s: 9");
  try {
    (void)params::load_string<WalkMachineParams>(yaml, "walk_machine.yaml");
    FAIL();
  } catch (const params::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("walk_machine.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("walk_machine.command.time_constant_s"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace strider::walk
