#pragma once
// The field as the server's camera sees it, and the camera itself (rcssserver3d's
// RestrictedVisionPerceptor as the NAO's naoneckhead.rsg sets it up: view cones 120 x 120 deg,
// dynamic sense axis, noise on, field lines sensed, a See every third cycle).
//
// Camera model, in the head body's SimSpark axes (x right, y forward, z up), camera at the head
// centre:
//   horizontal angle = atan2(y, x) - 90 deg (0 straight ahead, + to the left), normalised,
//   vertical angle   = atan2(z, |(x, y)|) (+ up); an object is seen when both are within
//   +-60 deg and it is more than 0.1 m away.
//   Noise (on by default): a calibration offset e, uniform in +-0.005 m per axis and drawn once
//   per camera, is added to every relative position (the distance is taken before it); then
//   distance += N(0, 0.0965) * distance / 100, horizontal += N(0, 0.1480) deg,
//   vertical += N(0, 0.1225) deg.
//   A field line is reported by its two end points; a line that leaves the view is clipped to
//   the image window (a square of +-tan 60 deg at focal length 0.1 m) as the server does.
//
// Everything here is pure and allocation-free; the world calls it with the head pose.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include <Eigen/Core>

#include "strider/protocol/perception.hpp"
#include "strider/world/field.hpp"

namespace strider::sim {

// Field dimensions, landmarks and lines: world/field.hpp.
using world::kFieldLength_m;
using world::kFieldWidth_m;
using world::kGoalWidth_m;
using world::kGoalHeight_m;
using world::FieldLandmark;
using world::field_landmarks;
using world::kPenaltyLength_m;
using world::kPenaltyAreaWidth_m;
using world::kCentreCircleRadius_m;
using world::kFieldLineCount;
using world::FieldLine;
using world::field_lines;
inline constexpr double kBallRadius_m = 0.042;

// A player the camera may see: its team (as it percepts it), uniform number and the world
// positions of the server's five reported parts (head, lower arms, feet; protocol::BodyPart).
struct VisiblePlayer {
  protocol::TeamName team;
  int unum = 0;
  std::array<Eigen::Vector3d, protocol::kBodyPartCount> world_p_part_m{};
};

struct CameraPose {
  Eigen::Vector3d world_p_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d world_R_simspark = Eigen::Matrix3d::Identity();  // head body, SimSpark axes
};

// Seedable noise source of the camera (splitmix64 / xoshiro256**, Box-Muller), deterministic on
// every platform.
class NoiseSource {
 public:
  explicit NoiseSource(std::uint64_t seed);
  double uniform(double lo, double hi);
  double normal(double sigma);

 private:
  std::uint64_t next();
  std::array<std::uint64_t, 4> s_{};
  bool has_spare_ = false;
  double spare_ = 0.0;
};

class Camera {
 public:
  static constexpr double kHalfViewCone_deg = 60.0;
  static constexpr double kMinDistance_m = 0.1;
  static constexpr double kSigmaDistance = 0.0965;  // times distance / 100
  static constexpr double kSigmaHorizontal_deg = 0.1480;
  static constexpr double kSigmaVertical_deg = 0.1225;
  static constexpr double kCalibrationError_m = 0.005;

  Camera(bool noise, std::uint64_t seed);

  // Fills out (present = true, the server's order: landmarks, ball, players, lines).
  void sense(const CameraPose& camera, const Eigen::Vector3d& world_p_ball_m,
             std::span<const VisiblePlayer> players, protocol::Vision& out);

  const Eigen::Vector3d& calibration_error_m() const { return error_m_; }

 private:
  bool noise_;
  NoiseSource rng_;
  Eigen::Vector3d error_m_ = Eigen::Vector3d::Zero();
};

}  // namespace strider::sim
