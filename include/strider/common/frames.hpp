#pragma once
// Frames. Strider's robot frames are x forward, y left, z up; the field (world) frame is
// SimSpark's: origin at the centre, x towards the opponent's goal, y left, z up.
//
// SimSpark's own torso (and foot) body frame, in which GYR, ACC and FRP are reported and in
// which the model files place bodies, is x to the robot's RIGHT, y FORWARD, z up. The two
// functions below are the only place that convention is converted (a test checks each axis).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace strider {

// Vector given in SimSpark's body frame (x right, y forward, z up) -> Strider's robot frame
// (x forward, y left, z up).
inline Eigen::Vector3d from_simspark_body(const Eigen::Vector3d& v_simspark) {
  return {v_simspark.y(), -v_simspark.x(), v_simspark.z()};
}

// Inverse of from_simspark_body.
inline Eigen::Vector3d to_simspark_body(const Eigen::Vector3d& v_robot) {
  return {-v_robot.y(), v_robot.x(), v_robot.z()};
}

// Rotation taking Strider robot-frame coordinates to SimSpark body-frame coordinates:
// v_simspark = simspark_R_robot * v_robot.
inline Eigen::Matrix3d simspark_R_robot() {
  Eigen::Matrix3d r;
  r << 0, -1, 0,
       1, 0, 0,
       0, 0, 1;
  return r;
}

}  // namespace strider
