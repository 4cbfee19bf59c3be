// 3D bodies that heave, roll and pitch (BodyState): the kinematics, the pose against the same
// surface turned in its file, and the grid's symmetry between the axes for a body that moves
// along or turns about each of them.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include "overtake/cfd/flow_solver.hpp"
#include "overtake/cfd/surface.hpp"

using namespace overtake::cfd;

namespace {

constexpr double kPi = std::numbers::pi;

/// A uniform cubic grid [-L/2, L/2]^3 of n^3 cells, periodic on every side: x, y and z are alike
/// but for the order of the implicit sweeps.
FlowSolver periodic_box(double L, int n, double nu, double dt) {
  FlowOptions o;
  o.density = 1.0;
  o.viscosity = nu;
  o.dt = dt;
  o.threads = 1;
  o.boundaries = std::array<BoundaryKind, 4>{BoundaryKind::periodic, BoundaryKind::periodic, BoundaryKind::periodic, BoundaryKind::periodic};
  o.z_boundaries = {BoundaryKind::periodic, BoundaryKind::periodic};
  return FlowSolver(make_grid_3d(Axis::uniform(-L / 2, L / 2, n), Axis::uniform(-L / 2, L / 2, n), Axis::uniform(-L / 2, L / 2, n)), o);
}

/// The loads as one vector: Fx, Fy, Fz, Mx, My, Mz.
Eigen::Matrix<double, 6, 1> load_vector(const BodyLoads& l) {
  Eigen::Matrix<double, 6, 1> v;
  v << l.force.x(), l.force.y(), l.force_z, l.moment_xy.x(), l.moment_xy.y(), l.moment;
  return v;
}

/// The skew-symmetric part of A as the vector w with A w-hat = w x.
Eigen::Vector3d vee(const Eigen::Matrix3d& a) {
  return 0.5 * Eigen::Vector3d(a(2, 1) - a(1, 2), a(0, 2) - a(2, 0), a(1, 0) - a(0, 1));
}

}  // namespace

// The angular velocity that set_euler_rates gives is the one of the rotation's time derivative,
// dR/dt R^T = omega x, and its angular acceleration is d(omega)/dt, both by central differences
// along a trajectory that rolls, pitches and yaws at once.
TEST(BodyMotion3d, EulerRatesGiveTheRotationsAngularVelocityAndAcceleration) {
  const std::function<Eigen::Vector3d(double)> angles = [](double t) {
    return Eigen::Vector3d(0.1 + 0.3 * std::sin(2.0 * t), -0.2 * std::cos(1.3 * t), 0.2 + 0.5 * t + 0.1 * t * t);
  };
  const double h = 1e-5;
  auto state_at = [&](double t) {
    BodyState s;
    const Eigen::Vector3d a = angles(t);
    s.roll = a.x();
    s.pitch = a.y();
    s.yaw = a.z();
    const Eigen::Vector3d rate = (angles(t + h) - angles(t - h)) / (2 * h);
    const Eigen::Vector3d accel = (angles(t + h) - 2.0 * a + angles(t - h)) / (h * h);
    set_euler_rates(s, rate, accel);
    return s;
  };
  auto omega_of = [](const BodyState& s) { return Eigen::Vector3d(s.angular_velocity_xy.x(), s.angular_velocity_xy.y(), s.yaw_rate); };
  for (double t : {0.0, 0.7, 1.9}) {
    const BodyState s = state_at(t);
    BodyState before = s, after = s;
    const Eigen::Vector3d a0 = angles(t - h), a1 = angles(t + h);
    before.roll = a0.x(), before.pitch = a0.y(), before.yaw = a0.z();
    after.roll = a1.x(), after.pitch = a1.y(), after.yaw = a1.z();
    const Eigen::Matrix3d r_dot = (body_rotation(after) - body_rotation(before)) / (2 * h);
    const Eigen::Vector3d omega = omega_of(s);
    EXPECT_LT((vee(r_dot * body_rotation(s).transpose()) - omega).norm(), 1e-6 * omega.norm()) << "t = " << t;
    // The rotation is orthonormal with determinant 1.
    EXPECT_LT((body_rotation(s) * body_rotation(s).transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-14);
    const double h2 = 1e-4;
    const Eigen::Vector3d alpha_fd = (omega_of(state_at(t + h2)) - omega_of(state_at(t - h2))) / (2 * h2);
    const Eigen::Vector3d alpha(s.angular_acceleration_xy.x(), s.angular_acceleration_xy.y(), s.yaw_acceleration);
    EXPECT_LT((alpha - alpha_fd).norm(), 1e-3 * alpha.norm()) << "t = " << t;
  }
}

// A body posed with roll, pitch and yaw feels what the same surface feels when its vertices are
// turned in the file and it is posed at zero: an ellipsoid (axes 1.6, 0.6, 0.6) in a stream.
// The two rasters differ (one is turned with the body, the other is not), so the loads agree to
// the raster's interpolation error, not to round-off.
TEST(BodyMotion3d, APosedBodyFeelsWhatTheSameSurfaceTurnedInItsFileFeels) {
  std::vector<std::array<Eigen::Vector3d, 3>> tris = Surface::sphere(1.0, 3).triangle_list();
  for (auto& t : tris)
    for (auto& p : t) p = Eigen::Vector3d(1.6 * p.x(), 0.6 * p.y(), 0.6 * p.z());
  BodyState pose;
  pose.roll = 0.25;
  pose.pitch = 0.35;
  pose.yaw = 0.3;
  const Eigen::Matrix3d turn = body_rotation(pose);
  std::vector<std::array<Eigen::Vector3d, 3>> turned = tris;
  for (auto& t : turned)
    for (auto& p : t) p = turn * p;
  auto run = [](const Surface& surface, const BodyState& state) {
    FlowOptions o;
    o.density = 1.0;
    o.viscosity = 0.05;
    o.dt = 0.05;
    o.freestream = Eigen::Vector2d(1.0, 0.0);
    o.threads = 1;
    FlowSolver s(make_grid_3d(Axis::uniform(-2.0, 4.0, 36), Axis::uniform(-1.5, 1.5, 18), Axis::uniform(-1.5, 1.5, 18)), o);
    s.add_body(surface, state);
    s.initialize_uniform(o.freestream);
    for (int k = 0; k < 30; ++k) s.step();
    return load_vector(s.loads(0));
  };
  const Eigen::Matrix<double, 6, 1> posed = run(Surface(tris), pose), in_file = run(Surface(turned), BodyState{});
  std::printf("posed:   F %.4f %.4f %.4f  M %.4f %.4f %.4f\n", posed[0], posed[1], posed[2], posed[3], posed[4], posed[5]);
  std::printf("in file: F %.4f %.4f %.4f  M %.4f %.4f %.4f\n", in_file[0], in_file[1], in_file[2], in_file[3], in_file[4], in_file[5]);
  // The turned ellipsoid has a side force, a lift, and moments about y and z (about x, the
  // stream's axis, a spheroid's is small): each is a test of the pose.
  for (int c : {1, 2}) EXPECT_GT(std::fabs(in_file[c]), 0.05 * std::fabs(in_file[0])) << c;
  for (int c : {4, 5}) EXPECT_GT(std::fabs(in_file[c]), 0.02 * std::fabs(in_file[0])) << c;
  const double f_scale = in_file.head<3>().norm(), m_scale = in_file.tail<3>().norm();
  EXPECT_LT((posed.head<3>() - in_file.head<3>()).norm(), 0.02 * f_scale);
  EXPECT_LT((posed.tail<3>() - in_file.tail<3>()).norm(), 0.04 * m_scale);
}

// A sphere heaving (z) in fluid at rest feels along z what the same sphere swaying (y) feels
// along y, on a grid alike in y and z: the heave's velocity, acceleration and vertical force are
// those of a translation like any other. The force's part in phase with the acceleration is the
// added mass plus the boundary layer's share, which Stokes' solution for an oscillating sphere
// gives (Landau & Lifshitz, Fluid Mechanics, section 24, problem 5):
//   F = -(m_a + 3 pi R^2 rho delta) a - 6 pi mu R (1 + R / delta) u,  m_a = 2/3 pi rho R^3,
//   delta = sqrt(2 nu / omega),
// here (R = 0.5 m, nu = 0.01 m^2/s, f = 1 Hz, amplitude 0.05 m) 0.262 + 0.133 = 0.395 kg. The
// diffuse surface makes the sphere look larger by a fraction of a cell, so the grid's value falls
// toward Stokes' as the cells shrink.
TEST(BodyMotion3d, AHeavingSphereFeelsWhatASwayingSphereFeelsAndApproachesStokes) {
  const double A = 0.05, f = 1.0, w = 2 * kPi * f, dt = 0.025, nu = 0.01, R = 0.5;
  const int steps = 80, from = 40;  // two periods; the second one after the impulsive start
  auto run = [&](int axis, int cells) {
    FlowSolver s = periodic_box(4.0, cells, nu, dt);
    s.add_body(Surface::sphere(2 * R, 3), BodyState{});
    s.initialize_uniform(Eigen::Vector2d::Zero());
    std::vector<double> force, accel;
    for (int n = 1; n <= steps; ++n) {
      const double t = n * dt;
      BodyState b;
      const double x = A * std::sin(w * t), v = A * w * std::cos(w * t), a = -A * w * w * std::sin(w * t);
      if (axis == 1) {
        b.position.y() = x;
        b.velocity.y() = v;
        b.acceleration.y() = a;
      } else {
        b.heave = x;
        b.heave_rate = v;
        b.heave_acceleration = a;
      }
      s.set_body_state(0, b);
      s.step();
      force.push_back(axis == 1 ? s.loads(0).force.y() : s.loads(0).force_z);
      accel.push_back(a);
    }
    return std::pair{force, accel};
  };
  auto in_phase_mass = [&](const std::vector<double>& force, const std::vector<double>& accel) {
    double fa = 0.0, aa = 0.0;
    for (int k = from; k < steps; ++k) {
      fa += force[static_cast<std::size_t>(k)] * accel[static_cast<std::size_t>(k)];
      aa += accel[static_cast<std::size_t>(k)] * accel[static_cast<std::size_t>(k)];
    }
    return -fa / aa;
  };
  const auto [sway, accel] = run(1, 24);
  const auto heave = run(2, 24).first;
  double peak = 0.0, diff = 0.0;
  for (int k = from; k < steps; ++k) {
    peak = std::max(peak, std::fabs(sway[static_cast<std::size_t>(k)]));
    diff = std::max(diff, std::fabs(heave[static_cast<std::size_t>(k)] - sway[static_cast<std::size_t>(k)]));
  }
  const double stokes = 2.0 / 3.0 * kPi * R * R * R + 3 * kPi * R * R * std::sqrt(2 * nu / w);
  const double coarse = in_phase_mass(heave, accel), fine = in_phase_mass(run(2, 32).first, accel);
  std::printf("heave against sway: peak force %.4f N, largest difference %.2e N\n", peak, diff);
  std::printf("in-phase mass: 6 cells/D %.4f kg (%+.1f %%), 8 cells/D %.4f kg (%+.1f %%); Stokes %.4f kg\n", coarse,
              100 * (coarse / stokes - 1), fine, 100 * (fine / stokes - 1), stokes);
  EXPECT_GT(peak, 0.0);
  EXPECT_LT(diff, 1e-9 * peak);
  // The force opposes the acceleration, above Stokes' value and falling toward it as the cells
  // shrink (measured: +34 % at 6 cells/D, +20 % at 8, +11 % at 10; docs/cfd.md).
  EXPECT_GT(coarse, fine);
  EXPECT_GT(fine, stokes);
  EXPECT_LT((fine - stokes) / (coarse - stokes), 1.0 / 1.4);
  EXPECT_LT(fine, 1.3 * stokes);
}

// A sphere spinning about x (roll), y (pitch) or z (yaw) at the same rate feels the same torque
// about that axis, opposing the spin, and none about the others: the angular velocity about the
// grid's x and y axes enters the surface's velocity as the yaw rate does. Stokes' torque on a
// spinning sphere, -8 pi mu R^3 Omega, is the low-Reynolds-number scale.
TEST(BodyMotion3d, ASphereSpinningAboutEachAxisFeelsTheSameTorque) {
  const double omega = 1.0, dt = 0.05, nu = 0.1;
  const int steps = 20;
  auto run = [&](int axis) {
    FlowSolver s = periodic_box(4.0, 24, nu, dt);
    s.add_body(Surface::sphere(1.0, 3), BodyState{});
    s.initialize_uniform(Eigen::Vector2d::Zero());
    Eigen::Vector3d angles = Eigen::Vector3d::Zero(), rates = Eigen::Vector3d::Zero();
    rates[axis] = omega;
    for (int n = 1; n <= steps; ++n) {
      angles[axis] = omega * n * dt;
      BodyState b;
      b.roll = angles.x();
      b.pitch = angles.y();
      b.yaw = angles.z();
      set_euler_rates(b, rates, Eigen::Vector3d::Zero());
      s.set_body_state(0, b);
      s.step();
    }
    return load_vector(s.loads(0));
  };
  const Eigen::Matrix<double, 6, 1> roll = run(0), pitch = run(1), yaw = run(2);
  const double stokes = -8.0 * kPi * nu * 0.125 * omega;
  std::printf("spin torque: roll Mx %.5f, pitch My %.5f, yaw Mz %.5f (Stokes %.5f)\n", roll[3], pitch[4], yaw[5], stokes);
  EXPECT_LT(yaw[5], 0.0);
  EXPECT_NEAR(roll[3], yaw[5], 0.01 * std::fabs(yaw[5]));
  EXPECT_NEAR(pitch[4], yaw[5], 0.01 * std::fabs(yaw[5]));
  for (const auto& [l, axis] : {std::pair{roll, 0}, std::pair{pitch, 1}, std::pair{yaw, 2}}) {
    EXPECT_LT(l.head<3>().norm(), 0.02 * std::fabs(yaw[5])) << "force of the spin about axis " << axis;
    for (int c = 0; c < 3; ++c)
      if (c != axis) {
        EXPECT_LT(std::fabs(l[3 + c]), 0.02 * std::fabs(yaw[5])) << "spin about " << axis << ", moment " << c;
      }
  }
  // Within a factor of the Stokes torque: the spin's Reynolds number is 2.5 and the surface diffuse.
  EXPECT_GT(std::fabs(yaw[5]), 0.5 * std::fabs(stokes));
  EXPECT_LT(std::fabs(yaw[5]), 2.0 * std::fabs(stokes));
}
