#pragma once
// Open-loop replay of a dynamic recording (../shared/simspark/reference/dynamic/README.md):
// the documented initial state at t = 1.00, the command of row 0.98 already in flight, then
// one step per row with that row's exact command string; compared with the next rows. An
// optional observer sees the world after each step.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

#include <Eigen/Geometry>

#include "replay_data.hpp"
#include "strider/robot/robot_model.hpp"
#include "strider/sim/world.hpp"
#include "strider_test_paths.hpp"

namespace strider::sim::testing {

inline robot::RobotModel nao(int type) {
  return robot::load_robot_model(strider::testing::source_dir() / "config" / "robots" / "nao.yaml", type);
}

struct ReplayStats {
  std::size_t rows = 0;
  double worst_position_mm = 0.0;
  double worst_position_t = 0.0;
  double worst_orientation_deg = 0.0;
  double worst_orientation_t = 0.0;
  double worst_joint_deg = 0.0;
  double worst_joint_t = 0.0;
  std::string worst_joint;
  std::size_t contact_agree = 0;
  double worst_fz_n = 0.0;
  double contact_agreement_pct() const { return rows ? 100.0 * static_cast<double>(contact_agree) / static_cast<double>(rows) : 0.0; }
};

inline double rotation_angle_deg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const double c = std::clamp(((a.transpose() * b).trace() - 1.0) / 2.0, -1.0, 1.0);
  return rad_to_deg(std::acos(c));
}

inline ReplayStats replay(const Recording& rec, WorldOptions options = {},
                          const std::function<void(const World&, RobotIndex)>& after_step = {}) {
  options.beam_noise = false;
  options.vision = false;  // the pose replay does not need it (test_perception_wire checks vision)
  World world(options);
  const RobotIndex r = world.add_robot(nao(rec.robot_type));
  world.init_robot(r, protocol::TeamSide::Left, "Test", 1);
  world.step();  // the init's announcement is consumed
  world.set_play_mode(protocol::PlayMode::PlayOn);
  // The documented start: zero pose, torso at (-5, 0, 0.40), facing +x, at rest, t = 1.00.
  std::size_t start = 0;
  while (start < rec.rows.size() && std::abs(rec.rows[start].t - 1.00) > 1e-9) ++start;
  world.reset_zero_pose(r, Eigen::Vector3d(-5.0, 0.0, 0.40), 0.0);
  world.set_game_time(1.00);
  world.set_cycle(50);
  world.set_pending_command_text(r, rec.commands.at(start - 1));

  ReplayStats s;
  for (std::size_t i = start; i + 1 < rec.rows.size(); ++i) {
    world.set_command_text(r, rec.commands[i]);
    world.step();
    if (after_step) after_step(world, r);
    const RecordedRow& want = rec.rows[i + 1];
    const RobotTruth& truth = world.truth(r);
    const auto& torso = truth.body[index(robot::BodyId::Torso)];
    ++s.rows;
    const double dp = (torso.world_p_m - want.world_p_torso_m).norm() * 1000.0;
    if (dp > s.worst_position_mm) {
      s.worst_position_mm = dp;
      s.worst_position_t = want.t;
    }
    const double dr = rotation_angle_deg(torso.world_R_simspark, want.world_R_torso_simspark);
    if (dr > s.worst_orientation_deg) {
      s.worst_orientation_deg = dr;
      s.worst_orientation_t = want.t;
    }
    const auto& p = world.perception(r);
    for (std::size_t j = 0; j < kJointCount; ++j) {
      if (!want.joint_deg[j] || !p.joint_present[j]) continue;
      const double dj = std::abs(rad_to_deg(p.joint_angle_rad[j]) - *want.joint_deg[j]);
      if (dj > s.worst_joint_deg) {
        s.worst_joint_deg = dj;
        s.worst_joint_t = want.t;
        s.worst_joint = std::string(kJointNames[j].perceptor);
      }
    }
    bool agree = true;
    for (std::size_t k = 0; k < protocol::kFootSensorCount; ++k) {
      if (p.foot[k].contact != want.foot_contact[k]) agree = false;
      if (p.foot[k].contact && want.foot_fz_n[k])
        s.worst_fz_n = std::max(s.worst_fz_n, std::abs(p.foot[k].force_n.z() - *want.foot_fz_n[k]));
    }
    if (agree) ++s.contact_agree;
  }
  return s;
}

inline void print(const std::string& name, const ReplayStats& s) {
  std::printf("%-22s rows %3zu  pos %.3f mm (t %.2f)  orient %.4f deg (t %.2f)  joint %.3f deg (%s t %.2f)  "
              "feet %.1f %%  fz %.2f N\n",
              name.c_str(), s.rows, s.worst_position_mm, s.worst_position_t, s.worst_orientation_deg,
              s.worst_orientation_t, s.worst_joint_deg, s.worst_joint.c_str(), s.worst_joint_t,
              s.contact_agreement_pct(), s.worst_fz_n);
}

}  // namespace strider::sim::testing
