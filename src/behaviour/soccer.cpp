#include "strider/behaviour/soccer.hpp"
#include "strider/common/units.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "strider/world/field.hpp"

namespace strider::behaviour {

namespace {

using protocol::PlayMode;
using protocol::TeamSide;


// What the play mode asks of the team.
enum class Phase : std::uint8_t { Stop, Play, OwnSetPlay, OpponentKickOff, OpponentSetPlay };

// The team a side-specific play mode belongs to (nullopt: neither).
std::optional<TeamSide> mode_side(PlayMode m) {
  switch (m) {
    case PlayMode::KickOffLeft: case PlayMode::KickInLeft: case PlayMode::CornerKickLeft:
    case PlayMode::GoalKickLeft: case PlayMode::OffsideLeft: case PlayMode::FreeKickLeft:
    case PlayMode::DirectFreeKickLeft: case PlayMode::PassLeft:
      return TeamSide::Left;
    case PlayMode::KickOffRight: case PlayMode::KickInRight: case PlayMode::CornerKickRight:
    case PlayMode::GoalKickRight: case PlayMode::OffsideRight: case PlayMode::FreeKickRight:
    case PlayMode::DirectFreeKickRight: case PlayMode::PassRight:
      return TeamSide::Right;
    default:
      return std::nullopt;
  }
}

Phase phase_of(PlayMode m, TeamSide own) {
  switch (m) {
    case PlayMode::Unknown: case PlayMode::BeforeKickOff: case PlayMode::GameOver:
    case PlayMode::GoalLeft: case PlayMode::GoalRight:
      return Phase::Stop;
    case PlayMode::PlayOn:
      return Phase::Play;
    default:
      break;
  }
  const std::optional<TeamSide> side = mode_side(m);
  if (!side) return Phase::Play;
  if (*side == own) return m == PlayMode::PassLeft || m == PlayMode::PassRight ? Phase::Play : Phase::OwnSetPlay;
  return m == PlayMode::KickOffLeft || m == PlayMode::KickOffRight ? Phase::OpponentKickOff : Phase::OpponentSetPlay;
}

Eigen::Vector2d flip(const Eigen::Vector2d& v, TeamSide side) { return side == TeamSide::Right ? Eigen::Vector2d(-v) : v; }

// Pushes p out to at least r from c (along the line from c; straight back towards the own goal if
// p is on c).
Eigen::Vector2d keep_away(const Eigen::Vector2d& p, const Eigen::Vector2d& c, double r) {
  const Eigen::Vector2d d = p - c;
  const double n = d.norm();
  if (n >= r) return p;
  return c + (n > 1e-6 ? Eigen::Vector2d(d / n) : Eigen::Vector2d(-1.0, 0.0)) * r;
}

}  // namespace

const char* role_name(Role r) {
  switch (r) {
    case Role::Goalie: return "goalie";
    case Role::Striker: return "striker";
    case Role::Supporter: return "supporter";
  }
  return "?";
}

const char* skill_name(Skill s) {
  switch (s) {
    case Skill::Stand: return "stand";
    case Skill::Position: return "position";
    case Skill::Approach: return "approach";
    case Skill::Dribble: return "dribble";
    case Skill::Guard: return "guard";
    case Skill::Wait: return "wait";
    case Skill::Dive: return "dive";
    case Skill::Kick: return "kick";
    case Skill::Receive: return "receive";
  }
  return "?";
}

world::WorldState to_team_frame(const world::WorldState& s, TeamSide side) {
  if (side == TeamSide::Left) return s;
  world::WorldState t = s;  // the covariance of (x, y) is unchanged by a half turn; theta's too
  t.pose = {-s.pose.x_m, -s.pose.y_m, wrap_angle(s.pose.theta_rad + std::numbers::pi)};
  t.ball_p_m = -s.ball_p_m;
  t.ball_v_m_s = -s.ball_v_m_s;
  for (world::TrackedPlayer& o : t.players) {
    o.p_m = -o.p_m;
    o.v_m_s = -o.v_m_s;
  }
  return t;
}

world::Pose2 to_field_frame(const world::Pose2& p, TeamSide side) {
  if (side == TeamSide::Left) return p;
  return {-p.x_m, -p.y_m, wrap_angle(p.theta_rad + std::numbers::pi)};
}

SoccerPlayer::SoccerPlayer(const SoccerParams& p) : p_(p) {
  GoToPoseParams f;
  f.backward_vx_scale = p_.backward_vx_scale;
  follower_ = PoseFollower(f);
  GoToPoseParams a;
  a.near_m = 1.5;
  a.forward_gain_per_m = p_.approach_gain_per_m;
  a.backward_vx_scale = p_.backward_vx_scale;
  a.max_side = p_.approach_max_side;
  a.arrive_m = 0.0;  // never "there": the dribble takes over once aligned
  a.leave_m = 0.0;
  approach_ = PoseFollower(a);
}

void SoccerPlayer::hear(const protocol::HeardMessage& m, std::string_view own_team, double now_s) {
  if (!m.direction_rad || m.team.view() != own_team) return;  // our own words, or the other team's
  const std::optional<BallClaim> c = decode_claim(m.message.view());
  if (!c) return;
  Claim& k = claims_[static_cast<std::size_t>(c->unum - 1)];
  k.cost_s = c->cost_s;
  k.heard_s = now_s;
  k.ball_m = c->ball_m;
}

double SoccerPlayer::claim_cost(const world::WorldState& ts, const Eigen::Vector2d& ball, int unum) const {
  const Eigen::Vector2d p(ts.pose.x_m, ts.pose.y_m);
  const Eigen::Vector2d d = (aim(ts, ball) - ball).normalized();
  const Eigen::Vector2d behind = ball - d * p_.approach_m;
  double cost = (behind - p).norm() / p_.cost_speed_m_s;
  cost += std::abs(wrap_angle(std::atan2(d.y(), d.x()) - ts.pose.theta_rad)) / p_.cost_turn_rad_s;
  if ((p - ball).dot(d) > -0.1) cost += p_.cost_go_around_s;  // beside or in front of the ball
  if (unum == 1 && !goalie_may_play(ts, ball)) cost += p_.goalie_penalty_s;
  if (striker_) cost -= p_.striker_bonus_s;
  return std::clamp(cost, 0.0, kMaxClaimCost_s - 0.1);
}

bool SoccerPlayer::goalie_may_play(const world::WorldState& ts, const Eigen::Vector2d& ball) const {
  const bool in_own_area = ball.x() < -world::kFieldLength_m / 2 + world::kPenaltyLength_m &&
                           std::abs(ball.y()) < world::kPenaltyAreaWidth_m / 2;
  return in_own_area && (ball - Eigen::Vector2d(ts.pose.x_m, ts.pose.y_m)).norm() < p_.goalie_reach_m &&
         ts.ball_v_m_s.norm() < p_.dive_min_speed_m_s;
}

bool SoccerPlayer::touched_by_other(const world::WorldState& ts, const Eigen::Vector2d& ball) {
  // A player beside a ball that lies still has not touched it: the server counts contacts only.
  const Eigen::Vector2d self(ts.pose.x_m, ts.pose.y_m);
  bool near = false;
  for (const world::TrackedPlayer& o : ts.players)
    near |= o.known && (o.p_m - self).norm() > 0.25 && (o.p_m - ball).norm() < p_.touch_m;
  if (!near) untouched_ball_ = ball;
  return near && (ball - untouched_ball_).norm() > p_.touch_moved_m;
}

int SoccerPlayer::striker_unum(int unum, double own_cost, double now_s) const {
  int best = own_cost < kMaxClaimCost_s ? unum : 0;
  double lowest = own_cost;
  for (std::size_t i = 0; i < claims_.size(); ++i) {
    const int other = static_cast<int>(i) + 1;
    const Claim& c = claims_[i];
    if (other == unum || now_s - c.heard_s > p_.claim_timeout_s || c.cost_s >= kMaxClaimCost_s) continue;
    if (c.cost_s < lowest || (c.cost_s == lowest && other < best)) {
      lowest = c.cost_s;
      best = other;
    }
  }
  return best;
}

bool SoccerPlayer::elected(int unum, double own_cost, double now_s) const {
  for (std::size_t i = 0; i < claims_.size(); ++i) {
    const int other = static_cast<int>(i) + 1;
    const Claim& c = claims_[i];
    if (other == unum || now_s - c.heard_s > p_.claim_timeout_s) continue;
    // The claims are rounded to 0.1 s: a tie goes to the lower number.
    const double mine = std::round(own_cost * 10.0) / 10.0;
    if (c.cost_s < mine || (c.cost_s == mine && other < unum)) return false;
  }
  return true;
}

Eigen::Vector2d SoccerPlayer::aim(const world::WorldState& ts, const Eigen::Vector2d& ball) const {
  const Eigen::Vector2d goal(world::kFieldLength_m / 2 + 0.3, 0.0);
  const Eigen::Vector2d d = (goal - ball).normalized();
  const Eigen::Vector2d n(-d.y(), d.x());
  const Eigen::Vector2d self(ts.pose.x_m, ts.pose.y_m);
  // The nearest player in the ball's way.
  double nearest = p_.block_ahead_m;
  double side = 0.0;
  for (const world::TrackedPlayer& o : ts.players) {
    if (!o.known) continue;
    const Eigen::Vector2d r = o.p_m - ball;
    const double along = r.dot(d), across = r.dot(n);
    if (along <= 0.0 || along >= nearest || std::abs(across) >= p_.block_lateral_m) continue;
    if ((o.p_m - self).norm() < 0.25) continue;  // the camera's own body, should the model keep one
    nearest = along;
    side = across;
  }
  if (nearest >= p_.block_ahead_m) return goal;
  const Eigen::Vector2d blocker = ball + d * nearest + n * side;
  const Eigen::Vector2d to_blocker = blocker - ball;
  if (to_blocker.norm() < p_.close_block_m) {
    // Lodged against it: along its side, goal-wards (a point beside it could only be reached from
    // where the blocker stands). Straight ahead of it: towards the field's middle.
    Eigen::Vector2d t(-to_blocker.y(), to_blocker.x());
    t.normalize();
    if (t.dot(d) < -1e-3 || (std::abs(t.dot(d)) <= 1e-3 && t.y() * ball.y() > 0.0)) t = -t;
    return ball + t * p_.pass_by_m;
  }
  // Beside it, on the side with more room (the side of the line it is not on; towards the
  // field's middle when it stands on the line).
  double s = side > 0.0 ? -1.0 : 1.0;
  if (std::abs(side) < 0.05) s = ball.y() > 0.0 ? -1.0 : 1.0;
  return ball + d * nearest + n * (side + s * p_.pass_by_m);
}

SoccerDecision SoccerPlayer::go_to(const world::WorldState& ts, const world::Pose2& target, Skill skill,
                                   const std::optional<Eigen::Vector2d>& ball) {
  SoccerDecision out;
  out.skill = skill;
  out.target = target;
  double facing = target.theta_rad;
  if (ball) facing = std::atan2(ball->y() - ts.pose.y_m, ball->x() - ts.pose.x_m);
  out.message = follower_.step(ts, target, facing).message;
  return out;
}

std::optional<walk::FallSide> SoccerPlayer::dive(const world::WorldState& ts) const {
  if (!ts.ball_known) return std::nullopt;
  const Eigen::Vector2d b = ts.ball_p_m, v = ts.ball_v_m_s;
  const Eigen::Vector2d g(ts.pose.x_m, ts.pose.y_m);
  if (v.x() > -p_.dive_min_speed_m_s || b.x() <= g.x()) return std::nullopt;
  const double t = (g.x() - b.x()) / v.x();  // to the goalie's line (rolling friction aside: sooner is safe)
  if (t > p_.dive_horizon_s) return std::nullopt;
  const double y = b.y() + v.y() * t;
  if (std::abs(y) > world::kGoalWidth_m / 2 + 0.3) return std::nullopt;  // wide of the goal
  // Where it passes, in the goalie's frame: to its left (+) or right.
  const double side = std::cos(ts.pose.theta_rad) * (y - g.y());  // the crossing point, across the goalie
  if (std::abs(side) < p_.block_m || std::abs(side) > p_.dive_reach_m) return std::nullopt;
  return side > 0.0 ? walk::FallSide::Left : walk::FallSide::Right;
}

bool SoccerPlayer::kick_wanted(const world::WorldState& ts, const Eigen::Vector2d& ball, bool set_play) const {
  if (set_play) return true;
  const Eigen::Vector2d goal(world::kFieldLength_m / 2 + 0.3, 0.0);
  if ((goal - ball).norm() >= p_.shoot_range_m || (aim(ts, ball) - goal).norm() > 1e-9) return false;
  const Eigen::Vector2d goal_centre(world::kFieldLength_m / 2, 0.0);
  for (int unum = 1; unum <= 11; ++unum) {
    const world::TrackedPlayer& o = ts.players[world::player_slot(false, unum)];
    if (o.known && ((o.p_m - goal_centre).norm() < p_.shoot_guard_m || (o.p_m - ball).norm() < p_.shoot_press_m))
      return true;
  }
  return false;
}

SoccerDecision SoccerPlayer::place_for_kick(const world::WorldState& ts, const Eigen::Vector2d& ball,
                                            const Eigen::Vector2d& d) {
  SoccerDecision out;
  out.skill = Skill::Kick;
  const double th = ts.pose.theta_rad;
  const Eigen::Vector2d p(ts.pose.x_m, ts.pose.y_m);
  const Eigen::Vector2d r = ball - p;
  const double bx = std::cos(th) * r.x() + std::sin(th) * r.y();  // the ball in the robot frame
  const double by = -std::sin(th) * r.x() + std::cos(th) * r.y();
  if (!kick_foot_) kick_foot_ = by >= 0.0 ? Side::Left : Side::Right;
  const double foot_y = *kick_foot_ == Side::Left ? p_.kick_foot_y_m : -p_.kick_foot_y_m;
  const double ex = bx - p_.kick_ahead_m, ey = by - foot_y;
  const double heading_err = wrap_angle(std::atan2(d.y(), d.x()) - th);
  out.target = {ball.x() - d.x() * p_.kick_ahead_m, ball.y() - d.y() * p_.kick_ahead_m, std::atan2(d.y(), d.x())};
  const double tol = kick_asked_ ? p_.kick_keep_m : p_.kick_tolerance_m;
  const double heading_tol = kick_asked_ ? 2.0 * p_.kick_heading_tol_rad : p_.kick_heading_tol_rad;
  kick_asked_ = std::abs(ex) < tol && std::abs(ey) < tol && std::abs(heading_err) < heading_tol &&
                ts.ball_known && ts.ball_age_s < p_.kick_ball_age_s;
  if (kick_asked_) {
    out.kick = kick_foot_;
    out.message.verb = walk::SteeringVerb::Stop;
    return out;
  }
  const double vmax = std::hypot(ex, ey) < p_.kick_slow_m ? p_.kick_slow_speed : p_.kick_max_speed;
  out.message.verb = walk::SteeringVerb::Walk;
  // It aims short of the place, further while sideways or turned still: the walk's lag carries it
  // on, and a toe at the ball is the set play's first touch before the kick.
  const bool aside = std::abs(ey) >= p_.kick_tolerance_m || std::abs(heading_err) >= p_.kick_heading_tol_rad;
  const double short_m = aside ? p_.kick_hold_m : p_.kick_short_m;
  out.message.vx_fraction =
      walk_vx(std::clamp(p_.kick_gain_per_m * (ex - short_m), -vmax, vmax), p_.backward_vx_scale);
  out.message.vy_fraction = std::clamp(p_.kick_gain_per_m * ey, -vmax, vmax);
  out.message.turn_rate_rad_s = std::clamp(1.5 * heading_err, -0.6, 0.6);
  return out;
}

SoccerDecision SoccerPlayer::dribble(const world::WorldState& ts, const Eigen::Vector2d& ball, bool kick) {
  SoccerDecision out;
  const Eigen::Vector2d p(ts.pose.x_m, ts.pose.y_m);
  const Eigen::Vector2d d = (aim(ts, ball) - ball).normalized();
  const Eigen::Vector2d n(-d.y(), d.x());
  const double heading = std::atan2(d.y(), d.x());
  const double th = ts.pose.theta_rad;
  const Eigen::Vector2d rel = p - ball;
  const double u = rel.dot(d), w = rel.dot(n);  // u < 0: behind the ball
  const double heading_err = wrap_angle(heading - th);
  // Further behind the ball, more of a sideways offset is still made good on the way.
  const double slack = p_.lateral_slack_per_m * std::max(0.0, -u);
  if (dribbling_) {
    dribbling_ = u < -p_.keep_behind_min_m && u > -p_.keep_behind_max_m && std::abs(w) < p_.keep_lateral_m + slack &&
                 std::abs(heading_err) < p_.keep_heading_rad;
  } else {
    dribbling_ = u < -0.05 && u > -p_.keep_behind_max_m + 0.1 && std::abs(w) < p_.align_lateral_m + slack &&
                 std::abs(heading_err) < p_.align_heading_rad;
  }
  if (dribbling_ && kick) return place_for_kick(ts, ball, d);
  kick_foot_.reset();
  kick_asked_ = false;
  if (dribbling_) {
    out.skill = Skill::Dribble;
    out.target = {ball.x(), ball.y(), heading};
    // The ball in the robot frame: its sideways offset is what the sidestep removes.
    const Eigen::Vector2d b = ball - p;
    const double by = -std::sin(th) * b.x() + std::cos(th) * b.y();
    out.message.verb = walk::SteeringVerb::Walk;
    out.message.vx_fraction = p_.dribble_vx * std::clamp(1.0 - std::abs(heading_err) / p_.keep_heading_rad, 0.3, 1.0);
    out.message.vy_fraction = std::clamp(p_.dribble_side_gain_per_m * by, -0.6, 0.6);
    out.message.turn_rate_rad_s = std::clamp(p_.dribble_turn_gain_per_s * heading_err, -1.0, 1.0);
    return out;
  }
  out.skill = Skill::Approach;
  world::Pose2 target{ball.x() - d.x() * p_.approach_m, ball.y() - d.y() * p_.approach_m, heading};
  if (u > -0.15 && rel.norm() < 3.0) {
    // Beside or in front of the ball: first to a point beside it, behind its middle.
    const double s = w >= 0.0 ? 1.0 : -1.0;
    const Eigen::Vector2d q = ball - d * p_.go_around_m * 0.5 + n * s * p_.go_around_m;
    target = {q.x(), q.y(), heading};
  }
  out.target = target;
  out.message = approach_.step(ts, target, heading).message;
  if (out.message.verb == walk::SteeringVerb::Stop && ts.localised) {
    // On the approach point, but not aligned enough to dribble: creep onto the line.
    out.message.verb = walk::SteeringVerb::Walk;
    out.message.turn_rate_rad_s = std::clamp(1.5 * heading_err, -0.8, 0.8);
  }
  return out;
}

SoccerDecision SoccerPlayer::step(const SoccerInput& in, double now_s) {
  const world::WorldState ts = to_team_frame(*in.world, in.side);
  // The ball: our own estimate, else the freshest a teammate has told of.
  std::optional<Eigen::Vector2d> ball;
  if (ts.ball_known) ball = ts.ball_p_m;
  if (!ball) {
    double newest = -1e9;
    for (const Claim& c : claims_)
      if (c.ball_m && now_s - c.heard_s < p_.claim_timeout_s && c.heard_s > newest) {
        newest = c.heard_s;
        ball = flip(*c.ball_m, in.side);
      }
  }
  const Phase phase = phase_of(in.mode, in.side);
  // The taker of the own set play: the mode has turned (its touch made it PlayOn).
  if (taking_set_play_ && phase != Phase::OwnSetPlay) {
    barred_ = phase == Phase::Play;
    barred_since_s_ = now_s;
    if (ball) untouched_ball_ = *ball;  // not where an earlier set play's ball lay
  }
  const bool touched = barred_ && ball && touched_by_other(ts, *ball);
  if (barred_ && (phase != Phase::Play || now_s - barred_since_s_ > p_.taker_bar_max_s ||
                  (now_s - barred_since_s_ > p_.taker_retreat_s && touched)))
    barred_ = false;
  const bool barred = barred_;
  const bool able = !in.down && ts.localised && ts.position_sd_m() < 0.5 && ball.has_value() && !barred;
  const double cost = able ? claim_cost(ts, *ball, in.unum) : kMaxClaimCost_s;
  // The goalie plays only a slow ball in its area, near it: it leaves its goal for nothing else.
  striker_ = able && phase != Phase::Stop && elected(in.unum, cost, now_s) &&
             (in.unum != 1 || goalie_may_play(ts, *ball));
  taking_set_play_ = striker_ && phase == Phase::OwnSetPlay;
  if (!striker_) {
    kick_foot_.reset();
    kick_asked_ = false;
  }

  SoccerDecision out;
  const Eigen::Vector2d own_goal(-world::kFieldLength_m / 2, 0.0);
  if (phase == Phase::Stop || in.down) {
    out.skill = Skill::Stand;
    dribbling_ = false;
  } else if (in.unum == 1 && phase == Phase::Play && (out.dive = dive(ts))) {
    dribbling_ = false;
    out.skill = Skill::Dive;
    out.target = ts.pose;
  } else if (striker_ && (phase == Phase::Play || phase == Phase::OwnSetPlay)) {
    out = dribble(ts, *ball, kick_wanted(ts, *ball, phase == Phase::OwnSetPlay));
  } else if (barred && now_s - barred_since_s_ < p_.taker_retreat_s) {
    // The set play's taker, just after its kick: straight back, away from the ball.
    dribbling_ = false;
    out.skill = Skill::Wait;
    out.target = ts.pose;
    out.message.verb = walk::SteeringVerb::Walk;
    out.message.vx_fraction = -p_.taker_retreat_vx;
  } else if (barred && ball) {
    // ... then away from the ball, behind it, while a teammate plays it on.
    dribbling_ = false;
    const Eigen::Vector2d q = *ball + (own_goal - *ball).normalized() * p_.taker_back_m;
    out = go_to(ts, {q.x(), q.y(), 0.0}, Skill::Wait, ball);
  } else if (striker_ && phase == Phase::OpponentSetPlay) {
    dribbling_ = false;
    const Eigen::Vector2d q = ball.value() + (own_goal - *ball).normalized() * p_.set_play_distance_m;
    out = go_to(ts, {q.x(), q.y(), 0.0}, Skill::Wait, ball);
  } else if (in.unum == 1) {
    dribbling_ = false;
    Eigen::Vector2d q = own_goal + Eigen::Vector2d(p_.goalie_line_m, 0.0);
    if (ball) q = own_goal + (*ball - own_goal).normalized() * p_.goalie_line_m;
    q.x() = std::max(q.x(), own_goal.x() + 0.3);
    q.y() = std::clamp(q.y(), -world::kGoalWidth_m / 2 + 0.15, world::kGoalWidth_m / 2 - 0.15);
    out = go_to(ts, {q.x(), q.y(), 0.0}, Skill::Guard, ball);
  } else {
    dribbling_ = false;
    Eigen::Vector2d q(home_.x_m, home_.y_m);
    if (ball && phase != Phase::OpponentKickOff) {
      q.x() += p_.support_shift * ball->x();
      q.y() += p_.support_shift_y * ball->y();
    }
    const double area_x = own_goal.x() + world::kPenaltyLength_m + p_.own_area_margin_m;
    const bool kick_off = in.mode == PlayMode::KickOffLeft || in.mode == PlayMode::KickOffRight;
    Skill skill = Skill::Position;
    if (ball && phase == Phase::OwnSetPlay && !kick_off && in.unum != 1) {
      // The receiver: the supporter nearest to where the kick lands, that the striker is not.
      const Eigen::Vector2d d = (aim(ts, *ball) - *ball).normalized();
      const Eigen::Vector2d land = *ball + d * p_.receive_m;
      const int striker = striker_unum(in.unum, cost, now_s);
      const double mine = (land - Eigen::Vector2d(ts.pose.x_m, ts.pose.y_m)).norm();
      bool nearest = striker != in.unum;
      for (int u = 2; u <= 11 && nearest; ++u) {
        const world::TrackedPlayer& t = ts.players[world::player_slot(true, u)];
        if (u != in.unum && u != striker && t.known && (t.p_m - land).norm() < mine) nearest = false;
      }
      if (nearest) {
        q = land - d * 0.5;
        skill = Skill::Receive;
      }
    }
    q.x() = std::clamp(q.x(), area_x, world::kFieldLength_m / 2 - 1.0);
    q.y() = std::clamp(q.y(), -world::kFieldWidth_m / 2 + 0.5, world::kFieldWidth_m / 2 - 0.5);
    if (phase == Phase::OpponentKickOff) {
      q.x() = std::min(q.x(), -0.3);
      q = keep_away(q, Eigen::Vector2d::Zero(), world::kCentreCircleRadius_m + 0.3);
    } else if (ball) {
      q = keep_away(q, *ball, phase == Phase::OpponentSetPlay ? p_.set_play_distance_m : p_.support_min_ball_m);
    }
    out = go_to(ts, {q.x(), q.y(), home_.theta_rad}, skill, ball);
  }
  out.role = striker_ ? Role::Striker : (in.unum == 1 ? Role::Goalie : Role::Supporter);
  if (out.skill == Skill::Stand) out.message.verb = walk::SteeringVerb::Stop;
  out.target = to_field_frame(out.target, in.side);
  out.cost_s = cost;
  if (is_say_slot(in.game_time_s, in.unum)) {
    BallClaim c;
    c.unum = in.unum;
    c.cost_s = cost;
    if (ts.ball_known) c.ball_m = in.world->ball_p_m;
    out.say = encode_claim(c);
  }
  return out;
}

}  // namespace strider::behaviour
