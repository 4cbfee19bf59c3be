#include "overtake/base/relative_state.hpp"

#include "overtake/base/elementary.hpp"
#include "overtake/base/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace overtake::base {

CarPlanarState initial_planar_state(const CarOptions& car) {
  CarPlanarState s;
  s.x = car.x;
  s.y = car.y;
  s.vx = car.speed;
  s.body = car.body;
  return s;
}

void prescribed_motion(const CarOptions& c, CouplingMode mode, double t, CarPlanarState& s) {
  s.x = c.x + c.speed * t;
  s.y = c.y;
  s.vx = c.speed;
  s.vy = 0.0;
  s.yaw = 0.0;
  s.yaw_rate = 0.0;
  if (mode != CouplingMode::forced) return;
  const double ws = 2.0 * std::numbers::pi * c.forced.sway_frequency, wy = 2.0 * std::numbers::pi * c.forced.yaw_frequency;
  s.y += c.forced.sway_amplitude * std::sin(ws * t);
  s.vy = c.forced.sway_amplitude * ws * std::cos(ws * t);
  s.yaw = c.forced.yaw_amplitude_rad * std::sin(wy * t + c.forced.phase_rad);
  s.yaw_rate = c.forced.yaw_amplitude_rad * wy * std::cos(wy * t + c.forced.phase_rad);
}

std::array<Eigen::Vector2d, 4> footprint(const CarPlanarState& car) {
  double s, c;
  numerics::sin_cos(car.yaw, s, c);  // the runtime evaluates this ten times per step
  const double front = car.body.front_to_reference;
  const double rear = car.body.length - car.body.front_to_reference;
  const double half = 0.5 * car.body.width;
  const std::array<Eigen::Vector2d, 4> local{Eigen::Vector2d(front, half), Eigen::Vector2d(front, -half),
                                             Eigen::Vector2d(-rear, -half), Eigen::Vector2d(-rear, half)};
  std::array<Eigen::Vector2d, 4> out;
  for (std::size_t i = 0; i < 4; ++i)
    out[i] = Eigen::Vector2d(car.x + c * local[i].x() - s * local[i].y(), car.y + s * local[i].x() + c * local[i].y());
  return out;
}

namespace {
// Separating-axis test for two convex quadrilaterals.
bool separated_on_axes(const std::array<Eigen::Vector2d, 4>& a, const std::array<Eigen::Vector2d, 4>& b) {
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector2d edge = a[(i + 1) % 4] - a[i];
    const Eigen::Vector2d axis(-edge.y(), edge.x());
    double amin = std::numeric_limits<double>::infinity(), amax = -amin, bmin = amin, bmax = -amin;
    for (const auto& p : a) {
      amin = std::min(amin, axis.dot(p));
      amax = std::max(amax, axis.dot(p));
    }
    for (const auto& p : b) {
      bmin = std::min(bmin, axis.dot(p));
      bmax = std::max(bmax, axis.dot(p));
    }
    if (amax < bmin || bmax < amin) return true;
  }
  return false;
}

}  // namespace

FootprintExtent footprint_extent(const CarPlanarState& car) {
  // A corner is (x + c lx - s ly, y + s lx + c ly) with lx in {front, -rear}, ly in {half, -half}:
  // each coordinate is a sum of a term in lx and one in ly, so its extremes are the sums of the
  // terms' extremes, rounded as footprint() rounds them (negating a product is exact).
  double s, c;
  numerics::sin_cos(car.yaw, s, c);
  const double front = car.body.front_to_reference;
  const double rear = car.body.length - car.body.front_to_reference;
  const double half = 0.5 * car.body.width;
  const double xf = c * front, xr = c * -rear, yf = s * front, yr = s * -rear;
  const double xs = std::abs(s * half), ys = std::abs(c * half);
  return {car.x + std::min(xf, xr) - xs, car.x + std::max(xf, xr) + xs, car.y + std::min(yf, yr) - ys,
          car.y + std::max(yf, yr) + ys};
}

bool footprints_overlap(const CarPlanarState& a, const CarPlanarState& b) {
  const auto fa = footprint(a), fb = footprint(b);
  return !separated_on_axes(fa, fb) && !separated_on_axes(fb, fa);
}

double x_over_L(const CarPlanarState& reference, const CarPlanarState& other, double L) {
  return (other.x - reference.x) / L;
}

double lateral_gap(const CarPlanarState& a, const CarPlanarState& b) {
  return lateral_gap(a, b, footprint_extent(a), footprint_extent(b));
}

ApparentWind apparent_wind(const CarPlanarState& car, const Eigen::Vector2d& wind_ground, double density) {
  const Eigen::Vector2d rel_ground = wind_ground - Eigen::Vector2d(car.vx, car.vy);
  double s, c;
  numerics::sin_cos(car.yaw, s, c);
  ApparentWind w;
  w.air_velocity_body = Eigen::Vector2d(c * rel_ground.x() + s * rel_ground.y(), -s * rel_ground.x() + c * rel_ground.y());
  w.speed = w.air_velocity_body.norm();
  w.yaw_angle = w.speed > 0.0 ? std::atan2(w.air_velocity_body.y(), -w.air_velocity_body.x()) : 0.0;
  w.dynamic_pressure = 0.5 * density * w.speed * w.speed;
  return w;
}

CarFeatures car_features(std::span<const CarPlanarState> cars, std::size_t self, const Eigen::Vector2d& wind_at_self,
                         double density, double L) {
  const CarPlanarState& me = cars[self];
  CarFeatures f;
  const ApparentWind w = apparent_wind(me, wind_at_self, density);
  f.own_yaw = me.yaw;
  f.own_lateral_velocity = me.vy;
  f.apparent_speed = w.speed;
  f.apparent_yaw = w.yaw_angle;
  f.dynamic_pressure = w.dynamic_pressure;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < cars.size(); ++j) {
    if (j == self) continue;
    const double d = std::fabs(cars[j].x - me.x);
    if (d < best) {
      best = d;
      f.partner = j;
      f.has_partner = true;
    }
  }
  if (f.has_partner) {
    const CarPlanarState& other = cars[f.partner];
    f.x_over_L = x_over_L(me, other, L);
    f.lateral_gap = lateral_gap(me, other);
    f.partner_yaw = other.yaw;
    f.partner_lateral_velocity = other.vy;
    f.speed_difference = other.vx - me.vx;
  }
  return f;
}

FeatureRow to_feature_row(const CarFeatures& f) {
  return {f.x_over_L,
          f.lateral_gap,
          f.own_yaw,
          f.partner_yaw,
          f.own_lateral_velocity,
          f.partner_lateral_velocity,
          f.apparent_speed,
          f.apparent_yaw,
          f.speed_difference,
          f.dynamic_pressure,
          f.has_partner ? 1.0 : 0.0};
}

CarFeatures from_feature_row(std::span<const double> row) {
  OVERTAKE_CHECK(row.size() >= kFeatureCount, "a feature row has 11 columns");
  CarFeatures f;
  f.x_over_L = row[kXOverL];
  f.lateral_gap = row[kLateralGap];
  f.own_yaw = row[kOwnYaw];
  f.partner_yaw = row[kPartnerYaw];
  f.own_lateral_velocity = row[kOwnLateralVelocity];
  f.partner_lateral_velocity = row[kPartnerLateralVelocity];
  f.apparent_speed = row[kApparentSpeed];
  f.apparent_yaw = row[kApparentYaw];
  f.speed_difference = row[kSpeedDifference];
  f.dynamic_pressure = row[kDynamicPressure];
  f.has_partner = row[kHasPartner] > 0.5;
  return f;
}

}  // namespace overtake::base
