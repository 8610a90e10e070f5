#include "strider/behaviour/team_talk.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace strider::behaviour {

namespace {

// Reads an integer at text[i...]; advances i.
std::optional<int> read_int(std::string_view text, std::size_t& i) {
  int v = 0;
  const char* begin = text.data() + i;
  const auto [end, ec] = std::from_chars(begin, text.data() + text.size(), v);
  if (ec != std::errc{} || end == begin) return std::nullopt;
  i += static_cast<std::size_t>(end - begin);
  return v;
}

bool expect(std::string_view text, std::size_t& i, char c) {
  if (i >= text.size() || text[i] != c) return false;
  ++i;
  return true;
}

}  // namespace

std::optional<protocol::SayText> encode_claim(const BallClaim& claim) {
  if (claim.unum < 1 || claim.unum > 11) return std::nullopt;
  const int cost = static_cast<int>(std::lround(std::clamp(claim.cost_s, 0.0, kMaxClaimCost_s) * 10.0));
  char buf[32];
  int n = 0;
  if (claim.ball_m) {
    const int x = static_cast<int>(std::lround(std::clamp(claim.ball_m->x(), -32.7, 32.7) * 10.0));
    const int y = static_cast<int>(std::lround(std::clamp(claim.ball_m->y(), -32.7, 32.7) * 10.0));
    n = std::snprintf(buf, sizeof buf, "S%dc%db%d,%d", claim.unum, cost, x, y);
  } else {
    n = std::snprintf(buf, sizeof buf, "S%dc%d", claim.unum, cost);
  }
  if (n <= 0 || n >= static_cast<int>(sizeof buf)) return std::nullopt;
  return protocol::SayText::make(std::string_view(buf, static_cast<std::size_t>(n)));
}

std::optional<BallClaim> decode_claim(std::string_view text) {
  std::size_t i = 0;
  BallClaim c;
  if (!expect(text, i, 'S')) return std::nullopt;
  const std::optional<int> unum = read_int(text, i);
  if (!unum || *unum < 1 || *unum > 11 || !expect(text, i, 'c')) return std::nullopt;
  const std::optional<int> cost = read_int(text, i);
  if (!cost || *cost < 0 || *cost > 999) return std::nullopt;
  c.unum = *unum;
  c.cost_s = *cost / 10.0;
  if (i == text.size()) return c;
  if (!expect(text, i, 'b')) return std::nullopt;
  const std::optional<int> x = read_int(text, i);
  if (!x || !expect(text, i, ',')) return std::nullopt;
  const std::optional<int> y = read_int(text, i);
  if (!y || i != text.size() || std::abs(*x) > 327 || std::abs(*y) > 327) return std::nullopt;
  c.ball_m = Eigen::Vector2d(*x / 10.0, *y / 10.0);
  return c;
}

bool is_say_slot(double game_time_s, int unum) {
  if (unum < 1 || unum > 11 || !(game_time_s >= 0.0)) return false;
  const long cycle = std::lround(game_time_s / 0.02);  // the clock prints two decimals: round to cycles
  return (cycle / 2) % 11 == unum - 1;
}

}  // namespace strider::behaviour
