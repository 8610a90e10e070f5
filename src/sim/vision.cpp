// The server's RestrictedVisionPerceptor (DynamicAxisPercept + SenseLine), reimplemented from its
// description in ../include/strider/sim/vision.hpp.
#include "strider/sim/vision.hpp"

#include <cmath>
#include <numbers>
#include <optional>

#include "strider/common/units.hpp"

namespace strider::sim {
namespace {

constexpr double kFocalLength_m = 0.1;

double normalize_deg(double deg) {
  while (deg > 180.0) deg -= 360.0;
  while (deg <= -180.0) deg += 360.0;
  return deg;
}

// Point relative to the camera, in the head's SimSpark axes.
struct Observed {
  Eigen::Vector3d rel = Eigen::Vector3d::Zero();
  double dist_m = 0.0;
  double theta_deg = 0.0;  // horizontal
  double phi_deg = 0.0;    // vertical
};

void angles_of(Observed& o) {
  o.theta_deg = normalize_deg(rad_to_deg(std::atan2(o.rel.y(), o.rel.x())) - 90.0);
  o.phi_deg = rad_to_deg(std::atan2(o.rel.z(), std::hypot(o.rel.x(), o.rel.y())));
}

bool in_view(const Observed& o) {
  return std::abs(o.theta_deg) <= Camera::kHalfViewCone_deg &&
         std::abs(o.phi_deg) <= Camera::kHalfViewCone_deg;
}

// The line end point test of the server (CheckVisuable): angles and distance from rel.
bool visible(Observed& o) {
  angles_of(o);
  o.dist_m = o.rel.norm();
  if (o.dist_m <= Camera::kMinDistance_m) return false;
  return in_view(o);
}

protocol::Polar to_polar(const Observed& o) {
  return {o.dist_m, deg_to_rad(o.theta_deg), deg_to_rad(o.phi_deg)};
}

// 2-D segment intersection (end points included).
std::optional<Eigen::Vector2d> intersect(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                                         const Eigen::Vector2d& q0, const Eigen::Vector2d& q1) {
  const Eigen::Vector2d r = p1 - p0;
  const Eigen::Vector2d s = q1 - q0;
  const double den = r.x() * s.y() - r.y() * s.x();
  if (den == 0.0) return std::nullopt;
  const Eigen::Vector2d qp = q0 - p0;
  const double t = (qp.x() * s.y() - qp.y() * s.x()) / den;
  const double u = (qp.x() * r.y() - qp.y() * r.x()) / den;
  if (t < 0.0 || t > 1.0 || u < 0.0 || u > 1.0) return std::nullopt;
  return p0 + t * r;
}

double triangle_angle(double adjacent1, double adjacent2, double opposite) {
  return std::acos((adjacent1 * adjacent1 + adjacent2 * adjacent2 - opposite * opposite) /
                   (2.0 * adjacent1 * adjacent2));
}

// Clips a line whose end points are not both in view to the image window; returns false when
// nothing of it is visible. b, e: end points relative to the camera (head axes).
bool clip_line(Observed& b, Observed& e) {
  bool see_b = visible(b);
  bool see_e = visible(e);
  if (see_b && see_e) return true;

  Eigen::Vector3d bp3 = b.rel;
  Eigen::Vector3d ep3 = e.rel;
  // Cut the part behind the focal plane (y < f).
  if (bp3.y() < kFocalLength_m && ep3.y() >= kFocalLength_m) {
    const double t = (kFocalLength_m - ep3.y()) / (bp3.y() - ep3.y());
    bp3 = ep3 + (bp3 - ep3) * t;
  } else if (ep3.y() < kFocalLength_m && bp3.y() >= kFocalLength_m) {
    const double t = (kFocalLength_m - bp3.y()) / (ep3.y() - bp3.y());
    ep3 = bp3 + (ep3 - bp3) * t;
  }
  if (!(bp3.y() > 0.0 && ep3.y() > 0.0)) return false;

  // Project onto the image plane (x right, z up at y = f) and intersect with the window edges.
  const double half = std::tan(deg_to_rad(Camera::kHalfViewCone_deg)) * kFocalLength_m;
  const Eigen::Vector2d ru(half, half), rb(half, -half), lu(-half, half), lb(-half, -half);
  const std::array<std::array<Eigen::Vector2d, 2>, 4> window{{{lu, ru}, {lb, rb}, {lu, lb}, {ru, rb}}};
  const Eigen::Vector2d bp = Eigen::Vector2d(bp3.x(), bp3.z()) * kFocalLength_m / bp3.y();
  const Eigen::Vector2d ep = Eigen::Vector2d(ep3.x(), ep3.z()) * kFocalLength_m / ep3.y();

  // The crossing X on the 3-D segment follows from the triangle camera C, end E, begin B and
  // the crossing's image Xf (law of sines).
  const double cb = bp3.norm();
  const double ce = ep3.norm();
  const double be = (bp3 - ep3).norm();
  const double ceb = triangle_angle(be, ce, cb);
  const Eigen::Vector3d ef(ep.x(), kFocalLength_m, ep.y());
  const double cef = ef.norm();

  std::array<Eigen::Vector3d, 2> x{};
  int found = 0;
  for (std::size_t i = 0; i < window.size() && found < 2; ++i) {
    const auto ip = intersect(bp, ep, window[i][0], window[i][1]);
    if (!ip) continue;
    const Eigen::Vector3d xf(ip->x(), kFocalLength_m, ip->y());
    const double cxf = xf.norm();
    const double xfef = (xf - ef).norm();
    const double xfcef = triangle_angle(cxf, cef, xfef);
    const double cxe = std::numbers::pi - ceb - xfcef;
    const double ex = ce / std::sin(cxe) * std::sin(xfcef);
    x[static_cast<std::size_t>(found++)] = ep3 + (bp3 - ep3) * (ex / be);
  }
  if (found == 2) {
    b.rel = x[0];
    visible(b);
    e.rel = x[1];
    visible(e);
    see_b = see_e = true;
  } else if (found == 1) {
    if (!see_b) {
      b.rel = x[0];
      visible(b);
      see_b = true;
    } else {
      e.rel = x[0];
      visible(e);
      see_e = true;
    }
  }
  return see_b && see_e;
}

std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

}  // namespace



NoiseSource::NoiseSource(std::uint64_t seed) {
  std::uint64_t x = seed;
  for (auto& s : s_) s = splitmix64(x);
}

std::uint64_t NoiseSource::next() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double NoiseSource::uniform(double lo, double hi) {
  const double u = static_cast<double>(next() >> 11) * 0x1.0p-53;  // [0, 1)
  return lo + (hi - lo) * u;
}

double NoiseSource::normal(double sigma) {
  if (has_spare_) {
    has_spare_ = false;
    return sigma * spare_;
  }
  double u1 = 0.0;
  do u1 = uniform(0.0, 1.0);
  while (u1 <= 0.0);
  const double u2 = uniform(0.0, 1.0);
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(2.0 * std::numbers::pi * u2);
  has_spare_ = true;
  return sigma * r * std::cos(2.0 * std::numbers::pi * u2);
}

Camera::Camera(bool noise, std::uint64_t seed) : noise_(noise), rng_(seed) {
  // The calibration offset is drawn once, whether or not noise is on (as the server does when
  // it sets its noise parameters); it is applied only with noise.
  error_m_ = {rng_.uniform(-kCalibrationError_m, kCalibrationError_m),
              rng_.uniform(-kCalibrationError_m, kCalibrationError_m),
              rng_.uniform(-kCalibrationError_m, kCalibrationError_m)};
}

void Camera::sense(const CameraPose& camera, const Eigen::Vector3d& world_p_ball_m,
                   std::span<const VisiblePlayer> players, protocol::Vision& out) {
  out = protocol::Vision{};
  out.present = true;
  const Eigen::Matrix3d head_R_world = camera.world_R_simspark.transpose();
  const Eigen::Vector3d offset = noise_ ? error_m_ : Eigen::Vector3d::Zero();

  auto add_noise = [this](Observed& o) {
    if (!noise_) return;
    o.dist_m += rng_.normal(kSigmaDistance) * o.dist_m / 100.0;
    o.theta_deg += rng_.normal(kSigmaHorizontal_deg);
    o.phi_deg += rng_.normal(kSigmaVertical_deg);
  };
  // An object (flag, post, ball, body part): distance before the calibration offset, angles
  // after it.
  auto observe = [&](const Eigen::Vector3d& world_p) -> std::optional<Observed> {
    const Eigen::Vector3d rel_world = world_p - camera.world_p_m;
    Observed o;
    o.dist_m = rel_world.norm();
    const Eigen::Vector3d rel_cal = rel_world + offset;
    if (rel_cal.norm() <= kMinDistance_m) return std::nullopt;
    o.rel = head_R_world * rel_cal;
    angles_of(o);
    if (!in_view(o)) return std::nullopt;
    add_noise(o);
    return o;
  };
  auto push_order = [&out](protocol::SeenKind kind, std::size_t index) {
    if (out.order_count < out.order.size())
      out.order[out.order_count++] = {kind, static_cast<std::uint8_t>(index)};
  };

  for (const auto& lm : field_landmarks()) {
    if (const auto o = observe(lm.world_p_m)) {
      const auto i = static_cast<std::size_t>(lm.id);
      out.landmark[i] = to_polar(*o);
      out.landmark_seen[i] = true;
      push_order(protocol::SeenKind::Landmark, i);
    }
  }
  if (const auto o = observe(world_p_ball_m)) {
    out.ball = to_polar(*o);
    out.ball_seen = true;
    push_order(protocol::SeenKind::Ball, 0);
  }
  for (const auto& p : players) {
    protocol::SeenPlayer seen;
    bool any = false;
    for (std::size_t k = 0; k < protocol::kBodyPartCount; ++k) {
      if (const auto o = observe(p.world_p_part_m[k])) {
        seen.part[k] = to_polar(*o);
        seen.part_seen[k] = true;
        any = true;
      }
    }
    if (!any) continue;
    if (out.player_count == out.players.size()) {
      ++out.overflow_count;
      continue;
    }
    seen.team = p.team;
    seen.id = p.unum;
    push_order(protocol::SeenKind::Player, out.player_count);
    out.players[out.player_count++] = seen;
  }
  // Lines: the camera position moved by minus the offset, i.e. the same +offset on the
  // relative positions.
  for (const auto& line : field_lines()) {
    Observed b;
    Observed e;
    b.rel = head_R_world * (line.world_begin_m - camera.world_p_m + offset);
    e.rel = head_R_world * (line.world_end_m - camera.world_p_m + offset);
    if (!clip_line(b, e)) continue;
    add_noise(b);
    add_noise(e);
    if (out.line_count == out.lines.size()) {
      ++out.overflow_count;
      continue;
    }
    push_order(protocol::SeenKind::Line, out.line_count);
    out.lines[out.line_count++] = {to_polar(b), to_polar(e)};
  }
}

}  // namespace strider::sim
