// The common stage is mostly header-only (units, frames, joints); the parameter schema's
// implementation joins it here.
#include "strider/common/joints.hpp"
#include "strider/common/units.hpp"
#include "strider/common/frames.hpp"

namespace strider {
static_assert(mirror(JointId::LKnee) == JointId::RKnee);
static_assert(mirror(JointId::RElbowRoll) == JointId::LElbowRoll);
static_assert(mirror(JointId::HeadYaw) == JointId::HeadYaw);
static_assert(joint_from_perceptor("rlj7") == JointId::RToe);
}  // namespace strider
