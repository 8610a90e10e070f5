// What the fast option (dWorldQuickStep) costs in fidelity, measured on the server recordings,
// and its failure contract: an ODE internal error surfaces as SimulationError (the process does
// not abort). On this model the iterative solver does not let the robot stand at all.
#include <gtest/gtest.h>

#include <cstdio>

#include "replay_runner.hpp"

namespace strider::sim::testing {
namespace {

TEST(FastSolver, ReportsItsFidelityAndFailsCleanly) {
  for (int iterations : {20, 100}) {
    WorldOptions o;
    o.fast = true;
    o.quickstep_iterations = iterations;
    bool threw = false;
    ReplayStats s;
    try {
      s = replay(load_recording("squat_type0_k10", 0), o);
    } catch (const SimulationError& e) {
      threw = true;
      std::printf("fast, %d iterations: SimulationError (%s)\n", iterations, e.what());
    }
    if (!threw) print("fast squat_type0_k10", s);
    // The measured cost: far outside the exact solver's bounds (which the exact replay meets).
    EXPECT_TRUE(threw || s.worst_position_mm > 2.0) << "the fast solver now follows the server: update the docs";
  }
}

}  // namespace
}  // namespace strider::sim::testing
