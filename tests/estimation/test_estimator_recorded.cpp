// The estimator on the real server's recordings (../shared/simspark/reference/dynamic): the raw
// perceptions go through the protocol decoder, the forward kinematics and the estimator, and the
// results are compared with the exact torso pose of the same cycle (the CSV's R11..R33, x, y, z
// from full-state monitor frames): an independent reference from rcssserver3d itself.
//
// - Attitude: the tilt error (angle between estimated and true up) and the full rotation error
//   (yaw included: the estimate's yaw origin is the facing at start, +x, as the truth's).
// - Kinematics: with the support sole fixed on the ground, world_p_torso - Rz(heading) *
//   support_p_torso must stay where that sole is; its drift is the error of the torso position
//   relative to the support foot (the COM relative to the foot adds only torso_R * torso_p_com,
//   an exact function of the same FK and attitude).
// - Support foot: follows the FRPs (step_gait lifts the left foot for 4 cycles).
#include <gtest/gtest.h>

#include "strider/common/frames.hpp"
#include "strider/common/units.hpp"
#include "strider/estimation/state_estimator.hpp"
#include "strider/protocol/perception_decoder.hpp"
#include "strider/robot/kinematics.hpp"
#include "strider/robot/robot_model.hpp"
#include "strider_test_paths.hpp"

#include <Eigen/Geometry>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace strider::estimation {
namespace {

struct Row {
  double t = 0.0;
  Eigen::Vector3d world_p_torso = Eigen::Vector3d::Zero();
  Eigen::Matrix3d world_R_torso = Eigen::Matrix3d::Identity();  // Strider torso axes
  bool lf = false, rf = false;                                   // FRP present
};

std::vector<Row> read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::string line;
  std::getline(in, line);
  std::map<std::string, std::size_t> col;
  {
    std::stringstream ss(line);
    std::string h;
    for (std::size_t i = 0; std::getline(ss, h, ','); ++i) col[h] = i;
  }
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    std::string f;
    while (std::getline(ss, f, ',')) c.push_back(f);
    c.resize(col.size());
    Row r;
    r.t = std::stod(c[col.at("t")]);
    r.world_p_torso = {std::stod(c[col.at("x")]), std::stod(c[col.at("y")]), std::stod(c[col.at("z")])};
    Eigen::Matrix3d R;  // world_R_torso with SimSpark's torso axes (x right, y forward, z up)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) R(i, j) = std::stod(c[col.at("R" + std::to_string(i + 1) + std::to_string(j + 1))]);
    r.world_R_torso = R * simspark_R_robot();
    r.lf = !c[col.at("lf_fz")].empty();
    r.rf = !c[col.at("rf_fz")].empty();
    rows.push_back(r);
  }
  return rows;
}

double heading(const Eigen::Matrix3d& world_R_frame) {
  return std::atan2(world_R_frame(1, 0), world_R_frame(0, 0));
}

struct Figures {
  double max_tilt_error_deg = 0.0;
  double max_rotation_error_deg = 0.0;
  double max_torso_position_error_m = 0.0;
  int rows = 0;
  int left_foot_lifted_cycles = 0;
  int support_switches = 0;
};

struct Case {
  std::string name;
  int type;
  double torso_tolerance_m;
};

class Recorded : public ::testing::TestWithParam<Case> {};

TEST_P(Recorded, AttitudeAndKinematicsMatchTheServer) {
  const Case& c = GetParam();
  const auto dir = strider::testing::simspark_dir() / "reference/dynamic";
  const std::vector<Row> rows = read_csv(dir / (c.name + ".csv"));
  std::ifstream perceptions(dir / (c.name + ".perceptions.txt"));
  ASSERT_TRUE(perceptions);
  const robot::RobotModel model =
      robot::load_robot_model(strider::testing::source_dir() / "config/robots/nao.yaml", c.type);
  const robot::KinematicModel kin = robot::make_kinematic_model(model);
  robot::FkResult fk;
  const EstimatorParams params = params::defaults<EstimatorParams>();
  EstimatorWorkspace ws;
  protocol::PerceptionDecoder decoder;
  protocol::Perception perception;

  Figures fig;
  std::array<bool, 2> have_sole{false, false};
  std::array<Eigen::Vector3d, 2> world_p_sole_ref;
  std::string line;
  const SupportDetectorParams& sp = params.support;
  for (const Row& row : rows) {
    ASSERT_TRUE(std::getline(perceptions, line));
    ASSERT_FALSE(decoder.decode(line, perception)) << "t " << row.t;
    const EstimatorInput in = make_estimator_input(kin, perception, fk);
    const EstimatedState out = step(in, params, ws);
    ++fig.rows;
    ASSERT_TRUE(out.attitude_initialised);

    const double tilt = rad_to_deg(tilt_error_rad(out.world_R_torso, row.world_R_torso));
    const double full = rad_to_deg(Eigen::AngleAxisd(out.world_R_torso.transpose() * row.world_R_torso).angle());
    fig.max_tilt_error_deg = std::max(fig.max_tilt_error_deg, tilt);
    fig.max_rotation_error_deg = std::max(fig.max_rotation_error_deg, full);

    // Contacts follow the FRPs (no FRP or below contact_off_n: none; at least contact_on_n: in
    // contact); in double support the clearly more loaded foot supports.
    for (const auto& [present, load, contact] : {std::tuple{row.lf, in.left_load_n, out.left_contact},
                                                 std::tuple{row.rf, in.right_load_n, out.right_contact}}) {
      if (!present || load < sp.contact_off_n) {
        EXPECT_FALSE(contact) << "t " << row.t;
      }
      if (present && load >= sp.contact_on_n) {
        EXPECT_TRUE(contact) << "t " << row.t;
      }
    }
    if (!row.lf && row.rf) {
      EXPECT_EQ(out.support_side, Side::Right) << "t " << row.t;
      ++fig.left_foot_lifted_cycles;
    }
    if (out.left_contact && out.right_contact && std::abs(in.left_load_n - in.right_load_n) > sp.switch_margin_n) {
      EXPECT_EQ(out.support_side, in.left_load_n > in.right_load_n ? Side::Left : Side::Right) << "t " << row.t;
    }
    fig.support_switches += out.support_switched ? 1 : 0;

    // The support sole implied by the true torso pose and the estimated support_p_torso.
    if (row.t < 1.5) continue;  // before: the start slot, the teleport and the landing
    const std::size_t f = out.support_side == Side::Left ? 0 : 1;
    const double foot_heading = heading(row.world_R_torso * in.torso_R_foot[f]);
    const Eigen::Vector3d world_p_sole =
        row.world_p_torso - Eigen::AngleAxisd(foot_heading, Eigen::Vector3d::UnitZ()) * out.support_p_torso_m;
    if (!have_sole[f]) {
      world_p_sole_ref[f] = world_p_sole;
      have_sole[f] = true;
    }
    fig.max_torso_position_error_m =
        std::max(fig.max_torso_position_error_m, (world_p_sole - world_p_sole_ref[f]).norm());
  }
  std::printf("%s: %d cycles, tilt error max %.4f deg, rotation error max %.4f deg, torso position "
              "relative to the support sole: drift max %.2f mm; %d support switches, left foot lifted "
              "in %d cycles\n",
              c.name.c_str(), fig.rows, fig.max_tilt_error_deg, fig.max_rotation_error_deg,
              1e3 * fig.max_torso_position_error_m, fig.support_switches, fig.left_foot_lifted_cycles);
  if (c.name == "step_gait_type0_k10") {
    EXPECT_EQ(fig.left_foot_lifted_cycles, 4);  // README: tp 0.72 .. 0.78
    EXPECT_GE(fig.support_switches, 10);        // the load alternates between the feet at 1 Hz
  }
  EXPECT_LT(fig.max_tilt_error_deg, 1.0);
  EXPECT_LT(fig.max_rotation_error_deg, 1.0);
  EXPECT_LT(fig.max_torso_position_error_m, c.torso_tolerance_m);
}

INSTANTIATE_TEST_SUITE_P(
    Server, Recorded,
    ::testing::Values(Case{"squat_type0_k10", 0, 0.005}, Case{"sway_type0_k10", 0, 0.005},
                      Case{"arms_type0_k10", 0, 0.005}, Case{"step_gait_type0_k10", 0, 0.005},
                      Case{"squat_type4_k10", 4, 0.005}, Case{"sway_type2_k10", 2, 0.005}),
    [](const ::testing::TestParamInfo<Case>& param) { return param.param.name; });

}  // namespace
}  // namespace strider::estimation
