#pragma once
// params/walk.yaml: the planners' block `walk` (planning/walk_params.hpp) and the LQG's weights
// and noise covariances `walk.lqg` (one set for both axes: the sagittal and frontal planes obey
// the same equations). Load with params::load<control::WalkParams>(file); the paper's tuned set
// ships as params/walk_paper_best.yaml.

#include "strider/common/params.hpp"
#include "strider/control/lqg.hpp"
#include "strider/planning/walk_params.hpp"

namespace strider::control {

struct WalkParams {
  planning::WalkPlannerParams planners;
  LqgParams lqg;
  // Whether the LQG corrects the planned COM and torso lean (false: the references go to IK as
  // planned, open loop). A property of the tuned walk: a walk tuned without the corrections is
  // not the same walk with them.
  bool lqg_enabled = true;
};

// Declares the LQG keys inside an already opened block (`walk.lqg`).
void declare_block(params::Block& lqg, LqgParams& p);
void declare_params(params::Block& root, WalkParams& p);

}  // namespace strider::control
