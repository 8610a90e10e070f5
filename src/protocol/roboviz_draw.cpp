#include "strider/protocol/roboviz_draw.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace strider::protocol {
namespace {

constexpr std::size_t kNumber = 6;

// Appends the pieces of one command at p; returns the position after them.
std::uint8_t* put_byte(std::uint8_t* p, std::uint8_t b) {
  *p = b;
  return p + 1;
}
std::uint8_t* put_number(std::uint8_t* p, double v) {
  char text[kNumber];
  write_draw_number(v, text);
  std::memcpy(p, text, kNumber);
  return p + kNumber;
}
std::uint8_t* put_point(std::uint8_t* p, const DrawPoint& q) {
  return put_number(put_number(put_number(p, q.x_m), q.y_m), q.z_m);
}
std::uint8_t* put_color(std::uint8_t* p, RgbColor c) { return put_byte(put_byte(put_byte(p, c.r), c.g), c.b); }
std::uint8_t* put_text(std::uint8_t* p, std::string_view s) {
  std::memcpy(p, s.data(), s.size());
  return put_byte(p + s.size(), 0);
}
// A text with a NUL inside would end early on the reader's side: refuse it.
bool clean(std::string_view s) { return s.find('\0') == std::string_view::npos; }

}  // namespace

void write_draw_number(double v, char* out) {
  if (!std::isfinite(v)) v = std::isnan(v) ? 0.0 : (v > 0 ? 99999.0 : -99999.0);
  v = std::clamp(v, -99999.0, 99999.0);
  char text[48];
  const int n = std::snprintf(text, sizeof text, "%6f", v);
  // "%6f" pads to at least 6 characters, so n >= 6 always.
  std::memcpy(out, text, std::min<std::size_t>(kNumber, static_cast<std::size_t>(std::max(n, 0))));
}

std::uint8_t* DrawBuffer::reserve(std::size_t n) {
  if (n > kCapacity - size_) return nullptr;
  std::uint8_t* p = data_.data() + size_;
  size_ += n;
  return p;
}

bool DrawBuffer::swap(std::string_view group) {
  if (!clean(group)) return false;
  std::uint8_t* p = reserve(3 + group.size());
  if (p == nullptr) return false;
  put_text(put_byte(put_byte(p, 0), 0), group);
  return true;
}

bool DrawBuffer::circle(double x_m, double y_m, double radius_m, double thickness_px, RgbColor c,
                        std::string_view group) {
  if (!clean(group)) return false;
  std::uint8_t* p = reserve(2 + 4 * kNumber + 3 + group.size() + 1);
  if (p == nullptr) return false;
  p = put_byte(put_byte(p, 1), 0);
  p = put_number(put_number(put_number(put_number(p, x_m), y_m), radius_m), thickness_px);
  put_text(put_color(p, c), group);
  return true;
}

bool DrawBuffer::line(const DrawPoint& a, const DrawPoint& b, double thickness_px, RgbColor c,
                      std::string_view group) {
  if (!clean(group)) return false;
  std::uint8_t* p = reserve(2 + 7 * kNumber + 3 + group.size() + 1);
  if (p == nullptr) return false;
  p = put_number(put_point(put_point(put_byte(put_byte(p, 1), 1), a), b), thickness_px);
  put_text(put_color(p, c), group);
  return true;
}

bool DrawBuffer::point_like(std::uint8_t shape, const DrawPoint& q, double size, RgbColor c, std::string_view group) {
  if (!clean(group)) return false;
  std::uint8_t* p = reserve(2 + 4 * kNumber + 3 + group.size() + 1);
  if (p == nullptr) return false;
  p = put_number(put_point(put_byte(put_byte(p, 1), shape), q), size);
  put_text(put_color(p, c), group);
  return true;
}

bool DrawBuffer::point(const DrawPoint& q, double size_px, RgbColor c, std::string_view group) {
  return point_like(2, q, size_px, c, group);
}

bool DrawBuffer::sphere(const DrawPoint& q, double radius_m, RgbColor c, std::string_view group) {
  return point_like(3, q, radius_m, c, group);
}

bool DrawBuffer::polygon(std::span<const DrawPoint> vertices, RgbColor c, std::uint8_t alpha,
                         std::string_view group) {
  if (!clean(group) || vertices.size() < 3 || vertices.size() > 255) return false;
  std::uint8_t* p = reserve(3 + 4 + 3 * kNumber * vertices.size() + group.size() + 1);
  if (p == nullptr) return false;
  p = put_byte(put_byte(put_byte(p, 1), 4), static_cast<std::uint8_t>(vertices.size()));
  p = put_byte(put_color(p, c), alpha);
  for (const DrawPoint& v : vertices) p = put_point(p, v);
  put_text(p, group);
  return true;
}

bool DrawBuffer::annotation(const DrawPoint& q, std::string_view text, RgbColor c, std::string_view group) {
  if (!clean(group) || !clean(text)) return false;
  std::uint8_t* p = reserve(2 + 3 * kNumber + 3 + text.size() + 1 + group.size() + 1);
  if (p == nullptr) return false;
  p = put_color(put_point(put_byte(put_byte(p, 2), 0), q), c);
  put_text(put_text(p, text), group);
  return true;
}

}  // namespace strider::protocol
