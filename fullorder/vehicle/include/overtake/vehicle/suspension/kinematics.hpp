// Suspension kinematics of one corner from its hardpoints, solved once and tabulated.
//
// The wheel carrier (upright + spindle) is a rigid body whose pose relative to the chassis is
// fixed by five scalar constraints, leaving one degree of freedom, the wheel travel s (vertical
// motion of the wheel centre in body axes, positive up = bump):
//   MacPherson strut   lower control arm: two distance constraints (front and rear pivots to
//                      the ball joint); strut: the chassis top mount lies on the strut axis
//                      fixed in the carrier (two constraints); tie rod: one distance constraint
//                      whose inner point moves with the steering rack.
//   multi-link         five distance constraints (upper arm front and rear, lateral link,
//                      trailing link, toe link), the kinematic equivalent of Chrono's
//                      MultiLink template (ball joints at both link ends).
// The carrier pose q = (translation, rotation vector) solves g(q; s, rack) = 0 (six equations:
// five constraints and z_wheel_centre - s = 0) by Newton's method with continuation in s.
// Tabulated on a uniform grid in s (rack centred): wheel-centre and contact-point paths and
// their derivatives, toe and camber, spring and damper lengths and their derivatives (motion
// ratios); and in rack travel (s = 0): the road-wheel steer angle and the rack's lever on the
// tire (how the contact point and the wheel's heading move per metre of rack: the virtual work
// of the tire's forces on the rack, for steering compliance). Toe from travel and from steering
// add (a standard superposition, exact to first order).
//
// Frame: body axes (ISO 8855: x forward, y left, z up), origin at the vehicle reference point.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace overtake::vehicle::suspension {

enum class Template { macpherson, multilink };

/// A link with ball joints at both ends: the distance between its two points is constant.
struct DistanceLink {
  std::string name;          ///< hardpoint key, for messages
  Eigen::Vector3d chassis;   ///< [m] body frame, design position
  Eigen::Vector3d carrier;   ///< [m] body frame, design position
  bool steered = false;      ///< chassis end moves with the rack along body y
};

/// MacPherson strut: the chassis top mount stays on the strut axis fixed in the carrier.
struct StrutGuide {
  Eigen::Vector3d top_mount;      ///< [m] chassis point, body frame
  Eigen::Vector3d carrier_point;  ///< [m] a carrier point on the strut axis (lower spring seat)
};

/// One corner at its design position (the static ride height), body frame.
struct CornerGeometry {
  Template kind = Template::multilink;
  Eigen::Vector3d wheel_centre = Eigen::Vector3d::Zero();
  std::vector<DistanceLink> links;
  std::optional<StrutGuide> strut;
  Eigen::Vector3d spring_chassis, spring_carrier;  ///< spring line [m]
  Eigen::Vector3d damper_chassis, damper_carrier;  ///< damper line [m]
  double contact_depth = 0.33;  ///< contact point below the wheel centre at design [m]
};

struct TableOptions {
  double travel_min = -0.10;  ///< [m] rebound limit of the table
  double travel_max = 0.10;   ///< [m] bump limit of the table
  int travel_nodes = 81;
  double rack_max = 0.08;     ///< [m] rack travel either way (steered corners)
  int rack_nodes = 33;
};

/// Thrown when the hardpoints admit no solution (or a singular one) in the table's range.
class GeometryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Interpolated kinematics at one travel (body frame; derivatives with respect to s).
struct CornerState {
  Eigen::Vector3d wheel_centre, d_wheel_centre, dd_wheel_centre;
  Eigen::Vector3d contact, d_contact;
  double toe = 0.0;          ///< steer angle of the wheel from travel [rad], positive nose left
  double camber = 0.0;       ///< carrier inclination about body x [rad] (ISO: top to the right > 0)
  double spring_length = 0.0, d_spring_length = 0.0;
  double damper_length = 0.0, d_damper_length = 0.0;
};

class KinematicsTable {
 public:
  /// Solves and tabulates; throws GeometryError when the geometry is impossible.
  static KinematicsTable solve(const CornerGeometry& geometry, const TableOptions& options);
  /// solve(), remembered for the process: a corner solved before (the same geometry and options,
  /// compared exactly) is copied instead of solved again, so the vehicles of a sweep, which share
  /// their specs, solve their corners once. The same table bit for bit; thread-safe.
  static KinematicsTable solve_remembered(const CornerGeometry& geometry, const TableOptions& options);

  /// Linear interpolation in s, clamped to the table range. Allocates nothing.
  void at(double s, CornerState& out) const;
  /// Steer angle [rad] of the road wheel for rack travel [m] (0 for an unsteered corner).
  double steer(double rack) const;
  /// The rack's lever on this wheel's tire at rack travel `rack` (s = 0): the velocity of the
  /// carrier point at the contact patch per rack speed [m/m] and the steer rate per rack speed
  /// [rad/m]. A force F at the contact point and an aligning moment Mz load the rack with
  /// F . d_contact + Mz d_steer [N] (virtual work). Zero for an unsteered corner.
  void rack_lever(double rack, Eigen::Vector3d& d_contact, double& d_steer) const;
  double travel_min() const { return s0_; }
  double travel_max() const { return s0_ + ds_ * (ns_ - 1); }
  bool steered() const { return !steer_.empty(); }

 private:
  static constexpr int kRow = 21;
  double s0_ = 0.0, ds_ = 1.0;
  int ns_ = 0;
  std::vector<double> rows_;   ///< ns_ x kRow
  double r0_ = 0.0, dr_ = 1.0;
  std::vector<double> steer_;  ///< road-wheel angle at rack nodes
  std::vector<double> lever_;  ///< per rack node: d contact / d rack (3), d steer / d rack
};

}  // namespace overtake::vehicle::suspension
