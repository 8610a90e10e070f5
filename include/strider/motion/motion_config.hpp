#pragma once
// The motion stage's tuning, file params/motion/motion.yaml: fall detection, when a get-up
// starts and ends, and the head's scan and ball tracking. The motions themselves are the
// keyframe files beside it (keyframes.hpp).

#include <filesystem>

#include "strider/common/params.hpp"
#include "strider/motion/head_control.hpp"
#include "strider/motion/motion_stage.hpp"

namespace strider::motion {

struct MotionConfig {
  MotionParams stage;
  HeadParams head;
};

void declare_params(params::Block& root, MotionConfig& c);

// params_dir/motion/motion.yaml; params::Error names a bad file, key or value.
MotionConfig load_motion_config(const std::filesystem::path& params_dir);

}  // namespace strider::motion
