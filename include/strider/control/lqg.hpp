#pragma once
// LQG controller with integral action (paper, section 4), one instance per axis (sagittal x,
// frontal y), on any of the three dynamics models.
//
// Offline, at construction (start-up):
//   * eq. (6): each cycle of the step ("phase bin" j; one bin for a time-invariant model) is
//     discretised by zero-order hold with mu averaged over the cycle (see dynamics_model.hpp):
//     X(k+1) = A_j X(k) + B_j u(k), y = C X + v, C = I.
//   * Integral action: x_i integrates the error of the position-like states (x_c; and theta_to
//     for the two-mass model), one integrator per input: x_i(k+1) = x_i(k) + dt E (x_est - x_r),
//     E selecting those states. The error system z = [x_est - x_r; x_i] is
//     z(k+1) = [A_j 0; dt E I] z + [B_j; 0] du.
//   * The optimal gain K_j: the DARE of that error system with Q = diag(state weights,
//     integral weights), R = diag(input weights) (discrete, per-cycle weights of the cost
//     J = sum z'Qz + du'R du, the discrete counterpart of the paper's J(u)).
//   * The state estimator: a steady-state Kalman filter, DARE of (A_j', C') with the process
//     noise covariance W and measurement noise covariance V (both diagonal); posterior gain
//     L_j = P C' (C P C' + V)^{-1}.
//   Any DARE that does not converge or leaves a relative residual above 1e-9 throws
//   DareError at start-up, naming the bin and the equation.
//
// Per cycle (step(); allocation-free, fixed-capacity Eigen types):
//   1. update:  x_est = x_pred + L_j (y - C x_pred)       (x_pred from the previous cycle)
//   2. control: u = u_r - K_j [x_est - x_r; x_i]           (paper: u = -K [x~ - x_r; x_i]; the
//               reference input u_r = planned ZMP and torso angular acceleration is the
//               feed-forward, the paper's u is the deviation du)
//   3. integrate: x_i += dt E (x_est - x_r)
//   4. predict: x_pred = A_j x_est + B_j u                 (the estimate for the next cycle)
//
// How the outputs correct the targets that go to IK (used by the walk tick):
//   The robot is position-controlled, so the commanded ZMP and torso acceleration u cannot be
//   sent to it directly; they are realised through the positions the model says they produce.
//   `target` = x_pred = A_j x_est + B_j u is the corrected state for the next cycle:
//     * COM target (per axis) for IK at cycle k+1 = target[0] (same frame as the references;
//       the walk tick turns the COM target into the hip target with the robot's COM offset);
//     * torso lean target (two-mass model) at cycle k+1 = target[2] (sagittal: pitch; frontal:
//       minus roll, see sinusoid_planner.hpp); for the LIPM variants the torso follows the
//       sinusoid planner unchanged.
//   `correction` = target - (A_j x_r + B_j u_r) is the part of the target due to feedback (zero
//   when the estimate is on the reference and the integrator is empty): planned COM/torso
//   (k+1) + correction equals target whenever the reference obeys the model.
//   u (the commanded ZMP) is also reported, for logging and for the emergency check.
//
// Boundary checks: a measurement of the wrong size or with a non-finite entry is rejected
// (status MeasurementRejected): the filter then predicts without an update.

#include <array>
#include <vector>

#include <Eigen/Core>

#include "strider/control/dare.hpp"
#include "strider/planning/dynamics_model.hpp"

namespace strider::control {

using planning::InputMatrix;
using planning::InputVector;
using planning::kMaxInputs;
using planning::kMaxStates;
using planning::StateMatrix;
using planning::StateVector;

inline constexpr int kMaxAugmented = kMaxStates + kMaxInputs;
using GainMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxInputs, kMaxAugmented>;
using IntegralVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxInputs, 1>;

// Per-axis weights and noise. Entries follow the two-mass state order
// [x_c, x_c', theta_to, theta_to'] and input order [p, theta_to'']; the LIPM variants use the
// first two state entries, the first integral entry and the first input entry.
// Default weights: chosen so that the paper's omnidirectional command sequence (through the
// walk's command lag filter) keeps the commanded ZMP within about 60% of the NAO sole on every
// model (tests/control/test_walk_invariants.cpp prints the figure): a ZMP deviation of 1 m costs
// as much as a COM error of 1 m; velocity errors are weighted lightly, since the reference
// velocity of eq. (9) jumps at step boundaries when the command changes.
struct LqgParams {
  std::array<double, kMaxStates> state_weight{1.0, 0.1, 1.0, 0.1};
  std::array<double, kMaxInputs> integral_weight{1.0, 1.0};
  std::array<double, kMaxInputs> input_weight{1.0, 1.0e-4};
  // Noise: the walk measures the COM by FK of the joint angles and the IMU (about 1 mm, 1 cm/s)
  // and the model misses the robot by about as much per cycle; with the paper's Figure 4 set-up
  // (V = 6.25e-4, W tiny) the filter trusts the model so far that on the robot its estimate
  // drifts off the measured COM within a step (tests/control/test_lqg_noise.cpp runs that set-up).
  std::array<double, kMaxStates> process_noise_variance{1e-6, 1e-4, 1e-6, 1e-4};
  std::array<double, kMaxStates> measurement_noise_variance{1e-6, 1e-4, 1e-6, 1e-4};
  double cycle_s = kCycle_s;
};

// One phase bin: the discrete model and the two gains, with their design figures.
struct LqgBin {
  double mu_1_s2 = 0.0;          // mu averaged over the bin's cycle
  StateMatrix a;                 // A_j
  InputMatrix b;                 // B_j
  GainMatrix k;                  // LQR gain on [x_est - x_r; x_i]
  StateMatrix l;                 // Kalman posterior gain
  double lqr_residual = 0.0;     // relative DARE residuals
  double kalman_residual = 0.0;
  double closed_loop_radius = 0.0;  // spectral radius of A_z - B_z K_j
  double estimator_radius = 0.0;    // spectral radius of (I - L_j C) A_j
  Eigen::MatrixXd lqr_x;         // Riccati solutions, kept for tests and logs
  Eigen::MatrixXd kalman_p;      // prior error covariance
};

enum class LqgStatus { Ok, MeasurementRejected };

struct LqgInput {
  double t_s = 0.0;        // time since the start of the step: selects the phase bin
  StateVector measured;    // y: measured state (n)
  StateVector reference;   // x_r(k) (n)
  InputVector reference_input;  // u_r(k) (m): planned ZMP [, torso angular acceleration]
};

struct LqgOutput {
  LqgStatus status = LqgStatus::Ok;
  InputVector input;       // u: commanded ZMP [, torso angular acceleration]
  StateVector estimate;    // x_est(k)
  StateVector target;      // A_j x_est + B_j u: corrected targets for cycle k+1
  StateVector correction;  // target - (A_j x_r + B_j u_r)
};

class LqgController {
 public:
  // Solves every DARE; throws DareError (non-convergence, residual) or std::invalid_argument
  // (a non-positive weight or variance, naming it).
  LqgController(const planning::DynamicsModel& model, const LqgParams& params);

  // Starts the estimator at x0 (n) with an empty integrator.
  void reset(const StateVector& x0);
  [[nodiscard]] LqgOutput step(const LqgInput& in);

  [[nodiscard]] int state_dim() const { return n_; }
  [[nodiscard]] int input_dim() const { return m_; }
  [[nodiscard]] double cycle_s() const { return dt_; }
  [[nodiscard]] int bin_count() const { return static_cast<int>(bins_.size()); }
  [[nodiscard]] int bin_index(double t_s) const;
  [[nodiscard]] const LqgBin& bin(int j) const { return bins_.at(static_cast<std::size_t>(j)); }
  [[nodiscard]] const IntegralVector& integral() const { return integral_; }
  // The estimate for the coming cycle (x_pred) and the integrator: the controller's memory.
  [[nodiscard]] const StateVector& prediction() const { return predicted_; }
  // Replaces that memory (used by change_frame); false, and nothing changed, if a size differs.
  [[nodiscard]] bool set_memory(const StateVector& prediction, const IntegralVector& integral);
  // Index of the state integrated by integrator i (0: x_c, 1: theta_to).
  [[nodiscard]] static int integrated_state(int i) { return 2 * i; }

 private:
  int n_ = 0;
  int m_ = 0;
  double dt_ = 0.0;
  std::vector<LqgBin> bins_;  // built at start-up, read-only afterwards
  StateVector predicted_;
  IntegralVector integral_;
};

// Frames. The two axis controllers work in one horizontal frame chosen by the walk tick; the
// recommended one is the current support foot's (x forward, y left), so that the sagittal
// and frontal torso leans of the sinusoid planner stay on their axes while the robot turns. At
// a step switch the tick re-expresses the planners' inputs in the new support foot's frame and
// calls change_frame so that the controllers' memory follows: with the new frame's origin
// (origin_x_m, origin_y_m) and yaw_rad given in the old frame, positions map to
// R(-yaw) (p - origin) and every other state (velocities, torso leans and their rates, the
// integrated errors) to R(-yaw) v. Allocation-free; false (nothing changed) if the two
// controllers' dimensions differ.
[[nodiscard]] bool change_frame(LqgController& x_axis, LqgController& y_axis, double yaw_rad, double origin_x_m,
                  double origin_y_m);

}  // namespace strider::control
