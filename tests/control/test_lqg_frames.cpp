// change_frame: the two axis controllers' memory follows a change of the horizontal frame. The
// reference is the same pair of controllers run in the new frame from the start: the LQG is
// linear, translation invariant and the same on both axes, so after the change the two pairs
// must agree exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "../planning/model_fixtures.hpp"
#include "strider/control/lqg.hpp"

namespace strider::control {
namespace {

using planning::DynamicsModelKind;

struct Pair {
  StateVector x, y;
};

// A horizontal point/vector pair of axis state vectors in a frame rotated by yaw with origin o.
Pair to_frame(const Pair& p, double yaw, double ox, double oy, bool first_is_position) {
  Pair out = p;
  const double c = std::cos(yaw), s = std::sin(yaw);
  for (Eigen::Index i = 0; i < p.x.size(); ++i) {
    double vx = p.x(i), vy = p.y(i);
    if (i == 0 && first_is_position) {
      vx -= ox;
      vy -= oy;
    }
    out.x(i) = c * vx + s * vy;
    out.y(i) = -s * vx + c * vy;
  }
  return out;
}

class LqgFrames : public ::testing::TestWithParam<DynamicsModelKind> {};

TEST_P(LqgFrames, ChangeFrameEqualsRunningInTheNewFrame) {
  const planning::DynamicsModel model(GetParam(), testing::nao_like_split(), testing::walk_com_motion());
  const int n = model.state_dim(), m = model.input_dim();
  const double yaw = 0.7, ox = 0.13, oy = -0.04;
  LqgController old_x(model, LqgParams{}), old_y(model, LqgParams{});
  LqgController new_x(model, LqgParams{}), new_y(model, LqgParams{});
  auto signal = [](int k, int axis, int i) {
    return 0.01 * std::sin(0.3 * k + 1.1 * i + 2.0 * axis) + 0.002 * (i + 1) * (axis ? -1 : 1);
  };
  auto vec = [&](int k, int axis, int dim) {
    StateVector v(dim);
    for (int i = 0; i < dim; ++i) v(i) = signal(k, axis, i);
    return v;
  };
  const Pair start{vec(0, 0, n), vec(0, 1, n)};
  const Pair start_new = to_frame(start, yaw, ox, oy, true);
  old_x.reset(start.x);
  old_y.reset(start.y);
  new_x.reset(start_new.x);
  new_y.reset(start_new.y);
  for (int k = 0; k < 40; ++k) {
    if (k == 17) {
      ASSERT_TRUE(change_frame(old_x, old_y, yaw, ox, oy));
    }
    const Pair meas{vec(k, 0, n), vec(k, 1, n)};
    const Pair ref{vec(k + 5, 0, n), vec(k + 5, 1, n)};
    Pair uref{InputVector(m), InputVector(m)};
    for (int i = 0; i < m; ++i) {
      uref.x(i) = 0.02 * std::cos(0.2 * k + i);
      uref.y(i) = -0.01 * std::sin(0.25 * k + i);
    }
    const Pair meas_n = to_frame(meas, yaw, ox, oy, true);
    const Pair ref_n = to_frame(ref, yaw, ox, oy, true);
    const Pair uref_n = to_frame(uref, yaw, ox, oy, true);  // u[0] is the ZMP: a position
    const bool changed = k >= 17;
    const double t = (k % 10) * kCycle_s;
    const LqgOutput ax = old_x.step({t, changed ? meas_n.x : meas.x, changed ? ref_n.x : ref.x, changed ? uref_n.x : uref.x});
    const LqgOutput ay = old_y.step({t, changed ? meas_n.y : meas.y, changed ? ref_n.y : ref.y, changed ? uref_n.y : uref.y});
    const LqgOutput bx = new_x.step({t, meas_n.x, ref_n.x, uref_n.x});
    const LqgOutput by = new_y.step({t, meas_n.y, ref_n.y, uref_n.y});
    if (changed) {
      EXPECT_LT((ax.target - bx.target).cwiseAbs().maxCoeff(), 1e-12) << k;
      EXPECT_LT((ay.target - by.target).cwiseAbs().maxCoeff(), 1e-12) << k;
      EXPECT_LT((ax.input - bx.input).cwiseAbs().maxCoeff(), 1e-12) << k;
      EXPECT_LT((ay.input - by.input).cwiseAbs().maxCoeff(), 1e-12) << k;
    } else {
      // Before the change, the old pair's target expressed in the new frame is the new pair's.
      const Pair t_old = to_frame(Pair{ax.target, ay.target}, yaw, ox, oy, true);
      EXPECT_LT((t_old.x - bx.target).cwiseAbs().maxCoeff(), 1e-12) << k;
    }
  }
}

TEST(LqgFrames, MismatchedControllersAreRefused) {
  const planning::DynamicsModel a(DynamicsModelKind::Lipm, testing::nao_like_split(), testing::walk_com_motion());
  const planning::DynamicsModel b(DynamicsModelKind::TwoMass, testing::nao_like_split(), testing::walk_com_motion());
  LqgController x(a, LqgParams{}), y(b, LqgParams{});
  const StateVector before = x.prediction();
  EXPECT_FALSE(change_frame(x, y, 0.3, 0.1, 0.0));
  EXPECT_EQ(x.prediction(), before);
}

INSTANTIATE_TEST_SUITE_P(AllModels, LqgFrames,
                         ::testing::Values(DynamicsModelKind::Lipm,
                                           DynamicsModelKind::LipmVerticalCom,
                                           DynamicsModelKind::TwoMass),
                         [](const auto& param_info) { return testing::kind_name(param_info.param); });

}  // namespace
}  // namespace strider::control
