#pragma once
// The soccer field of rcssserver3d (soccer.rsg / the server's Soccer namespace, NAO field) in the
// server's world frame: origin at the centre spot, +x towards the right team's goal (the left
// team attacks +x), z up. The landmarks are the vision perceptor's flags and goal posts; the
// field lines are the segments it reports by their end points.

#include <array>
#include <cstddef>

#include <Eigen/Core>

#include "strider/protocol/perception.hpp"

namespace strider::world {

inline constexpr double kFieldLength_m = 30.0;
inline constexpr double kFieldWidth_m = 20.0;
inline constexpr double kGoalWidth_m = 2.1;
inline constexpr double kGoalHeight_m = 0.8;
inline constexpr double kPenaltyLength_m = 1.8;
inline constexpr double kPenaltyAreaWidth_m = 6.0;   // PenaltyWidth 3.9 + GoalWidth 2.1
inline constexpr double kCentreCircleRadius_m = 2.0;  // FreeKickDistance

struct FieldLandmark {
  protocol::Landmark id;
  Eigen::Vector3d world_p_m;
};

// The landmarks in the server's scene-graph order (G1L G2L G2R G1R F1L F2L F1R F2R). goal.rsg: a
// goal's flags sit at its front corners, top of the posts; the right goal is the left one turned
// by 180 deg, so its first flag (G2R) is at -y.
inline const std::array<FieldLandmark, protocol::kLandmarkCount>& field_landmarks() {
  using protocol::Landmark;
  constexpr double hl = kFieldLength_m / 2.0, hw = kFieldWidth_m / 2.0, gw = kGoalWidth_m / 2.0, gh = kGoalHeight_m;
  static const std::array<FieldLandmark, protocol::kLandmarkCount> landmarks{{
      {Landmark::G1L, {-hl, gw, gh}},   {Landmark::G2L, {-hl, -gw, gh}}, {Landmark::G2R, {hl, -gw, gh}},
      {Landmark::G1R, {hl, gw, gh}},    {Landmark::F1L, {-hl, hw, 0.0}}, {Landmark::F2L, {-hl, -hw, 0.0}},
      {Landmark::F1R, {hl, hw, 0.0}},   {Landmark::F2R, {hl, -hw, 0.0}},
  }};
  return landmarks;
}

// A landmark's world position by its id.
inline const Eigen::Vector3d& landmark_position(protocol::Landmark id) {
  for (const FieldLandmark& l : field_landmarks())
    if (l.id == id) return l.world_p_m;
  return field_landmarks()[0].world_p_m;  // unreachable: every id is in the table
}

inline constexpr std::size_t kFieldLineCount = 21;
struct FieldLine {
  Eigen::Vector3d world_begin_m;
  Eigen::Vector3d world_end_m;
};

// The 21 line segments in scene-graph order: centre line, goal lines, side lines, the six
// penalty-area lines, the ten segments of the centre circle.
const std::array<FieldLine, kFieldLineCount>& field_lines();

}  // namespace strider::world
