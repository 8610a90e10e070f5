#include "strider/walk/steering.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <system_error>

namespace strider::walk {

namespace {

constexpr std::size_t kMaxFields = 6;  // one more than the longest message, to detect extras

bool is_separator(char c) { return c == ' ' || c == '\t'; }

// A finite decimal number, the whole token.
std::optional<double> parse_number(std::string_view t) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  if (t.empty() || t.front() == '+' || t.front() == ' ') return std::nullopt;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

SteeringParse parse_steering_datagram(std::string_view datagram) {
  SteeringParse out;
  // One trailing line end, then trailing separators, may go.
  while (!datagram.empty() && (datagram.back() == '\n' || datagram.back() == '\r' || is_separator(datagram.back())))
    datagram.remove_suffix(1);
  for (char c : datagram) {
    const auto u = static_cast<unsigned char>(c);
    if ((u < 0x20 && c != '\t') || u == 0x7f) {
      out.error = SteeringError::BadCharacter;
      return out;
    }
  }

  std::array<std::string_view, kMaxFields> fields{};
  std::size_t n = 0;
  std::size_t pos = 0;
  while (pos < datagram.size()) {
    while (pos < datagram.size() && is_separator(datagram[pos])) ++pos;
    if (pos >= datagram.size()) break;
    const std::size_t start = pos;
    while (pos < datagram.size() && !is_separator(datagram[pos])) ++pos;
    if (n == kMaxFields) {
      out.error = SteeringError::TooManyFields;
      return out;
    }
    fields[n++] = datagram.substr(start, pos - start);
  }
  if (n == 0) {
    out.error = SteeringError::Empty;
    return out;
  }

  std::size_t numbers_required = 0;
  if (fields[0] == "walk") {
    out.message.verb = SteeringVerb::Walk;
    numbers_required = 3;
  } else if (fields[0] == "stop") {
    out.message.verb = SteeringVerb::Stop;
    numbers_required = 0;
  } else if (fields[0] == "fall") {
    out.message.verb = SteeringVerb::Fall;
    if (n < 2) {
      out.error = SteeringError::MissingField;
      return out;
    }
    const std::string_view d = fields[1];
    if (d == "front") out.message.fall = FallSide::Front;
    else if (d == "back") out.message.fall = FallSide::Back;
    else if (d == "left") out.message.fall = FallSide::Left;
    else if (d == "right") out.message.fall = FallSide::Right;
    else {
      out.error = SteeringError::BadDirection;
      return out;
    }
    for (std::size_t i = 1; i + 1 < n; ++i) fields[i] = fields[i + 1];  // the rest: [GAME_TIME]
    --n;
    numbers_required = 0;
  } else if (fields[0] == "kick") {
    out.message.verb = SteeringVerb::Kick;
    if (n < 2) {
      out.error = SteeringError::MissingField;
      return out;
    }
    if (fields[1] == "left") out.message.kick = Side::Left;
    else if (fields[1] == "right") out.message.kick = Side::Right;
    else {
      out.error = SteeringError::BadDirection;
      return out;
    }
    for (std::size_t i = 1; i + 1 < n; ++i) fields[i] = fields[i + 1];
    --n;
    numbers_required = 0;
  } else {
    out.error = SteeringError::UnknownVerb;
    return out;
  }
  const std::size_t numbers = n - 1;
  if (numbers < numbers_required) {
    out.error = SteeringError::MissingField;
    return out;
  }
  if (numbers > numbers_required + 1) {
    out.error = SteeringError::TooManyFields;
    return out;
  }
  std::array<double, kMaxFields> v{};
  for (std::size_t i = 0; i < numbers; ++i) {
    const std::optional<double> x = parse_number(fields[i + 1]);
    if (!x) {
      out.error = SteeringError::BadNumber;
      return out;
    }
    v[i] = *x;
  }
  if (out.message.verb == SteeringVerb::Walk) {
    if (std::abs(v[0]) > 1.0 || std::abs(v[1]) > 1.0) {
      out.error = SteeringError::OutOfRange;
      return out;
    }
    out.message.vx_fraction = v[0];
    out.message.vy_fraction = v[1];
    out.message.turn_rate_rad_s = v[2];
  }
  if (numbers == numbers_required + 1) {
    if (v[numbers_required] < 0.0) {
      out.error = SteeringError::OutOfRange;
      return out;
    }
    out.message.game_time_s = v[numbers_required];
  }
  return out;
}

void SteeringInbox::receive(std::string_view datagram) {
  const SteeringParse p = parse_steering_datagram(datagram);
  last_error_ = p.error;
  if (!p.ok()) {
    ++malformed_;
    return;
  }
  if (latest_ && latest_->game_time_s && p.message.game_time_s &&
      *p.message.game_time_s < *latest_->game_time_s) {
    ++stale_;
    return;
  }
  if (p.message.verb == SteeringVerb::Fall) {
    fall_ = p.message.fall;
    ++accepted_;
    return;
  }
  if (p.message.verb == SteeringVerb::Kick) {
    kick_ = p.message.kick;
    ++accepted_;
    return;
  }
  latest_ = p.message;
  ++accepted_;
}

}  // namespace strider::walk
