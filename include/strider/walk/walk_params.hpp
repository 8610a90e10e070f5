#pragma once
// The walk stage's own parameters (file params/walk_machine.yaml): the state machine's
// Initialize timer and emergency bounds, the command filter and the residual-policy file. The
// step and double-support times belong to the planners (params/walk.yaml) and reach the state
// machine as plain numbers (PhaseTimings).

#include <string>

#include "strider/common/params.hpp"
#include "strider/walk/state_machine.hpp"

namespace strider::walk {

struct EmergencyParams {
  EmergencyLimits limits;
  double crouch_depth_m = 0.03;  // how far the COM is lowered in Emergency
};

struct WalkMachineParams {
  double initialize_s = 0.4;
  EmergencyParams emergency;
  double command_time_constant_s = 0.3;
  std::string policy_file;  // empty: no policy, zero residuals; relative paths from the repo root
};

void declare_params(params::Block& root, WalkMachineParams& p);

}  // namespace strider::walk
