// The simulator's cycle allocates nothing once warm (STYLE.md, "Model apart from data"): this
// binary counts every operator new while a moving robot is stepped, sensed (vision included)
// and its wire text written.
#include <gtest/gtest.h>

#include <new>

#include "allocation_counter.hpp"
#include "replay_runner.hpp"

namespace strider::sim::testing {
namespace {

TEST(NoAllocation, SteppingAMovingRobotAllocatesNothing) {
  World w;
  const RobotIndex r = w.add_robot(nao(0));
  w.init_robot(r, protocol::TeamSide::Left, "A", 1);
  w.reset_zero_pose(r, Eigen::Vector3d(-5.0, 0.0, 0.4), 0.0);
  w.set_play_mode(protocol::PlayMode::PlayOn);
  protocol::EffectorCommand cmd;
  auto cycle = [&](int c) {
    const double s = std::sin(0.1 * c);
    for (std::size_t j = 0; j < kJointCountNoToes; ++j) cmd.set_speed(joint_at(j), 0.5 * s);
    cmd.say = protocol::SayText::make("HI");
    w.set_command(r, cmd);
    w.step();
    (void)w.perception_text(r);
    (void)w.truth(r);
  };
  for (int c = 0; c < 10; ++c) cycle(c);  // warm-up
  const strider::testing::AllocationCounter counter;
  for (int c = 10; c < 110; ++c) cycle(c);
  EXPECT_EQ(counter.count(), 0u);
  // The counter counts (the test would be blind otherwise).
  const strider::testing::AllocationCounter probe;
  void* p = ::operator new(sizeof(int));  // a call, not a new-expression: never elided
  ::operator delete(p);
  EXPECT_EQ(probe.count(), 1u);
}

}  // namespace
}  // namespace strider::sim::testing
