// The vehicle's data as plain values (filled from data/vehicles/*.yaml by io/spec_io.hpp; the
// physics never sees YAML). SI units; body axes ISO 8855 (x forward, y left, z up) with the
// origin at the reference point, the centre of the four wheel hubs at design ride height.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "overtake/base/scenario.hpp"
#include "overtake/vehicle/suspension/kinematics.hpp"
#include "overtake/vehicle/tire/magic_formula.hpp"

namespace overtake::vehicle {

/// The sprung mass (body in white, powertrain, occupants), a rigid body.
struct ChassisSpec {
  double mass = 1430.0;                                     ///< [kg]
  Eigen::Vector3d cg = Eigen::Vector3d(0.15, 0.0, 0.22);   ///< centre of gravity, body frame [m]
  Eigen::Vector3d inertia = Eigen::Vector3d(255.0, 1138.0, 1270.0);  ///< Ixx, Iyy, Izz about the CG [kg m^2]
};

/// One axle: the left corner's hardpoints (relative to its wheel centre at design), mirrored
/// (y -> -y) for the right corner, plus the force elements.
struct AxleSpec {
  suspension::Template kind = suspension::Template::multilink;
  std::string key;                  ///< "front_suspension" / "rear_suspension", for messages
  double x = 0.0;                   ///< axle position ahead of the reference point [m] (+/- wheelbase/2)
  double half_track = 0.8;          ///< [m]
  double unsprung_mass = 40.0;      ///< carrier + wheel + tire + brake, per corner [kg]
  double spin_inertia = 1.0;        ///< wheel + tire about the spin axis [kg m^2]
  /// Links with hardpoints relative to the left wheel centre; the strut for a MacPherson axle.
  std::vector<suspension::DistanceLink> links;
  std::optional<suspension::StrutGuide> strut;
  Eigen::Vector3d spring_chassis, spring_carrier, damper_chassis, damper_carrier;
  double spring_rate = 0.0;         ///< along the spring axis [N/m]
  double damping = 0.0;             ///< along the damper axis [N s/m] (linear)
  double anti_roll_rate = 0.0;      ///< anti-roll bar, referred to the wheel travel difference [N/m]
  double bump_stop_clearance = 0.07;   ///< wheel travel at which the jounce bumper touches [m]
  double bump_stop_rate = 2.0e5;       ///< [N/m] at the wheel, beyond the clearance
  bool steered = false;
  bool driven = false;
};

struct SteeringSpec {
  /// Rack travel per steering-wheel angle [m/rad] (rack-and-pinion c-factor / 2 pi).
  double rack_per_steering_rad = 0.0085;
  double max_rack_travel = 0.075;   ///< [m] either way
  /// Torsional stiffness of the steering system between the steering wheel (held by the
  /// driver) and the rack, referred to the steering wheel [N m/rad]; 0: rigid. The rack gives
  /// way to the tires' load on it (trail, scrub radius, aligning moments) by that compliance.
  double column_stiffness = 0.0;
};

/// Drive torque holding the speed: T = Kp (V_ref - u) + Ki integral(V_ref - u), split equally
/// between the driven wheels (open differential).
struct DriveSpec {
  double speed_gain = 800.0;     ///< Kp [N m / (m/s)]
  double integral_gain = 400.0;  ///< Ki [N m / m]
  double max_torque = 3000.0;    ///< |T| limit at the axle [N m]
};

/// Lane-keeping driver (single-point preview, Ackermann curvature law); gains.
struct DriverSpec {
  double max_steering_wheel_angle = 3.0;  ///< [rad]
  double steering_rate_limit = 10.0;       ///< [rad/s] of the steering wheel
};

/// Butcher table of the fixed-step explicit Runge-Kutta method (SUNDIALS ARKODE ERKStep).
enum class RungeKutta {
  rk2,  ///< Heun's second-order (explicit trapezoidal), 2 stages
  rk3,  ///< Kutta's third-order, 3 stages (default)
  rk4,  ///< classical fourth-order, 4 stages (Kutta 1901)
};

struct IntegratorSpec {
  double max_step = 1.0e-3;              ///< [s] fixed step; an exchange step is split into equal sub-steps
  RungeKutta method = RungeKutta::rk3;   ///< YAML `method: rk2 | rk3 | rk4`
};

struct VehicleSpec {
  std::string name;
  std::filesystem::path file;
  base::BodyDimensions body;
  ChassisSpec chassis;
  AxleSpec front, rear;
  SteeringSpec steering;
  std::filesystem::path tire_file;
  tire::MagicFormulaCoefficients tire;
  double measured_friction = 1.0;   ///< friction of the surface the tire set was measured on
  DriveSpec drive;
  DriverSpec driver;
  IntegratorSpec integrator;
  suspension::TableOptions tables;
  double gravity = 9.81;            ///< [m/s^2]

  double total_mass() const { return chassis.mass + 2.0 * (front.unsprung_mass + rear.unsprung_mass); }
};

/// The geometry of one corner (0 FL, 1 FR, 2 RL, 3 RR) in body axes, mirrored for the right.
suspension::CornerGeometry corner_geometry(const VehicleSpec& spec, int corner, double contact_depth);

}  // namespace overtake::vehicle
