// Equations of motion of the fast model (internal). See vehicle.hpp and docs/vehicle.md.
//
// State y (33):
//   0-2   X, Y, Z      reference point, ground frame [m]
//   3-5   phi, theta, psi   roll, pitch, yaw (Z-Y-X Euler) [rad]
//   6-8   u, v, w      reference-point velocity, body axes [m/s]
//   9-11  p, q, r      angular velocity, body axes [rad/s]
//   12-15 s_i          wheel travel FL, FR, RL, RR [m]
//   16-19 ds_i/dt      [m/s]
//   20-23 Omega_i      wheel spin [rad/s]
//   24-27 alpha'_i     relaxed slip angle [rad]
//   28-31 kappa'_i     relaxed slip ratio [-]
//   32    integral of the speed error [m]
//
// Kane's equations with generalized speeds z = (v, omega, ds/dt) (10):
//   M(s) dz/dt = Q(y) - sum_b A_b^T m_b a_b(y) - [0; omega x I omega; 0]
// with A_b the partial velocities of the point masses (chassis CG, four carriers at the wheel
// centres): A = [I, -[c]x, dc/ds e_i^T]; a_b the velocity-dependent part of their acceleration,
//   omega x v + omega x (omega x c) + 2 omega x (dc/ds ds/dt) + d2c/ds2 (ds/dt)^2,
// and Q the generalized forces: tires (Fx at the wheel centre, Fy and Fz at the contact point,
// Mz), gravity, aero, drive-torque reaction, and on s_i the springs, dampers, anti-roll bars
// and bump stops (internal forces, which do no work on the chassis speeds).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "overtake/base/conventions.hpp"
#include "overtake/vehicle/spec.hpp"
#include "overtake/vehicle/suspension/kinematics.hpp"
#include "overtake/vehicle/tire/magic_formula.hpp"
#include "overtake/vehicle/vehicle.hpp"

namespace overtake::vehicle::detail {

inline constexpr int N = Vehicle::kStateSize;
enum Index : int { iX = 0, iPhi = 3, iU = 6, iP = 9, iS = 12, iSd = 16, iOm = 20, iAlpha = 24, iKappa = 28, iInt = 32 };

/// Inputs held constant over one exchange step.
struct Inputs {
  base::AeroLoads aero;
  double steering_wheel = 0.0;  ///< [rad]
  double speed_reference = 0.0; ///< [m/s]
  bool hold_speed = true;
};

/// Quantities computed along with the derivatives (outputs, equilibrium).
struct Diagnostics {
  std::array<WheelOutputs, 4> wheels;
  double drive_torque = 0.0;
};

class Model {
 public:
  Model(const VehicleSpec& spec, double road_friction);

  /// dy/dt. `steady_slip`: use the instantaneous slips in place of the relaxed ones (static
  /// equilibrium). Allocates nothing.
  void derivatives(const double* y, double* dydt, Diagnostics* diag = nullptr, bool steady_slip = false) const;

  Inputs inputs;
  const VehicleSpec& spec() const { return spec_; }
  const suspension::KinematicsTable& table(int corner) const { return tables_[static_cast<std::size_t>(corner)]; }
  /// Rack travel [m] for a steering-wheel angle [rad] (sign set so that + steers left).
  double rack(double steering_wheel) const;
  double spring_free_length(int corner) const { return free_length_[static_cast<std::size_t>(corner)]; }
  const tire::MagicFormula& tire(int corner) const { return tires_[static_cast<std::size_t>(corner)]; }
  double design_hub_height() const { return spec_.body.reference_height; }

 private:
  /// One tire's contact kinematics and forces at a given road-wheel angle (body axes); `forces`:
  /// forces already evaluated for this tire (the Magic Formula call is skipped).
  struct Contact {
    Eigen::Vector3d axis_body, heading, lateral;
    double inclination = 0.0, centre_height = 0.0, Fz = 0.0, Re = 0.0, Vref = 0.0;
    double alpha = 0.0, kappa = 0.0;      ///< instantaneous slips
    double alpha_r = 0.0, kappa_r = 0.0;  ///< the slips the forces use (relaxed, or steady)
    tire::TireForces forces;
  };
  void tire_contact(std::size_t k, const suspension::CornerState& ks, double steer, const Eigen::Vector3d& pos,
                    const Eigen::Vector3d& v, const Eigen::Vector3d& w_x_c, const Eigen::Vector3d& w_x_ez,
                    const Eigen::Vector3d& ez, const double* y, bool steady_slip, Contact& out,
                    const tire::TireForces* forces = nullptr) const;

  VehicleSpec spec_;
  std::vector<suspension::KinematicsTable> tables_;
  std::vector<tire::MagicFormula> tires_;
  std::array<double, 4> free_length_{};
  std::array<double, 4> unsprung_{}, spin_inertia_{}, spring_rate_{}, damping_{}, bump_clearance_{}, bump_rate_{};
  std::array<bool, 4> driven_{}, steered_{};
  double arb_front_ = 0.0, arb_rear_ = 0.0;
  double rack_sign_ = 1.0;
  double rack_stiffness_ = 0.0;            ///< steering compliance at the rack [N/m]; 0: rigid
  double total_mass_ = 0.0;                ///< chassis + carriers [kg]
  Eigen::Vector3d chassis_first_moment_;  ///< m_c c_cg [kg m], body axes
  Eigen::Matrix3d chassis_inertia_;       ///< chassis rotational block of M about the reference point [kg m^2]
  int driven_count_ = 0;
};

}  // namespace overtake::vehicle::detail
