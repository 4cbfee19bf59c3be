// FlowSolver: set-up and the time loop. One step, in the order of the algorithm:
//   move_bodies -> momentum predictor -> direct forcing -> momentum corrector -> direct forcing
//   (loads) -> pressure corrector -> checks
#include "overtake/cfd/flow_solver.hpp"

#include <omp.h>

#include <cmath>
#include <sstream>

#include "flow_state.hpp"
#include "overtake/base/error.hpp"

namespace overtake::cfd {

FlowSolver::FlowSolver(Grid grid, FlowOptions options) : s_(std::make_unique<State>()) {
  OVERTAKE_CHECK(options.dt > 0.0 && options.viscosity >= 0.0 && options.density > 0.0, "bad flow options");
  State& s = *s_;
  s.grid = std::move(grid);
  s.options = options;
  s.nx = static_cast<int>(s.grid.nx());
  s.ny = static_cast<int>(s.grid.ny());
  s.nz = static_cast<int>(s.grid.nz());
  s.three_d = s.nz > 1;
  OVERTAKE_CHECK(s.nx >= 4 && s.ny >= 4, "the grid needs at least 4 x 4 cells");
  if (s.three_d) {
    // The 3D path so far: laminar, bodies forced with the solid fraction.
    if (s.nz < 4) throw std::invalid_argument("a 3D grid needs at least 4 cells in z (nz = 1 is the 2D plan view)");
    if (options.interface_kernel != InterfaceKernel::linear && options.interface_kernel != InterfaceKernel::smooth)
      throw std::invalid_argument("3D bodies are forced with the solid fraction (interface kernel linear or smooth) so far");
  }
  if (!(options.plan_view_relaxation >= 0.0 && options.plan_view_relaxation <= 1000.0))
    throw std::invalid_argument("plan-view relaxation rate " + std::to_string(options.plan_view_relaxation) + " 1/s: expected 0 to 1000");
  if (options.plan_view_relaxation > 0.0 && (s.three_d || options.interface_kernel == InterfaceKernel::markers))
    throw std::invalid_argument("the plan-view relaxation is for 2D grids with a solid-fraction interface kernel (not 3D, not markers)");
  if (!(options.interface_width >= 0.5 && options.interface_width <= 4.0))
    throw std::invalid_argument("interface width " + std::to_string(options.interface_width) + " cells: expected 0.5 to 4");
  if (!(options.marker_retraction >= 0.0 && options.marker_retraction <= 1.0))
    throw std::invalid_argument("marker retraction " + std::to_string(options.marker_retraction) + " cells: expected 0 to 1");
  if (options.marker_passes < 1 || options.marker_passes > 10)
    throw std::invalid_argument("marker passes " + std::to_string(options.marker_passes) + ": expected 1 to 10");
  s.build_boundaries();
  s.cb = 0;
  s.ce = s.nx;
  if (options.communicator && options.communicator->size() > 1) {
    s.comm = options.communicator.get();
    s.rank = s.comm->rank();
    s.ranks = s.comm->size();
    // Each rank's slab is at least a ghost layer wider than the ghosts it lends its neighbours.
    const Slab slab = split_cells(s.nx, s.ranks, s.rank, PaddedField::kGhost + 2);
    s.cb = slab.begin;
    s.ce = slab.end;
    if (s.periodic_x) throw std::invalid_argument("across ranks, x cannot be periodic (the ranks are slabs of x)");
    if (options.interface_kernel == InterfaceKernel::markers)
      throw std::invalid_argument("across ranks, bodies are forced with the solid fraction (not markers) so far");
    if (options.pressure_solver == PressureSolver::cholmod)
      throw std::invalid_argument("across ranks, the pressure is solved by diagonalization (not cholmod)");
  }
  s.nxl = s.ce - s.cb;
  s.x_min_here = s.cb == 0;
  s.x_max_here = s.ce == s.nx;
  s.fb = s.cb;
  s.fe = s.x_max_here ? s.nx + 1 : s.ce;
  s.ax.build(s.grid.x, s.periodic_x);
  s.ay.build(s.grid.y, s.periodic_y);
  s.az.build(s.grid.z, s.periodic_z);
  s.build_ambient();
  for (PaddedField* f : {&s.u, &s.u_old, &s.us, &s.eu, &s.eu_old, &s.eu_pass, &s.du}) f->resize(s.nxl + 1, s.ny, s.nz, s.cb);
  for (PaddedField* f : {&s.v, &s.v_old, &s.vs, &s.ev, &s.ev_old, &s.ev_pass, &s.dv}) f->resize(s.nxl, s.ny + 1, s.nz, s.cb);
  if (s.three_d)
    for (PaddedField* f : {&s.w, &s.w_old, &s.ws, &s.ew, &s.ew_old, &s.ew_pass, &s.dw}) f->resize(s.nxl, s.ny, s.nz + 1, s.cb);
  s.p.resize(s.nxl, s.ny, s.nz, s.cb);
  s.nu_eff.resize(s.nxl, s.ny, s.nz, s.cb);
  std::fill(s.nu_eff.a.begin(), s.nu_eff.a.end(), options.viscosity);
  if (options.turbulence == Turbulence::rng_k_epsilon) {
    // Inflow turbulence from intensity and length scale; a body moving through still air uses
    // its own speed as the reference.
    s.turbulence.coefficients = options.k_epsilon;
    const double U = std::max(options.freestream.norm(), 1e-3);
    s.turbulence.initialize(s.nxl, s.ny, s.nz, U, options.inflow_turbulence_intensity, options.inflow_length_scale, s.cb);
    const double nut = s.turbulence.nu_t()(s.cb, 0, 0);
    std::fill(s.nu_eff.a.begin(), s.nu_eff.a.end(), options.viscosity + nut);
  }
  s.assemble_pressure_operator();
  if (options.threads > 0) omp_set_num_threads(options.threads);
  s.prepare_scratch();
}

FlowSolver::~FlowSolver() = default;
FlowSolver::FlowSolver(FlowSolver&&) noexcept = default;
FlowSolver& FlowSolver::operator=(FlowSolver&&) noexcept = default;

std::size_t FlowSolver::add_body(Outline outline, const BodyState& state) {
  State& s = *s_;
  if (s.three_d) throw std::invalid_argument("a 3D grid takes a body as a closed surface (add_body(Surface, ...)), not an outline");
  Body b;
  b.outline = std::move(outline);
  b.state = state;
  // Signed-distance raster at a quarter of the finest cell, covering the outline plus a margin.
  const double h = 0.25 * std::min(s.grid.x.min_size(), s.grid.y.min_size());
  const double margin = 4.0 * std::max(s.grid.x.min_size(), s.grid.y.min_size());
  b.raster_h = h;
  b.raster_x0 = b.outline.lower().x() - margin;
  b.raster_y0 = b.outline.lower().y() - margin;
  b.raster_nx = static_cast<int>(std::ceil((b.outline.upper().x() - b.outline.lower().x() + 2 * margin) / h)) + 2;
  b.raster_ny = static_cast<int>(std::ceil((b.outline.upper().y() - b.outline.lower().y() + 2 * margin) / h)) + 2;
  b.raster.resize(static_cast<std::size_t>(b.raster_nx) * static_cast<std::size_t>(b.raster_ny));
#pragma omp parallel for schedule(static)
  for (int j = 0; j < b.raster_ny; ++j)
    for (int i = 0; i < b.raster_nx; ++i)
      b.raster[static_cast<std::size_t>(j * b.raster_nx + i)] =
          b.outline.signed_distance(Eigen::Vector2d(b.raster_x0 + i * h, b.raster_y0 + j * h));
  if (s.options.interface_kernel == InterfaceKernel::markers)
    lay_out_markers(b, std::sqrt(s.grid.x.min_size() * s.grid.y.min_size()), s.options.marker_retraction);
  s.bodies.push_back(std::move(b));
  return s.bodies.size() - 1;
}

std::size_t FlowSolver::add_body(const Surface& surface, const BodyState& state) {
  State& s = *s_;
  if (!s.three_d) throw std::invalid_argument("a surface is a 3D body: a 2D grid takes its plan-view outline (Surface::slice)");
  Body b;
  b.state = state;
  // Raster at half the finest cell; the band covers the solid fraction's reach on the cells
  // around the body's box at its first pose, with one cell to spare.
  const double h = 0.5 * std::min({s.grid.x.min_size(), s.grid.y.min_size(), s.grid.z.min_size()});
  const double reach = std::max(std::hypot(surface.lower().x(), surface.lower().y()), std::hypot(surface.upper().x(), surface.upper().y()));
  double largest = 0.0;
  for (double x : {state.position.x() - reach, state.position.x() + reach})
    largest = std::max(largest, s.grid.x.size(s.grid.x.locate(x)));
  for (double y : {state.position.y() - reach, state.position.y() + reach})
    largest = std::max(largest, s.grid.y.size(s.grid.y.locate(y)));
  for (double z : {surface.lower().z(), surface.upper().z()}) largest = std::max(largest, s.grid.z.size(s.grid.z.locate(z)));
  build_surface_raster(b, surface, h, (0.5 * s.options.interface_width + 1.0) * largest);
  s.bodies.push_back(std::move(b));
  return s.bodies.size() - 1;
}

void FlowSolver::set_body_state(std::size_t body, const BodyState& state) {
  if (!s_->three_d && (state.heave != 0.0 || state.roll != 0.0 || state.pitch != 0.0 || state.heave_rate != 0.0 ||
                       state.angular_velocity_xy != Eigen::Vector2d::Zero()))
    throw std::invalid_argument("a body on a 2D grid moves in its plane only: heave, roll and pitch need a 3D grid");
  s_->bodies.at(body).state = state;
}
const BodyState& FlowSolver::body_state(std::size_t body) const { return s_->bodies.at(body).state; }
std::size_t FlowSolver::bodies() const { return s_->bodies.size(); }
const BodyLoads& FlowSolver::loads(std::size_t body) const { return s_->bodies.at(body).loads; }
double FlowSolver::time() const { return s_->time; }
long FlowSolver::steps() const { return s_->steps; }
const Grid& FlowSolver::grid() const { return s_->grid; }
const FlowOptions& FlowSolver::options() const { return s_->options; }
std::array<BoundaryKind, 4> FlowSolver::boundaries() const { return s_->bc; }
Slab FlowSolver::x_slab() const { return {s_->cb, s_->ce}; }
double FlowSolver::factorization_seconds() const { return s_->pressure.factor_seconds + s_->separable.factor_seconds; }
double FlowSolver::pressure_solve_seconds() const { return s_->pressure.solve_seconds + s_->separable.solve_seconds; }

void FlowSolver::initialize_uniform(const Eigen::Vector2d& velocity) {
  if (grid().is_2d()) initialize([&](const Eigen::Vector2d&) { return velocity; });
  else initialize_3d([&](const Eigen::Vector3d&) { return Eigen::Vector3d(velocity.x(), velocity.y(), 0.0); });
}

void FlowSolver::initialize_ambient() {
  const State& s = *s_;
  if (!s.options.ambient_wind) {
    initialize_uniform(s.options.freestream);
    return;
  }
  const double t = s.time, Uf = s.options.ambient_frame_speed;
  const auto& wind = s.options.ambient_wind;
  if (grid().is_2d()) {
    initialize([&](const Eigen::Vector2d& x) { return Eigen::Vector2d(wind(x.x() + Uf * t, t) - Eigen::Vector2d(Uf, 0.0)); });
  } else {
    initialize_3d([&](const Eigen::Vector3d& x) {
      const Eigen::Vector2d a = wind(x.x() + Uf * t, t) - Eigen::Vector2d(Uf, 0.0);
      return Eigen::Vector3d(a.x(), a.y(), 0.0);
    });
  }
}

void FlowSolver::set_velocity_from(const std::vector<double>& uf, const std::vector<double>& vf, const std::vector<double>& wf) {
  State& s = *s_;
  OVERTAKE_CHECK(uf.size() == static_cast<std::size_t>((s.nx + 1) * s.ny * s.nz) && vf.size() == static_cast<std::size_t>(s.nx * (s.ny + 1) * s.nz) &&
                     wf.size() == (s.three_d ? static_cast<std::size_t>(s.nx * s.ny * (s.nz + 1)) : 0),
                 "face velocity arrays of the wrong size");
  // The whole grid's faces given; the slab takes its own and its neighbours' next to it.
  constexpr int G = PaddedField::kGhost;
  const int i0 = std::max(0, s.cb - G), i1 = std::min(s.nx, s.ce + G);
  for (int k = 0; k < s.nz; ++k)
    for (int j = 0; j < s.ny; ++j)
      for (int i = i0; i <= i1; ++i) s.u(i, j, k) = uf[static_cast<std::size_t>((k * s.ny + j) * (s.nx + 1) + i)];
  for (int k = 0; k < s.nz; ++k)
    for (int j = 0; j <= s.ny; ++j)
      for (int i = i0; i < i1; ++i) s.v(i, j, k) = vf[static_cast<std::size_t>((k * (s.ny + 1) + j) * s.nx + i)];
  if (s.three_d)
    for (int k = 0; k <= s.nz; ++k)
      for (int j = 0; j < s.ny; ++j)
        for (int i = i0; i < i1; ++i) s.w(i, j, k) = wf[static_cast<std::size_t>((k * s.ny + j) * s.nx + i)];
  s.u_old = s.u;
  s.v_old = s.v;
  s.w_old = s.w;
  std::fill(s.p.a.begin(), s.p.a.end(), 0.0);
  s.time = 0.0;
  s.steps = 0;
}

StepReport FlowSolver::State::check_step() const {
  StepReport r;
  double courant = 0.0, divergence = 0.0;
  bool finite = true;
  const double dt = options.dt;
  // Maxima in any order are the same number: the threads share the rows.
#pragma omp parallel for collapse(2) schedule(static) reduction(max : courant, divergence) reduction(&& : finite)
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = cb; i < ce; ++i) {
        const double uc = 0.5 * (u(i, j, k) + u(i + 1, j, k)), vc = 0.5 * (v(i, j, k) + v(i, j + 1, k));
        if (!std::isfinite(uc) || !std::isfinite(vc) || !std::isfinite(p(i, j, k))) finite = false;
        double rate = std::fabs(uc) / ax.size(i) + std::fabs(vc) / ay.size(j);
        double div = (u(i + 1, j, k) - u(i, j, k)) / ax.size(i) + (v(i, j + 1, k) - v(i, j, k)) / ay.size(j);
        if (three_d) {
          const double wc = 0.5 * (w(i, j, k) + w(i, j, k + 1));
          if (!std::isfinite(wc)) finite = false;
          rate += std::fabs(wc) / az.size(k);
          div += (w(i, j, k + 1) - w(i, j, k)) / az.size(k);
        }
        courant = std::max(courant, rate * dt);
        divergence = std::max(divergence, std::fabs(div));
      }
  if (comm != nullptr) {  // the maxima over the ranks (and whether any rank's flow is not finite)
    double m[3] = {courant, divergence, finite ? 0.0 : 1.0};
    comm->max(m, 3);
    courant = m[0];
    divergence = m[1];
    finite = m[2] == 0.0;
  }
  r.max_courant = courant;
  r.max_divergence = divergence;
  if (!finite) throw DivergenceError("the flow solution is no longer finite (NaN or infinity) at t = " + std::to_string(time));
  if (courant > options.max_courant) {
    std::ostringstream m;
    m << "Courant number " << courant << " exceeds the limit " << options.max_courant << " at t = " << time
      << " s: reduce the time step or refine less";
    throw DivergenceError(m.str());
  }
  return r;
}

void FlowSolver::set_time_step(double dt) {
  OVERTAKE_CHECK(dt > 0.0, "the time step must be positive");
  if (dt == s_->options.dt) return;
  s_->options.dt = dt;
  s_->restart_history = true;
}

StepReport FlowSolver::step() {
  State& s = *s_;
  const bool bdf2 = s.options.second_order_time && s.steps > 0 && !s.restart_history;
  s.restart_history = false;
  const double beta = bdf2 ? 2.0 / 3.0 : 1.0;
  s.update_ambient(bdf2);
  s.move_bodies();
  s.momentum_predictor(beta, bdf2, /*corrector=*/false);
  s.direct_forcing(beta, /*record_loads=*/false);
  if (s.options.project_predictor) s.project_prediction(beta);
  s.momentum_predictor(beta, bdf2, /*corrector=*/true);
  s.direct_forcing(beta, /*record_loads=*/true);
  s.pressure_corrector(beta);
  if (s.options.turbulence == Turbulence::rng_k_epsilon) s.turbulence_step();
  s.time += s.options.dt;
  ++s.steps;
  // Across ranks: the slab's ghosts as they are now (the east face, which the east neighbour
  // corrected; v, w and p beside the slab), for what is read of the step's result.
  s.exchange_x(s.u, true);
  s.exchange_x(s.v, false);
  if (s.three_d) s.exchange_x(s.w, false);
  s.exchange_x(s.p, false);
  StepReport r = s.check_step();
  r.step = s.steps;
  r.time = s.time;
  return r;
}

namespace {

// The samplers' interpolation at a point (the rank must hold the point's cell and its neighbours).
Eigen::Vector2d velocity_2d(const FlowSolver::State& s, const Eigen::Vector2d& x);
double pressure_2d(const FlowSolver::State& s, const Eigen::Vector2d& x);
double pressure_3d(const FlowSolver::State& s, const Eigen::Vector3d& x);
Eigen::Vector3d velocity_3d(const FlowSolver::State& s, const Eigen::Vector3d& x);

// The cell of x along x (clamped to the grid) as the samplers find it: the rank whose slab holds it answers.
int sampled_cell(const FlowSolver::State& s, double x) {
  int i = 0;
  while (i < s.nx - 1 && s.ax.face(i + 1) < x) ++i;
  return i;
}

}  // namespace

Eigen::Vector2d FlowSolver::velocity_at(const Eigen::Vector2d& x) const {
  const State& s = *s_;
  OVERTAKE_CHECK(s.ranks == 1, "the flow is sampled at a point on one process (across ranks: sample)");
  OVERTAKE_CHECK(!s.three_d, "velocity_at(x, y) samples a 2D grid");
  return velocity_2d(s, x);
}

double FlowSolver::pressure_at(const Eigen::Vector2d& x) const {
  const State& s = *s_;
  OVERTAKE_CHECK(s.ranks == 1, "the flow is sampled at a point on one process (across ranks: sample)");
  OVERTAKE_CHECK(!s.three_d, "pressure_at(x, y) samples a 2D grid");
  return pressure_2d(s, x);
}

double FlowSolver::pressure_at(const Eigen::Vector3d& x) const {
  const State& s = *s_;
  OVERTAKE_CHECK(s.ranks == 1, "the flow is sampled at a point on one process (across ranks: sample)");
  OVERTAKE_CHECK(s.three_d, "pressure_at(x, y, z) samples a 3D grid");
  return pressure_3d(s, x);
}

Eigen::Vector3d FlowSolver::velocity_at(const Eigen::Vector3d& x) const {
  const State& s = *s_;
  OVERTAKE_CHECK(s.ranks == 1, "the flow is sampled at a point on one process (across ranks: sample)");
  OVERTAKE_CHECK(s.three_d, "velocity_at(x, y, z) samples a 3D grid");
  return velocity_3d(s, x);
}

namespace {

// Each rank's answers to the points in its slab, gathered; every rank takes each point's value
// from the rank that holds it (`per` values a point, in point order within each rank).
template <class Point, class Answer>
std::vector<double> answered(const FlowSolver::State& s, const std::vector<Point>& points, int per, Answer answer) {
  std::vector<double> mine;
  std::vector<int> owner(points.size());
  for (std::size_t q = 0; q < points.size(); ++q) {
    const int i = sampled_cell(s, points[q].x());
    owner[q] = s.comm == nullptr ? 0 : owner_of(i, s.nx, s.ranks);
    if (owner[q] == s.rank) answer(points[q], mine);
  }
  if (s.comm == nullptr) return mine;
  const std::vector<double> all = s.comm->gather(mine);
  // Where each rank's answers start in `all`.
  std::vector<std::size_t> start(static_cast<std::size_t>(s.ranks) + 1, 0);
  for (int o : owner) start[static_cast<std::size_t>(o) + 1] += static_cast<std::size_t>(per);
  for (int r = 0; r < s.ranks; ++r) start[static_cast<std::size_t>(r) + 1] += start[static_cast<std::size_t>(r)];
  std::vector<double> out(points.size() * static_cast<std::size_t>(per));
  for (std::size_t q = 0; q < points.size(); ++q) {
    std::size_t& from = start[static_cast<std::size_t>(owner[q])];
    for (int c = 0; c < per; ++c) out[q * static_cast<std::size_t>(per) + static_cast<std::size_t>(c)] = all[from++];
  }
  return out;
}

}  // namespace

void FlowSolver::sample(const std::vector<Eigen::Vector2d>& points, std::vector<Eigen::Vector2d>& velocity, std::vector<double>& pressure) const {
  const State& s = *s_;
  OVERTAKE_CHECK(!s.three_d, "sample(2D points) samples a 2D grid");
  const std::vector<double> v = answered(s, points, 3, [&](const Eigen::Vector2d& x, std::vector<double>& out) {
    const Eigen::Vector2d u = velocity_2d(s, x);
    out.insert(out.end(), {u.x(), u.y(), pressure_2d(s, x)});
  });
  velocity.resize(points.size());
  pressure.resize(points.size());
  for (std::size_t q = 0; q < points.size(); ++q) {
    velocity[q] = Eigen::Vector2d(v[3 * q], v[3 * q + 1]);
    pressure[q] = v[3 * q + 2];
  }
}

void FlowSolver::sample(const std::vector<Eigen::Vector3d>& points, std::vector<Eigen::Vector3d>& velocity, std::vector<double>& pressure) const {
  const State& s = *s_;
  OVERTAKE_CHECK(s.three_d, "sample(3D points) samples a 3D grid");
  const std::vector<double> v = answered(s, points, 4, [&](const Eigen::Vector3d& x, std::vector<double>& out) {
    const Eigen::Vector3d u = velocity_3d(s, x);
    out.insert(out.end(), {u.x(), u.y(), u.z(), pressure_3d(s, x)});
  });
  velocity.resize(points.size());
  pressure.resize(points.size());
  for (std::size_t q = 0; q < points.size(); ++q) {
    velocity[q] = Eigen::Vector3d(v[4 * q], v[4 * q + 1], v[4 * q + 2]);
    pressure[q] = v[4 * q + 3];
  }
}

namespace {

Eigen::Vector2d velocity_2d(const FlowSolver::State& s, const Eigen::Vector2d& x) {
  // u lives at (face_i, centre_j), v at (centre_i, face_j): bilinear in each lattice.
  auto bilinear = [](const PaddedField& f, const PaddedAxis& axi, bool faces_i, const PaddedAxis& axj, bool faces_j, int ni,
                     int nj, double px, double py) {
    auto coord_i = [&](int k) { return faces_i ? axi.face(k) : axi.centre(k); };
    auto coord_j = [&](int k) { return faces_j ? axj.face(k) : axj.centre(k); };
    int i = 0;
    while (i < ni - 2 && coord_i(i + 1) < px) ++i;
    int j = 0;
    while (j < nj - 2 && coord_j(j + 1) < py) ++j;
    const double tx = std::clamp((px - coord_i(i)) / (coord_i(i + 1) - coord_i(i)), 0.0, 1.0);
    const double ty = std::clamp((py - coord_j(j)) / (coord_j(j + 1) - coord_j(j)), 0.0, 1.0);
    return (1 - tx) * (1 - ty) * f(i, j) + tx * (1 - ty) * f(i + 1, j) + (1 - tx) * ty * f(i, j + 1) + tx * ty * f(i + 1, j + 1);
  };
  return Eigen::Vector2d(bilinear(s.u, s.ax, true, s.ay, false, s.nx + 1, s.ny, x.x(), x.y()),
                         bilinear(s.v, s.ax, false, s.ay, true, s.nx, s.ny + 1, x.x(), x.y()));
}

double pressure_2d(const FlowSolver::State& s, const Eigen::Vector2d& x) {
  int i = 0;
  while (i < s.nx - 2 && s.ax.centre(i + 1) < x.x()) ++i;
  int j = 0;
  while (j < s.ny - 2 && s.ay.centre(j + 1) < x.y()) ++j;
  const double tx = std::clamp((x.x() - s.ax.centre(i)) / (s.ax.centre(i + 1) - s.ax.centre(i)), 0.0, 1.0);
  const double ty = std::clamp((x.y() - s.ay.centre(j)) / (s.ay.centre(j + 1) - s.ay.centre(j)), 0.0, 1.0);
  const double kin = (1 - tx) * (1 - ty) * s.p(i, j) + tx * (1 - ty) * s.p(i + 1, j) + (1 - tx) * ty * s.p(i, j + 1) +
                     tx * ty * s.p(i + 1, j + 1);
  return s.options.density * kin;
}

double pressure_3d(const FlowSolver::State& s, const Eigen::Vector3d& x) {
  auto cell_below = [](const PaddedAxis& a, int n, double c) {
    int i = 0;
    while (i < n - 2 && a.centre(i + 1) < c) ++i;
    return std::pair{i, std::clamp((c - a.centre(i)) / (a.centre(i + 1) - a.centre(i)), 0.0, 1.0)};
  };
  const auto [i, tx] = cell_below(s.ax, s.nx, x.x());
  const auto [j, ty] = cell_below(s.ay, s.ny, x.y());
  const auto [k, tz] = cell_below(s.az, s.nz, x.z());
  double kin = 0.0;
  for (int c = 0; c < 8; ++c) {
    const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
    kin += (di ? tx : 1 - tx) * (dj ? ty : 1 - ty) * (dk ? tz : 1 - tz) * s.p(i + di, j + dj, k + dk);
  }
  return s.options.density * kin;
}

Eigen::Vector3d velocity_3d(const FlowSolver::State& s, const Eigen::Vector3d& x) {
  // u lives at (face_i, centre_j, centre_k), v at (centre_i, face_j, centre_k), w at (centre_i,
  // centre_j, face_k): trilinear in each lattice.
  auto below = [](const PaddedAxis& a, bool faces, int n, double c) {
    auto at = [&](int k) { return faces ? a.face(k) : a.centre(k); };
    int i = 0;
    while (i < n - 2 && at(i + 1) < c) ++i;
    return std::pair{i, std::clamp((c - at(i)) / (at(i + 1) - at(i)), 0.0, 1.0)};
  };
  auto trilinear = [&](const PaddedField& f, bool fx, bool fy, bool fz) {
    const auto [i, tx] = below(s.ax, fx, s.nx + (fx ? 1 : 0), x.x());
    const auto [j, ty] = below(s.ay, fy, s.ny + (fy ? 1 : 0), x.y());
    const auto [k, tz] = below(s.az, fz, s.nz + (fz ? 1 : 0), x.z());
    double value = 0.0;
    for (int c = 0; c < 8; ++c) {
      const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
      value += (di ? tx : 1 - tx) * (dj ? ty : 1 - ty) * (dk ? tz : 1 - tz) * f(i + di, j + dj, k + dk);
    }
    return value;
  };
  return Eigen::Vector3d(trilinear(s.u, true, false, false), trilinear(s.v, false, true, false), trilinear(s.w, false, false, true));
}

}  // namespace

bool FlowSolver::inside_body(const Eigen::Vector3d& x) const {
  for (const Body& b : s_->bodies) {
    if (!b.surface_body) continue;
    const RigidMotion m(b.state);
    const Eigen::Vector3d r = x - m.origin;
    if (r.norm() > b.radius) continue;
    if (b.signed_distance_3d(m.to_body(r), 0.0) < 0.0) return true;
  }
  return false;
}

bool FlowSolver::inside_body(const Eigen::Vector2d& x) const {
  for (const Body& b : s_->bodies) {
    const Eigen::Vector2d r = x - b.state.position;
    if (r.norm() > b.outline.radius()) continue;
    const double c = std::cos(b.state.yaw), sn = std::sin(b.state.yaw);
    if (b.signed_distance(Eigen::Vector2d(c * r.x() + sn * r.y(), -sn * r.x() + c * r.y()), 0.0) < 0.0) return true;
  }
  return false;
}

void FlowSolver::cell_w(std::vector<double>& wc) const {
  const State& s = *s_;
  wc.assign(static_cast<std::size_t>(s.nxl * s.ny * s.nz), 0.0);
  if (!s.three_d) return;
  for (int k = 0; k < s.nz; ++k)
    for (int j = 0; j < s.ny; ++j)
      for (int i = s.cb; i < s.ce; ++i) wc[static_cast<std::size_t>(s.cell(i, j, k))] = 0.5 * (s.w(i, j, k) + s.w(i, j, k + 1));
}

void FlowSolver::cell_fields(std::vector<double>& uc, std::vector<double>& vc, std::vector<double>& pc,
                             std::vector<double>& solid) const {
  const State& s = *s_;
  const auto n = static_cast<std::size_t>(s.nxl * s.ny * s.nz);
  uc.assign(n, 0.0);
  vc.assign(n, 0.0);
  pc.assign(n, 0.0);
  solid.assign(n, 0.0);
  for (int k = 0; k < s.nz; ++k)
    for (int j = 0; j < s.ny; ++j)
      for (int i = s.cb; i < s.ce; ++i) {
        const auto c = static_cast<std::size_t>(s.cell(i, j, k));
        uc[c] = 0.5 * (s.u(i, j, k) + s.u(i + 1, j, k));
        vc[c] = 0.5 * (s.v(i, j, k) + s.v(i, j + 1, k));
        pc[c] = s.options.density * s.p(i, j, k);
      }
  for (const Body& b : s.bodies) {
    const double c = std::cos(b.state.yaw), sn = std::sin(b.state.yaw);
    if (b.surface_body) {
      const RigidMotion m(b.state);
      for (int k = 0; k < s.nz; ++k)
        for (int j = 0; j < s.ny; ++j)
          for (int i = s.cb; i < s.ce; ++i) {
            const Eigen::Vector3d local = m.to_body(Eigen::Vector3d(s.ax.centre(i), s.ay.centre(j), s.az.centre(k)) - m.origin);
            const double delta = std::cbrt(s.ax.size(i) * s.ay.size(j) * s.az.size(k));
            const double alpha = std::clamp(0.5 - b.signed_distance_3d(local, 0.5 * delta) / delta, 0.0, 1.0);
            auto& a = solid[static_cast<std::size_t>(s.cell(i, j, k))];
            a = std::max(a, alpha);
          }
      continue;
    }
    for (int j = 0; j < s.ny; ++j)
      for (int i = s.cb; i < s.ce; ++i) {
        const Eigen::Vector2d r = Eigen::Vector2d(s.ax.centre(i), s.ay.centre(j)) - b.state.position;
        if (r.norm() > b.outline.radius() + 2 * std::max(s.ax.size(i), s.ay.size(j))) continue;
        const Eigen::Vector2d local(c * r.x() + sn * r.y(), -sn * r.x() + c * r.y());
        const double delta = std::sqrt(s.ax.size(i) * s.ay.size(j));
        const double d = b.signed_distance(local, 0.5 * delta);
        const double alpha = std::clamp(0.5 - d / delta, 0.0, 1.0);
        auto& a = solid[static_cast<std::size_t>(s.cell(i, j, 0))];
        a = std::max(a, alpha);
      }
  }
}

void FlowSolver::turbulence_fields(std::vector<double>& kf, std::vector<double>& ef, std::vector<double>& nf) const {
  const State& s = *s_;
  const auto n = static_cast<std::size_t>(s.nxl * s.ny * s.nz);  // zeros on laminar runs
  kf.assign(n, 0.0);
  ef.assign(n, 0.0);
  nf.assign(n, 0.0);
  if (s.options.turbulence != Turbulence::rng_k_epsilon) return;
  for (int k = 0; k < s.nz; ++k)
    for (int j = 0; j < s.ny; ++j)
      for (int i = s.cb; i < s.ce; ++i) {
        const auto idx = static_cast<std::size_t>(s.cell(i, j, k));
        kf[idx] = s.turbulence.k(i, j, k);
        ef[idx] = s.turbulence.epsilon(i, j, k);
        nf[idx] = s.turbulence.nu_t()(i, j, k);
      }
}

void FlowSolver::set_turbulence(double kv, double ev) {
  State& s = *s_;
  OVERTAKE_CHECK(s.options.turbulence == Turbulence::rng_k_epsilon, "set_turbulence needs the k-epsilon model");
  s.turbulence.set_uniform(kv, ev);
  const double nut = s.turbulence.nu_t()(s.cb, 0, 0);
  std::fill(s.nu_eff.a.begin(), s.nu_eff.a.end(), s.options.viscosity + nut);
}

const std::vector<double>& FlowSolver::face_u() const {
  State& s = *s_;
  s.flat_u.resize(static_cast<std::size_t>((s.nxl + 1) * s.ny * s.nz));
  for (int k = 0; k < s.nz; ++k)
    for (int j = 0; j < s.ny; ++j)
      for (int i = s.cb; i <= s.ce; ++i) s.flat_u[static_cast<std::size_t>((k * s.ny + j) * (s.nxl + 1) + i - s.cb)] = s.u(i, j, k);
  return s.flat_u;
}

const std::vector<double>& FlowSolver::face_v() const {
  State& s = *s_;
  s.flat_v.resize(static_cast<std::size_t>(s.nxl * (s.ny + 1) * s.nz));
  for (int k = 0; k < s.nz; ++k)
    for (int j = 0; j <= s.ny; ++j)
      for (int i = s.cb; i < s.ce; ++i) s.flat_v[static_cast<std::size_t>((k * (s.ny + 1) + j) * s.nxl + i - s.cb)] = s.v(i, j, k);
  return s.flat_v;
}

const std::vector<double>& FlowSolver::face_w() const {
  State& s = *s_;
  s.flat_w.resize(s.three_d ? static_cast<std::size_t>(s.nxl * s.ny * (s.nz + 1)) : 0);
  if (!s.three_d) return s.flat_w;
  for (int k = 0; k <= s.nz; ++k)
    for (int j = 0; j < s.ny; ++j)
      for (int i = s.cb; i < s.ce; ++i) s.flat_w[static_cast<std::size_t>((k * s.ny + j) * s.nxl + i - s.cb)] = s.w(i, j, k);
  return s.flat_w;
}

}  // namespace overtake::cfd
