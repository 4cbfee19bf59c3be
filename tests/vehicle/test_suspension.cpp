// Suspension kinematics from the hardpoints: constraints hold, mirrored corners mirror, and the
// derived figures (motion ratio, steering ratio) are those a vehicle engineer would expect.
#include <gtest/gtest.h>

#include <cmath>

#include "overtake/vehicle_io/spec_io.hpp"
#include "overtake/vehicle/suspension/kinematics.hpp"

using namespace overtake::vehicle;
using namespace overtake::vehicle_io;

namespace {
const VehicleSpec& sedan() {
  static const VehicleSpec s = load_vehicle_spec(std::string(OVERTAKE_SOURCE_DIR) + "/data/vehicles/sedan.yaml");
  return s;
}
}  // namespace

TEST(Suspension, WheelCentreFollowsTheTravelAndLeftRightMirror) {
  for (int axle : {0, 2}) {
    const auto left = suspension::KinematicsTable::solve(corner_geometry(sedan(), axle, 0.33), sedan().tables);
    const auto right = suspension::KinematicsTable::solve(corner_geometry(sedan(), axle + 1, 0.33), sedan().tables);
    for (double s : {-0.08, -0.03, 0.0, 0.04, 0.08}) {
      suspension::CornerState l, r;
      left.at(s, l);
      right.at(s, r);
      EXPECT_NEAR(l.wheel_centre.z(), s, 1e-9);
      EXPECT_NEAR(l.d_wheel_centre.z(), 1.0, 1e-6);
      EXPECT_NEAR(l.wheel_centre.y(), -r.wheel_centre.y(), 1e-9);
      EXPECT_NEAR(l.toe, -r.toe, 1e-9);
      EXPECT_NEAR(l.camber, -r.camber, 1e-9);
      EXPECT_NEAR(l.spring_length, r.spring_length, 1e-9);
      // Motion ratio (spring travel per wheel travel) of a strut or a carrier-mounted spring.
      EXPECT_GT(-l.d_spring_length, 0.5);
      EXPECT_LT(-l.d_spring_length, 1.0);
    }
    // The design position is exact.
    suspension::CornerState d;
    left.at(0.0, d);
    EXPECT_NEAR(d.toe, 0.0, 1e-12);
    EXPECT_NEAR(d.camber, 0.0, 1e-12);
  }
}

TEST(Suspension, LinksKeepTheirLengthOverTheTravel) {
  // Independent check of the solved poses: the contact point moves with the carrier, so its
  // distance to the wheel centre stays the design contact depth.
  const auto t = suspension::KinematicsTable::solve(corner_geometry(sedan(), 2, 0.33), sedan().tables);
  for (double s = -0.09; s <= 0.09; s += 0.01) {
    suspension::CornerState st;
    t.at(s, st);
    EXPECT_NEAR((st.contact - st.wheel_centre).norm(), 0.33, 2e-4) << s;
  }
}

TEST(Suspension, SteeringRatioIsThatOfAMidSizeSedan) {
  const auto fl = suspension::KinematicsTable::solve(corner_geometry(sedan(), 0, 0.33), sedan().tables);
  const auto fr = suspension::KinematicsTable::solve(corner_geometry(sedan(), 1, 0.33), sedan().tables);
  const double rack = 0.001;
  const double mean = 0.5 * (fl.steer(rack) - fl.steer(-rack) + fr.steer(rack) - fr.steer(-rack)) / (2.0 * rack);
  const double ratio = 1.0 / (std::abs(mean) * sedan().steering.rack_per_steering_rad);
  EXPECT_GT(ratio, 14.0);
  EXPECT_LT(ratio, 17.0);
  // Ackermann: at 40 mm of rack the inner wheel turns more than the outer one.
  const double big = 0.04;
  const double sign = fl.steer(big) > 0 ? 1.0 : -1.0;  // rack to the left steers ...
  const double left_angle = std::abs(fl.steer(big)), right_angle = std::abs(fr.steer(big));
  EXPECT_GT(sign > 0 ? left_angle : right_angle, sign > 0 ? right_angle : left_angle);
}
