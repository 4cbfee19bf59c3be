#include "dynamics/model.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "overtake/base/error.hpp"
#include "overtake/base/elementary.hpp"

namespace overtake::vehicle::detail {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// Cholesky factorisation and solve of a 6 x 6 symmetric positive definite system S x = b,
/// in place on the lower triangle of S (row-major a[i][j], j <= i). Fixed-size loops the compiler
/// unrolls: a third of the instructions of Eigen's general unblocked LLT at this size. A matrix
/// that is not positive definite (a diverged state) gives NaN, which the caller's checks see.
void solve_spd6(double a[6][6], double b[6]) {
  double inv_diag[6];
  for (int j = 0; j < 6; ++j) {
    double d = a[j][j];
    for (int k = 0; k < j; ++k) d -= a[j][k] * a[j][k];
    const double l = std::sqrt(d);
    inv_diag[j] = 1.0 / l;
    for (int i = j + 1; i < 6; ++i) {
      double v = a[i][j];
      for (int k = 0; k < j; ++k) v -= a[i][k] * a[j][k];
      a[i][j] = v * inv_diag[j];
    }
  }
  for (int i = 0; i < 6; ++i) {  // L y = b
    double v = b[i];
    for (int k = 0; k < i; ++k) v -= a[i][k] * b[k];
    b[i] = v * inv_diag[i];
  }
  for (int i = 5; i >= 0; --i) {  // L^T x = y
    double v = b[i];
    for (int k = i + 1; k < 6; ++k) v -= a[k][i] * b[k];
    b[i] = v * inv_diag[i];
  }
}

}  // namespace

Model::Model(const VehicleSpec& spec, double road_friction) : spec_(spec) {
  const double depth = spec_.body.reference_height;
  for (int i = 0; i < 4; ++i) {
    tables_.push_back(suspension::KinematicsTable::solve_remembered(corner_geometry(spec_, i, depth), spec_.tables));
    tires_.emplace_back(spec_.tire, i % 2 == 0 ? tire::TireSide::left : tire::TireSide::right, road_friction,
                        spec_.measured_friction);
    const AxleSpec& a = i < 2 ? spec_.front : spec_.rear;
    const auto k = static_cast<std::size_t>(i);
    unsprung_[k] = a.unsprung_mass;
    spin_inertia_[k] = a.spin_inertia;
    spring_rate_[k] = a.spring_rate;
    damping_[k] = a.damping;
    bump_clearance_[k] = a.bump_stop_clearance;
    bump_rate_[k] = a.bump_stop_rate;
    driven_[k] = a.driven;
    steered_[k] = a.steered && tables_.back().steered();
    if (a.driven) ++driven_count_;
  }
  arb_front_ = spec_.front.anti_roll_rate;
  arb_rear_ = spec_.rear.anti_roll_rate;
  // Constant parts of the mass matrix: the chassis as a point mass m_c at its CG c plus its
  // inertia, and the carriers' masses on the translational diagonal (their other terms move).
  {
    const double m = spec_.chassis.mass;
    const Vec3& c = spec_.chassis.cg;
    double carriers = 0.0;
    for (double mu : unsprung_) carriers += mu;
    total_mass_ = m + carriers;
    chassis_first_moment_ = m * c;
    chassis_inertia_ = m * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());  // -m [c]x [c]x
    chassis_inertia_ += spec_.chassis.inertia.asDiagonal();
  }
  // Steering compliance: the column's torsional stiffness at the steering wheel, referred to the
  // rack through the rack gain (rack travel per steering-wheel radian): k_rack = k_column / c^2.
  if (spec_.steering.column_stiffness > 0.0)
    rack_stiffness_ = spec_.steering.column_stiffness /
                      (spec_.steering.rack_per_steering_rad * spec_.steering.rack_per_steering_rad);
  // Steering sign: a positive steering-wheel angle steers the front wheels to the left.
  if (steered_[0]) rack_sign_ = tables_[0].steer(1e-3) > tables_[0].steer(-1e-3) ? 1.0 : -1.0;

  // Spring seats: each spring carries its corner's static sprung load at design travel (s = 0):
  //   -k (L(0) - L_free) dL/ds(0) = -W_s   =>   L_free = L(0) - W_s / (k dL/ds(0)).
  const double L = spec_.body.wheelbase;
  const double front_share = (spec_.chassis.cg.x() + L / 2.0) / L;
  for (int i = 0; i < 4; ++i) {
    suspension::CornerState st;
    tables_[static_cast<std::size_t>(i)].at(0.0, st);
    const double share = i < 2 ? front_share : 1.0 - front_share;
    const double Ws = 0.5 * share * spec_.chassis.mass * spec_.gravity;
    free_length_[static_cast<std::size_t>(i)] = st.spring_length - Ws / (spring_rate_[static_cast<std::size_t>(i)] * st.d_spring_length);
  }
}

double Model::rack(double steering_wheel) const {
  const double r = rack_sign_ * spec_.steering.rack_per_steering_rad * steering_wheel;
  return std::clamp(r, -spec_.steering.max_rack_travel, spec_.steering.max_rack_travel);
}

void Model::tire_contact(std::size_t k, const suspension::CornerState& ks, double steer, const Eigen::Vector3d& pos,
                         const Eigen::Vector3d& v, const Eigen::Vector3d& w_x_c, const Eigen::Vector3d& w_x_ez,
                         const Eigen::Vector3d& ez, const double* y, bool steady_slip, Contact& out,
                         const tire::TireForces* forces) const {
  // Wheel orientation: spin axis from toe (+ steer) and camber, body axes; heading = axis x e_z
  // (normalised) and lateral = e_z x heading lie in the road plane.
  double sdl, cd, sg, cg;
  numerics::sin_cos(steer, sdl, cd);
  numerics::sin_cos(ks.camber, sg, cg);
  out.axis_body = Vec3(-sdl * cg, cd * cg, sg);
  out.heading = out.axis_body.cross(ez).normalized();
  out.lateral = ez.cross(out.heading);
  out.inclination = std::asin(std::clamp(out.axis_body.dot(ez), -1.0, 1.0));

  // Contact: point contact below the wheel centre on the flat road z = 0, i.e. the wheel centre
  // moved by its height h along -e_z: p = c - h e_z.
  const int i = static_cast<int>(k);
  const double sd = y[iSd + i];
  out.centre_height = pos.z() + ez.dot(ks.wheel_centre);
  const Vec3 v_centre = v + w_x_c + ks.d_wheel_centre * sd;
  const Vec3 v_contact = v + w_x_c - out.centre_height * w_x_ez + ks.d_contact * sd;
  const tire::MagicFormula& tire = tires_[k];
  const auto& tc = tire.coefficients();
  const double deflection = tc.UNLOADED_RADIUS - out.centre_height;
  out.Fz = deflection > 0.0 ? std::max(0.0, tc.VERTICAL_STIFFNESS * deflection - tc.VERTICAL_DAMPING * ez.dot(v_centre)) : 0.0;
  out.Re = tire.effective_rolling_radius(out.Fz);
  const double Vx = v_contact.dot(out.heading);
  const double Vy = v_contact.dot(out.lateral);
  out.Vref = std::max(std::abs(Vx), tc.VXLOW);
  out.kappa = (y[iOm + i] * out.Re - Vx) / out.Vref;
  out.alpha = numerics::atan(Vy / out.Vref);
  out.alpha_r = steady_slip ? out.alpha : y[iAlpha + i];
  out.kappa_r = steady_slip ? out.kappa : y[iKappa + i];
  out.forces = forces ? *forces : tire.forces(out.kappa_r, out.alpha_r, out.inclination, out.Fz);
}

void Model::derivatives(const double* y, double* yd, Diagnostics* diag, bool steady_slip) const {
  const double g = spec_.gravity;
  const Vec3 pos(y[0], y[1], y[2]);
  double sphi, cphi, sth, cth;
  numerics::sin_cos(y[3], sphi, cphi);
  numerics::sin_cos(y[4], sth, cth);
  const Vec3 v(y[iU], y[iU + 1], y[iU + 2]);
  const Vec3 w(y[iP], y[iP + 1], y[iP + 2]);
  // Road normal e_z in body axes: the last row of R = Rz(psi) Ry(theta) Rx(phi) (body -> ground).
  // The wheel loop works in body axes throughout (dot products, hence slips and loads, are the
  // same in any frame), so R itself is needed only for the position rate at the end.
  const Vec3 ez(-sth, cth * sphi, cth * cphi);
  const Vec3 gravity_body = -g * ez;
  const Vec3 w_x_v = w.cross(v);
  const Vec3 w_x_ez = w.cross(ez);

  // Generalized forces: rhs = (chassis force, moment about the reference point, the four travels).
  // --- chassis (sprung mass): point mass at the CG plus its rotational inertia about the CG
  const ChassisSpec& ch = spec_.chassis;
  Vec3 force = ch.mass * (gravity_body - w_x_v - w.cross(w.cross(ch.cg)));
  Vec3 moment = ch.cg.cross(force) - w.cross(ch.inertia.cwiseProduct(w));

  // --- external aerodynamic load at the reference point
  force += inputs.aero.force;
  moment += inputs.aero.moment;

  // --- drive torque (PI on the forward speed), split equally between the driven wheels
  double drive = 0.0;
  if (inputs.hold_speed && driven_count_ > 0) {
    const double e = inputs.speed_reference - v.x();
    drive = std::clamp(spec_.drive.speed_gain * e + spec_.drive.integral_gain * y[iInt], -spec_.drive.max_torque,
                       spec_.drive.max_torque);
  }
  yd[iInt] = inputs.speed_reference - v.x();
  double rack_travel = rack(inputs.steering_wheel);
  // Steering compliance: the rack gives way to the load of the steered tires, quasi-statically,
  // rack = rack(steering wheel) + Q / k_rack with Q = sum over steered wheels of
  // F . d(contact)/d(rack) + Mz d(steer)/d(rack) (the virtual work of the tire forces, which
  // carries the mechanical and pneumatic trail and the scrub radius). Q is taken at the rigid
  // rack position: the forces come from the relaxed slips (state), so there is no algebraic
  // loop; the neglected change of the forces' directions is second order in the deflection.
  // The steered tires' forces are evaluated once, here, and reused below with the deflected
  // heading: the Magic Formula sees the relaxed slips and the load, which the deflection does not
  // change, and the inclination at the rigid rack position (a change of the order of the
  // deflection times the camber, left out).
  std::array<tire::TireForces, 4> rigid_rack_forces{};
  const bool compliant = rack_stiffness_ > 0.0;
  if (compliant) {
    double load = 0.0;
    suspension::CornerState cs;
    for (std::size_t k = 0; k < 4; ++k) {
      if (!steered_[k]) continue;
      tables_[k].at(y[iS + static_cast<int>(k)], cs);
      const Vec3 w_x_c = w.cross(cs.wheel_centre);
      Contact ct;
      tire_contact(k, cs, cs.toe + tables_[k].steer(rack_travel), pos, v, w_x_c, w_x_ez, ez, y, steady_slip, ct);
      rigid_rack_forces[k] = ct.forces;
      Vec3 d_contact;
      double d_steer = 0.0;
      tables_[k].rack_lever(rack_travel, d_contact, d_steer);
      const Vec3 F = ct.forces.Fx * ct.heading + ct.forces.Fy * ct.lateral + ct.Fz * ez;
      load += F.dot(d_contact) + ct.forces.Mz * d_steer;
    }
    rack_travel = std::clamp(rack_travel + load / rack_stiffness_, -spec_.steering.max_rack_travel,
                             spec_.steering.max_rack_travel);
  }
  const double arb_f = arb_front_ * (y[iS] - y[iS + 1]);
  const double arb_r = arb_rear_ * (y[iS + 2] - y[iS + 3]);

  // Mass matrix, assembled in the pieces its solution needs (see the solve below):
  // chassis block A = [m_tot I, -[mc]x; [mc]x, J] with mc = sum m_b c_b, J = sum -m_b [c_b]x^2 + I_cg,
  // and for each carrier k its coupling column B_k = m_k u_k, u_k = (dc_k, c_k x dc_k), and its
  // diagonal D_k = m_k |dc_k|^2 (the travel block of M is diagonal: each carrier has its own s).
  Vec3 first_moment = chassis_first_moment_;
  Mat3 J = chassis_inertia_;
  std::array<Eigen::Matrix<double, 6, 1>, 4> u;
  std::array<double, 4> dc2{}, r_travel{};

  suspension::CornerState ks;
  for (int i = 0; i < 4; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double s = y[iS + i], sd = y[iSd + i];
    tables_[k].at(s, ks);
    const Vec3& c = ks.wheel_centre;
    const Vec3& dc = ks.d_wheel_centre;

    // Carrier: point mass m moving along c(s) in the body frame. Mass-matrix terms, and its
    // applied-minus-inertial force with the velocity-dependent acceleration
    //   a_bias = omega x v + omega x (omega x c) + 2 omega x (dc/ds ds/dt) + d2c/ds2 (ds/dt)^2.
    const double m = unsprung_[k];
    first_moment += m * c;
    J += m * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());  // -m [c]x [c]x
    const Vec3 c_x_dc = c.cross(dc);
    u[k] << dc, c_x_dc;
    dc2[k] = dc.squaredNorm();
    const Vec3 w_x_c = w.cross(c);
    const Vec3 a_bias = w_x_v + w.cross(w_x_c) + (2.0 * sd) * w.cross(dc) + ks.dd_wheel_centre * (sd * sd);
    const Vec3 f_carrier = m * gravity_body - m * a_bias;
    double Qs = dc.dot(f_carrier);

    // Suspension force elements (generalized forces on s_i).
    Qs -= spring_rate_[k] * (ks.spring_length - free_length_[k]) * ks.d_spring_length +
          damping_[k] * ks.d_damper_length * ks.d_damper_length * sd;
    if (s > bump_clearance_[k]) Qs -= bump_rate_[k] * (s - bump_clearance_[k]);
    const double arb = i < 2 ? arb_f : arb_r;
    Qs -= (i % 2 == 0) ? arb : -arb;

    double steer = ks.toe;
    if (steered_[k]) steer += tables_[k].steer(rack_travel);
    Contact ct;
    tire_contact(k, ks, steer, pos, v, w_x_c, w_x_ez, ez, y, steady_slip, ct,
                 compliant && steered_[k] ? &rigid_rack_forces[k] : nullptr);
    const double Fz = ct.Fz, Re = ct.Re, spin = y[iOm + i];
    const double alpha_r = ct.alpha_r, kappa_r = ct.kappa_r, inclination = ct.inclination, centre_height = ct.centre_height;
    const Vec3& heading = ct.heading;
    const Vec3& lateral = ct.lateral;
    const Vec3& axis_body = ct.axis_body;
    yd[iAlpha + i] = ct.Vref / tires_[k].lateral_relaxation_length(Fz) * (ct.alpha - y[iAlpha + i]);
    yd[iKappa + i] = ct.Vref / tires_[k].longitudinal_relaxation_length(Fz) * (ct.kappa - y[iKappa + i]);
    const tire::TireForces& tf = ct.forces;

    // Fx through the hub; Fy and Fz at the contact point; Mz about the road normal. With the
    // carrier's force at c: moment c x (f + Fx + Fyz) - h e_z x Fyz, and e_z x Fyz =
    // Fy e_z x (e_z x heading) = -Fy heading.
    const Vec3 Fx_body = tf.Fx * heading;
    const Vec3 Fyz_body = tf.Fy * lateral + Fz * ez;
    const Vec3 f_wheel = f_carrier + Fx_body + Fyz_body;
    force += f_wheel;
    moment += c.cross(f_wheel) + (centre_height * tf.Fy) * heading + tf.Mz * ez;
    Qs += dc.dot(Fx_body) + ks.d_contact.dot(Fyz_body);
    r_travel[k] = Qs;

    // Wheel spin: J dOmega/dt = T - Fx Re; the drive torque reacts on the chassis.
    const double T = driven_[k] ? drive / driven_count_ : 0.0;
    yd[iOm + i] = (T - tf.Fx * Re) / spin_inertia_[k];
    moment -= T * axis_body;

    if (diag) {
      WheelOutputs& o = diag->wheels[k];
      o.Fz = Fz;
      o.Fx = tf.Fx;
      o.Fy = tf.Fy;
      o.Mz = tf.Mz;
      o.slip_angle = alpha_r;
      o.slip_ratio = kappa_r;
      o.travel = s;
      o.steer = steer;
      o.inclination = inclination;
      o.spin = spin;
    }
    yd[iS + i] = sd;
  }
  if (diag) diag->drive_torque = drive;

  // --- solve M dz/dt = rhs, M = [A, B; B^T, D] with D diagonal: eliminate the travels,
  //   S = A - B D^-1 B^T = A - sum_k m_k u_k u_k^T / |dc_k|^2   (6 x 6, SPD),
  //   S z_1 = r_1 - B D^-1 r_2 = r_1 - sum_k u_k r_2k / |dc_k|^2,
  //   z_2k = (r_2k - B_k^T z_1) / D_k = (r_2k / m_k - u_k . z_1) / |dc_k|^2.
  // Exact; only the lower triangle of the symmetric S is formed. No allocation.
  double S[6][6];
  double z1[6] = {force.x(), force.y(), force.z(), moment.x(), moment.y(), moment.z()};
  for (int r = 0; r < 3; ++r) {
    for (int col = 0; col <= r; ++col) {
      S[r][col] = r == col ? total_mass_ : 0.0;
      S[r + 3][col + 3] = J(r, col);
    }
  }
  // [mc]x, the lower-left block (rows: moment, columns: force).
  const Vec3& mc = first_moment;
  S[3][0] = 0.0, S[3][1] = -mc.z(), S[3][2] = mc.y();
  S[4][0] = mc.z(), S[4][1] = 0.0, S[4][2] = -mc.x();
  S[5][0] = -mc.y(), S[5][1] = mc.x(), S[5][2] = 0.0;
  for (std::size_t k = 0; k < 4; ++k) {
    const double inv = 1.0 / dc2[k];
    const double mk = unsprung_[k] * inv;
    const double rk = r_travel[k] * inv;
    for (int r = 0; r < 6; ++r) {
      const double mu_r = mk * u[k](r);
      for (int col = 0; col <= r; ++col) S[r][col] -= mu_r * u[k](col);
      z1[r] -= rk * u[k](r);
    }
  }
  solve_spd6(S, z1);
  for (int j = 0; j < 6; ++j) yd[iU + j] = z1[j];
  for (std::size_t k = 0; k < 4; ++k) {
    double uz = 0.0;
    for (int r = 0; r < 6; ++r) uz += u[k](r) * z1[r];
    yd[iSd + static_cast<int>(k)] = (r_travel[k] / unsprung_[k] - uz) / dc2[k];
  }

  // --- kinematics: position and Euler-angle rates
  double sps, cps;
  numerics::sin_cos(y[5], sps, cps);  // the library's sin and cos beyond |yaw| = 0.5
  // R = Rz(psi) Ry(theta) Rx(phi): body -> ground.
  Mat3 R;
  R << cps * cth, cps * sth * sphi - sps * cphi, cps * sth * cphi + sps * sphi,  //
      sps * cth, sps * sth * sphi + cps * cphi, sps * sth * cphi - cps * sphi,   //
      ez.transpose();
  const Vec3 vg = R * v;
  yd[0] = vg.x();
  yd[1] = vg.y();
  yd[2] = vg.z();
  const double qs = w.y() * sphi + w.z() * cphi;
  yd[3] = w.x() + qs * sth / cth;
  yd[4] = w.y() * cphi - w.z() * sphi;
  yd[5] = qs / cth;
}

}  // namespace overtake::vehicle::detail
