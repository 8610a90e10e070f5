// The per-cycle calls of the planning and control stages do not touch the heap: every global
// operator new is counted (tests/support/allocation_counter), and Eigen's own malloc guard
// (EIGEN_RUNTIME_NO_MALLOC, active with assertions) is armed around the calls; this binary
// compiles the planning and control sources itself with that guard defined.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Core>

#include "allocation_counter.hpp"
#include "../planning/model_fixtures.hpp"
#include "strider/control/lqg.hpp"
#include "strider/planning/footstep_planner.hpp"
#include "strider/planning/hip_planner.hpp"
#include "strider/planning/sinusoid_planner.hpp"
#include "strider/planning/swing_planner.hpp"
#include "strider/planning/zmp_planner.hpp"

namespace strider::testing {
namespace {

using planning::DynamicsModelKind;

TEST(CycleAllocation, TheCounterSeesAnAllocation) {
  const AllocationCounter counter;
  int* volatile p = new int(3);  // volatile: the allocation cannot be elided
  EXPECT_EQ(counter.count(), 1u);
  delete p;
}

#ifndef NDEBUG
TEST(CycleAllocationDeathTest, EigenGuardCatchesAHeapMatrix) {
  EXPECT_DEATH(
      {
        Eigen::internal::set_is_malloc_allowed(false);
        Eigen::MatrixXd m(8, 8);
        m.setZero();
      },
      "");
}
#endif

planning::FeetState initial_feet_for_test() {
  planning::FeetState s;
  s.left = planning::FootState{{0.0, 0.05, 0.0}, planning::FootRole::Swing};
  s.right = planning::FootState{{0.0, -0.05, 0.0}, planning::FootRole::Support};
  return s;
}

class CycleAllocation : public ::testing::TestWithParam<DynamicsModelKind> {};

TEST_P(CycleAllocation, PlannersAndLqgDoNotAllocate) {
  using namespace planning;
  const VerticalComMotion com = walk_com_motion();
  const DynamicsModel model(GetParam(), nao_like_split(), com);
  const HipModel hm = hip_model(model);
  control::LqgController lqg(model, control::LqgParams{});  // start-up: allocates
  SinusoidParams sp;
  sp.com = com;
  sp.torso_lean_x_rad = Sinusoid{0.1, 0.02, kPi / 2, 1};
  const FootstepParams fp;
  const ZmpParams zp{com.step_period_s, 0.0};
  const SwingParams swp{com.step_period_s, 0.03};
  FeetState feet = initial_feet_for_test();
  control::LqgInput in;
  in.measured = StateVector::Zero(model.state_dim());
  double sink = 0.0;

  const AllocationCounter counter;
  Eigen::internal::set_is_malloc_allowed(false);
  for (int step = 0; step < 20; ++step) {
    const FootstepOutput fs = plan_footstep(FootstepInput{feet, WalkCommand{0.04, 0.01, 0.05}}, fp);
    for (int k = 0; k < 10; ++k) {
      const double t = k * kCycle_s;
      const Point2 z = plan_zmp(ZmpInput{t, {fs.support.x_m, fs.support.y_m}, {fs.target.x_m, fs.target.y_m}}, zp);
      const SinusoidOutput so = plan_sinusoids(SinusoidInput{t, feet.swing_side(), 0.001}, sp);
      const SwingOutput sw = plan_swing(SwingInput{t, feet.foot(feet.swing_side()).pose, fs.target, 0.0, 0.0}, swp);
      const HipAxisOutput h = plan_hip_axis(
          HipAxisInput{t, 0.0, fs.support.x_m, fs.target.x_m, z.x_m, sp.torso_lean_x_rad, feet.swing_side()}, hm);
      in.t_s = t;
      in.reference = h.reference;
      in.reference_input = h.reference_input;
      in.measured = h.reference;
      in.measured(0) += 0.001;
      const control::LqgOutput out = lqg.step(in);
      sink += out.target(0) + so.com_height_m.value + sw.z_m;
    }
    feet = fs.next;
  }
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(counter.count(), 0u) << kind_name(GetParam());
  EXPECT_TRUE(std::isfinite(sink));
}

INSTANTIATE_TEST_SUITE_P(AllModels, CycleAllocation,
                         ::testing::Values(DynamicsModelKind::Lipm,
                                           DynamicsModelKind::LipmVerticalCom,
                                           DynamicsModelKind::TwoMass),
                         [](const auto& param_info) { return kind_name(param_info.param); });

}  // namespace
}  // namespace strider::testing
