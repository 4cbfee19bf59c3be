#include "dynamics/integrator.hpp"

#include <arkode/arkode_butcher.h>
#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "overtake/base/error.hpp"

namespace overtake::vehicle::detail {
namespace {

// Vector operations for the 33-value state. The serial N_Vector's own operations are general
// (special cases, one call per term: ARKODE's N_VLinearCombination falls back to a chain of
// N_VScale/N_VLinearSum calls unless fused operations are enabled) and cost about a quarter of
// the step at this size (callgrind). These fused loops compute the same sums, one pass per
// stage. They are installed on the vector before ERKStepCreate, so ARKODE's clones inherit them.
// The serial vector's content read in place (what the NV_DATA_S / NV_LENGTH_S macros do): the
// library's accessor functions are out-of-line calls, a tenth of the integrator's overhead.
double* data(N_Vector v) { return static_cast<N_VectorContent_Serial>(v->content)->data; }
sunindextype length(N_Vector v) { return static_cast<N_VectorContent_Serial>(v->content)->length; }

void linear_sum(double a, N_Vector x, double b, N_Vector y, N_Vector z) {
  const double* xd = data(x);
  const double* yd = data(y);
  double* zd = data(z);
  const sunindextype n = length(x);
  for (sunindextype i = 0; i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
}

void scale(double c, N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  const sunindextype n = length(x);
  if (c == 1.0) {  // a copy: ten per step (ERKStep's reset, stage and interpolant bookkeeping)
    if (xd != zd) std::memcpy(zd, xd, static_cast<std::size_t>(n) * sizeof(double));
    return;
  }
  for (sunindextype i = 0; i < n; ++i) zd[i] = c * xd[i];
}

void constant(double c, N_Vector z) {
  double* zd = data(z);
  const sunindextype n = length(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = c;
}

/// z = sum_k c_k X_k for a fixed number of terms, element by element (so z may alias any X_k).
template <int Terms>
void combine(const double* c, const double* const* x, double* z, sunindextype n) {
  for (sunindextype i = 0; i < n; ++i) {
    double s = c[0] * x[0][i];
    for (int k = 1; k < Terms; ++k) s += c[k] * x[k][i];
    z[i] = s;
  }
}

int linear_combination(int nvec, double* c, N_Vector* X, N_Vector z) {
  constexpr int kMax = 6;  // stages + 1 of the largest table here (RK4: 5)
  if (nvec < 1 || nvec > kMax) return -1;
  const double* x[kMax];
  for (int k = 0; k < nvec; ++k) x[k] = data(X[k]);
  double* zd = data(z);
  const sunindextype n = length(z);
  switch (nvec) {
    case 1: combine<1>(c, x, zd, n); break;
    case 2: combine<2>(c, x, zd, n); break;
    case 3: combine<3>(c, x, zd, n); break;
    case 4: combine<4>(c, x, zd, n); break;
    case 5: combine<5>(c, x, zd, n); break;
    default: combine<6>(c, x, zd, n); break;
  }
  return 0;
}

double wrms_norm(N_Vector x, N_Vector w) {
  const double* xd = data(x);
  const double* wd = data(w);
  const sunindextype n = length(x);
  double s = 0.0;
  for (sunindextype i = 0; i < n; ++i) s += (xd[i] * wd[i]) * (xd[i] * wd[i]);
  return std::sqrt(s / static_cast<double>(n));
}

}  // namespace

ExplicitIntegrator::ExplicitIntegrator(int n, double* state, Rhs rhs, void* user, double step, RungeKutta method)
    : rhs_(rhs), user_(user), step_(step), method_(method) {
  check(SUNContext_Create(nullptr, &ctx_), "SUNContext_Create");
  y_ = N_VMake_Serial(n, state, ctx_);
  if (!y_) throw std::runtime_error("vehicle integrator: N_VMake_Serial failed");
  y_->ops->nvlinearsum = &linear_sum;
  y_->ops->nvscale = &scale;
  y_->ops->nvconst = &constant;
  y_->ops->nvlinearcombination = &linear_combination;
  y_->ops->nvwrmsnorm = &wrms_norm;
  mem_ = ERKStepCreate(&ExplicitIntegrator::callback, 0.0, y_, ctx_);
  if (!mem_) throw std::runtime_error("vehicle integrator: ERKStepCreate failed");
  check(ERKStepSetUserData(mem_, this), "ERKStepSetUserData");
  ARKodeButcherTable table = nullptr;
  if (method_ == RungeKutta::rk4) {
    // Classical RK4 (Kutta 1901): c = (0, 1/2, 1/2, 1), b = (1/6, 1/3, 1/3, 1/6).
    const double A[16] = {0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1, 0};
    const double c[4] = {0, 0.5, 0.5, 1};
    const double b[4] = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};
    stages_ = 4;
    table = ARKodeButcherTable_Create(4, 4, 0, const_cast<double*>(c), const_cast<double*>(A),
                                      const_cast<double*>(b), nullptr);
  } else if (method_ == RungeKutta::rk2) {
    // Heun's second-order method (the explicit trapezoidal rule): c = (0, 1), a21 = 1,
    // b = (1/2, 1/2). Its last node is 1, so ERKStep copies the last stage instead of evaluating f
    // at the end of the step: two evaluations per step. (Ralston's table, c_2 = 2/3, has a smaller
    // error constant but costs a third evaluation at the end of every step, which the reset before
    // the next step then discards.) Stability: every two-stage second-order table has
    // R(z) = 1 + z + z^2/2; for the linearised sedan's eigenvalues at h = 1 ms (|h lambda| <= 0.11,
    // the lightly damped wheel modes at -2 +- 101i 1/s) |R| = 0.998 against exp(-0.002) = 0.998, but
    // R has no stability on the imaginary axis (|R(iy)| = sqrt(1 + y^4 / 4)): a vehicle with
    // undamped fast modes needs rk3 (docs/vehicle.md).
    const double A[4] = {0, 0, 1.0, 0};
    const double c[2] = {0, 1.0};
    const double b[2] = {0.5, 0.5};
    stages_ = 2;
    table = ARKodeButcherTable_Create(2, 2, 0, const_cast<double*>(c), const_cast<double*>(A),
                                      const_cast<double*>(b), nullptr);
  } else {
    // Kutta's third-order method (Kutta 1901; Hairer, Norsett & Wanner, Solving ODEs I,
    // table II.1.1): c = (0, 1/2, 1), a21 = 1/2, a31 = -1, a32 = 2, b = (1/6, 2/3, 1/6).
    // Every eigenvalue of the linearised car lies within |h lambda| <= 0.11 at h = 1 ms from 2
    // to 40 m/s (docs/vehicle.md), far inside the RK3 stability region (real axis to -2.51,
    // imaginary axis to 1.73). A last node c_3 = 1 matters here: ARKODE 6.4 then copies the
    // last stage in place of evaluating f at the end of the step (see advance()).
    const double A[9] = {0, 0, 0, 0.5, 0, 0, -1.0, 2.0, 0};
    const double c[3] = {0, 0.5, 1.0};
    const double b[3] = {1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0};
    stages_ = 3;
    table = ARKodeButcherTable_Create(3, 3, 0, const_cast<double*>(c), const_cast<double*>(A),
                                      const_cast<double*>(b), nullptr);
  }
  if (!table) throw std::runtime_error("vehicle integrator: ARKodeButcherTable_Create failed");
  const int flag = ERKStepSetTable(mem_, table);
  ARKodeButcherTable_Free(table);
  check(flag, "ERKStepSetTable");
  check(ERKStepSetFixedStep(mem_, step_), "ERKStepSetFixedStep");
  check(ERKStepSetMaxNumSteps(mem_, -1), "ERKStepSetMaxNumSteps");
}

ExplicitIntegrator::~ExplicitIntegrator() {
  if (mem_) ERKStepFree(&mem_);
  if (y_) N_VDestroy(y_);
  if (ctx_) SUNContext_Free(&ctx_);
}

const char* ExplicitIntegrator::method() const {
  switch (method_) {
    case RungeKutta::rk2: return "SUNDIALS ARKODE ERKStep, Heun 2nd-order Runge-Kutta, fixed step";
    case RungeKutta::rk4: return "SUNDIALS ARKODE ERKStep, classical 4th-order Runge-Kutta, fixed step";
    case RungeKutta::rk3: break;
  }
  return "SUNDIALS ARKODE ERKStep, Kutta 3rd-order Runge-Kutta, fixed step";
}

void ExplicitIntegrator::check(int flag, const char* what) const {
  if (flag < 0)
    throw std::runtime_error(std::string("vehicle integrator: ") + what + " failed with flag " + std::to_string(flag));
}

int ExplicitIntegrator::callback(double t, N_Vector y, N_Vector ydot, void* self) {
  auto* me = static_cast<ExplicitIntegrator*>(self);
  ++me->rhs_evals_;
  me->rhs_(me->user_, t, data(y), data(ydot));
  return 0;
}

void ExplicitIntegrator::advance(double t, int steps, double step) {
  if (step != step_) {
    check(ERKStepSetFixedStep(mem_, step), "ERKStepSetFixedStep");
    step_ = step;
  }
  // Restart from the caller's state before every step: an explicit fixed-step method carries
  // no history, so this is exact (checkpoint/restart reproduces the continuous run). Restarting
  // per step, not per exchange, also makes ARKODE evaluate f(t_n, y_n) for the first stage of
  // every step: ERKStep 6.4 treats any table whose last node is c_s = 1 as first-same-as-last
  // and would otherwise reuse the last stage's f (taken at y_n + h (a_s1 k_1 + ...), not y_n+1)
  // as the next step's first stage, an O(h) error on every sub-step after the first.
  double tret = t;
  for (int k = 0; k < steps; ++k) {
    const double tk = t + step * k;
    check(ERKStepReset(mem_, tk, y_), "ERKStepReset");
    check(ERKStepEvolve(mem_, tk + step, y_, &tret, ARK_ONE_STEP), "ERKStepEvolve");
    ++steps_;
  }
}

}  // namespace overtake::vehicle::detail
