#pragma once
// strider-agent --log-dir DIR: one CSV row per cycle the tick ran (every answered one after the
// init's) in DIR/agent.csv, to hold against the monitor (scripts/localization_on_server.py joins
// them on the game time, scripts/plot_localization.py plots the result). Columns: game and server
// time, play mode, the world model's pose (field frame, m and rad) with its position and heading
// SD, the landmarks seen and used in the last See, the ball estimate, the motion stage's kind,
// the side it found the robot lying on, its tilt and the up direction's x and y in the torso
// frame (the fall detector's), the walk's state, the head's target and whether it tracks
// the ball, then the other players known (their count; each as t|o NUMBER:X:Y:AGE, space-separated,
// t a teammate, o an opponent). Written through a stdio buffer set up at open: a row allocates
// nothing.

#include <cstdio>
#include <filesystem>
#include <vector>

#include "strider/agent/agent_tick.hpp"
#include "strider/protocol/perception.hpp"

namespace strider::agent {

class CycleLog {
 public:
  // Creates DIR (and parents) and DIR/agent.csv with its header; throws AgentError-like
  // std::runtime_error naming the file when it cannot.
  explicit CycleLog(const std::filesystem::path& dir);
  ~CycleLog();
  CycleLog(const CycleLog&) = delete;
  CycleLog& operator=(const CycleLog&) = delete;

  void write(const protocol::Perception& perception, protocol::PlayMode mode, const AgentTick& tick);
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::FILE* f_ = nullptr;
  std::vector<char> buffer_;
};

}  // namespace strider::agent
