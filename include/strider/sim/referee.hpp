#pragma once
// strider::sim::Referee: the real server's session rules (admitting robots, beams, the
// self-collision rule's timing), kept apart from the physics so that matching rcssserver3d is
// one place to read and test; the World and strider-sim's server use it. What it follows
// (rcssserver3d 0.7.3, plugin/soccer/gamestateaspect, initeffector, beameffector,
// soccerruleaspect and naosoccersim.rb):
//
// - Sides: the first team name ever seen gets the left side, the second the right; a third is
//   refused (GetTeamIndex).
// - Uniform numbers 1..11 per team; 0 asks for the lowest free one (RequestUniformNumber).
// - Heterogeneous teams (InsertRobotType, naosoccersim.rb): at most 7 robots of one type, at
//   least 3 types in a full team (once the robots left to join could not otherwise bring the
//   team to 3 types, only new types are admitted), and no two types together above 9.
//   A team of 11 type-0 robots therefore fields 7: the 8th is refused.
// - A refused robot keeps no number and no team, but the number it asked for stays taken (the
//   server inserts the number before it checks the type, and does not undo it), and it is
//   moved to (0, 0, 10) (RequestInitPosition with no team): it falls onto the centre circle.
// - Start slots: left (-14.2, 9.2, 0.4), each next one 1.2 m lower, after y -10 the column
//   moves 0.8 m towards the centre; the right side mirrored. Orientation -90 (left), 90 (right)
//   degrees in MoveAndRotateAgent's convention.
// - Beams (BeamEffector): only in BeforeKickOff and after a goal; x clamped to [-15, 0], y to
//   [-10, 10] in the team's own frame (the right team's mirrored), torso at 0.4 m, the angle
//   plus the team's init orientation.
// - The self-collision rule's timing (SoccerRuleAspect::AutomaticSimpleReferee,
//   UpdateSelfCollisions; which boxes collide is the world's geometry, world.cpp): a joint on a
//   colliding box is frozen for 1 s unless it froze in the last 3 s, then it may not freeze for
//   2 s; a pause (BeforeKickOff, Goal_*; offside keeps the state) thaws every joint and forgets
//   every time. Only robots with a team and a number take part. Times are single precision,
//   like the server's game clock.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "strider/common/joints.hpp"
#include "strider/protocol/perception.hpp"

namespace strider::sim {

inline constexpr int kTeamSize = 11;

// naosoccersim.rb's values (addSoccerVar MaxRobotTypeCount, MinRobotTypesCount,
// MaxSumTwoRobotTypes).
struct TeamRules {
  int max_robots_of_a_type = 7;
  int min_robot_types = 3;
  int max_sum_of_two_types = 9;
};

inline constexpr float kSelfCollisionFrozen_s = 1.0f;  // SelfCollisionJointFrozenTime
inline constexpr float kSelfCollisionThaw_s = 2.0f;    // SelfCollisionJointThawTime

// Where a beam puts the robot: the torso centre and MoveAndRotateAgent's angle (deg).
struct BeamTarget {
  Eigen::Vector3d world_p_torso_m;
  double move_angle_deg = 0.0;
};

struct Admission {
  bool admitted = false;
  int unum = 0;                                 // 0 if refused
  std::optional<protocol::TeamSide> side;       // empty if refused
  Eigen::Vector3d world_p_torso_m{0.0, 0.0, 10.0};  // where init moves the robot
  double init_angle_deg = 0.0;                  // MoveAndRotateAgent's angle: -90 faces +x
  std::string refusal;                          // why, if refused (the server's log line)
};

class Referee {
 public:
  explicit Referee(TeamRules rules = {});

  // (init (unum N)(teamname T)) for a robot of the given type: the server's RequestUniform and
  // RequestInitPosition. Registers the team name as a side even if the robot is then refused.
  Admission admit(std::string_view team_name, int unum, int robot_type);
  // The same with the side fixed by the caller (in-process worlds): the team name is recorded
  // for that side.
  Admission admit_on_side(protocol::TeamSide side, std::string_view team_name, int unum, int robot_type);
  // A robot that left (ReturnUniform): its number and its type's place become free.
  void release(protocol::TeamSide side, int unum, int robot_type);

  // The side a team name plays on (registering it if a side is free), or none for a third team.
  std::optional<protocol::TeamSide> side_for_team(std::string_view team_name);
  std::string_view team_name(protocol::TeamSide side) const;

  // ---- beams
  static bool beam_allowed(protocol::PlayMode mode);
  // The beam (x, y in the team's own frame, rot deg counter-clockwise from its +x) after the
  // noise: nothing if a value is not finite (the server ignores it).
  static std::optional<BeamTarget> beam_target(std::optional<protocol::TeamSide> side, double x_m, double y_m,
                                               double rot_deg);

  // ---- the self-collision rule's timing
  // The play mode of this cycle, before the rule runs: sets or clears the pause.
  void update_pause(protocol::PlayMode mode);
  bool paused() const { return paused_; }
  // Whether the rule checks this robot at all (a team and a number).
  static bool checks(std::optional<protocol::TeamSide> side, int unum);
  // One robot's cycle of the rule at game time now_s: `hit` marks the joints of the boxes that
  // collided in it; `disabled` (the robot's effectors switched off) is updated.
  void self_collision_cycle(std::optional<protocol::TeamSide> side, int unum, const JointArray<bool>& hit,
                            float now_s, JointArray<bool>& disabled);
  // When the joint last froze, if within the last 3 s.
  std::optional<float> last_frozen_s(std::optional<protocol::TeamSide> side, int unum, JointId joint) const;
  // A robot placed anew (reset): its rule memory is forgotten.
  void forget_self_collisions(std::optional<protocol::TeamSide> side, int unum);
  // How many admitted robots of the type the side has.
  int robots_of_type(protocol::TeamSide side, int robot_type) const;

 private:
  struct Team {
    std::string name;
    std::array<bool, kTeamSize + 1> unum_taken{};
    int unums = 0;
    std::vector<int> type_count;
    Eigen::Vector3d next_slot;
  };
  Team& team(protocol::TeamSide side);
  const Team& team(protocol::TeamSide side) const;
  // InsertRobotType: the error if the type may not join, else empty (and counted).
  std::string insert_type(Team& t, int robot_type);

  using JointMemory = JointArray<std::optional<float>>;
  JointMemory* memory(std::optional<protocol::TeamSide> side, int unum);
  const JointMemory* memory(std::optional<protocol::TeamSide> side, int unum) const;

  TeamRules rules_;
  std::array<Team, 2> teams_;
  bool paused_ = true;  // GameStateAspect::mGamePaused, true at start
  std::array<std::array<JointMemory, kTeamSize + 1>, 2> last_frozen_{};
};

}  // namespace strider::sim
