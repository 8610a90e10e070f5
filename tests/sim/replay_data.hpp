#pragma once
// Readers for the server recordings of ../shared/simspark/reference/ (test support): the dynamic
// recordings' CSV rows and command lines, and the four reference runs.

#include <array>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "strider/common/joints.hpp"
#include "strider/common/units.hpp"
#include "strider/protocol/perception.hpp"
#include "strider_test_paths.hpp"

namespace strider::sim::testing {

inline std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, sep)) out.push_back(cell);
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

// One CSV file as named columns; empty cells are nullopt.
class Csv {
 public:
  explicit Csv(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open " + path.string());
    std::string line;
    std::getline(in, line);
    const auto header = split(line, ',');
    for (std::size_t i = 0; i < header.size(); ++i) column_[header[i]] = i;
    while (std::getline(in, line))
      if (!line.empty()) rows_.push_back(split(line, ','));
  }
  std::size_t size() const { return rows_.size(); }
  bool has(const std::string& name) const { return column_.count(name) != 0; }
  std::optional<double> get(std::size_t row, const std::string& name) const {
    const auto it = column_.find(name);
    if (it == column_.end()) throw std::runtime_error("no column " + name);
    const auto& r = rows_.at(row);
    if (it->second >= r.size() || r[it->second].empty()) return std::nullopt;
    return std::stod(r[it->second]);
  }
  double at(std::size_t row, const std::string& name) const {
    const auto v = get(row, name);
    if (!v) throw std::runtime_error("empty cell " + name + " in row " + std::to_string(row));
    return *v;
  }
  std::string text(std::size_t row, const std::string& name) const { return rows_.at(row).at(column_.at(name)); }

 private:
  std::map<std::string, std::size_t> column_;
  std::vector<std::vector<std::string>> rows_;
};

struct RecordedRow {
  double t = 0.0;
  std::string phase;
  Eigen::Vector3d world_p_torso_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d world_R_torso_simspark = Eigen::Matrix3d::Identity();
  JointArray<std::optional<double>> joint_deg{};
  std::array<bool, protocol::kFootSensorCount> foot_contact{};
  std::array<std::optional<double>, protocol::kFootSensorCount> foot_fz_n{};
  Eigen::Vector3d gyr_deg_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d acc_m_s2 = Eigen::Vector3d::Zero();
};

struct Recording {
  std::string name;
  int robot_type = 0;
  std::vector<RecordedRow> rows;
  std::vector<std::string> commands;  // the exact agent string of each row
};

inline Recording load_recording(const std::string& name, int robot_type) {
  const auto dir = strider::testing::simspark_dir() / "reference" / "dynamic";
  Csv csv(dir / (name + ".csv"));
  Recording rec;
  rec.name = name;
  rec.robot_type = robot_type;
  for (std::size_t i = 0; i < csv.size(); ++i) {
    RecordedRow r;
    r.t = csv.at(i, "t");
    r.phase = csv.text(i, "phase");
    r.world_p_torso_m = {csv.at(i, "x"), csv.at(i, "y"), csv.at(i, "z")};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        r.world_R_torso_simspark(a, b) = csv.at(i, "R" + std::to_string(a + 1) + std::to_string(b + 1));
    for (std::size_t j = 0; j < kJointCount; ++j) r.joint_deg[j] = csv.get(i, std::string(kJointNames[j].perceptor));
    for (std::size_t k = 0; k < protocol::kFootSensorCount; ++k) {
      r.foot_fz_n[k] = csv.get(i, std::string(protocol::kFootSensorNames[k]) + "_fz");
      r.foot_contact[k] = r.foot_fz_n[k].has_value();
    }
    r.gyr_deg_s = {csv.at(i, "gyr_x"), csv.at(i, "gyr_y"), csv.at(i, "gyr_z")};
    r.acc_m_s2 = {csv.at(i, "acc_x"), csv.at(i, "acc_y"), csv.at(i, "acc_z")};
    rec.rows.push_back(std::move(r));
  }
  std::ifstream in(dir / (name + ".commands.txt"));
  std::string line;
  while (std::getline(in, line)) {
    const auto tab = line.find('\t');
    rec.commands.push_back(tab == std::string::npos ? line : line.substr(tab + 1));
  }
  if (rec.commands.size() != rec.rows.size())
    throw std::runtime_error(name + ": " + std::to_string(rec.commands.size()) + " commands for " +
                             std::to_string(rec.rows.size()) + " rows");
  return rec;
}

inline std::vector<std::string> read_lines(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

}  // namespace strider::sim::testing
