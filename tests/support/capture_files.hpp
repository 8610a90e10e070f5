#pragma once
// The recorded perception files of ../shared/simspark (captures/perception_*.txt,
// captures/joint_moving_*.txt and reference/dynamic/*.perceptions.txt) and a line reader.
// Header-only, so a test needs only strider::testing.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "strider_test_paths.hpp"

namespace strider::testing {

inline std::vector<std::string> read_lines(const std::filesystem::path& file) {
  std::vector<std::string> lines;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

// Every perception recording (monitor captures excluded), sorted by path.
inline std::vector<std::filesystem::path> perception_files() {
  std::vector<std::filesystem::path> files;
  namespace fs = std::filesystem;
  for (const auto& e : fs::directory_iterator(simspark_dir() / "captures")) {
    const std::string name = e.path().filename().string();
    if (name.starts_with("perception_") || name.starts_with("joint_moving_")) files.push_back(e.path());
  }
  for (const auto& e : fs::directory_iterator(simspark_dir() / "reference" / "dynamic")) {
    if (e.path().filename().string().ends_with(".perceptions.txt")) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace strider::testing
