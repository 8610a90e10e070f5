#pragma once
// Effector writer (agent side): EffectorCommand -> the text an agent sends to rcssserver3d.
//   (scene rsg/agent/nao/nao_hetero.rsg 2)   (init (unum 3)(teamname Strider))
//   (beam -14.2 9.2 0)   (he1 0.00100)...(rle6 -0.01234)   (say hello)   (syn)
// Hinge speeds in rad/s as %.5f (-0.00000 written 0.00000), in JointId order (he1 he2 lae1..4
// rae1..4 lle1..6 rle1..6 lle7 rle7); beam's rotation in degrees, the only unit change here.
// Writes into a fixed buffer; never allocates.

#include <array>
#include <cstddef>
#include <string_view>

#include "strider/protocol/effector_command.hpp"
#include "strider/sexp/sexp.hpp"

namespace strider::protocol {

// Appends cmd (order: scene, init, beam, hinges, say, syn). Errors: Malformed for an rsg path or
// team name that is not a single atom; TooLarge when the writer's buffer overflowed.
sexp::Error write_effectors(const EffectorCommand& cmd, sexp::Writer& out);

// A hinge speed as the effector writer prints it: %.5f, with a negative zero printed unsigned.
// Returns the characters written into out (0 if out is too small).
std::size_t format_speed(double speed_rad_s, std::span<char> out);

// A write buffer of its own: one message at a time.
class EffectorWriter {
 public:
  static constexpr std::size_t kCapacity = 2048;  // 24 hinges ~ 400 bytes + scene/init/beam/say

  // The message for cmd (valid until the next call); empty with the error on failure.
  sexp::Error write(const EffectorCommand& cmd, std::string_view& message) {
    sexp::Writer w(buffer_);
    const auto err = write_effectors(cmd, w);
    message = err ? std::string_view{} : w.view();
    return err;
  }

 private:
  std::array<char, kCapacity> buffer_{};
};

}  // namespace strider::protocol
