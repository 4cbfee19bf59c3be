// Closed forms of the steering compliance for the tests: the front axle's effective cornering
// stiffness with the rack giving way (Gillespie 1992, Fundamentals of Vehicle Dynamics, ch. 6:
// the steering-compliance understeer W_f (r + p) / K_ss), from the car's own spec.
#pragma once

#include <cmath>

#include "overtake/vehicle/spec.hpp"
#include "overtake/vehicle/suspension/kinematics.hpp"
#include "overtake/vehicle/tire/magic_formula.hpp"

namespace overtake::vehicle::closed_form {

struct SteeringCompliance {
  double mechanical_trail = 0.0;   ///< t_m [m]: contact point behind the steering axis (from the rack lever)
  double pneumatic_trail = 0.0;    ///< t_p [m] = -Mz / Fy at small slip, static front load
  double wheel_stiffness = 0.0;    ///< the system's stiffness at the road wheels, both wheels' moments summed [N m/rad]
  double axle_stiffness = 0.0;     ///< C_f, both front tires, rigid steering [N/rad]
  double effective_axle_stiffness = 0.0;  ///< C_f / (1 + C_f (t_m + t_p) / K)
};

/// `front_load`: the static load of one front wheel [N]; `ratio`: the overall steering ratio.
inline SteeringCompliance steering_compliance(const VehicleSpec& spec, double front_load, double ratio) {
  SteeringCompliance c;
  const auto table = suspension::KinematicsTable::solve(corner_geometry(spec, 0, spec.body.reference_height), spec.tables);
  Eigen::Vector3d d_contact;
  double d_steer = 0.0;
  table.rack_lever(0.0, d_contact, d_steer);
  c.mechanical_trail = -d_contact.y() / d_steer;  // a left steer moves a trailing contact point right
  const tire::MagicFormula mf(spec.tire, tire::TireSide::left, 1.0, spec.measured_friction);
  const tire::TireForces small = mf.forces(0.0, -0.002, 0.0, front_load);
  const tire::TireForces zero = mf.forces(0.0, 0.0, 0.0, front_load);
  c.pneumatic_trail = -(small.Mz - zero.Mz) / (small.Fy - zero.Fy);
  // Rack stiffness k_column / c^2; a moment M at the wheels loads the rack with M d(steer)/d(rack)
  // and turns them by that over k_rack times d(steer)/d(rack) again: K = k_rack / (d steer/d rack)^2.
  const double c_rack = spec.steering.rack_per_steering_rad;
  const double d_steer_d_rack = 1.0 / (ratio * c_rack);
  c.wheel_stiffness = spec.steering.column_stiffness / (c_rack * c_rack) / (d_steer_d_rack * d_steer_d_rack);
  c.axle_stiffness = 2.0 * std::abs(mf.cornering_stiffness(0.0, front_load));
  const double trail = c.mechanical_trail + c.pneumatic_trail;
  c.effective_axle_stiffness =
      c.wheel_stiffness > 0.0 ? c.axle_stiffness / (1.0 + c.axle_stiffness * trail / c.wheel_stiffness) : c.axle_stiffness;
  return c;
}

}  // namespace overtake::vehicle::closed_form
