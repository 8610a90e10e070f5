#include "strider/estimation/support_detector.hpp"

#include <cmath>

namespace strider::estimation {

void declare_block(params::Block& b, SupportDetectorParams& p) {
  b.real("contact_on_n", p.contact_on_n,
         {.unit = params::kNewtons, .def = 5.0, .min = 3.0, .max = 100.0,
          .doc = "Foot load (normal force) at which its contact begins."});
  b.real("contact_off_n", p.contact_off_n,
         {.unit = params::kNewtons, .def = 2.0, .min = 0.0, .max = 2.5,
          .doc = "Foot load below which its contact ends (hysteresis; below contact_on_n)."});
  b.real("switch_margin_n", p.switch_margin_n,
         {.unit = params::kNewtons, .def = 4.0, .min = 0.0, .max = 100.0,
          .doc = "In double support, the load lead the other foot needs to become the support foot."});
}

namespace {
bool contact_with_hysteresis(bool was_in_contact, double load_n, const SupportDetectorParams& p) {
  return was_in_contact ? load_n >= p.contact_off_n : load_n >= p.contact_on_n;
}
}  // namespace

SupportDetectorOutput support_step(double left_load_n, double right_load_n,
                                   const SupportDetectorParams& p, SupportDetectorState& s) {
  const double left = std::isfinite(left_load_n) ? left_load_n : 0.0;
  const double right = std::isfinite(right_load_n) ? right_load_n : 0.0;
  s.left_contact = contact_with_hysteresis(s.left_contact, left, p);
  s.right_contact = contact_with_hysteresis(s.right_contact, right, p);

  const Side before = s.support;
  const bool was_initialised = s.initialised;
  if (!s.initialised) {
    s.support = right > left ? Side::Right : Side::Left;
    if (s.left_contact || s.right_contact) s.initialised = true;
  } else if (s.left_contact && !s.right_contact) {
    s.support = Side::Left;
  } else if (s.right_contact && !s.left_contact) {
    s.support = Side::Right;
  } else if (s.left_contact && s.right_contact) {
    const double current = s.support == Side::Left ? left : right;
    const double other = s.support == Side::Left ? right : left;
    if (other > current + p.switch_margin_n)
      s.support = s.support == Side::Left ? Side::Right : Side::Left;
  }

  SupportDetectorOutput out;
  out.support = s.support;
  out.left_contact = s.left_contact;
  out.right_contact = s.right_contact;
  out.airborne = !s.left_contact && !s.right_contact;
  out.switched = was_initialised && s.support != before;
  return out;
}

}  // namespace strider::estimation
