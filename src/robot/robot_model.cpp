// RobotModel helpers and the YAML loader (config/robots/nao.yaml).
#include "strider/robot/robot_model.hpp"

#include <numbers>

namespace strider::robot {

Eigen::Vector3d uniform_inertia_diag(const Shape& shape, double mass_kg) {
  struct Visitor {
    double m;
    // dMassSetBoxTotal: I_xx = m (ly^2 + lz^2) / 12, ...
    Eigen::Vector3d operator()(const BoxShape& b) const {
      const Eigen::Vector3d s2 = b.size_m.cwiseProduct(b.size_m);
      return {m / 12.0 * (s2.y() + s2.z()), m / 12.0 * (s2.x() + s2.z()),
              m / 12.0 * (s2.x() + s2.y())};
    }
    // dMassSetSphereTotal: I = 2/5 m r^2.
    Eigen::Vector3d operator()(const SphereShape& s) const {
      const double i = 0.4 * m * s.radius_m * s.radius_m;
      return {i, i, i};
    }
    // dMassSetCapsuleTotal (direction 3 = z): cylinder of length l plus two hemispherical caps,
    // uniform density, the caps' inertia about the centre as ODE's mass.cpp computes it.
    Eigen::Vector3d operator()(const CapsuleShape& c) const {
      const double r = c.radius_m;
      const double l = c.length_m;
      const double m1 = std::numbers::pi * r * r * l;             // cylinder volume
      const double m2 = 4.0 / 3.0 * std::numbers::pi * r * r * r;  // both caps' volume
      const double density = m / (m1 + m2);
      const double mc = m1 * density;
      const double ms = m2 * density;
      const double ia = mc * (0.25 * r * r + l * l / 12.0) +
                        ms * (0.4 * r * r + 0.375 * r * l + 0.25 * l * l);
      const double ib = (mc * 0.5 + ms * 0.4) * r * r;
      return {ia, ia, ib};
    }
  };
  return std::visit(Visitor{mass_kg}, shape);
}

}  // namespace strider::robot
