#include "strider/protocol/effector_writer.hpp"

#include <algorithm>
#include <array>

#include "strider/common/units.hpp"

namespace strider::protocol {

namespace {

using sexp::Error;
using sexp::ErrorCode;
using sexp::kOk;

constexpr int kSpeedDecimals = 5;
constexpr int kBeamDecimals = 4;

// A name the server reads as one atom.
bool is_atom_text(std::string_view s) {
  if (s.empty()) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return c > ' ' && c <= '~' && c != '(' && c != ')'; });
}

// Drops the sign of a printed zero ("-0.00000" -> "0.00000").
std::size_t unsigned_zero(std::span<char> text, std::size_t len) {
  if (len < 2 || text[0] != '-') return len;
  for (std::size_t i = 1; i < len; ++i)
    if (text[i] != '0' && text[i] != '.') return len;
  std::copy(text.begin() + 1, text.begin() + static_cast<std::ptrdiff_t>(len), text.begin());
  return len - 1;
}

// A beam coordinate: up to 4 decimals, trailing zeros dropped ("-14.2", "9.2", "0", "90").
void beam_number(sexp::Writer& out, double value) {
  std::array<char, 352> tmp;
  std::size_t len = sexp::format_fixed(value, kBeamDecimals, tmp);
  while (len > 0 && tmp[len - 1] == '0') --len;
  if (len > 0 && tmp[len - 1] == '.') --len;
  len = unsigned_zero(tmp, len);
  out.atom(std::string_view(tmp.data(), len));
}

}  // namespace

std::size_t format_speed(double speed_rad_s, std::span<char> out) {
  const std::size_t len = sexp::format_fixed(speed_rad_s, kSpeedDecimals, out);
  return unsigned_zero(out, len);
}

Error write_effectors(const EffectorCommand& cmd, sexp::Writer& out) {
  if (cmd.scene) {
    if (!is_atom_text(cmd.scene->rsg_path.view())) return Error{ErrorCode::Malformed, 0, "scene path is not a single atom"};
    out.open("scene").atom(cmd.scene->rsg_path.view());
    if (cmd.scene->robot_type) out.integer(*cmd.scene->robot_type);
    out.close();
  }
  if (cmd.init) {
    if (!is_atom_text(cmd.init->team_name.view())) return Error{ErrorCode::Malformed, 0, "team name is not a single atom"};
    out.open("init").space().open("unum").integer(cmd.init->unum).close();
    out.open("teamname").atom(cmd.init->team_name.view()).close().close();
  }
  if (cmd.beam) {
    out.open("beam");
    beam_number(out, cmd.beam->x_m);
    beam_number(out, cmd.beam->y_m);
    beam_number(out, rad_to_deg(cmd.beam->rot_rad));
    out.close();
  }
  std::array<char, 352> tmp;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (!cmd.send_hinge[i]) continue;
    const std::size_t len = format_speed(cmd.hinge_speed_rad_s[i], tmp);
    out.open(kJointNames[i].effector).atom(std::string_view(tmp.data(), len)).close();
  }
  if (cmd.say) out.open("say").atom(cmd.say->view()).close();
  if (cmd.syn) out.open("syn").close();
  if (out.overflowed()) return Error{ErrorCode::TooLarge, out.size(), "effector message does not fit the buffer"};
  return kOk;
}

}  // namespace strider::protocol
