// Internal state of FlowSolver, shared by its phase files. Not a public header.
#pragma once

#include <cholmod.h>
#include <omp.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "overtake/cfd/flow_solver.hpp"
#include "overtake/cfd/rng_k_epsilon.hpp"
#include "overtake/cfd/separable_solver.hpp"
#include "overtake/cfd/surface.hpp"

namespace overtake::cfd {

/// Values on an ni x nj (x nk) lattice with kGhost ghost layers on every side; a lattice with one
/// layer in k (2D) has no ghosts in k, so its layout is that of a plane and (i, j) is (i, j, 0).
/// On a rank that holds a slab of x, the lattice is the slab's: i runs over [i_first, i_first + ni)
/// (and its ghosts), indexed as on one process (global i).
struct PaddedField {
  static constexpr int kGhost = 2;
  int ni = 0, nj = 0, nk = 1;
  int i_first = 0;  ///< the first i held (0 on one process)
  std::size_t row = 0, plane = 0;  ///< strides in j and k
  std::ptrdiff_t origin = 0;       ///< offset of (0, 0, 0)
  std::vector<double> a;
  void resize(int ni_, int nj_, int nk_ = 1, int i_first_ = 0) {
    ni = ni_;
    nj = nj_;
    nk = nk_;
    i_first = i_first_;
    const int gk = nk > 1 ? kGhost : 0;
    row = static_cast<std::size_t>(ni + 2 * kGhost);
    plane = row * static_cast<std::size_t>(nj + 2 * kGhost);
    origin = static_cast<std::ptrdiff_t>(static_cast<std::size_t>(gk) * plane + static_cast<std::size_t>(kGhost) * row) + kGhost - i_first;
    a.assign(plane * static_cast<std::size_t>(nk + 2 * gk), 0.0);
  }
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(origin + static_cast<std::ptrdiff_t>(j) * static_cast<std::ptrdiff_t>(row) + i);
  }
  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(origin + static_cast<std::ptrdiff_t>(k) * static_cast<std::ptrdiff_t>(plane) +
                                    static_cast<std::ptrdiff_t>(j) * static_cast<std::ptrdiff_t>(row) + i);
  }
  /// The i of a flat index (the row stride is a multiple of everything above it).
  int column(std::size_t index) const { return static_cast<int>(index % row) - kGhost + i_first; }
  /// The (i, j, k) of a flat index.
  std::array<int, 3> position(std::size_t index) const {
    const int i = column(index);
    const auto rows = (static_cast<std::ptrdiff_t>(index) - origin - i) / static_cast<std::ptrdiff_t>(row);  // k (nj + 2 G) + j
    const auto per_plane = static_cast<std::ptrdiff_t>(nj + 2 * kGhost);
    const auto k = rows >= 0 ? rows / per_plane : -((-rows + per_plane - 1) / per_plane);
    return {i, static_cast<int>(rows - k * per_plane), static_cast<int>(k)};
  }
  double& operator()(int i, int j) { return a[index(i, j)]; }
  double operator()(int i, int j) const { return a[index(i, j)]; }
  double& operator()(int i, int j, int k) { return a[index(i, j, k)]; }
  double operator()(int i, int j, int k) const { return a[index(i, j, k)]; }
};

/// Coordinates along one axis with ghost cells (mirrored sizes, or wrapped when periodic).
struct PaddedAxis {
  static constexpr int kGhost = 2;
  std::vector<double> faces;    ///< index f + kGhost, f in [-kGhost, n + kGhost]
  std::vector<double> centres;  ///< index c + kGhost, c in [-kGhost, n + kGhost)
  int n = 0;
  void build(const Axis& axis, bool periodic);
  double face(int f) const { return faces[static_cast<std::size_t>(f + kGhost)]; }
  double centre(int c) const { return centres[static_cast<std::size_t>(c + kGhost)]; }
  double size(int c) const { return face(c + 1) - face(c); }
};

/// A face (u or v) touched by a body: flat index into the padded field, solid fraction, body velocity.
struct ForcedFace {
  std::size_t index = 0;
  double alpha = 0.0;
  double body_velocity = 0.0;  ///< the face-normal component of the body's velocity there
  double volume = 0.0;         ///< the face's control volume [m^2 per m depth]
  Eigen::Vector2d r = Eigen::Vector2d::Zero();  ///< from the body origin to the face [m]
  double acceleration = 0.0;   ///< the face-normal component of the body's acceleration there
  double rz = 0.0;             ///< 3D: the z component of r [m]
};

/// A face within a marker's kernel: flat index into the padded field, the kernel weight
/// phi(dx / h_x) phi(dy / h_y), and the spreading factor weight * marker volume / face volume.
struct MarkerTap {
  std::size_t index = 0;
  double weight = 0.0;
  double spread = 0.0;
};

/// A Lagrangian marker placed in the grid: where it is, how it moves, and its taps in
/// [begin, end) of the body's u_taps and v_taps.
struct PlacedMarker {
  Eigen::Vector2d r = Eigen::Vector2d::Zero();         ///< from the body origin [m]
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  ///< the body's velocity there [m/s]
  std::uint32_t u_begin = 0, u_end = 0, v_begin = 0, v_end = 0;
};

/// A body's rigid motion at one instant (BodyState) in grid axes: where a point sits in the body
/// frame, and the body's velocity and acceleration there. r is from the body origin, grid axes.
struct RigidMotion {
  explicit RigidMotion(const BodyState& s);  // immersed_surface.cpp
  Eigen::Matrix3d rotation;  ///< body to grid axes
  Eigen::Vector3d origin, velocity, acceleration, omega, alpha;
  bool tilted = false;       ///< rolled or pitched
  Eigen::Vector3d to_body(const Eigen::Vector3d& r) const { return rotation.transpose() * r; }
  Eigen::Vector3d to_grid(const Eigen::Vector3d& v) const { return rotation * v; }
  Eigen::Vector3d velocity_at(const Eigen::Vector3d& r) const { return velocity + omega.cross(r); }
  Eigen::Vector3d acceleration_at(const Eigen::Vector3d& r) const { return acceleration + alpha.cross(r) + omega.cross(omega.cross(r)); }
};

/// Where a 3D body can reach at a pose: its largest distance from the vertical through its
/// origin, and its lowest and highest z.
struct BodyReach {
  double horizontal = 0.0, z_low = 0.0, z_high = 0.0;
};

/// A body: outline, state, signed-distance raster in its own frame, forced faces.
struct Body {
  Outline outline;
  BodyState state;
  // Signed distance on a body-fixed raster (x0 + i h, y0 + j h), bilinear lookup.
  double raster_x0 = 0.0, raster_y0 = 0.0, raster_h = 0.0;
  int raster_nx = 0, raster_ny = 0;
  std::vector<double> raster;
  std::vector<ForcedFace> u_faces, v_faces;
  // InterfaceKernel::markers: markers in the body frame (retracted into the body), each with the
  // same volume (arc length x cell size [m^2 per m depth]), and their placement at the last move;
  // the outline's area integrals for the load of the fluid inside (body frame, about the origin).
  std::vector<Eigen::Vector2d> marker_points;
  double marker_volume = 0.0;
  std::vector<PlacedMarker> markers;
  double inside_area = 0.0, inside_polar_moment = 0.0;
  Eigen::Vector2d inside_centroid = Eigen::Vector2d::Zero();
  std::vector<MarkerTap> u_taps, v_taps;
  // 3D bodies (a closed surface on a 3D grid): the raster is (x0 + i h, y0 + j h, z0 + k h),
  // looked up trilinearly; faces on the w lattice; the surface's box in the body frame and its
  // largest distance from the body's vertical axis.
  bool surface_body = false;
  double raster_z0 = 0.0;
  int raster_nz = 1;
  Eigen::Vector3d box_lower = Eigen::Vector3d::Zero(), box_upper = Eigen::Vector3d::Zero();
  double horizontal_radius = 0.0;
  double radius = 0.0;  ///< the surface's largest distance from the body origin
  std::vector<ForcedFace> w_faces;
  /// 3D bodies: the reach at the pose m: the box of the unturned body when it only yaws, the
  /// sphere of `radius` about the origin when it rolls or pitches.
  BodyReach reach(const RigidMotion& m) const {
    if (m.tilted) return {radius, m.origin.z() - radius, m.origin.z() + radius};
    return {horizontal_radius, m.origin.z() + box_lower.z(), m.origin.z() + box_upper.z()};
  }
  bool placed = false;
  BodyState placed_state;
  BodyLoads loads;
  /// Signed distance from a point in the body's frame to its outline (negative inside): exact to
  /// the raster's bilinear error where it is below `cutoff`; where it is not, any value >= cutoff
  /// (the distance to the outline's bounding box, for points beyond the raster). Callers that only
  /// ask "is this point within the band / the wall layer?" pass that band as the cutoff and skip
  /// the exact outline search, which made up a third of a coupled run's time.
  double signed_distance(const Eigen::Vector2d& body_point, double cutoff = std::numeric_limits<double>::infinity()) const;
  /// Central-difference gradient of signed_distance over the raster spacing (body frame, not
  /// normalized): the outward normal direction near the outline.
  Eigen::Vector2d distance_gradient(const Eigen::Vector2d& body_point) const;
  /// 3D bodies: the same for a point in the body frame: exact to the raster's trilinear error
  /// within the raster's band about the surface, and +-band (or the distance to the box, beyond
  /// the raster) farther away, so callers pass a cutoff no larger than the band.
  double signed_distance_3d(const Eigen::Vector3d& body_point, double cutoff = std::numeric_limits<double>::infinity()) const;
  /// 3D bodies: central-difference gradient of signed_distance_3d over the raster spacing (body
  /// frame, not normalized), as distance_gradient in 2D.
  Eigen::Vector3d distance_gradient_3d(const Eigen::Vector3d& body_point) const;
};

/// The solid fraction of a face at signed distance d from a surface (negative inside), with Delta
/// the face's cell size (2D: sqrt of the control volume's area; 3D: cube root of its volume):
/// s = clamp(1/2 - d / (w Delta), 0, 1), and s^2 (3 - 2 s) for the smooth kernel.
inline double solid_fraction(double d, double delta, InterfaceKernel kernel, double width) {
  const double s = std::clamp(0.5 - d / (width * delta), 0.0, 1.0);
  return kernel == InterfaceKernel::smooth ? s * s * (3.0 - 2.0 * s) : s;
}

/// 3D bodies: fills b's signed-distance raster at spacing h from a closed surface (body frame):
/// unsigned distance to the nearest triangle within `band` of the surface (clamped to band
/// beyond), signed by the parity of a vertical ray's crossings. Throws std::invalid_argument
/// when a vertical line crosses the surface an odd number of times (not closed).
void build_surface_raster(Body& b, const Surface& surface, double h, double band);

/// Lays out b's markers along its outline at `spacing`, moved `retraction_cells` x spacing inward.
void lay_out_markers(Body& b, double spacing, double retraction_cells);

/// RAII wrapper of CHOLMOD: factor once, solve many times without allocating.
class CholeskySolver {
 public:
  CholeskySolver() = default;
  CholeskySolver(const CholeskySolver&) = delete;
  CholeskySolver& operator=(const CholeskySolver&) = delete;
  ~CholeskySolver();
  /// Factorizes the symmetric positive definite matrix given by its lower triangle (triplets).
  void factorize(int n, const std::vector<int>& rows, const std::vector<int>& cols, const std::vector<double>& values);
  /// Solves A x = b in place (b and x of length n).
  void solve(std::vector<double>& bx);
  double factor_seconds = 0.0;
  double solve_seconds = 0.0;
  long factor_nonzeros = 0;

 private:
  cholmod_common common_{};
  bool started_ = false;
  cholmod_factor* factor_ = nullptr;
  cholmod_dense* b_ = nullptr;
  cholmod_dense* x_ = nullptr;
  cholmod_dense* y_ = nullptr;
  cholmod_dense* e_ = nullptr;
  int n_ = 0;
};

/// The RNG k-epsilon model (overtake/cfd/rng_k_epsilon.hpp): its coefficients, the fields it
/// owns (k, epsilon, nu_t at cell centres) and its work space. correct() advances k and epsilon
/// one flow step with the velocities of the state and sets nu_t (turbulence/rng_k_epsilon.cpp).
class RngKEpsilon {
 public:
  RngKEpsilonCoefficients coefficients;
  PaddedField k, epsilon;  ///< [m^2/s^2], [m^2/s^3]
  double k_inflow = 0.0, eps_inflow = 0.0, k_floor = 0.0, eps_floor = 0.0;

  /// Sizes the fields for nx x ny x nz cells (a slab of x from i_first) and fills them with the inflow values from the
  /// inflow speed U [m/s], the turbulence intensity I and the length scale l [m]:
  /// k_in = 1.5 (I U)^2, eps_in = C_mu^(3/4) k_in^(3/2) / l, nu_t = C_mu k_in^2 / eps_in.
  void initialize(int nx, int ny, int nz, double U, double intensity, double length_scale, int i_first = 0);
  /// k and eps uniform (FlowSolver::set_turbulence), nu_t their equilibrium value.
  void set_uniform(double k_value, double eps_value);
  /// One flow step of k and epsilon (backward Euler, implicit sinks, ADI diffusion), then nu_t.
  void correct(FlowSolver::State& flow);
  /// The eddy viscosity [m^2/s] at cell centres (0 inside bodies).
  const PaddedField& nu_t() const { return nu_t_; }
  PaddedField& nu_t() { return nu_t_; }

 private:
  PaddedField nu_t_;
  PaddedField k_new_, eps_new_, scale_k_, scale_eps_, diff_k_, diff_e_;  // work fields
  std::vector<double> wall_nu_;  // per cell: wall-function viscosity (0: not a wall cell)
  std::vector<double> strain_;   // per cell: S = sqrt(2 S_ij S_ij) [1/s]
};

struct FlowSolver::State {
  Grid grid;
  FlowOptions options;
  std::array<BoundaryKind, 4> bc{};
  std::array<BoundaryKind, 2> bc_z{};  ///< z-min, z-max (3D)
  bool periodic_x = false, periodic_y = false, periodic_z = false;
  int nx = 0, ny = 0, nz = 1;
  bool three_d = false;  ///< nz > 1: the z terms and the w lattice are on
  // Across ranks (FlowOptions::communicator of more than one rank) this rank holds a slab of x:
  // every index stays global, the fields hold the slab and its ghosts, and the values beyond the
  // slab's cut sides come from the neighbours (exchange_x). On one process the slab is all of x.
  Communicator* comm = nullptr;  ///< null on one process
  int rank = 0, ranks = 1;
  int cb = 0, ce = 0;            ///< the cells of x held, [cb, ce)
  int fb = 0, fe = 0;            ///< the x-faces owned, [fb, fe): the cells' west faces, and face nx on the last rank
  int nxl = 0;                   ///< ce - cb
  bool x_min_here = true, x_max_here = true;  ///< the slab holds the x-min (x-max) side of the domain
  /// Across ranks: the field's values beyond the slab's cut sides from the neighbours (kGhost
  /// columns of cells, or of x-faces and the east face itself, which the east neighbour owns),
  /// on every row of the field, ghost rows included. Nothing on one process.
  void exchange_x(PaddedField& f, bool x_faces) const;
  mutable std::vector<double> halo_send, halo_receive;
  std::vector<double> phi_left;    ///< across ranks: the pressure correction of the cells just west of the slab, per (j, k)
  std::vector<double> line_store;  ///< across ranks: the x lines' eliminated rows between their two passes
  PaddedAxis ax, ay, az;

  // Kinematic pressure p/rho at cell centres; face velocities at time n and n-1; explicit terms.
  PaddedField u, v, u_old, v_old, p;
  PaddedField eu, ev, eu_old, ev_old;  ///< explicit convection + diffusion at n and n-1
  PaddedField eu_pass, ev_pass;        ///< explicit terms at the predicted velocity (corrector)
  PaddedField us, vs;                  ///< predicted velocities
  PaddedField du, dv;                  ///< diffusion D u^n on the u and v lattices
  // 3D only: w on z-faces and its work fields, as for u and v (empty in 2D).
  PaddedField w, w_old, ew, ew_old, ew_pass, ws, dw;
  PaddedField nu_eff;                  ///< effective kinematic viscosity nu + nu_t at cell centres
  RngKEpsilon turbulence;              ///< k, epsilon and nu_t (FlowOptions::turbulence rng_k_epsilon)
  std::vector<double> wall_distance;   ///< per cell: distance to the nearest body surface (inf: none near)
  std::vector<Eigen::Vector2d> wall_velocity;  ///< per cell: that body's velocity there
  std::vector<Eigen::Vector2d> wall_normal;    ///< per cell: outward unit normal of that surface
  std::vector<double> wall_normal_z;           ///< 3D: its z component (the ground's is 1)
  std::vector<double> wall_velocity_z;         ///< 3D: the z component of wall_velocity (0 on the ground)
  std::vector<double> scratch;         ///< per-thread line-solver work space
  std::vector<double> batch_scratch;   ///< per-thread work space of kLineBatch lines solved together (line_solver.hpp)
  std::vector<double> row_scratch;     ///< per-thread rows of face fluxes (kRowScratch rows of line_length)
  static constexpr int kRowScratch = 4;
  int line_length = 0;
  /// Row r (< kRowScratch) of the calling thread's face fluxes (line_length values).
  double* row_buffer(int r) {
    return row_scratch.data() + (static_cast<std::size_t>(omp_get_thread_num()) * kRowScratch + static_cast<std::size_t>(r)) *
                                    static_cast<std::size_t>(line_length);
  }
  std::vector<double> rhs;             ///< pressure right-hand side / solution, one per cell
  std::vector<double> flat_u, flat_v, flat_w;  ///< unpadded copies for face_u()/face_v()/face_w()
  CholeskySolver pressure;
  SeparableSolver separable;           ///< used instead of `pressure` when use_separable
  bool use_separable = false;

  std::vector<Body> bodies;
  std::vector<Eigen::Vector2d> marker_slip;  ///< per marker: body velocity minus interpolated velocity
  double time = 0.0;
  long steps = 0;
  bool restart_history = false;  ///< the next step uses backward Euler (after a time-step change)

  // Phases.
  void build_boundaries();
  void fill_ghosts(PaddedField& uu, PaddedField& vv) const;
  /// 3D: the z ghost layers of u and v, and every ghost of w.
  void fill_ghosts_z(PaddedField& uu, PaddedField& vv, PaddedField& ww) const;
  void move_bodies();
  void place_markers(Body& b, const BodyState& pose);
  /// 3D bodies: the forced faces of the three lattices at b's current state.
  void place_surface_faces(Body& b);
  /// Multi-direct forcing at the markers of b: adds the force on the fluid to `force`, `moment`.
  void marker_forcing(Body& b, double bdt, Eigen::Vector2d& force, double& moment);
  void explicit_terms(PaddedField& uu, PaddedField& vv, PaddedField& ww, PaddedField& e_u, PaddedField& e_v, PaddedField& e_w);
  void plan_view_relaxation(const PaddedField& uu, const PaddedField& vv, PaddedField& e_u, PaddedField& e_v);
  void diffusion_terms(PaddedField& uu, PaddedField& vv, PaddedField& ww);
  void implicit_diffusion(PaddedField& delta_u, PaddedField& delta_v, PaddedField& delta_w, double b);
  void fill_viscosity_ghosts();
  void prepare_scratch();
  void turbulence_step();
  void update_wall_cells();
  void fill_scalar_ghosts(PaddedField& f, double inflow_value) const;
  void scalar_adi(PaddedField& delta, const PaddedField& diffusivity, const PaddedField& scale, double dt_, bool dirichlet_inflow);
  // The viscosity on cell edges: the mean of the four cells around each (inline: the line sweeps
  // and the explicit terms ask for it at every row).
  double viscosity_at_corner(int i, int j) const { return viscosity_xy(i, j, 0); }  ///< x-y edge (face_x i, face_y j) of plane 0
  [[gnu::always_inline]] double viscosity_xy(int i, int j, int k) const {  ///< x-y edge (face_x i, face_y j) in plane k
    return 0.25 * (nu_eff(i - 1, j - 1, k) + nu_eff(i, j - 1, k) + nu_eff(i - 1, j, k) + nu_eff(i, j, k));
  }
  [[gnu::always_inline]] double viscosity_xz(int i, int j, int k) const {  ///< x-z edge (face_x i, face_z k) in row j
    return 0.25 * (nu_eff(i - 1, j, k - 1) + nu_eff(i, j, k - 1) + nu_eff(i - 1, j, k) + nu_eff(i, j, k));
  }
  [[gnu::always_inline]] double viscosity_yz(int i, int j, int k) const {  ///< y-z edge (face_y j, face_z k) in column i
    return 0.25 * (nu_eff(i, j - 1, k - 1) + nu_eff(i, j, k - 1) + nu_eff(i, j - 1, k) + nu_eff(i, j, k));
  }
  void momentum_predictor(double beta, bool bdf2, bool corrector);
  void direct_forcing(double beta, bool record_loads);
  void assemble_pressure_operator();
  void pressure_corrector(double beta);
  void project_prediction(double beta);
  /// Solves L phi = div(us, vs) / bdt into rhs (and, with rotational_nu > 0, p -= nu div).
  void solve_projection(double bdt, double rotational_nu);
  /// to = from - bdt grad phi on the solved and outflow faces.
  void subtract_gradient(const PaddedField& from_u, const PaddedField& from_v, const PaddedField& from_w, PaddedField& to_u,
                         PaddedField& to_v, PaddedField& to_w, double bdt) const;
  StepReport check_step() const;

  // Helpers.
  /// Is x-face i solved for (not a Dirichlet boundary face)? Likewise y-face j and z-face k.
  bool u_unknown(int i) const { return periodic_x ? (i >= 0 && i < nx) : (i >= 1 && i < nx); }
  bool v_unknown(int j) const { return periodic_y ? (j >= 0 && j < ny) : (j >= 1 && j < ny); }
  bool w_unknown(int k) const { return periodic_z ? (k >= 0 && k < nz) : (k >= 1 && k < nz); }
  /// Flat index of cell (i, j, k) of the slab in the pressure unknowns.
  int cell(int i, int j, int k) const { return (k * ny + j) * nxl + i - cb; }
  // The ambient flow the inflow sides take (FlowOptions::ambient_wind), along x at the x-faces
  // and at the cell centres, ghosts included (index f + kGhost, c + kGhost), at the time of the
  // step's new level; and its source in the form the predictor adds (beta dt S). Constant (the
  // freestream, no source) without an ambient wind: the boundary values are then those numbers.
  std::vector<double> ambient_u_face, ambient_v_face, ambient_v_centre, source_u_face, source_v_centre;
  std::vector<double> source_v_centre_corrector;  ///< the v source of the corrector pass
  /// The same at the step's old level: the ghosts of the explicit terms of u^n (a wind that
  /// jumps must not show at the boundary before it does inside).
  std::vector<double> ambient_u_face_old, ambient_v_face_old, ambient_v_centre_old;
  bool ambient_source = false;  ///< the source is not zero everywhere
  bool at_old_level = false;    ///< explicit_terms on u^n: the accessors below give the old level
  void build_ambient();
  /// At the start of a step to time + dt (BDF2 or backward Euler).
  void update_ambient(bool bdf2);
  double inflow_u(int face_i) const {
    return (at_old_level ? ambient_u_face_old : ambient_u_face)[static_cast<std::size_t>(face_i + PaddedField::kGhost)];
  }
  double inflow_v_face(int face_i) const {
    return (at_old_level ? ambient_v_face_old : ambient_v_face)[static_cast<std::size_t>(face_i + PaddedField::kGhost)];
  }
  double inflow_v(int centre_i) const {
    return (at_old_level ? ambient_v_centre_old : ambient_v_centre)[static_cast<std::size_t>(centre_i + PaddedField::kGhost)];
  }
};

/// Face interpolation of the advected quantity for the convection schemes (nonuniform grids):
/// phi_f = phi_C + psi(r) (phi_D - phi_C) (x_f - x_C) / (x_D - x_C), with r the ratio of the
/// upwind to the downwind gradient. Without branches (a limiter that would divide by a zero
/// gradient is computed and not taken), so that loops over faces become vector operations.
template <ConvectionScheme S>
[[gnu::always_inline]] inline double interpolate_face(double phi_u, double phi_c, double phi_d, double x_u, double x_c, double x_d, double x_f) {
  const double w = (x_f - x_c) / (x_d - x_c);
  double psi = 1.0;
  if constexpr (S == ConvectionScheme::upwind) {
    psi = 0.0;
  } else if constexpr (S == ConvectionScheme::limited_linear || S == ConvectionScheme::van_leer) {
    const double downwind = (phi_d - phi_c) / (x_d - x_c);
    const double upwind = (phi_c - phi_u) / (x_c - x_u);
    const double r = upwind / downwind;
    // max(0, min(2 r, 1)) as std::max and std::min compare (written out: no references, so no branches).
    const double two_r = 2.0 * r;
    const double capped = 1.0 < two_r ? 1.0 : two_r;
    const double limited = S == ConvectionScheme::limited_linear ? (0.0 < capped ? capped : 0.0) : (r + std::fabs(r)) / (1.0 + std::fabs(r));
    psi = std::fabs(downwind) < 1e-300 ? 0.0 : limited;
  }
  return phi_c + psi * w * (phi_d - phi_c);
}

/// The same with the scheme chosen at run time.
inline double interpolate_face(ConvectionScheme scheme, double phi_u, double phi_c, double phi_d, double x_u, double x_c,
                               double x_d, double x_f) {
  switch (scheme) {
    case ConvectionScheme::central: return interpolate_face<ConvectionScheme::central>(phi_u, phi_c, phi_d, x_u, x_c, x_d, x_f);
    case ConvectionScheme::upwind: return interpolate_face<ConvectionScheme::upwind>(phi_u, phi_c, phi_d, x_u, x_c, x_d, x_f);
    case ConvectionScheme::limited_linear:
      return interpolate_face<ConvectionScheme::limited_linear>(phi_u, phi_c, phi_d, x_u, x_c, x_d, x_f);
    case ConvectionScheme::van_leer: return interpolate_face<ConvectionScheme::van_leer>(phi_u, phi_c, phi_d, x_u, x_c, x_d, x_f);
  }
  return phi_c;
}

/// The advected value at a face from its upwind side: the face lies between b and c of four
/// values a, b, c, d in a line (at xa .. xd), and the interpolation takes (a, b, c) when the face
/// velocity is >= 0, else (d, c, b). The side is chosen by selecting the operands, so every lane
/// of a vector runs the same operations (those of interpolate_face on the chosen side).
template <ConvectionScheme S>
[[gnu::always_inline]] inline double upwind_face(double velocity, double a, double b, double c, double d, double xa, double xb, double xc, double xd,
                                                 double x_f) {
  const bool forward = velocity >= 0.0;
  return interpolate_face<S>(forward ? a : d, forward ? b : c, forward ? c : b, forward ? xa : xd, forward ? xb : xc, forward ? xc : xb, x_f);
}

}  // namespace overtake::cfd
