#pragma once
// Shared set-up of the scenario tests: the NAO of config/robots/nao.yaml in the embedded world.
#include <memory>

#include "strider/motion/motion_stage.hpp"
#include "strider/robot/robot_model.hpp"
#include "strider/scenario/embedded_world.hpp"
#include "strider/scenario/scenario.hpp"
#include "strider/walk/walk_engine.hpp"
#include "strider_test_paths.hpp"

namespace strider::scenario::testing {

inline const robot::RobotModel& nao() {
  static const robot::RobotModel m =
      robot::load_robot_model(strider::testing::source_dir() / "config/robots/nao.yaml", 0);
  return m;
}

inline WorldFactory embedded() {
  return [](std::uint64_t seed) -> std::unique_ptr<ScenarioWorld> {
    return std::make_unique<EmbeddedWorld>(nao(), seed, false);
  };
}

inline RunOptions short_options(double time_scale) {
  RunOptions o;
  o.time_scale = time_scale;
  o.progress = false;
  // The hand-tuned walk: the scenario tests measure the scenarios on it (the default walk has
  // tests of its own).
  o.walk = walk::load_walk_engine_config(strider::testing::source_dir() / "params",
                                         strider::testing::source_dir() / "params/walk_hand_tuned.yaml");
  return o;
}

// The shipped default walk and the shipped motions (params/), loaded once.
struct Shipped {
  walk::WalkEngineConfig walk = walk::load_walk_engine_config(strider::testing::source_dir() / "params");
  motion::MotionLibrary motions =
      motion::load_motion_library(strider::testing::source_dir() / "params", nao(), walk::WalkEngine(nao(), walk).stance());
};
inline const Shipped& shipped() {
  static const Shipped s;
  return s;
}

}  // namespace strider::scenario::testing
