// libFuzzer target: the steering datagram parser never crashes, and whatever it accepts obeys
// the grammar's ranges.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "strider/walk/steering.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const strider::walk::SteeringParse p = strider::walk::parse_steering_datagram(text);
  if (p.ok()) {
    const auto& m = p.message;
    if (!(std::abs(m.vx_fraction) <= 1.0 && std::abs(m.vy_fraction) <= 1.0 && std::isfinite(m.turn_rate_rad_s)))
      std::abort();
    if (m.game_time_s && !(*m.game_time_s >= 0.0 && std::isfinite(*m.game_time_s))) std::abort();
  }
  strider::walk::SteeringInbox inbox;
  inbox.receive(text);
  if (inbox.accepted() + inbox.malformed() != 1) std::abort();
  return 0;
}
