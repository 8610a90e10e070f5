#pragma once
// RoboViz's drawing protocol (its UDP port 32769): shapes in named groups ("sets"), shown once
// their group is swapped. Commands are packed back to back into one datagram buffer:
//   swap        0 0 group\0
//   circle      1 0 x y radius thickness r g b group\0
//   line        1 1 x1 y1 z1 x2 y2 z2 thickness r g b group\0
//   point       1 2 x y z size r g b group\0
//   sphere      1 3 x y z radius r g b group\0
//   polygon     1 4 n r g b a x1 y1 z1 ... xn yn zn group\0
//   annotation  2 0 x y z r g b text\0 group\0
// Each number is 6 ASCII characters, printf's "%6f" cut to 6 (so 1.5 is "1.5000", -12.345 is
// "-12.34"); colours are bytes. Positions are metres in the field frame (the server's: x towards
// the right team's goal), thickness and size in pixels.
//
// Fixed storage; encoding never allocates. A command that does not fit is refused whole (the
// caller sends the buffer and starts a new one).

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace strider::protocol {

struct RgbColor {
  std::uint8_t r = 255, g = 255, b = 255;
};

struct DrawPoint {
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
};

// The protocol's number: "%6f" cut to 6 characters, written to out[0..6). Values beyond what six
// characters hold (|v| >= 1e5) are clamped to +-99999; NaN is written as 0.
void write_draw_number(double v, char* out);

class DrawBuffer {
 public:
  // A UDP datagram that crosses no usual MTU.
  static constexpr std::size_t kCapacity = 1400;

  bool swap(std::string_view group);
  bool circle(double x_m, double y_m, double radius_m, double thickness_px, RgbColor c, std::string_view group);
  bool line(const DrawPoint& a, const DrawPoint& b, double thickness_px, RgbColor c, std::string_view group);
  bool point(const DrawPoint& p, double size_px, RgbColor c, std::string_view group);
  bool sphere(const DrawPoint& p, double radius_m, RgbColor c, std::string_view group);
  // 3 to 255 vertices; alpha 0-255.
  bool polygon(std::span<const DrawPoint> vertices, RgbColor c, std::uint8_t alpha, std::string_view group);
  bool annotation(const DrawPoint& p, std::string_view text, RgbColor c, std::string_view group);

  std::span<const std::uint8_t> bytes() const { return {data_.data(), size_}; }
  bool empty() const { return size_ == 0; }
  void clear() { size_ = 0; }

 private:
  // Reserves n bytes for one command, or refuses it (nullptr) if it does not fit.
  std::uint8_t* reserve(std::size_t n);
  // A point (shape 2) or a sphere (shape 3): a position and one number.
  bool point_like(std::uint8_t shape, const DrawPoint& q, double size, RgbColor c, std::string_view group);
  std::array<std::uint8_t, kCapacity> data_{};
  std::size_t size_ = 0;
};

}  // namespace strider::protocol
