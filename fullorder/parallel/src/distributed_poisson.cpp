#include "overtake/parallel/distributed_poisson.hpp"

#include <petscdmda.h>
#include <petscksp.h>

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

namespace overtake::parallel {

namespace {

// A PETSc call that failed: its name and PETSc's text for the code (the error handler returns,
// never aborts: Session pushes PetscReturnErrorHandler).
void check(PetscErrorCode code, const char* call) {
  if (code == 0) return;
  const char* text = nullptr;
  PetscErrorMessage(code, &text, nullptr);
  throw std::runtime_error(std::string("PETSc: ") + call + " failed: " + (text ? text : "error " + std::to_string(code)));
}
#define OVERTAKE_PETSC(call) check((call), #call)

// One axis with a ghost cell on each side, as the one-process solver pads it (boundary_conditions.cpp):
// periodic: the other end's cells; otherwise mirrored.
struct Padded {
  std::vector<double> faces;  // f + 1 for f in [-1, n + 1]
  int n = 0;
  Padded(const cfd::Axis& a, bool periodic) : n(static_cast<int>(a.cells())) {
    faces.assign(static_cast<std::size_t>(n + 3), 0.0);
    for (int f = 0; f <= n; ++f) faces[static_cast<std::size_t>(f + 1)] = a.face(static_cast<std::size_t>(f));
    const double length = a.max() - a.min();
    faces[0] = periodic ? a.face(static_cast<std::size_t>(n - 1)) - length : 2.0 * a.face(0) - a.face(1);
    faces[static_cast<std::size_t>(n + 2)] = periodic ? a.face(1) + length : 2.0 * a.face(static_cast<std::size_t>(n)) - a.face(static_cast<std::size_t>(n - 1));
  }
  double face(int f) const { return faces[static_cast<std::size_t>(f + 1)]; }
  double centre(int c) const { return 0.5 * (face(c) + face(c + 1)); }
  double size(int c) const { return face(c + 1) - face(c); }
};

}  // namespace

Session::Session(int& argc, char**& argv) {
  PetscBool up = PETSC_FALSE;
  PetscInitialized(&up);
  owner_ = !up;
  if (owner_) OVERTAKE_PETSC(PetscInitialize(&argc, &argv, nullptr, nullptr));
  PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
}

Session::~Session() {
  PetscPopErrorHandler();
  if (owner_) PetscFinalize();  // only what this session started
}

int Session::rank() const {
  int r = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &r);
  return r;
}

int Session::size() const {
  int s = 1;
  MPI_Comm_size(PETSC_COMM_WORLD, &s);
  return s;
}

struct DistributedPoisson::Impl {
  MPI_Comm comm = MPI_COMM_NULL;
  DM da = nullptr;
  Mat a = nullptr;
  Vec b = nullptr, x = nullptr;
  KSP ksp = nullptr;
  ~Impl() {
    if (ksp) KSPDestroy(&ksp);
    if (x) VecDestroy(&x);
    if (b) VecDestroy(&b);
    if (a) MatDestroy(&a);
    if (da) DMDestroy(&da);
  }
};

DistributedPoisson::DistributedPoisson(const cfd::Grid& grid, const PoissonSides& sides, const PoissonOptions& options, MPI_Comm communicator)
    : impl_(std::make_unique<Impl>()) {
  impl_->comm = communicator;
  MPI_Comm_size(communicator, &ranks_);
  const bool three_d = !grid.is_2d();
  const int dims = three_d ? 3 : 2;
  const std::array<int, 3> n{static_cast<int>(grid.nx()), static_cast<int>(grid.ny()), static_cast<int>(grid.nz())};
  const char* axis_name[3] = {"x", "y", "z"};
  std::array<bool, 3> periodic{};
  for (int d = 0; d < dims; ++d) {
    const bool lo = sides[2 * d] == PoissonSide::periodic, hi = sides[2 * d + 1] == PoissonSide::periodic;
    if (lo != hi) throw std::invalid_argument(std::string("a periodic side needs its opposite periodic too (axis ") + axis_name[d] + ")");
    periodic[static_cast<std::size_t>(d)] = lo;
    if (lo && n[static_cast<std::size_t>(d)] < 3)
      throw std::invalid_argument(std::string("a periodic axis needs at least 3 cells (axis ") + axis_name[d] + " has " +
                                  std::to_string(n[static_cast<std::size_t>(d)]) + ")");
  }
  if (three_d && (sides[4] == PoissonSide::zero_value || sides[5] == PoissonSide::zero_value))
    throw std::invalid_argument("the z sides take zero gradient or periodic, as the flow solver's (slip, wall or periodic)");
  // The decomposition: asked for, or PETSc's; every rank at least one cell along every axis.
  std::array<int, 3> m = options.ranks;
  if (!three_d) m[2] = 1;
  if (m[0] > 0 || m[1] > 0 || (three_d && m[2] > 0)) {
    long product = 1;
    for (int d = 0; d < dims; ++d) {
      if (m[static_cast<std::size_t>(d)] <= 0)
        throw std::invalid_argument(std::string("ranks along ") + axis_name[d] + ": give every axis's count, or none");
      product *= m[static_cast<std::size_t>(d)];
    }
    if (product != ranks_)
      throw std::invalid_argument("the ranks per axis multiply to " + std::to_string(product) + ", the run has " + std::to_string(ranks_));
  }
  for (int d = 0; d < dims; ++d)
    if (m[static_cast<std::size_t>(d)] > n[static_cast<std::size_t>(d)])
      throw std::invalid_argument(std::string("the grid has ") + std::to_string(n[static_cast<std::size_t>(d)]) + " cells along " + axis_name[d] +
                                  ", fewer than the " + std::to_string(m[static_cast<std::size_t>(d)]) + " ranks asked along it");
  long cells = 1;
  for (int d = 0; d < dims; ++d) cells *= n[static_cast<std::size_t>(d)];
  if (cells < ranks_)
    throw std::invalid_argument("the grid's " + std::to_string(cells) + " cells cannot be shared among " + std::to_string(ranks_) + " ranks");
  auto boundary = [&](int d) { return periodic[static_cast<std::size_t>(d)] ? DM_BOUNDARY_PERIODIC : DM_BOUNDARY_NONE; };
  auto pick = [&](int d) { return m[static_cast<std::size_t>(d)] > 0 ? m[static_cast<std::size_t>(d)] : PETSC_DECIDE; };
  PetscErrorCode code = three_d ? DMDACreate3d(communicator, boundary(0), boundary(1), boundary(2), DMDA_STENCIL_STAR, n[0], n[1], n[2], pick(0),
                                               pick(1), pick(2), 1, 1, nullptr, nullptr, nullptr, &impl_->da)
                                : DMDACreate2d(communicator, boundary(0), boundary(1), DMDA_STENCIL_STAR, n[0], n[1], pick(0), pick(1), 1, 1,
                                               nullptr, nullptr, &impl_->da);
  if (code == 0) code = DMSetUp(impl_->da);
  if (code != 0)
    throw std::invalid_argument("the grid (" + grid.describe() + ") cannot be split among " + std::to_string(ranks_) +
                                " ranks with at least one cell each along every axis");
  PetscInt xs = 0, ys = 0, zs = 0, xm = 0, ym = 0, zm = 0, px = 1, py = 1, pz = 1;
  OVERTAKE_PETSC(DMDAGetCorners(impl_->da, &xs, &ys, &zs, &xm, &ym, &zm));
  OVERTAKE_PETSC(DMDAGetInfo(impl_->da, nullptr, nullptr, nullptr, nullptr, &px, &py, &pz, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr));
  owned_.begin = {static_cast<int>(xs), static_cast<int>(ys), three_d ? static_cast<int>(zs) : 0};
  owned_.count = {static_cast<int>(xm), static_cast<int>(ym), three_d ? static_cast<int>(zm) : 1};
  per_axis_ = {static_cast<int>(px), static_cast<int>(py), three_d ? static_cast<int>(pz) : 1};
  // Values sent per ghost exchange: each block face with another rank beyond it.
  for (int d = 0; d < dims; ++d) {
    if (per_axis_[static_cast<std::size_t>(d)] < 2) continue;
    long face = 1;
    for (int e = 0; e < dims; ++e)
      if (e != d) face *= owned_.count[static_cast<std::size_t>(e)];
    const int lo = owned_.begin[static_cast<std::size_t>(d)], hi = lo + owned_.count[static_cast<std::size_t>(d)];
    if (lo > 0 || periodic[static_cast<std::size_t>(d)]) halo_values_ += face;
    if (hi < n[static_cast<std::size_t>(d)] || periodic[static_cast<std::size_t>(d)]) halo_values_ += face;
  }

  // The operator, row by row over the owned cells (the one-process assembly's coefficients).
  const Padded pa[3] = {Padded(grid.x, periodic[0]), Padded(grid.y, periodic[1]), Padded(grid.z, periodic[2])};
  bool any_zero_value = false;
  for (int s = 0; s < 2 * dims; ++s) any_zero_value = any_zero_value || sides[static_cast<std::size_t>(s)] == PoissonSide::zero_value;
  OVERTAKE_PETSC(DMCreateMatrix(impl_->da, &impl_->a));
  OVERTAKE_PETSC(MatSetOption(impl_->a, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE));
  for (PetscInt k = zs; k < zs + (three_d ? zm : 1); ++k)
    for (PetscInt j = ys; j < ys + ym; ++j)
      for (PetscInt i = xs; i < xs + xm; ++i) {
        const std::array<int, 3> c{static_cast<int>(i), static_cast<int>(j), static_cast<int>(k)};
        MatStencil row{};
        row.i = i;
        row.j = j;
        row.k = k;
        const bool pinned_row = !any_zero_value && i == 0 && j == 0 && k == 0;
        MatStencil cols[7];
        PetscScalar vals[7];
        int used = 1;
        double diag = 0.0;
        for (int d = 0; d < dims; ++d) {
          double area = 1.0;
          for (int e = 0; e < dims; ++e)
            if (e != d) area *= pa[e].size(c[static_cast<std::size_t>(e)]);
          for (int side = 0; side < 2; ++side) {
            std::array<int, 3> nb = c;
            nb[static_cast<std::size_t>(d)] += side == 0 ? 1 : -1;
            const int t = nb[static_cast<std::size_t>(d)];
            const int me = c[static_cast<std::size_t>(d)];
            const bool inside = t >= 0 && t < n[static_cast<std::size_t>(d)];
            if (inside || periodic[static_cast<std::size_t>(d)]) {
              const double coef = area / std::fabs(pa[d].centre(t) - pa[d].centre(me));
              diag += coef;
              const bool to_pinned = !any_zero_value && ((nb[0] + n[0]) % n[0]) == 0 && ((nb[1] + n[1]) % n[1]) == 0 &&
                                     (!three_d || ((nb[2] + n[2]) % n[2]) == 0);
              if (pinned_row || to_pinned) continue;
              cols[used] = row;
              cols[used].i = nb[0];
              cols[used].j = nb[1];
              cols[used].k = nb[2];
              vals[used] = -coef;
              ++used;
            } else if (sides[static_cast<std::size_t>(side == 0 ? 2 * d + 1 : 2 * d)] == PoissonSide::zero_value) {
              diag += area / (0.5 * pa[d].size(me));
            }
          }
        }
        cols[0] = row;
        vals[0] = pinned_row ? 1.0 : diag;
        OVERTAKE_PETSC(MatSetValuesStencil(impl_->a, 1, &row, used, cols, vals, INSERT_VALUES));
      }
  OVERTAKE_PETSC(MatAssemblyBegin(impl_->a, MAT_FINAL_ASSEMBLY));
  OVERTAKE_PETSC(MatAssemblyEnd(impl_->a, MAT_FINAL_ASSEMBLY));
  OVERTAKE_PETSC(MatSetOption(impl_->a, MAT_SYMMETRIC, PETSC_TRUE));
  OVERTAKE_PETSC(MatSetOption(impl_->a, MAT_SPD, PETSC_TRUE));
  OVERTAKE_PETSC(DMCreateGlobalVector(impl_->da, &impl_->b));
  OVERTAKE_PETSC(VecDuplicate(impl_->b, &impl_->x));

  // Conjugate gradients on the true residual; the preconditioner asked for. The options prefix
  // lets an expert override any of it on the command line (-overtake_pressure_ksp_monitor, ...).
  OVERTAKE_PETSC(KSPCreate(communicator, &impl_->ksp));
  OVERTAKE_PETSC(KSPSetOptionsPrefix(impl_->ksp, "overtake_pressure_"));
  OVERTAKE_PETSC(KSPSetOperators(impl_->ksp, impl_->a, impl_->a));
  OVERTAKE_PETSC(KSPSetType(impl_->ksp, KSPCG));
  OVERTAKE_PETSC(KSPSetNormType(impl_->ksp, KSP_NORM_UNPRECONDITIONED));
  OVERTAKE_PETSC(KSPSetTolerances(impl_->ksp, options.relative_tolerance, 1e-300, PETSC_DEFAULT, options.max_iterations));
  PC pc = nullptr;
  OVERTAKE_PETSC(KSPGetPC(impl_->ksp, &pc));
  if (options.preconditioner == "boomeramg") {
    OVERTAKE_PETSC(PCSetType(pc, PCHYPRE));
    OVERTAKE_PETSC(PCHYPRESetType(pc, "boomeramg"));
  } else if (options.preconditioner == "gamg") {
    OVERTAKE_PETSC(PCSetType(pc, PCGAMG));
  } else if (options.preconditioner == "bjacobi") {
    OVERTAKE_PETSC(PCSetType(pc, PCBJACOBI));
    PetscBool given = PETSC_FALSE;
    OVERTAKE_PETSC(PetscOptionsHasName(nullptr, nullptr, "-overtake_pressure_sub_pc_type", &given));
    if (!given) OVERTAKE_PETSC(PetscOptionsSetValue(nullptr, "-overtake_pressure_sub_pc_type", "icc"));
  } else {
    throw std::invalid_argument("preconditioner '" + options.preconditioner + "': expected boomeramg, gamg or bjacobi");
  }
  OVERTAKE_PETSC(KSPSetFromOptions(impl_->ksp));
  OVERTAKE_PETSC(KSPSetUp(impl_->ksp));
}

DistributedPoisson::~DistributedPoisson() = default;

namespace {
// A check every rank agrees on before a collective call: one rank's bad input stops them all with
// the message, none is left waiting in the collective.
void check_everywhere(MPI_Comm comm, bool ok, const std::string& message) {
  int bad = ok ? 0 : 1, any = 0;
  MPI_Allreduce(&bad, &any, 1, MPI_INT, MPI_MAX, comm);
  if (any) throw std::invalid_argument(ok ? "another rank: " + message : message);
}
}  // namespace

SolveReport DistributedPoisson::solve(const std::vector<double>& rhs, std::vector<double>& phi) {
  check_everywhere(impl_->comm, rhs.size() == owned_.cells(),
                   "the right-hand side has " + std::to_string(rhs.size()) + " values, the rank owns " + std::to_string(owned_.cells()) + " cells");
  const auto t0 = std::chrono::steady_clock::now();
  PetscScalar* p = nullptr;
  OVERTAKE_PETSC(VecGetArray(impl_->b, &p));
  std::copy(rhs.begin(), rhs.end(), p);
  OVERTAKE_PETSC(VecRestoreArray(impl_->b, &p));
  PetscReal bnorm = 0.0;
  OVERTAKE_PETSC(VecNorm(impl_->b, NORM_2, &bnorm));
  OVERTAKE_PETSC(VecSet(impl_->x, 0.0));
  OVERTAKE_PETSC(KSPSolve(impl_->ksp, impl_->b, impl_->x));
  SolveReport r;
  PetscInt its = 0;
  OVERTAKE_PETSC(KSPGetIterationNumber(impl_->ksp, &its));
  KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
  OVERTAKE_PETSC(KSPGetConvergedReason(impl_->ksp, &reason));
  PetscReal rnorm = 0.0;
  OVERTAKE_PETSC(KSPGetResidualNorm(impl_->ksp, &rnorm));
  r.iterations = static_cast<int>(its);
  r.converged = reason > 0;
  r.reason = KSPConvergedReasons[reason];
  r.residual = bnorm > 0.0 ? rnorm / bnorm : rnorm;
  const PetscScalar* q = nullptr;
  OVERTAKE_PETSC(VecGetArrayRead(impl_->x, &q));
  phi.assign(q, q + owned_.cells());
  OVERTAKE_PETSC(VecRestoreArrayRead(impl_->x, &q));
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::vector<double> DistributedPoisson::gather(const std::vector<double>& owned) const {
  check_everywhere(impl_->comm, owned.size() == owned_.cells(), "gather: the values are not the owned block's");
  // Destroyed however the function leaves.
  struct Objects {
    Vec global = nullptr, natural = nullptr, all = nullptr;
    VecScatter scatter = nullptr;
    ~Objects() {
      if (scatter) VecScatterDestroy(&scatter);
      if (all) VecDestroy(&all);
      if (natural) VecDestroy(&natural);
      if (global) VecDestroy(&global);
    }
  } objects;
  Vec &global = objects.global, &natural = objects.natural, &all = objects.all;
  VecScatter& scatter = objects.scatter;
  OVERTAKE_PETSC(DMCreateGlobalVector(impl_->da, &global));
  PetscScalar* p = nullptr;
  OVERTAKE_PETSC(VecGetArray(global, &p));
  std::copy(owned.begin(), owned.end(), p);
  OVERTAKE_PETSC(VecRestoreArray(global, &p));
  OVERTAKE_PETSC(DMDACreateNaturalVector(impl_->da, &natural));
  OVERTAKE_PETSC(DMDAGlobalToNaturalBegin(impl_->da, global, INSERT_VALUES, natural));
  OVERTAKE_PETSC(DMDAGlobalToNaturalEnd(impl_->da, global, INSERT_VALUES, natural));
  OVERTAKE_PETSC(VecScatterCreateToZero(natural, &scatter, &all));
  OVERTAKE_PETSC(VecScatterBegin(scatter, natural, all, INSERT_VALUES, SCATTER_FORWARD));
  OVERTAKE_PETSC(VecScatterEnd(scatter, natural, all, INSERT_VALUES, SCATTER_FORWARD));
  std::vector<double> out;
  int rank = 0;
  MPI_Comm_rank(impl_->comm, &rank);
  if (rank == 0) {
    PetscInt size = 0;
    OVERTAKE_PETSC(VecGetSize(all, &size));
    const PetscScalar* q = nullptr;
    OVERTAKE_PETSC(VecGetArrayRead(all, &q));
    out.assign(q, q + size);
    OVERTAKE_PETSC(VecRestoreArrayRead(all, &q));
  }
  return out;
}

}  // namespace overtake::parallel
