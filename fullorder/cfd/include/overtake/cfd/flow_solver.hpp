// Incompressible Navier-Stokes on a stretched Cartesian MAC grid with immersed moving bodies.
//
// One time step (each phase in its own file under src/, each opening with the equations it solves):
//   1. move bodies          immersed_boundary/immersed_boundary.cpp  solid fractions alpha and body velocities
//   2. momentum predictor   momentum/momentum_predictor.cpp  BDF2, convection extrapolated, then one
//                                                   outer corrector with it at the predicted u;
//                                                   diffusion implicit by ADI (momentum/implicit_diffusion.cpp)
//   3. direct forcing       immersed_boundary/immersed_boundary.cpp  u** = u* + alpha (u_body - u*), after each pass
//   4. pressure corrector   pressure/pressure_corrector.cpp  L phi = div u** / (beta dt), CHOLMOD factor reused
//   5. loads                immersed_boundary/immersed_boundary.cpp  force and moment on every body from the forcing
//   6. turbulence           turbulence/rng_k_epsilon.cpp  RNG k-epsilon with wall functions -> nu_t (the
//                                                   closure: rng_k_epsilon.hpp; the model: RngKEpsilon)
// The pressure operator never changes during a run (direct forcing solves the pressure in body
// interiors too), so its Cholesky factor is computed once per grid and reused every step.
//
// The grid frame is inertial: it may move at a constant velocity relative to the ground
// (Galilean), in which case the caller gives body velocities and the freestream in the grid
// frame. Units SI; forces per metre of depth in 2D.
//
// 2D and 3D: a grid with one cell in z is the plan view (unit depth); with nz > 1 the same phases
// add the z terms and the w velocity on z-faces, laminar or k-epsilon; its z sides are slip,
// periodic or moving walls (the ground), and its bodies closed surfaces (docs/cfd.md).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <array>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "overtake/cfd/communicator.hpp"
#include "overtake/cfd/grid.hpp"
#include "overtake/cfd/rng_k_epsilon.hpp"
#include "overtake/cfd/outline.hpp"
#include "overtake/cfd/surface.hpp"

namespace overtake::cfd {

/// Interpolation of the advected velocity to control-volume faces.
enum class ConvectionScheme {
  central,         ///< linear interpolation: second order, unbounded (order-of-accuracy tests)
  limited_linear,  ///< TVD, psi = max(0, min(2r, 1)) (OpenFOAM's limitedLinear 1): bounded, second order where smooth
  van_leer,        ///< TVD, psi = (r + |r|) / (1 + |r|)
  upwind,          ///< first order
};

/// Turbulence closure.
/// How the pressure equation is solved. Both are direct: the operator is set up once per grid.
enum class PressureSolver {
  /// diagonalization on every grid with an outflow side (2D and 3D; lines along x unless x is
  /// periodic), CHOLMOD otherwise (a closed domain: one cell pinned)
  automatic,
  cholmod,          ///< sparse Cholesky factor (SuiteSparse CHOLMOD), any grid and boundaries
  /// the tensor-product grid's operator is separable: its 1D eigenvectors along y (and z) turn
  /// it into one tridiagonal system along x per mode (Buzbee, Golub & Nielson 1970, the matrix
  /// decomposition method), or, with x periodic, the eigenvectors of every axis turn it diagonal
  /// (Lynch, Rice & Thomas 1964); needs an outflow side (a Dirichlet condition). Agrees with
  /// CHOLMOD to round-off; on the reference overtaking grid a solve takes a third of CHOLMOD's
  /// time and runs on every thread
  diagonalization,
};

/// Profile of the solid fraction across the immersed surface, over a band of `interface_width`
/// cells centred on the outline (d the signed distance, s = clamp(1/2 - d / (w Delta), 0, 1)):
enum class InterfaceKernel {
  linear,  ///< alpha = s: a straight wall's area fraction in a cell when w = 1; its slope jumps at the band's edges
  smooth,  ///< alpha = s^2 (3 - 2 s): the same mean wall position, a continuous slope (a face entering the band starts smoothly)
  area,    ///< the area that a straight wall (the local tangent) cuts from the face's control volume, for any wall direction; interface_width unused
  /// Lagrangian markers on the outline with a regularized delta (Uhlmann 2005; Roma et al.'s
  /// kernel smoothed over a cell, Yang et al. 2009) and multi-direct forcing passes (Luo et al.
  /// 2007; Breugem 2012): a moving body's forces do not depend on the step; interface_width unused
  markers,
};

enum class Turbulence {
  laminar,        ///< no model (validation at low Reynolds number)
  rng_k_epsilon,  ///< RNG k-epsilon (Yakhot & Orszag 1986; Yakhot et al. 1992) with scalable wall functions
};

/// Boundary condition on one side of the domain.
enum class BoundaryKind {
  inflow,    ///< velocity = freestream (Dirichlet), zero normal pressure gradient
  outflow,   ///< zero normal velocity gradient, pressure = 0 (Dirichlet)
  slip,      ///< zero normal velocity, zero shear
  periodic,  ///< wraps to the opposite side (both sides must be periodic)
  wall,      ///< no-slip, moving tangentially at FlowOptions::wall_velocity (z sides only: the ground)
};

/// Sides in the order x-min, x-max, y-min, y-max.
enum Side { x_min = 0, x_max = 1, y_min = 2, y_max = 3 };

struct FlowOptions {
  double density = 1.225;            ///< [kg/m^3]
  double viscosity = 1.4607e-5;      ///< kinematic [m^2/s]
  double dt = 1.0e-3;                ///< [s]
  Eigen::Vector2d freestream = Eigen::Vector2d::Zero();  ///< inflow velocity, grid frame [m/s]
  ConvectionScheme convection = ConvectionScheme::limited_linear;
  /// Per side; when unset, a side is inflow where the freestream enters through it, outflow where
  /// it leaves, and slip where the freestream is parallel to it.
  std::optional<std::array<BoundaryKind, 4>> boundaries;
  /// z-min and z-max (3D grids only): slip, periodic or wall.
  std::array<BoundaryKind, 2> z_boundaries{BoundaryKind::slip, BoundaryKind::slip};
  /// Tangential velocity of the wall sides, grid frame [m/s]: the moving ground is a z-min wall
  /// moving at the ground's velocity in the grid frame (minus the grid's velocity).
  Eigen::Vector2d wall_velocity = Eigen::Vector2d::Zero();
  double max_courant = 1.5;          ///< a step above this stops the run (DivergenceError)
  InterfaceKernel interface_kernel = InterfaceKernel::linear;
  PressureSolver pressure_solver = PressureSolver::automatic;
  double interface_width = 1.0;      ///< width of the solid-fraction band, in local cell sizes (0.5 to 4)
  double marker_retraction = 0.3;    ///< markers: inward shift of the markers from the outline, in cells (0 to 1)
  int marker_passes = 3;             ///< markers: forcing passes per forcing (1 to 10)
  bool second_order_time = true;     ///< BDF2 (else backward Euler, for tests)
  bool project_predictor = true;     ///< project the predicted velocity before the outer corrector
  int threads = 0;                   ///< OpenMP threads; 0 = the OpenMP default
  Turbulence turbulence = Turbulence::laminar;
  RngKEpsilonCoefficients k_epsilon;          ///< the model's constants (rng_k_epsilon.hpp)
  double inflow_turbulence_intensity = 0.01;  ///< I: k_in = 1.5 (I |U_inf|)^2
  double inflow_length_scale = 0.5;           ///< l [m]: eps_in = C_mu^(3/4) k_in^(3/2) / l
  /// Plan view only: rate lambda [1/s] of a relaxation of the fluid's velocity toward the
  /// freestream, -lambda (1 - alpha) (u - U_inf) in the momentum equation (momentum_predictor.cpp):
  /// the exchange of a mid-height section with the flow over the roof and under the floor that a
  /// plan view lacks. 0 (the default): none. Solid-fraction kernels only.
  double plan_view_relaxation = 0.0;
  /// A wind that changes in time or along the road (a gust, a wind zone), where the inflow is
  /// not the constant freestream: the wind w(x_a, t) [m/s] in the ambient frame, at its x_a [m]
  /// and time t [s], the ambient frame moving at -ambient_frame_speed along the grid's x (the
  /// road under a grid that moves with the cars), x_a = x + ambient_frame_speed t. The grid then
  /// sees U_a(x, t) = w(x + U_f t, t) - (U_f, 0): the inflow sides take it, the plan-view
  /// relaxation pulls toward it, and a source dw/dt at fixed x_a (in the solver's own time
  /// difference, so that U_a is an exact discrete solution where it is uniform) keeps it a
  /// solution of the inviscid equations away from the bodies. w's x component must not vary
  /// with x_a (U_a has no divergence then). Unset: the constant freestream. 2D and 3D grids (in
  /// 3D uniform in z, w = 0; a no-slip ground grows its boundary layer under it); `freestream`
  /// still sets which sides are inflow and outflow and the inflow turbulence.
  std::function<Eigen::Vector2d(double x_a, double t)> ambient_wind;
  double ambient_frame_speed = 0.0;  ///< U_f [m/s]
  /// The ranks that share the grid, each a slab of x (cfd::split_cells, in rank order); null or
  /// one rank: this process alone. Across ranks every rank builds the solver with the same grid
  /// and options and steps it together; the results are those of one rank to the bit. Across
  /// ranks so far: laminar flows (no turbulence model), x not periodic, the diagonalization
  /// pressure solver (an outflow side), bodies forced with the solid fraction.
  std::shared_ptr<Communicator> communicator;
};

/// Rigid-body state of an immersed body in the grid frame (z up; yaw counter-clockwise).
///
/// 3D bodies also heave, roll and pitch (these members stay zero in 2D): the body frame's origin
/// is at (position, heave) and its axes are rotated from the grid's by Rz(yaw) Ry(pitch) Rx(roll),
/// the z-y'-x'' sequence of ISO 8855 (roll positive right side down, pitch positive nose down for a
/// body whose x axis points forward). yaw_rate and yaw_acceleration are the z components of the
/// body's angular velocity and acceleration in grid axes, angular_velocity_xy and
/// angular_acceleration_xy their x and y components; for a body that only yaws, yaw_rate is the
/// rate of the yaw angle. set_euler_rates() turns the Euler angles' rates into these.
struct BodyState {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();      ///< body-frame origin [m]
  double yaw = 0.0;                                        ///< [rad]
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();      ///< of the origin [m/s]
  double yaw_rate = 0.0;                                   ///< [rad/s]
  Eigen::Vector2d acceleration = Eigen::Vector2d::Zero();  ///< of the origin [m/s^2]
  double yaw_acceleration = 0.0;                           ///< [rad/s^2]
  double heave = 0.0;                                      ///< 3D: height of the origin above z = 0 [m]
  double roll = 0.0, pitch = 0.0;                          ///< 3D: [rad]
  double heave_rate = 0.0;                                 ///< 3D: vertical velocity of the origin [m/s]
  double heave_acceleration = 0.0;                         ///< 3D: [m/s^2]
  Eigen::Vector2d angular_velocity_xy = Eigen::Vector2d::Zero();      ///< 3D: [rad/s], grid axes
  Eigen::Vector2d angular_acceleration_xy = Eigen::Vector2d::Zero();  ///< 3D: [rad/s^2], grid axes
};

/// Body to grid axes: Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d body_rotation(const BodyState& s);
/// Sets s's angular velocity and acceleration (yaw_rate, yaw_acceleration and the _xy members)
/// from the first and second time derivatives of its Euler angles (roll, pitch, yaw) at its
/// current attitude.
void set_euler_rates(BodyState& s, const Eigen::Vector3d& rates, const Eigen::Vector3d& accelerations);

/// The load the fluid exerts on a body, grid-frame axes, about the body-frame origin, per metre
/// of depth in 2D: force [N/m], moment about z [N m/m] (positive counter-clockwise). 3D bodies:
/// [N] and [N m], with the vertical force and the moments about the grid's x and y axes through
/// the body origin (right-handed, z up) besides.
struct BodyLoads {
  Eigen::Vector2d force = Eigen::Vector2d::Zero();
  double moment = 0.0;
  double force_z = 0.0;                                 ///< 3D: vertical force [N] (0 in 2D)
  Eigen::Vector2d moment_xy = Eigen::Vector2d::Zero();  ///< 3D: moments about x and y [N m] (0 in 2D)
};

struct StepReport {
  long step = 0;
  double time = 0.0;               ///< after the step [s]
  double max_courant = 0.0;        ///< max |u| dt / h over faces
  double max_divergence = 0.0;     ///< max |div u| after the projection [1/s]
};

/// Everything a step reads from earlier steps, as named arrays, for checkpoints of long runs: a
/// solver built with the same grid, options and bodies, given restore(checkpoint()), continues
/// bit for bit as the original would have (test `FlowCheckpoint.RestoredSolverContinuesBitForBit`).
/// The caller stores it; the solver never sees a file.
struct FlowCheckpoint {
  double time = 0.0;             ///< [s]
  long steps = 0;
  double dt = 0.0;               ///< the current (sub-)step [s]
  bool restart_history = false;  ///< the next step restarts BDF2 with backward Euler
  /// Name -> values: the grid's face coordinates, the fields with their ghost layers (velocities
  /// at n and n-1, the explicit terms at n-1, pressure, viscosity, k, epsilon, nu_t, wall cells)
  /// and per body its state, placed state, loads and forced faces.
  std::vector<std::pair<std::string, std::vector<double>>> arrays;
  const std::vector<double>* find(const std::string& name) const;
};

/// Thrown when a step produces NaN or a Courant number above FlowOptions::max_courant.
class DivergenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class FlowSolver {
 public:
  FlowSolver(Grid grid, FlowOptions options);
  ~FlowSolver();
  FlowSolver(FlowSolver&&) noexcept;
  FlowSolver& operator=(FlowSolver&&) noexcept;

  /// Adds a body (outline in its body frame) and returns its index. 2D grids.
  std::size_t add_body(Outline outline, const BodyState& state);
  /// Adds a 3D body, a closed surface in its body frame (z up; at zero heave the body's origin
  /// is on the grid's z = 0 plane), and returns its index. 3D grids. The state moves it in x, y
  /// and z and turns it about all three axes (BodyState).
  std::size_t add_body(const Surface& surface, const BodyState& state);
  /// The state the body has at the end of the next step (moved in phase 1).
  void set_body_state(std::size_t body, const BodyState& state);
  const BodyState& body_state(std::size_t body) const;
  std::size_t bodies() const;

  /// Sets u = velocity everywhere (bodies forced at the first step) and p = 0.
  void initialize_uniform(const Eigen::Vector2d& velocity);
  /// Sets u = the ambient flow at the solver's time (FlowOptions::ambient; the freestream when it
  /// is unset) and p = 0.
  void initialize_ambient();
  /// Sets the velocity from a function of position (tests: Taylor-Green vortex). 2D grids.
  template <class F>
  void initialize(F velocity_at);
  /// The same on a 3D grid, from a function Eigen::Vector3d -> Eigen::Vector3d.
  template <class F>
  void initialize_3d(F velocity_of);

  /// Advances one time step. Throws DivergenceError on NaN or too large a Courant number.
  StepReport step();
  /// The solver's time history (checkpoint of a run; see FlowCheckpoint).
  FlowCheckpoint checkpoint() const;
  /// Restores a checkpoint() of a solver with the same grid, options and bodies. Throws
  /// std::invalid_argument naming what differs (the grid, a missing array, a size).
  void restore(const FlowCheckpoint& checkpoint);
  /// Changes the time step; the next step restarts the BDF2 history with backward Euler. The
  /// pressure operator does not depend on dt, so its factor is kept.
  void set_time_step(double dt);

  const BodyLoads& loads(std::size_t body) const;
  double time() const;
  long steps() const;
  const Grid& grid() const;
  const FlowOptions& options() const;
  std::array<BoundaryKind, 4> boundaries() const;

  /// Velocity interpolated to a point, grid frame [m/s].
  Eigen::Vector2d velocity_at(const Eigen::Vector2d& x) const;
  /// Pressure interpolated to a point (kinematic pressure times density) [Pa].
  double pressure_at(const Eigen::Vector2d& x) const;
  /// The same on a 3D grid (trilinear between cell centres, clamped at the outer ones) [Pa].
  double pressure_at(const Eigen::Vector3d& x) const;
  /// The same on a 3D grid: u, v, w trilinear in their own lattices (clamped at the outer ones).
  Eigen::Vector3d velocity_at(const Eigen::Vector3d& x) const;
  /// velocity_at and pressure_at at many points, collective across ranks: every rank passes the
  /// same points and gets every value, each point answered by the rank whose slab holds it; the
  /// values are those one process gives, bit for bit. Pressure [Pa], velocity grid frame [m/s].
  void sample(const std::vector<Eigen::Vector2d>& points, std::vector<Eigen::Vector2d>& velocity, std::vector<double>& pressure) const;
  void sample(const std::vector<Eigen::Vector3d>& points, std::vector<Eigen::Vector3d>& velocity, std::vector<double>& pressure) const;
  /// Whether a point lies inside one of the body outlines.
  bool inside_body(const Eigen::Vector2d& x) const;
  /// Whether a point lies inside one of the 3D bodies' surfaces (their signed-distance rasters).
  bool inside_body(const Eigen::Vector3d& x) const;
  /// Cell-centre fields, row-major [nz][ny][nx]: u, v, p [Pa], solid fraction.
  void cell_fields(std::vector<double>& u, std::vector<double>& v, std::vector<double>& p, std::vector<double>& solid) const;
  /// The vertical velocity at cell centres, row-major [nz][ny][nx] (zeros on a 2D grid).
  void cell_w(std::vector<double>& w) const;
  /// Turbulence fields at cell centres, row-major [nz][ny][nx]: k [m^2/s^2], epsilon [m^2/s^3],
  /// nu_t [m^2/s] (zeros when laminar).
  void turbulence_fields(std::vector<double>& k, std::vector<double>& eps, std::vector<double>& nu_t) const;
  /// Sets uniform k and epsilon (tests).
  void set_turbulence(double k, double eps);
  /// Face velocities (MAC): u on x-faces [nz][ny][nx+1], v on y-faces [nz][ny+1][nx], w on
  /// z-faces [nz+1][ny][nx] (3D; empty in 2D, where nz = 1).
  const std::vector<double>& face_u() const;
  const std::vector<double>& face_v() const;
  const std::vector<double>& face_w() const;
  /// Seconds spent factorizing the pressure operator (once) and in pressure solves so far.
  double factorization_seconds() const;
  double pressure_solve_seconds() const;

  /// The cells of x this rank holds ([0, nx) on one process). Across ranks the field accessors
  /// (cell_fields, cell_w, turbulence_fields, face_u, face_v, face_w) give this rank's slab, in
  /// the same layout with the slab's nx; loads are every body's whole load on every rank.
  Slab x_slab() const;

  struct State;  ///< implementation (src/flow_state.hpp)

 private:
  void set_velocity_from(const std::vector<double>& u, const std::vector<double>& v, const std::vector<double>& w);
  std::unique_ptr<State> s_;
};

template <class F>
void FlowSolver::initialize(F velocity_at) {
  const Grid& g = grid();
  if (!g.is_2d()) throw std::invalid_argument("initialize(f(x, y)) sets a 2D grid: use initialize_3d on a 3D one");
  std::vector<double> u((g.nx() + 1) * g.ny()), v(g.nx() * (g.ny() + 1));
  for (std::size_t j = 0; j < g.ny(); ++j)
    for (std::size_t i = 0; i <= g.nx(); ++i) u[j * (g.nx() + 1) + i] = velocity_at(Eigen::Vector2d(g.x.face(i), g.y.centre(j))).x();
  for (std::size_t j = 0; j <= g.ny(); ++j)
    for (std::size_t i = 0; i < g.nx(); ++i) v[j * g.nx() + i] = velocity_at(Eigen::Vector2d(g.x.centre(i), g.y.face(j))).y();
  set_velocity_from(u, v, {});
}

template <class F>
void FlowSolver::initialize_3d(F velocity_of) {
  const Grid& g = grid();
  if (g.is_2d()) throw std::invalid_argument("initialize_3d sets a 3D grid: use initialize on a 2D one");
  const std::size_t nx = g.nx(), ny = g.ny(), nz = g.nz();
  std::vector<double> u((nx + 1) * ny * nz), v(nx * (ny + 1) * nz), w(nx * ny * (nz + 1));
  for (std::size_t k = 0; k < nz; ++k)
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i <= nx; ++i) u[(k * ny + j) * (nx + 1) + i] = velocity_of(Eigen::Vector3d(g.x.face(i), g.y.centre(j), g.z.centre(k))).x();
  for (std::size_t k = 0; k < nz; ++k)
    for (std::size_t j = 0; j <= ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) v[(k * (ny + 1) + j) * nx + i] = velocity_of(Eigen::Vector3d(g.x.centre(i), g.y.face(j), g.z.centre(k))).y();
  for (std::size_t k = 0; k <= nz; ++k)
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) w[(k * ny + j) * nx + i] = velocity_of(Eigen::Vector3d(g.x.centre(i), g.y.centre(j), g.z.face(k))).z();
  set_velocity_from(u, v, w);
}

}  // namespace overtake::cfd
