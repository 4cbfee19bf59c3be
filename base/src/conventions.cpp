#include "overtake/base/conventions.hpp"

#include <cmath>
#include <numbers>

#include "overtake/base/error.hpp"

namespace overtake::base {

AeroCoefficients to_coefficients(const AeroLoads& loads, double q, double area, double wheelbase) {
  OVERTAKE_CHECK(q > 0.0 && area > 0.0 && wheelbase > 0.0, "coefficients need q, area and wheelbase > 0");
  const double qa = q * area;
  const double qal = qa * wheelbase;
  return {-loads.force.x() / qa, loads.force.y() / qa,  loads.force.z() / qa,
          loads.moment.x() / qal, loads.moment.y() / qal, loads.moment.z() / qal};
}

AeroLoads from_coefficients(const AeroCoefficients& c, double q, double area, double wheelbase) {
  const double qa = q * area;
  const double qal = qa * wheelbase;
  AeroLoads l;
  l.force = Eigen::Vector3d(-c.drag * qa, c.side * qa, c.lift * qa);
  l.moment = Eigen::Vector3d(c.roll * qal, c.pitch * qal, c.yaw * qal);
  return l;
}

double load_ramp(double t) {
  if (t >= kLoadRampSeconds) return 1.0;
  if (t <= 0.0) return 0.0;
  return 0.5 * (1.0 - std::cos(std::numbers::pi * t / kLoadRampSeconds));
}

}  // namespace overtake::base
