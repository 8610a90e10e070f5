#pragma once
// The residual policy (paper, sections 7 and 8.3): observes the robot and the analytical
// controller's joint targets, adds residuals to the 8 arm joint targets and sets the COM height
// the planners use in the next cycle.
//
// Action scaling (per output i, done by the network's output scaling, see mlp.hpp):
//   y_i = clamp(output_offset_i + output_scale_i * raw_i, output_min_i, output_max_i)
// For the arm slots y_i is a residual in rad added to the analytical target of
// kResidualJoints[i]. For ActionSlot::ComHeightOffset y is an offset in m from the planners'
// nominal COM height: com_height_m = nominal_com_height_m + y, where the file's output_min /
// output_max of that slot bound the offset and the caller's com_height bounds (planner
// parameters) bound the result.
// With no network (default-constructed) every residual and the COM offset are zero: the
// targets pass through unchanged and the COM height is the nominal one.

#include <filesystem>
#include <optional>

#include <Eigen/Core>

#include "strider/common/joints.hpp"
#include "strider/policy/layout.hpp"
#include "strider/policy/mlp.hpp"

namespace strider::policy {

using Observation = Eigen::Matrix<double, static_cast<int>(kObservationSize), 1>;
using Action = Eigen::Matrix<double, static_cast<int>(kActionSize), 1>;

struct PolicyInput {
  double turn_rate_rad_s = 0.0;                   // commanded, counter-clockwise positive
  Eigen::Vector3d torso_gyro_rad_s = Eigen::Vector3d::Zero();   // robot frame
  Eigen::Vector3d torso_accel_m_s2 = Eigen::Vector3d::Zero();   // robot frame
  JointArray<double> joint_angle_rad{};           // measured
  JointArray<double> joint_speed_rad_s{};         // measured (estimated)
  JointArray<double> joint_target_rad{};          // analytical controller's targets
  double nominal_com_height_m = 0.0;              // the planners' COM height before the policy
};

struct ComHeightBounds {
  double min_m = 0.0;
  double max_m = 1.0;
};

struct PolicyOutput {
  JointArray<double> joint_target_rad{};  // the analytical targets with the arm residuals added
  double com_height_m = 0.0;              // for the planners in the next cycle
  Action action = Action::Zero();         // the raw scaled action (residuals, COM offset)
};

// Fills the observation vector in the layout of layout.hpp.
void build_observation(const PolicyInput& in, Observation& obs);

class ResidualPolicy {
 public:
  ResidualPolicy() = default;  // no network: zero residuals
  // Throws PolicyFileError(IncompatibleShape) unless the network maps kObservationSize inputs to
  // kActionSize outputs.
  explicit ResidualPolicy(Mlp network);
  // Loads `path` if given (PolicyFileError on any problem); nullopt gives zero residuals.
  static ResidualPolicy from_file(const std::optional<std::filesystem::path>& path);

  bool has_network() const { return network_.has_value(); }
  const std::optional<Mlp>& network() const { return network_; }

  // One cycle. No heap allocation.
  void step(const PolicyInput& in, const ComHeightBounds& bounds, PolicyOutput& out);

  const Observation& last_observation() const { return observation_; }
  // The action of the last step (network output + exploration), before the COM bounds.
  const Action& last_action() const { return action_; }

  // Exploration for a trainer (the agent never sets it): added to the network's action in every
  // following step (zero: the deterministic policy).
  void set_exploration(const Action& offset) { exploration_ = offset; }

 private:
  std::optional<Mlp> network_;
  MlpWorkspace workspace_;
  Observation observation_ = Observation::Zero();
  Action exploration_ = Action::Zero();
  Action action_ = Action::Zero();
};

}  // namespace strider::policy
