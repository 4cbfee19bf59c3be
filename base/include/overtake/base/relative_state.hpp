// Relative-state features of cars on a road: X/L, lateral gap, apparent wind.
//
// The full-order writer and the ROM runtime both compute these through this one header, so a ROM
// sees during a run exactly the inputs it was trained on. Definitions: docs/conventions.md.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <span>

#include "overtake/base/scenario.hpp"

namespace overtake::base {

/// Planar state of a car in the ground frame.
struct CarPlanarState {
  double x = 0.0;         ///< reference point, ground x [m]
  double y = 0.0;         ///< reference point, ground y [m]
  double yaw = 0.0;       ///< heading: angle from ground +x to body +x, CCW from above [rad]
  double vx = 0.0;        ///< velocity of the reference point, ground x [m/s]
  double vy = 0.0;        ///< velocity of the reference point, ground y [m/s]
  double yaw_rate = 0.0;  ///< [rad/s]
  BodyDimensions body;
};

/// The full pose and rates of a car body, ground frame (ISO 8855): what the vehicle model gives
/// and what a 3D aerodynamic model places. The planar state is its projection (planar_of).
struct CarPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< reference point, ground frame [m]
  double roll = 0.0;                                   ///< Euler angles Z-Y-X: roll, left side up [rad]
  double pitch = 0.0;                                  ///< nose down [rad]
  double yaw = 0.0;                                    ///< nose left [rad]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< of the reference point, ground frame [m/s]
  double roll_rate = 0.0;                              ///< body rates p, q, r [rad/s]
  double pitch_rate = 0.0;
  double yaw_rate = 0.0;
};

/// Sets the pose fields of `planar` (x, y, yaw, vx, vy, yaw rate) from `pose`; its body is left alone.
inline void planar_of(const CarPose& pose, CarPlanarState& planar) {
  planar.x = pose.position.x();
  planar.y = pose.position.y();
  planar.yaw = pose.yaw;
  planar.vx = pose.velocity.x();
  planar.vy = pose.velocity.y();
  planar.yaw_rate = pose.yaw_rate;
}

/// The pose of a car on its planar path: reference point at `height` above the road, level.
inline CarPose pose_of(const CarPlanarState& planar, double height) {
  CarPose p;
  p.position = Eigen::Vector3d(planar.x, planar.y, height);
  p.yaw = planar.yaw;
  p.velocity = Eigen::Vector3d(planar.vx, planar.vy, 0.0);
  p.yaw_rate = planar.yaw_rate;
  return p;
}

/// The state at the start of a scenario: straight ahead at the car's speed.
CarPlanarState initial_planar_state(const CarOptions& car);

/// The prescribed motion of the one-way, uncoupled and forced modes at time t: the straight path
/// at the car's speed, plus (forced) the sway y_a sin(2 pi f_s t) and the yaw
/// psi_a sin(2 pi f_y t + phase). Sets the pose and velocities of `state` in place (its body is
/// left alone, so the step copies nothing); the full-order solver and the runtime both call it.
void prescribed_motion(const CarOptions& car, CouplingMode mode, double t, CarPlanarState& state);

/// Corners of the body's rectangular footprint in the ground frame (front-left, front-right,
/// rear-right, rear-left).
std::array<Eigen::Vector2d, 4> footprint(const CarPlanarState& car);
bool footprints_overlap(const CarPlanarState& a, const CarPlanarState& b);

/// The footprint's axis-aligned bounding box in the ground frame [m]: the extremes of the four
/// corners of footprint(), to the last bit, from one sine and cosine and no corner array (the
/// runtime needs it ten times per step: lateral gaps, clearances, lane edges).
struct FootprintExtent {
  double lo_x, hi_x, lo_y, hi_y;
};
FootprintExtent footprint_extent(const CarPlanarState& car);

/// X/L = (x_other - x_reference) / L: negative while `other` is behind `reference`.
double x_over_L(const CarPlanarState& reference, const CarPlanarState& other, double L);

/// Lateral gap between the facing sides of two footprints, along ground y [m]: the distance
/// between the y-extents of the two rectangles (negative when they overlap in y).
double lateral_gap(const CarPlanarState& a, const CarPlanarState& b);
/// The same from the footprints' extents, for a caller that has them already (the runtime computes
/// them once per car and step); inline, since it runs for every pair of cars and every step.
inline double lateral_gap(const CarPlanarState& a, const CarPlanarState& b, const FootprintExtent& ea,
                          const FootprintExtent& eb) {
  // b on a's left (ground +y): from a's left side to b's right side; else the mirror.
  return b.y >= a.y ? eb.lo_y - ea.hi_y : ea.lo_y - eb.hi_y;
}

/// The wind as the car meets it.
struct ApparentWind {
  Eigen::Vector2d air_velocity_body = Eigen::Vector2d::Zero();  ///< air minus car velocity, body x/y [m/s]
  double speed = 0.0;              ///< |air_velocity_body| [m/s]
  double yaw_angle = 0.0;          ///< beta = atan2(u_y, -u_x) of air_velocity_body [rad]: >0 when the air comes from the right
  double dynamic_pressure = 0.0;   ///< q = rho speed^2 / 2 [Pa]
};
/// `wind_ground` is the wind velocity at the car, ground frame [m/s].
ApparentWind apparent_wind(const CarPlanarState& car, const Eigen::Vector2d& wind_ground, double density);

/// The inputs that drive the flow around one car (the ROM's inputs). The partner is the nearest
/// other car by longitudinal distance.
struct CarFeatures {
  bool has_partner = false;
  std::size_t partner = 0;             ///< index of the partner car
  double x_over_L = 0.0;               ///< (x_partner - x_self) / L [-]; 0 without a partner
  double lateral_gap = 0.0;            ///< [m]; 0 without a partner
  double own_yaw = 0.0;                ///< [rad]
  double partner_yaw = 0.0;            ///< [rad]
  double own_lateral_velocity = 0.0;   ///< ground vy [m/s]
  double partner_lateral_velocity = 0.0;  ///< ground vy [m/s]
  double apparent_speed = 0.0;         ///< [m/s]
  double apparent_yaw = 0.0;           ///< [rad]
  double speed_difference = 0.0;       ///< partner minus own ground vx [m/s]
  double dynamic_pressure = 0.0;       ///< [Pa]
};
/// Features of car `self`; `wind_at_self` the wind velocity at its reference point; L the
/// length that X/L is measured in (cars[0]'s body length).
CarFeatures car_features(std::span<const CarPlanarState> cars, std::size_t self, const Eigen::Vector2d& wind_at_self,
                         double density, double L);

/// The features as a row: the columns of a dataset's `/cars/<name>/features` and of the ROM's
/// inputs, in this order.
inline constexpr std::size_t kFeatureCount = 11;
inline constexpr std::array<const char*, kFeatureCount> kFeatureColumns = {
    "x_over_L",        "lateral_gap",          "own_yaw",        "partner_yaw",      "own_lateral_velocity",
    "partner_lateral_velocity", "apparent_speed", "apparent_yaw", "speed_difference", "dynamic_pressure",
    "has_partner"};
inline constexpr std::array<const char*, kFeatureCount> kFeatureUnits = {"-",   "m",   "rad", "rad", "m/s", "m/s",
                                                                         "m/s", "rad", "m/s", "Pa",  "-"};
/// Indices into a feature row.
enum FeatureIndex : std::size_t {
  kXOverL = 0,
  kLateralGap,
  kOwnYaw,
  kPartnerYaw,
  kOwnLateralVelocity,
  kPartnerLateralVelocity,
  kApparentSpeed,
  kApparentYaw,
  kSpeedDifference,
  kDynamicPressure,
  kHasPartner
};
using FeatureRow = std::array<double, kFeatureCount>;
FeatureRow to_feature_row(const CarFeatures& f);
CarFeatures from_feature_row(std::span<const double> row);


}  // namespace overtake::base
