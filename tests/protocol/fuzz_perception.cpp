// libFuzzer target: reader + perception decoder on arbitrary bytes. Whatever decodes must be
// written back by the server-side writer into text that decodes again to the same shape.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "strider/protocol/perception_decoder.hpp"
#include "strider/protocol/perception_writer.hpp"

namespace {

using namespace strider::protocol;

void check(bool condition) {
  if (!condition) std::abort();
}

bool same_shape(const Perception& a, const Perception& b) {
  if (a.has_time != b.has_time || a.has_game_state != b.has_game_state || a.has_gyro != b.has_gyro ||
      a.has_accel != b.has_accel || a.joint_present != b.joint_present || a.vision.present != b.vision.present ||
      a.vision.player_count != b.vision.player_count || a.vision.line_count != b.vision.line_count ||
      a.vision.landmark_seen != b.vision.landmark_seen || a.vision.ball_seen != b.vision.ball_seen ||
      a.heard_count != b.heard_count || a.game.play_mode != b.game.play_mode || a.game.unum != b.game.unum ||
      a.game.team_side != b.game.team_side || a.world_p_torso_m.has_value() != b.world_p_torso_m.has_value() ||
      a.world_yaw_rad.has_value() != b.world_yaw_rad.has_value())
    return false;
  for (std::size_t i = 0; i < kFootSensorCount; ++i)
    if (a.foot[i].contact != b.foot[i].contact) return false;
  for (std::size_t i = 0; i < a.heard_count; ++i)
    if (a.heard[i].message.view() != b.heard[i].message.view() || a.heard[i].team.view() != b.heard[i].team.view())
      return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static PerceptionDecoder decoder;
  static PerceptionDecoder redecoder;
  static PerceptionWriter writer;
  static Perception p, q;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto err = decoder.decode(text, p);
  if (err) {
    check(err.offset <= size);
    check(!err.message.empty());
    return 0;
  }
  check(p.vision.player_count <= kMaxSeenPlayers && p.vision.line_count <= kMaxSeenLines);
  check(p.vision.order_count <= kMaxSeenItems && p.heard_count <= kMaxHeard);
  std::string_view out;
  if (writer.write(p, out)) return 0;  // larger than the writer's buffer: reported, not written
  if (out.empty()) return 0;           // nothing known in the message
  const auto again = redecoder.decode(out, q);
  check(again.ok());
  check(same_shape(p, q));
  return 0;
}
