// The scenarios' runner: the Episode, episodes on worker threads, run_command_sequence.
#include "scenarios/runner.hpp"

#include <atomic>
#include <limits>
#include <chrono>
#include <mutex>

#include "strider/common/threads.hpp"
#include "strider/common/units.hpp"
#include "strider/walk/state_machine.hpp"

namespace strider::scenario {

namespace detail {

Episode::Episode(ScenarioWorld& world, const walk::WalkEngineConfig& config, const std::optional<policy::Mlp>& network,
                 int episode, std::size_t max_cycles)
    : world_(world),
      engine_(world.model(), config, network ? policy::ResidualPolicy(*network) : policy::ResidualPolicy()),
      servo_(control::servo_limits(world.model()), config.machine.servo),
      episode_(episode) {
  log_.reserve(max_cycles + static_cast<std::size_t>(kSettle_s / kCycle_s) + 2);
}

void Episode::start(double x_m, double y_m, double yaw_rad) {
  world_.place(x_m, y_m, yaw_rad);
  world_.set_play_mode(protocol::PlayMode::PlayOn);
  engine_.set_command({}, false);
  const int n = static_cast<int>(std::lround(kSettle_s / kCycle_s));
  for (int i = 0; i < n; ++i) world_.step(walk::tick_alone(engine_, servo_, world_.perception()));
  t0_s_ = world_.truth().time_s;
}

bool Episode::cycle(const WalkCommand& command, bool walk) {
  engine_.set_command(command, walk);
  const protocol::EffectorCommand& out = walk::tick_alone(engine_, servo_, world_.perception());
  // The attitude the perception describes, before the step: the estimate is compared with it.
  const Eigen::Matrix3d perceived_R_torso = world_.truth().world_R_torso;
  world_.step(out);
  record(command, walk, perceived_R_torso);
  return log_.rows().back().fallen;
}

void Episode::record(const WalkCommand& command, bool walk, const Eigen::Matrix3d& perceived_R_torso) {
  const walk::WalkTelemetry& tm = engine_.telemetry();
  const GroundTruth& gt = world_.truth();
  CycleRow r;
  r.time_s = gt.time_s - t0_s_;
  r.episode = episode_;
  r.cmd_x_m = command.step_length_m;
  r.cmd_y_m = command.step_width_m;
  r.cmd_alpha_rad = command.step_angle_rad;
  r.walk = walk;
  r.walk_state = static_cast<int>(tm.phase.state);
  r.support_left = tm.phase.support == Side::Left ? 1 : 0;
  r.emergency_cause = static_cast<int>(tm.phase.cause);
  r.com_ref_x_m = tm.reference.plan_p_com_m.x();
  r.com_ref_y_m = tm.reference.plan_p_com_m.y();
  r.com_ref_z_m = tm.reference.plan_p_com_m.z();
  r.com_est_x_m = tm.measured.plan_p_com_m.x();
  r.com_est_y_m = tm.measured.plan_p_com_m.y();
  r.com_est_z_m = tm.measured.plan_p_com_m.z();
  r.zmp_ref_x_m = tm.reference.plan_p_zmp_m.x();
  r.zmp_ref_y_m = tm.reference.plan_p_zmp_m.y();
  r.zmp_cmd_x_m = tm.control.plan_p_zmp_m.x();
  r.zmp_cmd_y_m = tm.control.plan_p_zmp_m.y();
  const planning::FeetState& feet = engine_.feet();
  r.left_x_m = feet.left.pose.x_m;
  r.left_y_m = feet.left.pose.y_m;
  r.left_yaw_rad = feet.left.pose.theta_rad;
  r.right_x_m = feet.right.pose.x_m;
  r.right_y_m = feet.right.pose.y_m;
  r.right_yaw_rad = feet.right.pose.theta_rad;
  r.joint_target_rad = tm.policy.joint_target_rad;
  r.joint_angle_rad = world_.perception().joint_angle_rad;
  r.torso_x_m = gt.world_p_torso_m.x();
  r.torso_y_m = gt.world_p_torso_m.y();
  r.torso_z_m = gt.world_p_torso_m.z();
  r.torso_yaw_rad = gt.yaw_rad();
  r.torso_tilt_rad = gt.tilt_rad();
  r.com_x_m = gt.world_p_com_m.x();
  r.com_y_m = gt.world_p_com_m.y();
  r.com_z_m = gt.world_p_com_m.z();
  r.fallen = is_fallen(r.torso_z_m, r.torso_tilt_rad) || (!log_.empty() && log_.rows().back().fallen);
  r.frozen_joints = gt.frozen_joints;
  const Eigen::Vector3d up_est = tm.estimate.world_R_torso.transpose().col(2);
  const Eigen::Vector3d up_true = perceived_R_torso.transpose().col(2);
  const Eigen::Vector3d tilt_error = up_est.cross(up_true);
  r.tilt_error_x_rad = tilt_error.x();
  r.tilt_error_y_rad = tilt_error.y();
  r.attitude_corrected = tm.estimate.attitude_corrected;
  const bool has_feet = gt.body_count > 0;
  const auto foot = [&](robot::BodyId b, int axis) {
    return has_feet ? gt.world_p_body_m[static_cast<std::size_t>(b)][axis] : std::numeric_limits<double>::quiet_NaN();
  };
  r.left_foot_x_m = foot(robot::BodyId::LFoot, 0);
  r.left_foot_y_m = foot(robot::BodyId::LFoot, 1);
  r.right_foot_x_m = foot(robot::BodyId::RFoot, 0);
  r.right_foot_y_m = foot(robot::BodyId::RFoot, 1);
  log_.push(r);
}

Incidents incidents_of(std::span<const CycleRow> rows) {
  Incidents i;
  i.first_fall = first_fall(rows);
  i.fell = i.first_fall < rows.size();
  if (i.fell) i.fall_time_s = rows[i.first_fall].time_s;
  i.emergencies = emergency_entries(rows);
  return i;
}

void for_each_episode(int n, const RunOptions& options, std::string_view name, const std::function<void(int)>& fn) {
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  const auto start = std::chrono::steady_clock::now();
  std::mutex print_mutex;
  const auto worker = [&](std::size_t) {
    for (int e = next++; e < n; e = next++) {
      try {
        fn(e);
      } catch (...) {
        next = n;  // the other threads stop after their current episode; on_threads rethrows
        throw;
      }
      const int d = ++done;
      if (options.progress) {
        const std::lock_guard<std::mutex> lock(print_mutex);
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double rate = d / std::max(elapsed, 1e-9);
        std::fprintf(stderr, "\r%.*s: %d/%d episodes, %.2f episodes/s, %.0f s left   ",
                     static_cast<int>(name.size()), name.data(), d, n, rate, (n - d) / rate);
        if (d == n) std::fprintf(stderr, "\n");
      }
    }
  };
  on_threads(std::clamp<unsigned>(options.threads, 1u, static_cast<unsigned>(std::max(n, 1))), worker);
}

}  // namespace detail

RunLog run_command_sequence(ScenarioWorld& world, const walk::WalkEngineConfig& config,
                            const std::vector<CommandSegment>& segments, double x_m, double y_m,
                            double yaw_rad, const std::optional<policy::Mlp>& policy) {
  double total = 0.0;
  for (const auto& s : segments) total += s.duration_s;
  detail::Episode ep(world, config, policy, 0, detail::cycles_for(total));
  ep.start(x_m, y_m, yaw_rad);
  double end = 0.0;
  for (const auto& s : segments) {
    end += s.duration_s;
    while (ep.time_s() < end - 1e-9)
      if (ep.cycle(s.command, s.walk)) return std::move(ep.log());
  }
  return std::move(ep.log());
}

StabilityRun run_stability_course(ScenarioWorld& world, const walk::WalkEngineConfig& config, std::uint64_t seed,
                                  double cap_s, bool end_at_emergency, const std::optional<policy::Mlp>& policy,
                                  int episode) {
  StabilityCourse course(config.walk.planners);
  StabilityRun r;
  r.start = course.reset(seed);
  detail::Episode ep(world, config, policy, episode, detail::cycles_for(cap_s));
  ep.start(r.start.x_m, r.start.y_m, r.start.yaw_rad);
  while (ep.time_s() < cap_s) {
    if (stability_fell(ep.truth()) && ep.time_s() > 0.0) {
      r.ended_low = true;
      break;
    }
    ep.cycle(course.command(ep.truth()), true);
    if (end_at_emergency && ep.log().rows().back().walk_state == static_cast<int>(walk::WalkState::Emergency)) {
      r.ended_emergency = true;
      break;
    }
    if (stability_frozen(ep.truth())) {
      r.ended_frozen = true;
      break;
    }
  }
  r.log = std::move(ep.log());
  return r;
}

}  // namespace strider::scenario
