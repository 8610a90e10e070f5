#pragma once
// A reader of RoboViz drawing datagrams for the tests, written from the protocol's description
// (independent of protocol/roboviz_draw.cpp): the commands packed in one datagram, each with its
// numbers parsed back from their 6 ASCII characters.

#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace strider::testing {

struct DrawCommand {
  int kind = 0, shape = 0;      // the first two bytes
  std::vector<double> numbers;  // in order
  std::vector<int> bytes;       // colour (and the polygon's vertex count first)
  std::string text;             // the annotation's text
  std::string group;
};

inline std::vector<DrawCommand> read_draw_commands(const std::vector<std::uint8_t>& d) {
  std::vector<DrawCommand> out;
  std::size_t i = 0;
  const auto need = [&](std::size_t n) {
    if (i + n > d.size()) throw std::runtime_error("draw datagram ends inside a command at byte " + std::to_string(i));
  };
  const auto number = [&] {
    need(6);
    const std::string s(d.begin() + static_cast<long>(i), d.begin() + static_cast<long>(i + 6));
    i += 6;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + 6) throw std::runtime_error("not a 6-character number: '" + s + "'");
    return v;
  };
  const auto byte = [&] {
    need(1);
    return static_cast<int>(d[i++]);
  };
  const auto text = [&] {
    std::string s;
    for (;;) {
      need(1);
      const char c = static_cast<char>(d[i++]);
      if (c == '\0') return s;
      s.push_back(c);
    }
  };
  while (i < d.size()) {
    DrawCommand c;
    c.kind = byte();
    c.shape = byte();
    int numbers = 0, colour = 3;
    if (c.kind == 0 && c.shape == 0) {
      colour = 0;
    } else if (c.kind == 1 && c.shape == 0) {
      numbers = 4;
    } else if (c.kind == 1 && c.shape == 1) {
      numbers = 7;
    } else if (c.kind == 1 && (c.shape == 2 || c.shape == 3)) {
      numbers = 4;
    } else if (c.kind == 1 && c.shape == 4) {
      const int n = byte();
      c.bytes.push_back(n);
      for (int k = 0; k < 4; ++k) c.bytes.push_back(byte());
      for (int k = 0; k < 3 * n; ++k) c.numbers.push_back(number());
      c.group = text();
      out.push_back(c);
      continue;
    } else if (c.kind == 2 && c.shape == 0) {
      numbers = 3;
    } else {
      throw std::runtime_error("unknown draw command " + std::to_string(c.kind) + " " + std::to_string(c.shape));
    }
    for (int k = 0; k < numbers; ++k) c.numbers.push_back(number());
    for (int k = 0; k < colour; ++k) c.bytes.push_back(byte());
    if (c.kind == 2) c.text = text();
    c.group = text();
    out.push_back(c);
  }
  return out;
}

}  // namespace strider::testing
