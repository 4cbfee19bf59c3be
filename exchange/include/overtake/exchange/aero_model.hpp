// The one interface through which the exchange drives an aerodynamic model: the full-order CFD
// (fullorder/coupled, 2D now), the reduced-order model (runtime), a test's analytic loads.
//
// Every exchange step calls, in this order,
//   place(t1, cars)   the bodies at their poses at t^{n+1}, as the aerodynamics sees them
//   advance(t1)       the aerodynamics from t^n to t^{n+1}
//   loads(i)          the loads on car i at t^{n+1}
// The vehicle models step on the process that owns the exchange; an aerodynamic model spread over
// several processes (MPI ranks) takes the poses in place() and returns its reduced loads in
// loads(), so it fits behind the same three calls.
//
// Loads: the force and moment the air exerts on the car, body axes (x forward, y left, z up),
// about the reference point (centre of the four wheel hubs); positive as in
// base/conventions.hpp (Fx forward, so drag is -Fx; Fy left; Mz nose left).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <stdexcept>

#include "overtake/base/conventions.hpp"
#include "overtake/base/relative_state.hpp"

namespace overtake::exchange {

/// One car as the aerodynamic model is given it for the step to t^{n+1}.
struct AeroInput {
  /// Where the aerodynamics sees the car at t^{n+1}: the full six-DOF pose, ground frame. In
  /// two-way mode the vehicle model's pose; on prescribed paths (one-way, uncoupled, forced) the
  /// path's, level, with the reference point at its design height.
  base::CarPose pose;
  Eigen::Vector2d wind = Eigen::Vector2d::Zero();  ///< crosswind at the reference point at t^{n+1}, ground frame [m/s]
  base::CarFeatures features;                      ///< the relative state at t^{n+1} (base::car_features of the seen poses)
};

/// What the aerodynamic model returns for one car.
struct AeroOutput {
  base::AeroLoads loads;                ///< body axes, about the reference point [N, N m]
  base::AeroCoefficients coefficients;  ///< the same over the apparent wind's dynamic pressure (base::to_coefficients)
};

/// An aerodynamic model's failure to advance (a diverged flow): the exchange step that threw did
/// not complete, and the run stops with the message.
class AeroDiverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class AeroModel {
 public:
  virtual ~AeroModel() = default;
  /// Places the bodies at t1 = t^{n+1} [s]; `cars` has one entry per car, in the scenario's order.
  virtual void place(double t1, std::span<const AeroInput> cars) = 0;
  /// Advances the aerodynamics to t1 [s]. Throws AeroDiverged when it cannot.
  virtual void advance(double t1) = 0;
  /// The loads on car `car` at t1, after advance().
  virtual const AeroOutput& loads(std::size_t car) const = 0;
};

}  // namespace overtake::exchange
