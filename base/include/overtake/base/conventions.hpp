// Units, frames and signs shared by every module (the prose is docs/conventions.md).
//
// Frames (ISO 8855):
//   ground frame  x along the road in the direction of travel, y to the left, z up; origin on the
//                 road surface at cars[0]'s initial reference point.
//   body frame    x forward, y left, z up, fixed to the car body, origin at the reference point.
// Reference point: the centre of the four wheel hubs (mid-wheelbase, on the centre line, at hub
// height), where the reference study applied the aerodynamic load to its multibody model.
// Aerodynamic loads are the force and moment that the air exerts on the car, in body axes,
// about the reference point. Positive: Fx forward, Fy to the left, Fz up; Mx rolls the left side
// up (right-hand about x), My pitches the nose down, Mz turns the nose to the left.
#pragma once

#include <Eigen/Core>

namespace overtake::base {

/// Frontal area of the reference study's sedan [m^2].
inline constexpr double kReferenceArea = 2.334;

/// Aerodynamic force [N] and moment [N m] on a car: body axes, about the reference point.
struct AeroLoads {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
};

/// Dimensionless coefficients of AeroLoads, with q the dynamic pressure of the apparent wind:
///   drag  C_D = -Fx / (q A)   (positive when the air pushes the car backward)
///   side  C_S =  Fy / (q A)   (positive to the left)
///   lift  C_L =  Fz / (q A)   (positive up)
///   roll  C_Mx = Mx / (q A l), pitch C_My = My / (q A l), yaw C_Mz = Mz / (q A l), l = wheelbase.
struct AeroCoefficients {
  double drag = 0.0;
  double side = 0.0;
  double lift = 0.0;
  double roll = 0.0;
  double pitch = 0.0;
  double yaw = 0.0;
};

AeroCoefficients to_coefficients(const AeroLoads& loads, double dynamic_pressure, double area, double wheelbase);
AeroLoads from_coefficients(const AeroCoefficients& c, double dynamic_pressure, double area, double wheelbase);

/// The start of every coupled run: the full-order bodies appear impulsively in the stream at t = 0
/// (the first flow steps carry loads of 1e5 N), so the vehicles get the aerodynamic loads through a
/// half-cosine ramp over kLoadRampSeconds. The ROM runtime applies the same ramp, so that the two
/// start their vehicles alike (X/L moves by 0.4 in it in the reference study, which starts at -6).
inline constexpr double kLoadRampSeconds = 0.2;
/// The ramp's factor at time t [s] of the run: 0 at t = 0, 1 from kLoadRampSeconds on.
double load_ramp(double t);

}  // namespace overtake::base
