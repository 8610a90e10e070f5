#pragma once
// ScenarioWorld over a real SimSpark server's two ports (rcssserver3d 0.7.3 or strider-sim; see
// ../shared/simspark/FACTS.md): the robot is an ordinary agent on the agent port, in sync mode,
// and ground truth, placement and the play mode go through the monitor/trainer port.
//
// Agent port: (scene rsg/agent/nao/nao_hetero.rsg T), (init (unum 0)(teamname TEAM)) (the
// server picks the number; the GS carries it and the side once). The first cycles of an agent
// count as synced on the server, so after init the world reads perceptions until the server
// waits for it; from then on each step() sends the command with (syn) and reads exactly one
// perception.
//
// Monitor port: ground truth from the scene graph (MonitorTruthReader): the torso is the body
// transform whose visual loads models/naobody<type>.obj and whose materials name the robot
// (matNum<unum> matLeft|matRight); the robot's other bodies follow in the server's scene order
// (sim::monitor_body_order), so the COM is the mass-weighted mean of the body centres. With
// exact_truth (the default) every step asks (reqfullstate) before its (syn), so the message
// after the step is a full state with every matrix (six significant digits); otherwise the
// updates are used, whose matrices the server sends only once an element moved by more than
// 0.005 (so positions lag by up to 5 mm). After each perception the world reads monitor
// messages until one carries the perception's game time; if none comes within
// monitor_wait_s (a server that sends every second cycle, as rcssserver3d) the truth of the
// last one is kept and counted (stale_truth_cycles()), and later cycles wait at most 20 ms.
//
// place(): (time 0) (so a game never reaches its 600 s end), (playMode PlayOn), then for
// kPlaceHold_s the robot is held upright in the air above the point by a trainer
// (agent ... (move x y z ang)) every cycle while its joints are driven to 0, and finally moved
// with its soles 5 mm above the ground, every joint speed 0 (trainer moves zero the velocities).
// The game time is the one the server keeps; truth().time_s is the perception's simulation time.
//
// push_torso(): SimSpark's trainer protocol has no command that changes a robot's velocity
// (agent pos/move teleport it with its velocities zeroed), so a server world cannot push; it
// throws std::runtime_error saying so. Push scenarios run on the embedded world.
//
// One ServerWorld at a time per server (it is a robot of the game); scenario episodes on a
// server therefore run in sequence (threads = 1).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "strider/protocol/perception.hpp"
#include "strider/scenario/world.hpp"

namespace strider::scenario {

// The ground truth of one robot in the monitor stream of a SimSpark server.
class MonitorTruthReader {
 public:
  // model: the robot's masses (for the COM) and type (for the scene order of its bodies).
  explicit MonitorTruthReader(const robot::RobotModel& model);
  ~MonitorTruthReader();
  MonitorTruthReader(MonitorTruthReader&&) noexcept;
  MonitorTruthReader& operator=(MonitorTruthReader&&) noexcept;

  // Which robot to follow (found again in the next full state).
  void set_robot(int unum, protocol::TeamSide side);

  // Reads one monitor message (full state or update). False if it is not a monitor message
  // (then nothing changes).
  bool read(std::string_view message);

  bool last_was_full_state() const;
  // The header time of the last message (the game time).
  double game_time_s() const;
  // The followed robot was in the last full state (its torso pose is known).
  bool has_robot() const;
  // The robot's pose: torso (Strider axes), every body when the scene held all of them (then
  // the COM too). time_s is left as it is.
  void fill(GroundTruth& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct ServerWorldOptions {
  std::string host = "127.0.0.1";
  std::uint16_t agent_port = 3100;
  std::uint16_t monitor_port = 3200;
  std::string team = "Strider";
  bool exact_truth = true;      // (reqfullstate) every cycle
  double timeout_s = 10.0;      // connect and perception timeout
  double monitor_wait_s = 0.5;  // longest wait for the monitor message of a cycle
  // After (init) the server may step a cycle without waiting for the answer; the world reads
  // until the agent port stays quiet this long before it answers the newest perception.
  double sync_catch_up_s = 0.3;
};

inline constexpr double kPlaceHold_s = 0.6;

class ServerWorld final : public ScenarioWorld {
 public:
  // Connects both ports, creates the robot (type model.robot_type) and waits for its number.
  // Throws net::NetError (connection) or std::runtime_error (protocol) with a one-line message.
  ServerWorld(const robot::RobotModel& model, const ServerWorldOptions& options);
  ~ServerWorld() override;
  ServerWorld(const ServerWorld&) = delete;
  ServerWorld& operator=(const ServerWorld&) = delete;

  void place(double x_m, double y_m, double yaw_rad) override;
  void set_play_mode(protocol::PlayMode mode) override;
  void step(const protocol::EffectorCommand& command) override;
  const protocol::Perception& perception() const override { return perception_; }
  const GroundTruth& truth() const override { return truth_; }
  // Throws std::runtime_error: SimSpark servers have no push (see above).
  void push_torso(const Eigen::Vector3d& world_impulse_n_s) override;
  void place_ball(const Eigen::Vector3d& world_p_ball_m) override;
  const robot::RobotModel& model() const override { return model_; }

  int unum() const { return unum_; }
  protocol::TeamSide side() const { return side_; }
  // Steps whose monitor message did not come in time (the truth of an earlier cycle was kept).
  std::uint64_t stale_truth_cycles() const { return stale_; }

 private:
  struct Links;
  void send_agent(const protocol::EffectorCommand& command);
  void receive_perception();
  void decode(std::string_view frame);  // into perception_; throws with the decoder's error
  void read_truth();
  void trainer(std::string_view commands);
  std::string agent_selector() const;

  const robot::RobotModel& model_;
  ServerWorldOptions options_;
  std::unique_ptr<Links> links_;
  protocol::Perception perception_;
  GroundTruth truth_;
  int unum_ = 0;
  protocol::TeamSide side_ = protocol::TeamSide::Left;
  std::uint64_t stale_ = 0;
};

}  // namespace strider::scenario
