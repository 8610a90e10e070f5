// The get-up fitness on the embedded world: the shipped front get-up scores its time to stand
// (seconds; a second get-up now and then), the same motion without its hip yaw-pitch swing never
// stands up (15-20).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "strider/learn/get_up_fitness.hpp"
#include "strider/robot/robot_model.hpp"
#include "strider_test_paths.hpp"

namespace strider::learn {
namespace {

TEST(GetUpFitness, TheShippedFrontGetUpStandsAndWithoutItsHipYawPitchItDoesNot) {
  const std::filesystem::path root = strider::testing::source_dir();
  register_get_up_fitnesses({.params_dir = root / "params",
                             .robot = robot::load_robot_model(root / "config/robots/nao.yaml", 0)});
  const FitnessEntry f = find_fitness("get-up-front");
  const std::vector<std::string> names{"getup_front.frames.2.joints_deg.LHipYawPitch",
                                       "getup_front.frames.3.joints_deg.LHipYawPitch"};
  double up_sum = 0.0;
  for (const std::uint64_t seed : {11u, 12u, 13u, 14u}) {
    const std::vector<double> shipped{-89.9, -63.1};  // as in params/motion/getup_front.yaml
    const std::vector<double> none{0.0, 0.0};
    const double up = f.evaluate({names, shipped, seed});
    const double down = f.evaluate({names, none, seed});
    EXPECT_LT(up, 10.0) << seed;  // up and standing (a failed trial scores 10 or more)
    EXPECT_GE(down, 14.0) << seed;
    up_sum += up;
  }
  EXPECT_LT(up_sum / 4.0, 5.0);
}

}  // namespace
}  // namespace strider::learn
