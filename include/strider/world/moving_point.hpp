#pragma once
// A point moving on the ground (the ball, another player), tracked by a constant-velocity
// Kalman filter over (x, y, vx, vy) in the field frame. The velocity decays by exp(-friction t)
// between sightings: the server's rolling ball slows so; for a player it makes an unseen
// player's velocity die out instead of carrying it off the field. A sighting far outside the
// prediction (the referee put the ball elsewhere, a player was moved) restarts the track where it
// is seen, at rest, instead of turning the jump into a velocity. Fixed-size, no allocation.

#include <Eigen/Core>

namespace strider::world {

struct MovingPointParams {
  double friction_per_s = 0.0;       // the velocity decays by exp(-this t)
  double accel_noise_m_s2 = 1.0;     // process noise: white acceleration
  double initial_speed_sd_m_s = 1.0; // the velocity's SD when a track (re)starts
  double forget_s = 3.0;             // unseen this long: no estimate (the next sighting restarts it)
  double restart_chi2 = 25.0;        // a sighting this far from the prediction (squared Mahalanobis,
                                     // 2 dof) restarts the track there: the object was moved
};

class MovingPoint {
 public:
  explicit MovingPoint(const MovingPointParams& p = {}) : p_(p) {}

  void predict(double dt_s);
  // A sighting at z (field frame) with covariance R; restarts a track that is not known() or that
  // it lies restart_chi2 away from.
  void observe(const Eigen::Vector2d& z, const Eigen::Matrix2d& R);
  void forget() { has_ = false; }

  bool known() const { return has_ && age_s_ <= p_.forget_s; }
  Eigen::Vector2d position_m() const { return x_.head<2>(); }
  Eigen::Vector2d velocity_m_s() const { return x_.tail<2>(); }
  const Eigen::Matrix4d& covariance() const { return sigma_; }
  double age_s() const { return age_s_; }  // since the last sighting

 private:
  MovingPointParams p_;
  Eigen::Vector4d x_ = Eigen::Vector4d::Zero();
  Eigen::Matrix4d sigma_ = Eigen::Matrix4d::Identity();
  bool has_ = false;
  double age_s_ = 0.0;
};

}  // namespace strider::world
