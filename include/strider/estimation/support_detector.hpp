#pragma once
// Which foot supports the robot, from the foot force sensors (FRP).
//
// Load of a foot: the normal component (foot-frame z, clamped at 0) of the FRP force of the foot
// plus, on type 4, of its toe. SimSpark sends an FRP only while the body touches something, with
// no noise; standing, each foot of the 4.6 kg NAO carries about 22 N.
//
// Contact per foot, with hysteresis: it begins when the load reaches contact_on_n and ends when
// the load falls below contact_off_n (contact_off_n < contact_on_n), so a foot rolling on its
// edge with a few newtons does not flicker.
// Support foot:
//  - exactly one foot in contact: that foot;
//  - both in contact: the current support foot stays until the other foot carries more than
//    switch_margin_n more than it (hysteresis on the load difference);
//  - none in contact (flight, fallen, lifted): the last support foot stays, airborne = true;
//  - before the first contact: the foot with the larger load (left on a tie).

#include "strider/common/joints.hpp"
#include "strider/common/params.hpp"

namespace strider::estimation {

// Declared once, with units and bounds, in declare_block below (estimator.support.*). The
// bounds keep contact_off_n below contact_on_n.
struct SupportDetectorParams {
  double contact_on_n = 0.0;     // load at which a foot's contact begins, N
  double contact_off_n = 0.0;    // load below which it ends, N
  double switch_margin_n = 0.0;  // load lead the other foot needs to take over the support, N
};

void declare_block(params::Block& block, SupportDetectorParams& p);

struct SupportDetectorState {
  bool left_contact = false;
  bool right_contact = false;
  Side support = Side::Left;
  bool initialised = false;
};

struct SupportDetectorOutput {
  Side support = Side::Left;
  bool left_contact = false;
  bool right_contact = false;
  bool airborne = false;   // neither foot in contact
  bool switched = false;   // the support foot changed this cycle
};

SupportDetectorOutput support_step(double left_load_n, double right_load_n,
                                   const SupportDetectorParams& params,
                                   SupportDetectorState& state);

}  // namespace strider::estimation
