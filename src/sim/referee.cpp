#include "strider/sim/referee.hpp"

#include <algorithm>
#include <cmath>

#include "strider/sim/vision.hpp"

namespace strider::sim {
namespace {

constexpr double kAgentRadius_m = 0.4;  // the NAO's AgentRadius (soccer var), slot spacing

std::size_t slot_of(protocol::TeamSide side) { return side == protocol::TeamSide::Right ? 1 : 0; }

}  // namespace

Referee::Referee(TeamRules rules) : rules_(rules) {
  // GameStateAspect's mLeftInit / mRightInit.
  teams_[0].next_slot = {-kFieldLength_m / 2 + 2 * kAgentRadius_m, kFieldWidth_m / 2 - 2 * kAgentRadius_m, kAgentRadius_m};
  teams_[1].next_slot = {kFieldLength_m / 2 - 2 * kAgentRadius_m, kFieldWidth_m / 2 - 2 * kAgentRadius_m, kAgentRadius_m};
}

Referee::Team& Referee::team(protocol::TeamSide side) { return teams_[slot_of(side)]; }
const Referee::Team& Referee::team(protocol::TeamSide side) const { return teams_[slot_of(side)]; }

std::optional<protocol::TeamSide> Referee::side_for_team(std::string_view name) {
  for (const protocol::TeamSide side : {protocol::TeamSide::Left, protocol::TeamSide::Right}) {
    Team& t = team(side);
    if (t.name.empty()) t.name.assign(name);
    if (t.name == name) return side;
  }
  return std::nullopt;
}

std::string_view Referee::team_name(protocol::TeamSide side) const { return team(side).name; }

int Referee::robots_of_type(protocol::TeamSide side, int robot_type) const {
  const Team& t = team(side);
  return robot_type >= 0 && static_cast<std::size_t>(robot_type) < t.type_count.size()
             ? t.type_count[static_cast<std::size_t>(robot_type)]
             : 0;
}

std::string Referee::insert_type(Team& t, int type) {
  if (type < 0) return "invalid robot type";
  const auto k = static_cast<std::size_t>(type);
  if (t.type_count.size() <= k) t.type_count.resize(k + 1, 0);
  int robots = 0, types = 0, max_two = 0;
  for (std::size_t j = 0; j < t.type_count.size(); ++j) {
    if (t.type_count[j] > 0) {
      robots += t.type_count[j];
      ++types;
    }
    const int two = t.type_count[k] + 1 + (j != k ? t.type_count[j] : 0);
    max_two = std::max(max_two, two);
  }
  const std::string of_type = "robots of type " + std::to_string(type);
  if (t.type_count[k] == rules_.max_robots_of_a_type)
    return "no more " + of_type + " (at most " + std::to_string(rules_.max_robots_of_a_type) + " of a type)";
  if (max_two > rules_.max_sum_of_two_types)
    return "no more " + of_type + " (at most " + std::to_string(rules_.max_sum_of_two_types) + " of two types)";
  if (kTeamSize - robots <= rules_.min_robot_types - types && t.type_count[k] != 0)
    return "no more " + of_type + " (a team needs at least " + std::to_string(rules_.min_robot_types) +
           " types: only a type not yet used may join)";
  ++t.type_count[k];
  return {};
}

Admission Referee::admit(std::string_view team_name, int unum, int robot_type) {
  const auto side = side_for_team(team_name);
  if (!side) {
    Admission a;
    a.refusal = "invalid team name " + std::string(team_name) + " (two teams play already)";
    return a;
  }
  return admit_on_side(*side, team_name, unum, robot_type);
}

Admission Referee::admit_on_side(protocol::TeamSide side, std::string_view team_name, int unum, int robot_type) {
  Team& t = team(side);
  t.name.assign(team_name);
  Admission a;
  if (unum == 0)
    for (int i = 1; i <= kTeamSize; ++i)
      if (!t.unum_taken[static_cast<std::size_t>(i)]) {
        unum = i;
        break;
      }
  // InsertUnum: a number in use, outside 1..11 (the server's set would take 12 and more until
  // 11 numbers are in use; Strider's agents never ask for one), or a full team.
  if (unum < 1 || unum > kTeamSize || t.unum_taken[static_cast<std::size_t>(unum)] || t.unums >= kTeamSize) {
    a.refusal = "cannot insert uniform number " + std::to_string(unum) + " to team " + t.name;
    return a;
  }
  t.unum_taken[static_cast<std::size_t>(unum)] = true;  // kept even if the type is refused
  ++t.unums;
  if (std::string why = insert_type(t, robot_type); !why.empty()) {
    a.refusal = "cannot insert robot of type " + std::to_string(robot_type) + " to team " + t.name + ": " + why;
    return a;
  }
  a.admitted = true;
  a.unum = unum;
  a.side = side;
  a.world_p_torso_m = t.next_slot;
  a.init_angle_deg = side == protocol::TeamSide::Left ? -90.0 : 90.0;
  // RequestInitPosition: the next slot 3 agent radii lower; below the field's edge a new
  // column 2 radii towards the centre.
  t.next_slot.y() -= 3.0 * kAgentRadius_m;
  if (t.next_slot.y() < -kFieldWidth_m / 2.0) {
    t.next_slot.y() = kFieldWidth_m / 2.0 - 2.0 * kAgentRadius_m;
    t.next_slot.x() += 2.0 * kAgentRadius_m;  // the server adds to x on both sides
  }
  return a;
}

void Referee::release(protocol::TeamSide side, int unum, int robot_type) {
  Team& t = team(side);
  if (unum < 1 || unum > kTeamSize || !t.unum_taken[static_cast<std::size_t>(unum)]) return;
  t.unum_taken[static_cast<std::size_t>(unum)] = false;
  --t.unums;
  if (robot_type >= 0 && static_cast<std::size_t>(robot_type) < t.type_count.size() &&
      t.type_count[static_cast<std::size_t>(robot_type)] > 0)
    --t.type_count[static_cast<std::size_t>(robot_type)];
}

bool Referee::beam_allowed(protocol::PlayMode m) {
  using protocol::PlayMode;
  return m == PlayMode::BeforeKickOff || m == PlayMode::GoalLeft || m == PlayMode::GoalRight;
}

std::optional<BeamTarget> Referee::beam_target(std::optional<protocol::TeamSide> side, double x, double y,
                                               double rot_deg) {
  if (!std::isfinite(x) || !std::isfinite(y)) return std::nullopt;
  x = std::clamp(x, -kFieldLength_m / 2.0, 0.0);
  y = std::clamp(y, -kFieldWidth_m / 2.0, kFieldWidth_m / 2.0);
  const bool right = side == protocol::TeamSide::Right;
  BeamTarget t;
  t.world_p_torso_m = right ? Eigen::Vector3d(-x, -y, kAgentRadius_m) : Eigen::Vector3d(x, y, kAgentRadius_m);
  t.move_angle_deg = rot_deg + (right ? 90.0 : -90.0);
  return t;
}

// GameStateAspect::mGamePaused as SoccerRuleAspect::Update's per-mode step leaves it before the
// referee runs: set in BeforeKickOff and Goal_* (SRA:2202, 2928), cleared by the other modes'
// updates (SRA:2240-2957), kept by offside (whose update does not touch it).
void Referee::update_pause(protocol::PlayMode mode) {
  using protocol::PlayMode;
  switch (mode) {
    case PlayMode::BeforeKickOff:
    case PlayMode::GoalLeft:
    case PlayMode::GoalRight:
      paused_ = true;
      break;
    case PlayMode::OffsideLeft:
    case PlayMode::OffsideRight:
    case PlayMode::Unknown:
      break;
    default:
      paused_ = false;
  }
}

bool Referee::checks(std::optional<protocol::TeamSide> side, int unum) {
  return side.has_value() && unum >= 1 && unum <= kTeamSize;
}

Referee::JointMemory* Referee::memory(std::optional<protocol::TeamSide> side, int unum) {
  if (!checks(side, unum)) return nullptr;
  return &last_frozen_[slot_of(*side)][static_cast<std::size_t>(unum)];
}
const Referee::JointMemory* Referee::memory(std::optional<protocol::TeamSide> side, int unum) const {
  return const_cast<Referee*>(this)->memory(side, unum);
}

// AutomaticSimpleReferee's share of the rule (SRA:226-263): paused, every frozen joint is
// enabled and every time forgotten (UpdateSelfCollisions(true)); otherwise the collisions of
// this cycle freeze their joints (AnalyseSelfCollisionFouls, SRA:1001-1151), then the times run
// on (UpdateSelfCollisions(false), SRA:348-360).
void Referee::self_collision_cycle(std::optional<protocol::TeamSide> side, int unum, const JointArray<bool>& hit,
                                   float now_s, JointArray<bool>& disabled) {
  JointMemory* m = memory(side, unum);
  if (m == nullptr) return;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    std::optional<float>& last = (*m)[j];
    if (paused_) {
      if (last) disabled[j] = false;
      last.reset();
      continue;
    }
    // Frozen now unless frozen within the last 3 s (then nothing: no re-freeze, no extension).
    if (hit[j] && (!last || now_s - *last > kSelfCollisionFrozen_s + kSelfCollisionThaw_s)) {
      last = now_s;
      disabled[j] = true;
    }
    if (!last) continue;
    const float since_s = now_s - *last;
    if (since_s >= kSelfCollisionFrozen_s) disabled[j] = false;
    if (since_s >= kSelfCollisionFrozen_s + kSelfCollisionThaw_s) last.reset();
  }
}

std::optional<float> Referee::last_frozen_s(std::optional<protocol::TeamSide> side, int unum, JointId joint) const {
  const JointMemory* m = memory(side, unum);
  return m == nullptr ? std::nullopt : (*m)[strider::index(joint)];
}

void Referee::forget_self_collisions(std::optional<protocol::TeamSide> side, int unum) {
  if (JointMemory* m = memory(side, unum)) m->fill(std::nullopt);
}

}  // namespace strider::sim
