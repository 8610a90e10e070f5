#pragma once
// Perception writer (server side, for the embedded simulator): Perception -> the exact text
// rcssserver3d 0.7.3 sends. Every number with two decimals (C printf %.2f, so a small negative
// value prints -0.00 as the server's does), degrees for angles and deg/s for the gyro, SimSpark's
// body axes for GYR/ACC/FRP, and the server's scene-graph order:
//   time, GS, GYR, ACC, HJ hj1, HJ hj2, [See], HJ raj1..4, HJ laj1..4, HJ rlj1..5, [FRP rf],
//   HJ rlj6, [FRP rf1], [HJ rlj7], HJ llj1..5, [FRP lf], HJ llj6, [FRP lf1], [HJ llj7], [hear].
// Only what is present is written: has_time / has_game_state / has_gyro / has_accel, the joints of
// joint_present, FRP only in contact, See when vision.present, GS's unum and team only when set.
// See keeps vision.order when given, else the server's usual order (landmarks, ball, players,
// lines). mypos / myorien go at the end of See (top level when there is no See).

#include <array>
#include <cstddef>
#include <string_view>

#include "strider/protocol/perception.hpp"
#include "strider/sexp/sexp.hpp"

namespace strider::protocol {

// Appends the message; TooLarge when the writer's buffer overflowed.
sexp::Error write_perception(const Perception& p, sexp::Writer& out);

class PerceptionWriter {
 public:
  static constexpr std::size_t kCapacity = 16384;  // a full-vision perception is about 2 KB

  sexp::Error write(const Perception& p, std::string_view& message) {
    sexp::Writer w(buffer_);
    const auto err = write_perception(p, w);
    message = err ? std::string_view{} : w.view();
    return err;
  }

 private:
  std::array<char, kCapacity> buffer_{};
};

}  // namespace strider::protocol
