#include "strider/world/world_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <Eigen/Dense>

#include "strider/world/field.hpp"

namespace strider::world {

namespace {

double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

Eigen::Matrix2d rot(double a) {
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return r;
}

// The estimator's attitude without its heading: the levelled torso frame's rotation.
Eigen::Matrix3d tilt_of(const Eigen::Matrix3d& world_R_torso) {
  const double yaw = std::atan2(world_R_torso(1, 0), world_R_torso(0, 0));
  return Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * world_R_torso;
}

// A seen object's vector in the torso frame (camera at the head's centre, Strider axes).
Eigen::Vector3d torso_vector(const protocol::Polar& s, const robot::BodyPose& head) {
  const double c = std::cos(s.vertical_rad);
  const Eigen::Vector3d head_v(s.distance_m * c * std::cos(s.horizontal_rad), s.distance_m * c * std::sin(s.horizontal_rad),
                               s.distance_m * std::sin(s.vertical_rad));
  return head.torso_R_body * head_v + head.torso_p_body_m;
}

}  // namespace

double WorldState::position_sd_m() const {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> e(covariance.topLeftCorner<2, 2>(), Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(0.0, e.eigenvalues().maxCoeff()));
}

double WorldState::heading_sd_rad() const { return std::sqrt(std::max(0.0, covariance(2, 2))); }

Pose2 fit_pose(const Eigen::Vector2d* seen, const Eigen::Vector2d* field, int n) {
  Eigen::Vector2d cs = Eigen::Vector2d::Zero(), cf = Eigen::Vector2d::Zero();
  for (int i = 0; i < n; ++i) {
    cs += seen[i];
    cf += field[i];
  }
  cs /= n;
  cf /= n;
  double cross = 0.0, dot = 0.0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d s = seen[i] - cs, f = field[i] - cf;
    cross += s.x() * f.y() - s.y() * f.x();
    dot += s.dot(f);
  }
  const double theta = std::atan2(cross, dot);
  const Eigen::Vector2d t = cf - rot(theta) * cs;
  return {t.x(), t.y(), theta};
}

WorldModel::WorldModel(const robot::RobotModel& model, const WorldModelParams& params)
    : p_(params),
      kinematics_(robot::make_kinematic_model(model)),
      ball_({params.ball_friction_per_s, params.ball_accel_noise_m_s2, 1.0, params.ball_forget_s}) {
  players_.fill(MovingPoint({params.player_friction_per_s, params.player_accel_noise_m_s2, 1.0, params.player_forget_s}));
}

void WorldModel::set_team(std::string_view name, int unum) {
  team_valid_ = team_.assign(name);
  unum_ = unum;
}

void WorldModel::reset(const Pose2& pose, double sd_m, double sd_rad) {
  mu_ = {pose.x_m, pose.y_m, pose.theta_rad};
  sigma_ = Eigen::Vector3d(sd_m * sd_m, sd_m * sd_m, sd_rad * sd_rad).asDiagonal();
  has_pose_ = true;
  rejected_sees_ = 0;
}

void WorldModel::forget() {
  has_pose_ = false;
  rejected_sees_ = 0;
}

template <int M>
bool WorldModel::correct(const Eigen::Matrix<double, M, 3>& H, const Eigen::Matrix<double, M, 1>& nu,
                         const Eigen::Matrix<double, M, M>& R, double gate_chi2) {
  const Eigen::Matrix<double, M, M> S_inv = (H * sigma_ * H.transpose() + R).inverse();
  if (nu.dot(S_inv * nu) > gate_chi2) return false;
  const Eigen::Matrix<double, 3, M> K = sigma_ * H.transpose() * S_inv;
  mu_ += K * nu;
  mu_.z() = wrap(mu_.z());
  sigma_ = (Eigen::Matrix3d::Identity() - K * H) * sigma_;
  sigma_ = 0.5 * (sigma_ + sigma_.transpose());
  return true;
}

const WorldState& WorldModel::update(const Input& in) {
  predict(in);
  if (in.perception != nullptr && in.perception->vision.present && !in.down) observe(in);
  WorldState& s = state_;
  s.localised = has_pose_;
  s.pose = {mu_.x(), mu_.y(), wrap(mu_.z())};
  s.covariance = sigma_;
  s.ball_known = ball_.known();
  s.ball_p_m = ball_.position_m();
  s.ball_v_m_s = ball_.velocity_m_s();
  s.ball_age_s = ball_.age_s();
  s.players_known = 0;
  for (std::size_t i = 0; i < kTrackedPlayers; ++i) {
    TrackedPlayer& t = s.players[i];
    t.known = players_[i].known();
    t.p_m = players_[i].position_m();
    t.v_m_s = players_[i].velocity_m_s();
    t.age_s = players_[i].age_s();
    s.players_known += t.known ? 1 : 0;
  }
  return s;
}

void WorldModel::predict(const Input& in) {
  const protocol::Perception* pr = in.perception;
  double dyaw = 0.0;
  if (pr != nullptr && pr->has_gyro && pr->gyro_rad_s.allFinite())
    dyaw = (tilt_of(in.world_R_torso) * pr->gyro_rad_s).z() * in.dt_s;
  const double dx = p_.odometry_scale * in.odometry_m.x(), dy = p_.odometry_scale * in.odometry_m.y();
  const double th = mu_.z(), c = std::cos(th), s = std::sin(th);
  mu_.x() += c * dx - s * dy;
  mu_.y() += s * dx + c * dy;
  mu_.z() = wrap(th + dyaw);
  Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
  F(0, 2) = -s * dx - c * dy;
  F(1, 2) = c * dx - s * dy;
  double sd_t = p_.odometry_noise_fraction * std::hypot(dx, dy) + p_.odometry_noise_m;
  double sd_r = p_.yaw_noise_fraction * std::abs(dyaw) + p_.yaw_noise_rad;
  if (in.down) {
    sd_t += p_.down_noise_m;
    sd_r += p_.down_noise_rad;
  }
  sigma_ = F * sigma_ * F.transpose();
  sigma_.diagonal() += Eigen::Vector3d(sd_t * sd_t, sd_t * sd_t, sd_r * sd_r);

  // The ball rolls on, slowing down; the players walk on.
  ball_.predict(in.dt_s);
  for (MovingPoint& m : players_) m.predict(in.dt_s);
}

void WorldModel::observe(const Input& in) {
  const protocol::Perception& pr = *in.perception;
  const Eigen::Matrix3d level = tilt_of(in.world_R_torso);
  if (std::acos(std::clamp(level(2, 2), -1.0, 1.0)) > p_.max_tilt_rad) return;
  robot::forward_kinematics(kinematics_, pr.joint_angle_rad, fk_);
  const robot::BodyPose& head = fk_.body(robot::BodyId::Head);

  std::array<Eigen::Vector2d, protocol::kLandmarkCount> seen, field;
  int n = 0;
  for (std::size_t i = 0; i < protocol::kLandmarkCount; ++i) {
    if (!pr.vision.landmark_seen[i]) continue;
    const Eigen::Vector3d v = level * torso_vector(pr.vision.landmark[i], head);
    seen[static_cast<std::size_t>(n)] = v.head<2>();
    field[static_cast<std::size_t>(n)] = landmark_position(static_cast<protocol::Landmark>(i)).head<2>();
    ++n;
  }
  state_.landmarks_seen = n;
  state_.landmarks_used = 0;
  const auto refix = [&] {
    const Pose2 f = fit_pose(seen.data(), field.data(), n);
    mu_ = {f.x_m, f.y_m, f.theta_rad};
    sigma_ = Eigen::Vector3d(0.15 * 0.15, 0.15 * 0.15, 0.05 * 0.05).asDiagonal();
    has_pose_ = true;
    rejected_sees_ = 0;
    ++state_.refixes;
  };
  if (!has_pose_) {
    if (n >= 2) refix();
  } else {
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d d = field[static_cast<std::size_t>(k)] - mu_.head<2>();
      const double q = std::max(d.squaredNorm(), 1e-6), r_hat = std::sqrt(q);
      const Eigen::Vector2d& z = seen[static_cast<std::size_t>(k)];
      const double r = z.norm();
      Eigen::Vector2d nu(r - r_hat, wrap(std::atan2(z.y(), z.x()) - wrap(std::atan2(d.y(), d.x()) - mu_.z())));
      Eigen::Matrix<double, 2, 3> H;
      H << -d.x() / r_hat, -d.y() / r_hat, 0.0, d.y() / q, -d.x() / q, -1.0;
      const double sr = p_.range_noise_fraction * r + p_.range_noise_m;
      const Eigen::Matrix2d R = Eigen::Vector2d(sr * sr, p_.bearing_noise_rad * p_.bearing_noise_rad).asDiagonal();
      if (!correct<2>(H, nu, R, p_.gate_chi2)) {
        ++state_.rejected;
        continue;
      }
      ++state_.landmarks_used;
    }
    if (n > 0 && state_.landmarks_used == 0) {
      if (++rejected_sees_ >= p_.refix_after_rejects && n >= 2) refix();
    } else if (n > 0) {
      rejected_sees_ = 0;
    }
  }
  if (!has_pose_) return;
  observe_lines(pr.vision, level, head);
  if (pr.vision.ball_seen) {
    const Eigen::Vector3d v = level * torso_vector(pr.vision.ball, head);
    Eigen::Vector2d z;
    Eigen::Matrix2d R;
    seen_point(v.head<2>(), p_.ball_noise_fraction, p_.ball_noise_m, z, R);
    ball_.observe(z, R);
  }
  observe_players(pr.vision, level, head);
}

void WorldModel::observe_lines(const protocol::Vision& v, const Eigen::Matrix3d& level, const robot::BodyPose& head) {
  state_.lines_seen = static_cast<int>(v.line_count);
  state_.lines_used = 0;
  if (!p_.use_lines) return;
  for (std::size_t k = 0; k < v.line_count; ++k) {
    if (sigma_.topLeftCorner<2, 2>().trace() > 2.0 * p_.line_max_sd_m * p_.line_max_sd_m ||
        sigma_(2, 2) > p_.line_max_heading_sd_rad * p_.line_max_heading_sd_rad)
      return;
    const std::array<Eigen::Vector2d, 2> seen{(level * torso_vector(v.lines[k].begin, head)).head<2>(),
                                              (level * torso_vector(v.lines[k].end, head)).head<2>()};
    if ((seen[1] - seen[0]).norm() < p_.line_min_length_m) continue;
    // The field line it is: the nearest that runs the same way and overlaps it.
    const Eigen::Matrix2d R = rot(mu_.z());
    const Eigen::Vector2d a = mu_.head<2>() + R * seen[0], b = mu_.head<2>() + R * seen[1];
    const Eigen::Vector2d dir = (b - a).normalized();
    const FieldLine* match = nullptr;
    double best = 1e9;
    for (const FieldLine& l : field_lines()) {
      const Eigen::Vector2d o = l.world_begin_m.head<2>(), d = l.world_end_m.head<2>() - o;
      const double len = d.norm();
      const Eigen::Vector2d u = d / len, n(-u.y(), u.x());
      if (std::abs(dir.dot(u)) < std::cos(p_.line_max_angle_rad)) continue;
      const double ta = u.dot(a - o), tb = u.dot(b - o);
      if (std::max(ta, tb) < -0.5 || std::min(ta, tb) > len + 0.5) continue;
      const double cost = std::pow(n.dot(a - o), 2) + std::pow(n.dot(b - o), 2);
      if (cost < best) {
        best = cost;
        match = &l;
      }
    }
    if (match == nullptr) continue;
    const Eigen::Vector2d o = match->world_begin_m.head<2>();
    const Eigen::Vector2d u = (match->world_end_m.head<2>() - o).normalized(), n(-u.y(), u.x());
    bool used = false;
    for (const Eigen::Vector2d& p : seen) {
      // h = n . (t + R(theta) p - o), measured 0; dh/dtheta = n . R'(theta) p, R' = R rotated by 90 deg.
      const Eigen::Vector2d Rp = rot(mu_.z()) * p;
      const Eigen::Matrix<double, 1, 3> H(n.x(), n.y(), n.dot(Eigen::Vector2d(-Rp.y(), Rp.x())));
      const double sd = p_.line_noise_fraction * p.norm() + p_.line_noise_m;
      const Eigen::Matrix<double, 1, 1> nu(-n.dot(mu_.head<2>() + Rp - o));
      used |= correct<1>(H, nu, Eigen::Matrix<double, 1, 1>(sd * sd), p_.line_gate_chi2);
    }
    state_.lines_used += used ? 1 : 0;
  }
}

void WorldModel::observe_players(const protocol::Vision& v, const Eigen::Matrix3d& level, const robot::BodyPose& head) {
  using protocol::BodyPart;
  for (std::size_t k = 0; k < v.player_count; ++k) {
    const protocol::SeenPlayer& sp = v.players[k];
    if (!sp.id || *sp.id < 1 || *sp.id > 11) continue;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int n = 0;
    for (const BodyPart b : {BodyPart::LFoot, BodyPart::RFoot}) {
      const std::size_t i = static_cast<std::size_t>(b);
      if (!sp.part_seen[i]) continue;
      sum += (level * torso_vector(sp.part[i], head)).head<2>();
      ++n;
    }
    if (n == 0) {  // no foot: the head, on the ground
      const std::size_t i = static_cast<std::size_t>(BodyPart::Head);
      if (!sp.part_seen[i]) continue;
      sum = (level * torso_vector(sp.part[i], head)).head<2>();
      n = 1;
    }
    Eigen::Vector2d z;
    Eigen::Matrix2d R;
    seen_point(sum / n, p_.player_noise_fraction, p_.player_noise_m, z, R);
    const bool teammate = team_valid_ && sp.team == team_.view();
    if (teammate && *sp.id == unum_) continue;  // its own feet and arms
    players_[player_slot(teammate, *sp.id)].observe(z, R);
  }
}

void WorldModel::seen_point(const Eigen::Vector2d& robot_v_m, double noise_fraction, double noise_m, Eigen::Vector2d& z,
                            Eigen::Matrix2d& R) const {
  z = mu_.head<2>() + rot(mu_.z()) * robot_v_m;
  const double d = robot_v_m.norm();
  const double sd = noise_fraction * d + noise_m;
  R = Eigen::Matrix2d::Identity() * (sd * sd + d * d * sigma_(2, 2)) + sigma_.topLeftCorner<2, 2>();
}

}  // namespace strider::world
