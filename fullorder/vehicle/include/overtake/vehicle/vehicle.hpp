// The vehicle model used by the coupled solver and the real-time runtime.
//
// Formulation (docs/vehicle.md): minimal coordinates. Chassis 6 DOF (position of the reference
// point in the ground frame, yaw-pitch-roll Euler angles Z-Y-X, body-frame velocity and angular
// velocity); four wheel carriers, each with one travel coordinate s whose kinematics (wheel
// centre and contact point paths, toe, camber, spring and damper lengths) are solved from the
// hardpoints and tabulated at construction; four wheel spins; steering rack driven by the
// steering-wheel angle through the rack gain; Magic Formula tires with first-order relaxation
// of slip angle and slip ratio; a PI drive torque holding the speed. The equations of motion
// are Kane's equations for the chassis and the four carriers (10 x 10 mass matrix, assembled and
// factorised every evaluation) plus the spin equations, integrated by SUNDIALS ARKODE (ERKStep,
// Kutta's third-order Runge-Kutta at a fixed step; classical RK4 selectable in the spec).
//
// Frames (ISO 8855): ground x along the road, y left, z up, origin on the road; body axes x
// forward, y left, z up at the reference point (centre of the four wheel hubs at design ride
// height). Angles: roll positive left side up, pitch positive nose down, yaw positive nose left.
//
// Exchange-step interface (coupled CFD and ROM runtime, every step):
//   vehicle.set_aero_loads(loads);   // body axes, about the reference point
//   vehicle.advance(dt);             // integrator restarted from the current state
// A fixed-step explicit method keeps no history, so a run stopped and resumed from
// checkpoint() / restore() reproduces the uninterrupted run exactly.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "overtake/base/conventions.hpp"
#include "overtake/base/relative_state.hpp"
#include "overtake/base/scenario.hpp"
#include "overtake/vehicle/spec.hpp"

namespace overtake::vehicle {

/// What a run sets per car (from the scenario).
struct VehicleOptions {
  double speed = 20.0;            ///< initial and held forward speed [m/s]
  double initial_x = 0.0;         ///< ground x of the reference point [m]
  double initial_y = 0.0;         ///< ground y of the reference point [m]
  base::DriverOptions driver;     ///< fixed steering or lane keeping
  double road_friction = 0.7;     ///< tire-road friction coefficient (reference study: 0.7)
  double exchange_step = 1.0e-3;  ///< the dt advance() is called with [s] (sizes the driver delay line)
};

/// Vehicle options of a car of a scenario (speed, position, driver, road friction, time step).
VehicleOptions vehicle_options(const base::CarOptions& car, const base::RoadOptions& road, double exchange_step);

/// Per wheel (0 FL, 1 FR, 2 RL, 3 RR).
struct WheelOutputs {
  double Fz = 0.0;         ///< vertical load [N]
  double Fx = 0.0;         ///< longitudinal tire force, wheel axes [N]
  double Fy = 0.0;         ///< lateral tire force, wheel axes [N]
  double Mz = 0.0;         ///< aligning moment [N m]
  double slip_angle = 0.0; ///< relaxed slip angle [rad]
  double slip_ratio = 0.0; ///< relaxed slip ratio [-]
  double travel = 0.0;     ///< wheel travel, bump positive [m]
  double steer = 0.0;      ///< road-wheel angle, toe + steering [rad]
  double inclination = 0.0;///< inclination to the road [rad]
  double spin = 0.0;       ///< wheel angular speed [rad/s]
};

struct VehicleOutputs {
  double time = 0.0;                                    ///< [s]
  Eigen::Vector3d position = Eigen::Vector3d::Zero();   ///< reference point, ground frame [m]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();   ///< reference point, ground frame [m/s]
  Eigen::Vector3d velocity_body = Eigen::Vector3d::Zero();  ///< u, v, w [m/s]
  double roll = 0.0, pitch = 0.0, yaw = 0.0;            ///< Euler angles [rad]
  double roll_rate = 0.0, pitch_rate = 0.0, yaw_rate = 0.0;  ///< body rates p, q, r [rad/s]
  double lateral_displacement = 0.0;                    ///< y - initial y [m]
  double steering_wheel_angle = 0.0;                    ///< [rad]
  double drive_torque = 0.0;                            ///< at the driven axle [N m]
  std::array<WheelOutputs, 4> wheels;
};

/// Result of the static-equilibrium step that sets the initial state.
struct EquilibriumReport {
  int iterations = 0;
  double residual = 0.0;                    ///< max |acceleration| left [m/s^2, rad/s^2]
  std::array<double, 4> wheel_loads{};      ///< [N]
  std::array<double, 4> travel{};           ///< [m]
  double heave = 0.0;                       ///< reference point height - design hub height [m]
  double pitch = 0.0, roll = 0.0;           ///< [rad]
};

struct IntegratorStats {
  std::string method;            ///< e.g. "SUNDIALS ARKODE ERKStep, Kutta 3rd-order Runge-Kutta, fixed step"
  int stages = 0;                ///< right-hand-side evaluations per step
  double step = 0.0;             ///< [s]
  long exchanges = 0;            ///< advance() calls
  long steps = 0;                ///< integrator steps
  long rhs_evaluations = 0;      ///< right-hand-side evaluations
};

class Vehicle {
 public:
  /// Builds the kinematic tables and settles the car to static equilibrium at `options.speed`.
  Vehicle(const VehicleSpec& spec, const VehicleOptions& options);
  ~Vehicle();
  Vehicle(Vehicle&&) noexcept;
  Vehicle& operator=(Vehicle&&) noexcept;

  /// Aerodynamic force [N] and moment [N m] on the car, body axes, about the reference point;
  /// held over the next advance().
  void set_aero_loads(const base::AeroLoads& loads);
  /// Integrates dt seconds (allocates nothing).
  void advance(double dt);

  double time() const;
  /// Where the car is and how it moves, from the state alone (cheap: the exchange calls it every
  /// step). The same numbers as outputs() gives, which evaluates the whole model.
  base::CarPose pose() const;
  /// False once any state variable is NaN or infinite (the integration diverged); outputs() must
  /// not be called then (the kinematic tables index by the wheel travel).
  bool state_finite() const;
  VehicleOutputs outputs() const;
  const EquilibriumReport& equilibrium() const;
  IntegratorStats stats() const;
  /// Steering-wheel angle per road-wheel angle at the centre position (from the kinematics; the
  /// rigid steering system's, without the compliance's give).
  double overall_steering_ratio() const;
  /// Ground y [m] of the path the driver follows at ground x [m]: the lane centre, moved out and
  /// back by a lane change (the initial y for a held or ramped steering wheel).
  double path_y(double x) const;

  /// Complete state (time, ODE state, driver delay line, loads) for checkpoints.
  std::vector<double> checkpoint() const;
  /// Restores a checkpoint() of a vehicle built from the same spec and options.
  void restore(std::span<const double> state);

  static constexpr int kStateSize = 33;
  /// Raw ODE state (layout in docs/vehicle.md).
  std::array<double, kStateSize> state() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace overtake::vehicle
