#pragma once
// Metrics of scenario runs, computed from the per-cycle log (ground truth columns) alone, so each
// can be checked on a synthetic log with a known answer.

#include <cstddef>
#include <span>
#include <vector>

#include "strider/scenario/run_log.hpp"

namespace strider::scenario {

// The robot has fallen: torso tilted more than kFallTilt_rad or its centre below kFallHeight_m.
inline constexpr double kFallTilt_rad = 1.0;
inline constexpr double kFallHeight_m = 0.25;
bool is_fallen(double torso_z_m, double torso_tilt_rad);

// Index of the first fallen row, or rows.size().
std::size_t first_fall(std::span<const CycleRow> rows);

// How often the walk entered its Emergency state in the rows (a row in Emergency after one not).
int emergency_entries(std::span<const CycleRow> rows);

// Velocity achieved over the rows with time in [t0_s, t1_s): each cycle's torso displacement
// projected on the torso heading of that cycle (forward) and its left normal (lateral), summed
// and divided by the time covered; yaw rate = unwrapped heading change / time.
struct Velocity {
  double forward_m_s = 0.0;
  double lateral_m_s = 0.0;
  double yaw_rate_rad_s = 0.0;
  double duration_s = 0.0;  // time actually covered by the rows (0: no rows)
};
Velocity achieved_velocity(std::span<const CycleRow> rows, double t0_s, double t1_s);

// The velocity a walk command asks for (footstep_planner.hpp): the body advances X per step,
// the feet move by Y per two steps, the robot turns by alpha per two steps; step_period_s is
// single support + double support.
Velocity commanded_velocity(double x_m, double y_m, double alpha_rad, double step_period_s);

// Smallest signed difference a - b of two angles, in (-pi, pi].
double angle_difference(double a_rad, double b_rad);

// eq. (10): f = -|dx| + |dy| + eps, eps = 100 if the robot fell, else 0 (dx, dy: distance
// covered along the field's x and y axes). Lower is better.
inline constexpr double kFallPenalty = 100.0;
double ga_fitness(double dx_m, double dy_m, bool fallen);

// eq. (11) summed over the rows: r = max(v . o, 0) + k per cycle, v = P_t - P_{t-1} (torso on
// the ground), o = the torso's heading unit vector; k = 0.01 (the paper's). Rows after a fall
// are not counted.
inline constexpr double kAliveReward = 0.01;
double ppo_return(std::span<const CycleRow> rows, double k = kAliveReward);

// Sum over consecutive rows of |q_t - q_{t-1}| over the given joints (measured angles).
double joint_angular_displacement_rad(std::span<const CycleRow> rows, std::span<const JointId> joints);

// The same sum per section of the path (paper, Figure 11: per metre of a straight walk): the
// displacement from row i-1 to row i counts in section floor(d_i / section_m), d_i = the ground
// distance of row i's torso from the first row's; the last section also takes anything beyond.
// Returns `sections` sums. Throws std::invalid_argument unless section_m > 0 and sections >= 1.
std::vector<double> section_angular_displacement_rad(std::span<const CycleRow> rows,
                                                     std::span<const JointId> joints, double section_m,
                                                     std::size_t sections);

// Distance on the ground from the first row's torso to the last one's.
double ground_distance_m(std::span<const CycleRow> rows);

// Length of the torso's path on the ground: the sum of its displacements between rows.
double path_length_m(std::span<const CycleRow> rows);

// Largest distance on the ground of the torso from the line through the first row's torso
// along direction heading_rad.
double max_lateral_deviation_m(std::span<const CycleRow> rows, double heading_rad);

// Root mean square of a_i - b_i over the common length (0 for no samples).
double rms_difference(std::span<const double> a, std::span<const double> b);

// One push of the push scenario: its impulse and whether the robot was up at the episode's end.
struct PushTrial {
  double impulse_n_s = 0.0;
  bool survived = false;
};
// The largest impulse survived in a growing sequence: the trials are sorted by impulse, and the
// answer is the impulse of the last survived trial before the first fall (0 if the smallest
// already falls). Later survivals after a fall do not count.
double largest_survived_impulse(std::span<const PushTrial> trials);

// How the episodes of a batch end over time (a life table). An episode lasts length_s and either
// ended then (a fall, say) or was stopped without ending (the time cap). The rate of a window
// (t0, t1] is the ends in it per second of episode time spent in it: ends / sum over episodes of
// the part of the window they lasted (0 where no episode lasted beyond t0).
struct EpisodeEnd {
  double length_s = 0.0;
  bool ended = true;  // false: stopped without ending (censored)
};
struct EndRate {
  double start_s = 0.0, end_s = 0.0;
  std::size_t going = 0;    // episodes that lasted beyond start_s
  std::size_t ended = 0;    // episodes that ended in (start_s, end_s]
  double exposure_s = 0.0;  // episode time spent in the window
  double rate_per_s = 0.0;  // ended / exposure_s
};
EndRate end_rate(std::span<const EpisodeEnd> episodes, double start_s, double end_s);
// Consecutive windows of bin_s from 0 up to the longest episode. Throws std::invalid_argument
// unless bin_s > 0.
std::vector<EndRate> end_rate_bins(std::span<const EpisodeEnd> episodes, double bin_s);

struct MeanSd {
  double mean = 0.0;
  double sd = 0.0;   // sample standard deviation (n - 1); 0 for fewer than two values
  std::size_t n = 0;
};
MeanSd mean_sd(std::span<const double> values);

}  // namespace strider::scenario
