#include "strider/scenario/embedded_world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace strider::scenario {

double GroundTruth::yaw_rad() const { return std::atan2(world_R_torso(1, 0), world_R_torso(0, 0)); }

double GroundTruth::tilt_rad() const { return std::acos(std::clamp(world_R_torso(2, 2), -1.0, 1.0)); }

bool GroundTruth::upright() const { return tilt_rad() < 0.5 && world_p_torso_m.z() > 0.22; }

namespace {
// Torso centre above the ground with every joint at 0 and the soles on the ground (the sole
// point lies 0.385 m below the torso centre on the NAO of nao.yaml), plus 5 mm to drop in.
constexpr double kZeroPoseTorsoHeight_m = 0.39;
}  // namespace

EmbeddedWorld::EmbeddedWorld(const robot::RobotModel& model, std::uint64_t seed, bool noise, PerceptionPath path,
                             int unum)
    : world_(sim::WorldOptions{.seed = seed, .beam_noise = noise, .vision_noise = noise}), path_(path) {
  robot_ = world_.add_robot(model);
  world_.init_robot(robot_, protocol::TeamSide::Left, "Strider", unum);
  world_.set_play_mode(protocol::PlayMode::BeforeKickOff);
  read_truth();
  read_perception();
}

void EmbeddedWorld::read_perception() {
  if (path_ != PerceptionPath::Wire) return;
  if (decoder_.decode(world_.perception_text(robot_), wire_))
    throw std::runtime_error("EmbeddedWorld: the simulator's perception text does not decode");
}

void EmbeddedWorld::place(double x_m, double y_m, double yaw_rad) {
  world_.reset_zero_pose(robot_, Eigen::Vector3d(x_m, y_m, kZeroPoseTorsoHeight_m), yaw_rad);
  read_truth();
  read_perception();
}

void EmbeddedWorld::set_play_mode(protocol::PlayMode mode) { world_.set_play_mode(mode); }

void EmbeddedWorld::step(const protocol::EffectorCommand& command) {
  world_.set_command(robot_, command);
  world_.step();
  read_truth();
  read_perception();
}

const protocol::Perception& EmbeddedWorld::perception() const {
  return path_ == PerceptionPath::Wire ? wire_ : world_.perception(robot_);
}

void EmbeddedWorld::push_torso(const Eigen::Vector3d& world_impulse_n_s) {
  world_.apply_impulse(robot_, robot::BodyId::Torso, world_impulse_n_s);
}

void EmbeddedWorld::place_ball(const Eigen::Vector3d& world_p_ball_m) {
  world_.set_ball(world_p_ball_m);
  world_.set_ball_velocity(Eigen::Vector3d::Zero());
}

const robot::RobotModel& EmbeddedWorld::model() const { return world_.model(robot_); }

void EmbeddedWorld::read_truth() {
  const sim::RobotTruth& t = world_.truth(robot_);
  const sim::BodyState& torso = t.body[static_cast<std::size_t>(robot::BodyId::Torso)];
  truth_.time_s = world_.sim_time_s();
  truth_.world_p_torso_m = torso.world_p_m;
  truth_.world_R_torso = torso.world_R_body;
  truth_.body_count = t.body_count;
  for (std::size_t i = 0; i < t.body_count && i < truth_.world_p_body_m.size(); ++i)
    truth_.world_p_body_m[i] = t.body[i].world_p_m;
  truth_.world_p_com_m = t.world_p_com_m;
  truth_.has_com = true;
  truth_.frozen_joints = 0;
  for (std::size_t j = 0; j < kJointCount; ++j)
    truth_.frozen_joints += world_.joint_freeze_s(robot_, static_cast<JointId>(j)) > 0.0 ? 1 : 0;
  truth_.has_ball = true;
  truth_.world_p_ball_m = world_.ball();
  truth_.other_count = 0;
  for (sim::RobotIndex r = 0; r < world_.robot_count() && truth_.other_count < GroundTruth::kMaxOtherRobots; ++r) {
    if (r == robot_) continue;
    GroundTruth::OtherRobot& o = truth_.others[truth_.other_count++];
    o.side = world_.team_side(r).value_or(protocol::TeamSide::Left);
    o.unum = world_.unum(r);
    o.world_p_torso_m = world_.truth(r).body[static_cast<std::size_t>(robot::BodyId::Torso)].world_p_m;
  }
}

sim::RobotIndex EmbeddedWorld::add_robot(protocol::TeamSide side, std::string_view team, int unum, double x_m, double y_m,
                                         double yaw_rad) {
  const sim::RobotIndex r = world_.add_robot(world_.model(robot_));
  world_.init_robot(r, side, team, unum);
  world_.reset_zero_pose(r, Eigen::Vector3d(x_m, y_m, kZeroPoseTorsoHeight_m), yaw_rad);
  read_truth();
  read_perception();
  return r;
}

}  // namespace strider::scenario
