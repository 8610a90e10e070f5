#include "strider/scenario/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "strider/planning/walk_params.hpp"
#include "strider/walk/state_machine.hpp"

namespace strider::scenario {

bool is_fallen(double torso_z_m, double torso_tilt_rad) {
  return torso_tilt_rad > kFallTilt_rad || torso_z_m < kFallHeight_m;
}

std::size_t first_fall(std::span<const CycleRow> rows) {
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i].fallen) return i;
  return rows.size();
}

int emergency_entries(std::span<const CycleRow> rows) {
  const int emergency = static_cast<int>(walk::WalkState::Emergency);
  int n = 0;
  for (std::size_t i = 0; i < rows.size(); ++i)
    n += rows[i].walk_state == emergency && (i == 0 || rows[i - 1].walk_state != emergency) ? 1 : 0;
  return n;
}

double angle_difference(double a_rad, double b_rad) {
  double d = std::remainder(a_rad - b_rad, 2.0 * std::numbers::pi);
  if (d <= -std::numbers::pi) d += 2.0 * std::numbers::pi;
  return d;
}

Velocity achieved_velocity(std::span<const CycleRow> rows, double t0_s, double t1_s) {
  Velocity v;
  double fwd = 0.0, lat = 0.0, yaw = 0.0, time = 0.0;
  const CycleRow* prev = nullptr;
  for (const CycleRow& r : rows) {
    if (r.time_s < t0_s || r.time_s >= t1_s) {
      prev = nullptr;
      continue;
    }
    if (prev != nullptr) {
      const double dx = r.torso_x_m - prev->torso_x_m;
      const double dy = r.torso_y_m - prev->torso_y_m;
      const double c = std::cos(prev->torso_yaw_rad), s = std::sin(prev->torso_yaw_rad);
      fwd += dx * c + dy * s;
      lat += -dx * s + dy * c;
      yaw += angle_difference(r.torso_yaw_rad, prev->torso_yaw_rad);
      time += r.time_s - prev->time_s;
    }
    prev = &r;
  }
  if (time <= 0.0) return v;
  v.forward_m_s = fwd / time;
  v.lateral_m_s = lat / time;
  v.yaw_rate_rad_s = yaw / time;
  v.duration_s = time;
  return v;
}

Velocity commanded_velocity(double x_m, double y_m, double alpha_rad, double step_period_s) {
  Velocity v;
  v.forward_m_s = x_m / step_period_s;
  v.lateral_m_s = y_m / (2.0 * step_period_s);
  v.yaw_rate_rad_s = planning::turn_rate_for_step_angle(alpha_rad, step_period_s);
  return v;
}

double ga_fitness(double dx_m, double dy_m, bool fallen) {
  // eq. (10): f(phi) = -|dx| + |dy| + eps
  return -std::abs(dx_m) + std::abs(dy_m) + (fallen ? kFallPenalty : 0.0);
}

double ppo_return(std::span<const CycleRow> rows, double k) {
  double sum = 0.0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i].fallen) break;
    const double vx = rows[i].torso_x_m - rows[i - 1].torso_x_m;
    const double vy = rows[i].torso_y_m - rows[i - 1].torso_y_m;
    // eq. (11): r = max(v . o, 0) + k
    const double along = vx * std::cos(rows[i].torso_yaw_rad) + vy * std::sin(rows[i].torso_yaw_rad);
    sum += std::max(along, 0.0) + k;
  }
  return sum;
}

double joint_angular_displacement_rad(std::span<const CycleRow> rows, std::span<const JointId> joints) {
  double sum = 0.0;
  for (std::size_t i = 1; i < rows.size(); ++i)
    for (JointId j : joints)
      sum += std::abs(rows[i].joint_angle_rad[index(j)] - rows[i - 1].joint_angle_rad[index(j)]);
  return sum;
}

std::vector<double> section_angular_displacement_rad(std::span<const CycleRow> rows,
                                                     std::span<const JointId> joints, double section_m,
                                                     std::size_t sections) {
  if (!(section_m > 0.0) || sections == 0)
    throw std::invalid_argument("section_angular_displacement_rad: section_m must be > 0 and sections >= 1");
  std::vector<double> sum(sections, 0.0);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double d = std::hypot(rows[i].torso_x_m - rows.front().torso_x_m, rows[i].torso_y_m - rows.front().torso_y_m);
    const auto k = std::min(static_cast<std::size_t>(d / section_m), sections - 1);
    for (JointId j : joints) sum[k] += std::abs(rows[i].joint_angle_rad[index(j)] - rows[i - 1].joint_angle_rad[index(j)]);
  }
  return sum;
}

double path_length_m(std::span<const CycleRow> rows) {
  double path = 0.0;
  for (std::size_t i = 1; i < rows.size(); ++i)
    path += std::hypot(rows[i].torso_x_m - rows[i - 1].torso_x_m, rows[i].torso_y_m - rows[i - 1].torso_y_m);
  return path;
}

double ground_distance_m(std::span<const CycleRow> rows) {
  if (rows.empty()) return 0.0;
  return std::hypot(rows.back().torso_x_m - rows.front().torso_x_m,
                    rows.back().torso_y_m - rows.front().torso_y_m);
}

double max_lateral_deviation_m(std::span<const CycleRow> rows, double heading_rad) {
  if (rows.empty()) return 0.0;
  const double c = std::cos(heading_rad), s = std::sin(heading_rad);
  double worst = 0.0;
  for (const CycleRow& r : rows) {
    const double dx = r.torso_x_m - rows.front().torso_x_m;
    const double dy = r.torso_y_m - rows.front().torso_y_m;
    worst = std::max(worst, std::abs(-dx * s + dy * c));
  }
  return worst;
}

double rms_difference(std::span<const double> a, std::span<const double> b) {
  const std::size_t n = std::min(a.size(), b.size());
  if (n == 0) return 0.0;
  double ss = 0.0;
  for (std::size_t i = 0; i < n; ++i) ss += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(ss / static_cast<double>(n));
}

double largest_survived_impulse(std::span<const PushTrial> trials) {
  std::vector<PushTrial> sorted(trials.begin(), trials.end());
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const PushTrial& a, const PushTrial& b) { return a.impulse_n_s < b.impulse_n_s; });
  double best = 0.0;
  for (const PushTrial& t : sorted) {
    if (!t.survived) break;
    best = t.impulse_n_s;
  }
  return best;
}

EndRate end_rate(std::span<const EpisodeEnd> episodes, double start_s, double end_s) {
  EndRate r;
  r.start_s = start_s;
  r.end_s = end_s;
  for (const EpisodeEnd& e : episodes) {
    if (!(e.length_s > start_s)) continue;
    ++r.going;
    r.exposure_s += std::min(e.length_s, end_s) - start_s;
    if (e.ended && e.length_s <= end_s) ++r.ended;
  }
  r.rate_per_s = r.exposure_s > 0.0 ? static_cast<double>(r.ended) / r.exposure_s : 0.0;
  return r;
}

std::vector<EndRate> end_rate_bins(std::span<const EpisodeEnd> episodes, double bin_s) {
  if (!(bin_s > 0.0)) throw std::invalid_argument("end_rate_bins: bin_s must be > 0");
  double longest = 0.0;
  for (const EpisodeEnd& e : episodes) longest = std::max(longest, e.length_s);
  std::vector<EndRate> out;
  for (std::size_t k = 0; static_cast<double>(k) * bin_s < longest; ++k)
    out.push_back(end_rate(episodes, static_cast<double>(k) * bin_s, static_cast<double>(k + 1) * bin_s));
  return out;
}

MeanSd mean_sd(std::span<const double> values) {
  MeanSd m;
  m.n = values.size();
  if (values.empty()) return m;
  double sum = 0.0;
  for (double v : values) sum += v;
  m.mean = sum / static_cast<double>(values.size());
  if (values.size() < 2) return m;
  double ss = 0.0;
  for (double v : values) ss += (v - m.mean) * (v - m.mean);
  m.sd = std::sqrt(ss / static_cast<double>(values.size() - 1));
  return m;
}

}  // namespace strider::scenario
