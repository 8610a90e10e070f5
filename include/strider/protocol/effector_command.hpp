#pragma once
// EffectorCommand: everything an agent sends in one message, in SI units. Plain data, fixed
// capacity. The effector writer turns it into the server's text (degrees only for beam's
// rotation, at the boundary); the server-side effector reader fills it from an agent's text.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "strider/common/joints.hpp"
#include "strider/protocol/fixed_string.hpp"
#include "strider/protocol/perception.hpp"

namespace strider::protocol {

inline constexpr std::size_t kRsgPathCapacity = 96;
inline constexpr std::size_t kSayMaxChars = 20;

// A character a say message may hold: printable ASCII other than space and parentheses.
constexpr bool say_char_allowed(char c) {
  return c > ' ' && c <= '~' && c != '(' && c != ')';
}

// True for 1..20 allowed characters (the server's rule for (say MSG)).
constexpr bool say_text_valid(std::string_view text) {
  if (text.empty() || text.size() > kSayMaxChars) return false;
  for (char c : text)
    if (!say_char_allowed(c)) return false;
  return true;
}

// (scene PATH [TYPE]): create the robot. TYPE is sent only when set (nao_hetero.rsg takes 0..4).
struct SceneRequest {
  FixedString<kRsgPathCapacity> rsg_path;
  std::optional<int> robot_type;
};

// (init (unum N)(teamname T)); unum 0 lets the server pick.
struct InitRequest {
  int unum = 0;
  TeamName team_name;
};

// (beam x y rot): field position (m) and heading (rad, counter-clockwise from +x; the writer
// sends degrees).
struct BeamRequest {
  double x_m = 0.0;
  double y_m = 0.0;
  double rot_rad = 0.0;
};

// A validated say text (say_text_valid); construct with make().
class SayText {
 public:
  static constexpr std::optional<SayText> make(std::string_view text) {
    if (!say_text_valid(text)) return std::nullopt;
    SayText s;
    s.text_.assign(text);
    return s;
  }
  constexpr std::string_view view() const { return text_.view(); }
  friend constexpr bool operator==(const SayText& a, const SayText& b) { return a.view() == b.view(); }

 private:
  FixedString<kSayMaxChars> text_;
};

struct EffectorCommand {
  JointArray<double> hinge_speed_rad_s{};  // target angular velocity per joint, indexed by JointId
  JointArray<bool> send_hinge{};           // which hinge effectors to write (the server keeps the last one)
  std::optional<SceneRequest> scene;
  std::optional<InitRequest> init;
  std::optional<BeamRequest> beam;
  std::optional<SayText> say;
  bool syn = false;  // sync mode: end the message with (syn)

  void set_speed(JointId j, double speed_rad_s) {
    hinge_speed_rad_s[index(j)] = speed_rad_s;
    send_hinge[index(j)] = true;
  }
};

}  // namespace strider::protocol
