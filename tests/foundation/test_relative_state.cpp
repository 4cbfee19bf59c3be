// X/L, lateral gap and apparent wind: closed forms from docs/conventions.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "overtake/base/relative_state.hpp"

using namespace overtake::base;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
CarPlanarState car(double x, double y, double vx, double yaw = 0.0) {
  CarPlanarState s;
  s.x = x;
  s.y = y;
  s.vx = vx;
  s.yaw = yaw;
  return s;
}
}  // namespace

TEST(RelativeState, ApparentWindOfTheReferenceStudy) {
  // 10 m/s crosswind toward +y: 26.6 deg on car 1 (20 m/s) and 18.4 deg on car 2 (30 m/s).
  const Eigen::Vector2d wind(0.0, 10.0);
  const ApparentWind w1 = apparent_wind(car(0, 0, 20), wind, 1.225);
  const ApparentWind w2 = apparent_wind(car(0, 3, 30), wind, 1.225);
  EXPECT_NEAR(w1.yaw_angle / kDeg, std::atan(0.5) / kDeg, 1e-12);
  EXPECT_NEAR(w1.yaw_angle / kDeg, 26.565, 1e-3);
  EXPECT_NEAR(w2.yaw_angle / kDeg, 18.435, 1e-3);
  EXPECT_NEAR(w1.speed, std::sqrt(500.0), 1e-12);
  EXPECT_NEAR(w1.dynamic_pressure, 0.5 * 1.225 * 500.0, 1e-9);
  // The flow the car sees comes from ahead (-x) and from its right (moving toward +y).
  EXPECT_LT(w1.air_velocity_body.x(), 0.0);
  EXPECT_GT(w1.air_velocity_body.y(), 0.0);
  // Opposite wind: opposite yaw angle.
  EXPECT_NEAR(apparent_wind(car(0, 0, 20), -wind, 1.225).yaw_angle, -w1.yaw_angle, 1e-12);
}

TEST(RelativeState, ApparentWindInTheBodyFrameOfAYawedCar) {
  // A car yawed by +beta into a wind that makes beta with the road sees the air head-on.
  const double beta = std::atan2(10.0, 20.0);
  const ApparentWind w = apparent_wind(car(0, 0, 20, -beta), Eigen::Vector2d(0.0, 10.0), 1.225);
  EXPECT_NEAR(w.yaw_angle, 0.0, 1e-12);
  EXPECT_NEAR(w.air_velocity_body.y(), 0.0, 1e-12);
}

TEST(RelativeState, XOverLAndLateralGap) {
  CarPlanarState a = car(0, 0, 20);
  CarPlanarState b = car(-30, 2.85, 30);
  EXPECT_DOUBLE_EQ(x_over_L(a, b, 5.0), -6.0);
  EXPECT_DOUBLE_EQ(x_over_L(b, a, 5.0), 6.0);
  EXPECT_NEAR(lateral_gap(a, b), 1.0, 1e-12);
  EXPECT_NEAR(lateral_gap(b, a), 1.0, 1e-12);
  // Yawing b by 2 degrees brings one of its corners closer by about half its length times the angle.
  b.yaw = 2.0 * kDeg;
  const double front = b.body.front_to_reference, rear = b.body.length - front;
  const double expected = 2.85 - 0.5 * a.body.width - (0.5 * b.body.width * std::cos(b.yaw) + rear * std::sin(b.yaw));
  EXPECT_NEAR(lateral_gap(a, b), expected, 1e-12);
  (void)front;
}

TEST(RelativeState, FootprintOverlap) {
  EXPECT_TRUE(footprints_overlap(car(0, 0, 0), car(1, 0.5, 0)));
  EXPECT_FALSE(footprints_overlap(car(0, 0, 0), car(0, 1.9, 0)));
  EXPECT_FALSE(footprints_overlap(car(0, 0, 0), car(5.1, 0, 0)));
  EXPECT_TRUE(footprints_overlap(car(0, 0, 0), car(0, 1.9, 0, 20 * kDeg)));
}

TEST(RelativeState, FootprintExtentIsTheCornersExtremesToTheLastBit) {
  // Yaw angles on the series path (|yaw| <= 0.5), beyond it, backwards and at the quadrants.
  for (const double yaw : {0.0, 0.03, -0.2, 0.5, -0.7, 1.5, std::numbers::pi / 2, 2.9, -std::numbers::pi, 4.0}) {
    CarPlanarState c = car(12.3, -0.85, 20.0, yaw);
    c.body.front_to_reference = 1.9;  // a reference point off the footprint's centre
    const FootprintExtent e = footprint_extent(c);
    double lo_x = 1e300, hi_x = -1e300, lo_y = 1e300, hi_y = -1e300;
    for (const Eigen::Vector2d& p : footprint(c)) {
      lo_x = std::min(lo_x, p.x()), hi_x = std::max(hi_x, p.x());
      lo_y = std::min(lo_y, p.y()), hi_y = std::max(hi_y, p.y());
    }
    EXPECT_EQ(e.lo_x, lo_x) << "yaw " << yaw;
    EXPECT_EQ(e.hi_x, hi_x) << "yaw " << yaw;
    EXPECT_EQ(e.lo_y, lo_y) << "yaw " << yaw;
    EXPECT_EQ(e.hi_y, hi_y) << "yaw " << yaw;
  }
}

TEST(RelativeState, FeaturesUseTheNearestPartner) {
  const std::vector<CarPlanarState> cars{car(0, 0, 20), car(-30, 2.85, 30), car(100, 0, 20)};
  const CarFeatures f = car_features(cars, 0, Eigen::Vector2d(0, 10), 1.225, 5.0);
  ASSERT_TRUE(f.has_partner);
  EXPECT_EQ(f.partner, 1u);
  EXPECT_DOUBLE_EQ(f.x_over_L, -6.0);
  EXPECT_NEAR(f.lateral_gap, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(f.speed_difference, 10.0);
  EXPECT_NEAR(f.apparent_yaw, std::atan(0.5), 1e-12);
  const std::vector<CarPlanarState> alone{car(0, 0, 20)};
  EXPECT_FALSE(car_features(alone, 0, Eigen::Vector2d(0, 10), 1.225, 5.0).has_partner);
}
