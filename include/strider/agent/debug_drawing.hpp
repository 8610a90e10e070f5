#pragma once
// The player's debug drawings for RoboViz (protocol/roboviz_draw.hpp), off unless asked for
// (strider-agent --roboviz): each answered cycle, in the field frame, three groups
// "strider.<L|R><unum>.<group>" swapped together:
//   walk:  the support sole (green), where the other foot lands (yellow), the ZMP the LQG asks
//          for (red), the planned COM (blue) and the estimated one (white), on the ground;
//   world: the pose estimate (cyan circle and a heading line), the ball estimate (orange), the
//          tracked players (teammates blue, opponents red);
//   skill: a line of text over the robot: the motion, the walk's state and the request.
// The walk's plan frame is placed on the field by the world model's pose (its torso at the
// estimated COM): a picture of the plan around the robot, not a second localisation. Before the
// world model has a pose only the skill's line is drawn (at the field's centre).
// No allocation per cycle: the group names are built once, the buffer is fixed.

#include <array>
#include <cstdint>

#include "strider/agent/agent_tick.hpp"
#include "strider/net/udp_sender.hpp"
#include "strider/protocol/roboviz_draw.hpp"

namespace strider::agent {

class DebugDrawing {
 public:
  // Opens the socket (throws NetError naming the address).
  explicit DebugDrawing(const net::UdpSenderConfig& config);

  // Draws the tick's last cycle for player `unum` of the left or right team and swaps its groups.
  void draw(const AgentTick& tick, int unum, bool right_team);

  std::uint64_t datagrams_sent() const { return sender_.sent(); }
  std::uint64_t send_errors() const { return sender_.errors(); }

 private:
  struct Group {
    std::array<char, 40> name{};
    std::size_t size = 0;
    std::string_view view() const { return {name.data(), size}; }
  };
  void name_groups(int unum, bool right_team);
  void flush();
  // Adds one command; a full buffer is sent first.
  template <class Draw>
  void add(Draw&& draw) {
    if (draw(buffer_)) return;
    flush();
    (void)draw(buffer_);
  }

  net::UdpSender sender_;
  protocol::DrawBuffer buffer_;
  int named_unum_ = -1;
  bool named_right_ = false;
  Group walk_, world_, skill_;
};

}  // namespace strider::agent
