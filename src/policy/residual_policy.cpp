#include "strider/policy/residual_policy.hpp"

#include <algorithm>
#include <string>

#include "strider/policy/policy_file.hpp"

namespace strider::policy {

void build_observation(const PolicyInput& in, Observation& obs) {
  obs[static_cast<Eigen::Index>(observation_index(ObservationBlock::TurnRate, 0))] = in.turn_rate_rad_s;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    obs[static_cast<Eigen::Index>(observation_index(ObservationBlock::Gyro, i))] = in.torso_gyro_rad_s[k];
    obs[static_cast<Eigen::Index>(observation_index(ObservationBlock::Accelerometer, i))] = in.torso_accel_m_s2[k];
  }
  for (std::size_t i = 0; i < kObservedJointCount; ++i) {
    const std::size_t j = index(kObservedJoints[i]);
    obs[static_cast<Eigen::Index>(observation_index(ObservationBlock::JointAngle, i))] = in.joint_angle_rad[j];
    obs[static_cast<Eigen::Index>(observation_index(ObservationBlock::JointSpeed, i))] = in.joint_speed_rad_s[j];
    obs[static_cast<Eigen::Index>(observation_index(ObservationBlock::JointTarget, i))] = in.joint_target_rad[j];
  }
}

ResidualPolicy::ResidualPolicy(Mlp network) {
  if (network.input_size() != kObservationSize || network.output_size() != kActionSize)
    throw PolicyFileError(PolicyFileErrorKind::IncompatibleShape,
                          "residual policy network maps " + std::to_string(network.input_size()) + " inputs to " +
                              std::to_string(network.output_size()) + " outputs, expected " +
                              std::to_string(kObservationSize) + " -> " + std::to_string(kActionSize));
  workspace_ = MlpWorkspace(network);
  network_.emplace(std::move(network));
}

ResidualPolicy ResidualPolicy::from_file(const std::optional<std::filesystem::path>& path) {
  if (!path) return ResidualPolicy();
  Mlp net = load_policy_file(*path);
  try {
    return ResidualPolicy(std::move(net));
  } catch (const PolicyFileError& e) {
    throw PolicyFileError(e.kind(), path->string() + ": " + e.what());
  }
}

void ResidualPolicy::step(const PolicyInput& in, const ComHeightBounds& bounds, PolicyOutput& out) {
  build_observation(in, observation_);
  if (network_)
    forward(*network_, observation_, workspace_, out.action);
  else
    out.action.setZero();
  out.action += exploration_;
  action_ = out.action;

  out.joint_target_rad = in.joint_target_rad;
  for (std::size_t i = 0; i < kArmResidualCount; ++i)
    out.joint_target_rad[index(kResidualJoints[i])] += out.action[static_cast<Eigen::Index>(i)];
  const double offset_m = out.action[static_cast<Eigen::Index>(index(ActionSlot::ComHeightOffset))];
  out.com_height_m = std::clamp(in.nominal_com_height_m + offset_m, bounds.min_m, bounds.max_m);
}

}  // namespace strider::policy
