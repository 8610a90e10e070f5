#pragma once
// The soccer player: from the world state, the play mode and what teammates said, what the robot
// does this cycle, as a walk request (the steering message strider-agent --play feeds the walk)
// and a claim to say. DESIGN.md's behaviour layer, above the walk.
//
// Frames. Decisions are made in the TEAM frame: the field frame turned so that the own team
// attacks +x (the right team's field frame turned by 180 deg); the opponent goal is at +15 m.
//
// Roles, each cycle:
//   striker    the one player of the team that plays the ball: the lowest claim (team_talk.hpp:
//              the time it reckons it needs to reach the ball from behind) among its own and the
//              claims heard within claim_timeout_s; ties go to the lower number. The striker
//              announces its claim less striker_bonus_s, so that roles do not flap.
//   goalie     number 1: guards the goal (on the line from the goal's centre to the ball,
//              goalie_line_m ahead of it); it plays the ball only while the ball lies slow in
//              the own penalty area within goalie_reach_m of it (and claims it with
//              goalie_penalty_s added otherwise). A shot (the ball coming at the
//              goal faster than dive_min_speed_m_s, reaching the goalie's line within
//              dive_horizon_s, between the posts and some) that passes it more than block_m to
//              a side but within dive_reach_m makes it dive that way (a deliberate fall, then
//              the get-up); nearer, it blocks (stands in the ball's way).
//   supporter  the others: their formation position (the beam pose, "home") moved with the ball
//              (support_shift of its x, support_shift_y of its y), kept support_min_ball_m from the
//              ball and out of the own penalty area (the crowding rule), facing the ball.
// Play modes:
//   own kick-off, own set plays (kick-in, corner, goal kick, free kicks) and PlayOn: as above, the
//     striker dribbles the ball towards the opponent goal;
//   the opponent's kick-off: everybody at home, outside the centre circle;
//   the opponent's set plays: the striker waits set_play_distance_m from the ball on the own
//     goal's side, the others keep that distance too;
//   BeforeKickOff, goals, game over: stand (the agent beams where the rules allow).
// Set plays and the second touch: the server gives the opponents a free kick when the player who
// took a kick-off or set play touches the ball again (more than 0.1 s after the first touch)
// before anybody else has (SoccerRuleAspect::CheckFreeKickTakerFoul). So the own set plays are
// kicked (one short contact; a push with the walk touched the ball again within the step), and
// the taker (the striker when the mode turned from the own set play to PlayOn) walks straight
// back (taker_retreat_s) and
// claims nothing until another player has touched the ball (a known player other than itself
// within touch_m of it while the ball moves touch_moved_m from where it lay before that player
// came near; at most taker_bar_max_s): a teammate plays the ball on. The kick-off
// formation puts a second player near the ball; in the other own set plays one supporter (the
// one nearest to where the kick lands, receive_m ahead of the ball towards the aim, that the
// striker is not) waits 0.5 m short of that point to receive it.
// Dribbling (the skill of the striker): with the ball's "dribble direction" d towards the aim
// (the goal's centre, moved aside when a player stands in the ball's way within block_ahead_m;
// along the player's side, goal-wards, when the ball lies against it),
//   approach   walk to approach_m behind the ball along d, facing d; a robot beside or in front
//              of the ball first walks to a point beside it (go_around_m), so as not to push it
//              the wrong way;
//   dribble    once behind it (within align_lateral_m of the line, facing d within
//              align_heading_rad): walk forward at dribble_vx into the ball, turning onto d and
//              sidestepping to keep the ball in front of the middle of the feet; back to the
//              approach when the ball is lost from in front of the feet (hysteresis).
// Kicking (the striker's other skill): the own kick-offs and set plays are taken with a kick (one
// touch: no second-touch foul), and in play the striker shoots when the ball lies within
// shoot_range_m of the opponent goal with the way to it clear and an opponent guards the goal
// (within shoot_guard_m of its centre) or presses (within shoot_press_m of the ball); with
// nobody there it dribbles on, which scores sooner (docs/soccer.md). It approaches as for dribbling; once
// behind the ball and aligned it places the ball before one foot (the foot on the ball's side
// of its path) by small steps in the robot frame, kick_ahead_m ahead of the torso and
// kick_foot_y_m beside it (slower within kick_slow_m); within kick_tolerance_m and
// kick_heading_tol_rad it stands and asks for the kick, and keeps asking while the ball stays
// within kick_keep_m (the motion stage plays it once the walk has stood).
// Allocation-free; the state kept is the dribble hysteresis, the kick's foot, the role and the
// heard claims.

#include <array>
#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "strider/behaviour/go_to_pose.hpp"
#include "strider/behaviour/team_talk.hpp"
#include "strider/protocol/effector_command.hpp"
#include "strider/protocol/perception.hpp"
#include "strider/walk/steering.hpp"
#include "strider/world/world_model.hpp"

namespace strider::behaviour {

enum class Role : std::uint8_t { Goalie, Striker, Supporter };
enum class Skill : std::uint8_t { Stand, Position, Approach, Dribble, Guard, Wait, Dive, Kick, Receive };
const char* role_name(Role r);
const char* skill_name(Skill s);

struct SoccerParams {
  // Dribbling (team frame, metres behind the ball's centre along the dribble direction).
  double approach_m = 0.32;
  double go_around_m = 0.45;
  double align_lateral_m = 0.07;
  double align_heading_rad = 0.3;
  double keep_lateral_m = 0.22;       // dribbling goes on while within these ...
  double keep_heading_rad = 0.6;
  double keep_behind_max_m = 1.5;     // ... and the ball at most this far ahead ...
  double keep_behind_min_m = 0.02;    // ... and not behind the torso
  double lateral_slack_per_m = 0.1;   // the lateral tolerances grow by this per metre behind the ball
  double approach_gain_per_m = 2.5;   // the approach's forward speed (VX) per metre to go, near the ball
  double approach_max_side = 1.0;     // ... and its fastest sideways speed (VY)
  double dribble_vx = 0.88;            // 0.8 of the default walk's step (its speed curve)
  double dribble_turn_gain_per_s = 1.5;
  double dribble_side_gain_per_m = 2.0;
  double line_lookahead_m = 1e6;     // dribbling steers back onto the ball's line over this distance
  double block_ahead_m = 2.5;         // a player within this ahead of the ball ...
  double block_lateral_m = 0.5;       // ... and this close to the ball's path blocks it
  double pass_by_m = 0.8;             // the aim goes this far beside a blocking player ...
  double close_block_m = 0.6;         // ... or, a blocker this near the ball, along its side
  // Team.
  double claim_timeout_s = 1.0;
  double striker_bonus_s = 1.0;
  double cost_speed_m_s = 0.6;        // the claim: walking at this speed ...
  double cost_turn_rad_s = 1.0;       // ... turning at this rate ...
  double cost_go_around_s = 2.0;      // ... and this for going round a ball it stands in front of
  double goalie_penalty_s = 3.0;
  double goalie_line_m = 0.6;
  double goalie_reach_m = 2.0;        // the goalie claims a slow ball in its area this near it
  double support_shift = 0.6;
  double support_shift_y = 0.25;
  double support_min_ball_m = 1.5;
  double set_play_distance_m = 2.3;   // FreeKickDistance 2 m, and some
  double own_area_margin_m = 0.5;     // supporters stay this far outside the own penalty area
  double dive_min_speed_m_s = 0.8;    // the goalie's dive: a ball this fast towards the goal ...
  double dive_horizon_s = 1.2;        // ... at the goalie's line within this ...
  double block_m = 0.2;               // ... passing it further than this to a side ...
  double dive_reach_m = 1.0;          // ... and no further than this
  double taker_bar_max_s = 20.0;      // the set play's taker leaves the ball to others until touched, at most this long
  double touch_m = 0.3;               // another player this near the ball ...
  double touch_moved_m = 0.15;        // ... that moves this far has touched it
  double taker_back_m = 0.7;          // ... standing this far behind it ...
  double taker_retreat_s = 1.0;       // ... after walking straight back this long ...
  double taker_retreat_vx = 1.0;      // ... at this VX (the walk's backward step)
  // Kicking.
  double shoot_range_m = 4.5;         // shoot at the goal from within this, the way clear, when ...
  double shoot_guard_m = 2.5;         // ... an opponent stands this near the goal's centre ...
  double shoot_press_m = 2.0;         // ... or this near the ball (else it dribbles on)
  double kick_ahead_m = 0.163;        // the ball's place before the kicking foot: ahead of the torso ...
  double kick_foot_y_m = 0.055;       // ... and beside it (the foot's centre)
  double kick_tolerance_m = 0.015;    // kick within this of the place, both ways ...
  double kick_heading_tol_rad = 0.12; // ... facing the aim within this; once asked for, the kick
  double kick_keep_m = 0.025;         // is asked for while the ball stays within this (the walk stops)
  double kick_slow_m = 0.12;          // the placing steps slow to kick_slow_speed within this
  double kick_gain_per_m = 2.5;       // the placing steps: VX, VY per metre of the ball's error
  double kick_max_speed = 0.3;        // ... at most this (fractions of the fastest)
  double kick_slow_speed = 0.1;
  double kick_short_m = 0.011;        // ... and aim this far short of the place (within the tolerance: the walk's lag carries it on)
  double kick_hold_m = 0.03;          // ... or this far short while beside the place or turned
  double backward_vx_scale = 2.2;     // a backward VX over a forward one of the same speed (as GoToPoseParams')
  double kick_ball_age_s = 0.3;       // a kick is asked for only with the ball seen this recently
  double receive_m = 2.5;             // an own set play's kick lands this far ahead: the receiver's spot
};

// Field-frame <-> team-frame (the right team's field turned by 180 deg).
world::WorldState to_team_frame(const world::WorldState& s, protocol::TeamSide side);
world::Pose2 to_field_frame(const world::Pose2& p, protocol::TeamSide side);

struct SoccerInput {
  const world::WorldState* world = nullptr;  // field frame
  protocol::PlayMode mode = protocol::PlayMode::Unknown;
  protocol::TeamSide side = protocol::TeamSide::Left;
  int unum = 0;
  double game_time_s = 0.0;
  bool down = false;                         // fallen or getting up
};

struct SoccerDecision {
  walk::SteeringMessage message;             // Walk or Stop
  Role role = Role::Supporter;
  Skill skill = Skill::Stand;
  std::optional<walk::FallSide> dive;        // the goalie dives this way (left / right of the robot)
  std::optional<Side> kick;                  // kick with this foot (once the walk stands)
  std::optional<protocol::SayText> say;      // the claim, in this player's say slot
  world::Pose2 target;                       // field frame: where it is going (drawing)
  double cost_s = kMaxClaimCost_s;           // its own claim this cycle
};

class SoccerPlayer {
 public:
  explicit SoccerPlayer(const SoccerParams& p = {});

  // The formation position, team frame (config/agent.yaml's start pose of the number).
  void set_home(const world::Pose2& home_team_frame) { home_ = home_team_frame; }
  // A message heard this cycle (any team's; claims of the own team count). `now_s`: the
  // caller's clock, which ages the claims (game time stops in some play modes).
  void hear(const protocol::HeardMessage& m, std::string_view own_team, double now_s);
  SoccerDecision step(const SoccerInput& in, double now_s);

 private:
  struct Claim {
    double cost_s = kMaxClaimCost_s;
    double heard_s = -1e9;
    std::optional<Eigen::Vector2d> ball_m;   // field frame
  };
  double claim_cost(const world::WorldState& ts, const Eigen::Vector2d& ball, int unum) const;
  bool elected(int unum, double own_cost, double now_s) const;
  bool goalie_may_play(const world::WorldState& ts, const Eigen::Vector2d& ball) const;
  Eigen::Vector2d aim(const world::WorldState& ts, const Eigen::Vector2d& ball) const;
  // The goalie's dive, if the ball is a shot it can reach only so.
  std::optional<walk::FallSide> dive(const world::WorldState& ts) const;
  // Dribbling towards the aim, or (kick) placing the ball before a foot and kicking it there.
  SoccerDecision dribble(const world::WorldState& ts, const Eigen::Vector2d& ball, bool kick);
  // Whether the striker kicks rather than dribbles (in play; set plays always kick).
  bool kick_wanted(const world::WorldState& ts, const Eigen::Vector2d& ball, bool set_play) const;
  SoccerDecision place_for_kick(const world::WorldState& ts, const Eigen::Vector2d& ball, const Eigen::Vector2d& d);
  SoccerDecision go_to(const world::WorldState& ts, const world::Pose2& target, Skill skill,
                       const std::optional<Eigen::Vector2d>& ball);

  SoccerParams p_;
  world::Pose2 home_;
  std::array<Claim, 11> claims_{};
  bool striker_ = false;
  bool dribbling_ = false;
  std::optional<Side> kick_foot_;    // the kick's foot, kept while placing the ball
  bool kick_asked_ = false;          // the kick asked for (the ball placed), kept within kick_keep_m
  bool taking_set_play_ = false;     // the striker in the own set play, last cycle
  bool barred_ = false;              // the set play's taker, until another player touches the ball
  double barred_since_s_ = -1e9;
  Eigen::Vector2d untouched_ball_{0.0, 0.0};  // the ball, last seen with no other player near
  // Whether another known player than this one is within touch_m of the ball and the ball has
  // moved touch_moved_m since no other player was near (updates untouched_ball_).
  bool touched_by_other(const world::WorldState& ts, const Eigen::Vector2d& ball);
  // The lowest fresh claim's number (this player's own included), 0 if none.
  int striker_unum(int unum, double own_cost, double now_s) const;
  PoseFollower follower_;
  PoseFollower approach_;
};

}  // namespace strider::behaviour
