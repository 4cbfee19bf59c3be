#include "overtake/training/fidelity_correction.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <limits>
#include <cmath>
#include <vector>

#include "overtake/base/error.hpp"

namespace overtake::training {

namespace {

constexpr std::size_t P = rom::kQuasiSteadyParameters;

std::size_t bump(std::size_t j, std::size_t offset) { return rom::kIsolatedParameters + j * rom::kBumpParameters + offset; }

struct Sample {
  rom::QuasiSteadyInputs in;
  double base, y;
};

struct CorrectionResidual {
  Sample s;
  template <class T>
  bool operator()(const T* rho, const T* d, T* residual) const {
    residual[0] = T(s.y) - rho[0] * s.base - rom::quasi_steady(d, s.in);
    return true;
  }
};

// rho toward 1 in units of the base model's size; the apparent-yaw slope and the discrepancy's
// shape terms toward 0 and its decay lengths toward long (as the map's fit does,
// quasi_steady_fit.hpp): what the runs cannot tell apart stays at the simplest correction.
struct CorrectionRegularisation {
  double weight, base_size;
  template <class T>
  bool operator()(const T* rho, const T* d, T* residual) const {
    std::size_t k = 0;
    residual[k++] = weight * base_size * (rho[0] - 1.0);
    residual[k++] = weight * d[1];  // the apparent-yaw slope: runs at one crosswind cannot tell it from the offset
    residual[k++] = weight * d[3];
    for (std::size_t j = 0; j < rom::kBumps; ++j) {
      residual[k++] = weight * d[bump(j, rom::kAmplitudeBeta)];
      residual[k++] = weight * d[bump(j, rom::kCentreGap)];
      residual[k++] = weight * d[bump(j, rom::kWidthGap)];
      residual[k++] = weight / d[bump(j, rom::kDecayLength)];
    }
    return true;
  }
};
constexpr int kRegularisationResiduals = 3 + 4 * static_cast<int>(rom::kBumps);

// The terms of the template the discrepancy leaves out (held at 0): the apparent yaw's square, the
// relative yaw, the bumps' apparent-yaw amplitudes and their gap-dependent centres and widths. A
// handful of high-fidelity runs cannot tell them from the rest (three runs fit any parabola in
// the apparent yaw exactly, and its extrapolation to a fourth is wild); what stays is an offset
// and a slope in the apparent yaw, and two bumps over X/L (amplitude, centre, width) that decay
// with the gap.
constexpr std::size_t kB1 = rom::kIsolatedParameters, kB2 = rom::kIsolatedParameters + rom::kBumpParameters;
constexpr std::array<std::size_t, 8> kFixedAtZero = {2, 3, kB1 + rom::kAmplitudeBeta, kB1 + rom::kCentreGap, kB1 + rom::kWidthGap,
                                                     kB2 + rom::kAmplitudeBeta, kB2 + rom::kCentreGap, kB2 + rom::kWidthGap};

double rms(const std::vector<double>& r) {
  double s = 0.0;
  for (double x : r) s += x * x;
  return r.empty() ? 0.0 : std::sqrt(s / static_cast<double>(r.size()));
}

}  // namespace

CorrectionFit fit_fidelity_correction(const std::vector<rom::QuasiSteadyInputs>& all_inputs, const Eigen::VectorXd& all_base,
                                      const Eigen::VectorXd& all_y, const CorrectionFitOptions& options) {
  OVERTAKE_CHECK(static_cast<Eigen::Index>(all_inputs.size()) == all_y.size() && all_base.size() == all_y.size() && all_y.size() > 0,
                 "one base value and one target per input");
  const std::size_t n_all = all_inputs.size();
  const std::size_t stride = std::max<std::size_t>(1, (n_all + options.max_samples - 1) / options.max_samples);
  std::vector<Sample> samples;
  for (std::size_t i = 0; i < n_all; i += stride)
    samples.push_back({all_inputs[i], all_base(static_cast<Eigen::Index>(i)), all_y(static_cast<Eigen::Index>(i))});
  const auto n = static_cast<double>(samples.size());

  // 1. Start (variable projection, as the map's fit starts): for a grid of bump centres and widths
  // (decay lengths 5 m), the linear parameters rho, c0, c_beta, a1, a2 by least squares; the best.
  double base_size = 0.0;
  for (const Sample& s : samples) base_size += s.base * s.base;
  base_size = std::sqrt(base_size / n);
  CorrectionFit fit;
  const Eigen::Index rows = static_cast<Eigen::Index>(samples.size());
  Eigen::VectorXd y(rows);
  for (Eigen::Index i = 0; i < rows; ++i) y(i) = samples[static_cast<std::size_t>(i)].y;
  const std::array<std::size_t, 4> linear = {0, 1, kB1 + rom::kAmplitude, kB2 + rom::kAmplitude};
  auto solve_linear = [&](std::array<double, P>& d, double& rho) {
    Eigen::MatrixXd J(rows, 1 + static_cast<Eigen::Index>(linear.size()));
    for (Eigen::Index i = 0; i < rows; ++i) {
      const Sample& s = samples[static_cast<std::size_t>(i)];
      J(i, 0) = options.fit_scale ? s.base : 0.0;
      for (std::size_t k = 0; k < linear.size(); ++k) {
        std::array<double, P> e = d;
        for (std::size_t l : linear) e[l] = 0.0;
        e[linear[k]] = 1.0;
        J(i, 1 + static_cast<Eigen::Index>(k)) = rom::quasi_steady(e.data(), s.in);
      }
    }
    Eigen::VectorXd target = y;
    if (!options.fit_scale)
      for (Eigen::Index i = 0; i < rows; ++i) target(i) -= samples[static_cast<std::size_t>(i)].base;
    Eigen::MatrixXd normal = J.transpose() * J;
    normal.diagonal().array() += 1e-10 * (normal.diagonal().maxCoeff() + 1.0);
    const Eigen::VectorXd x = normal.ldlt().solve(J.transpose() * target);
    rho = options.fit_scale ? x(0) : 1.0;
    for (std::size_t k = 0; k < linear.size(); ++k) d[linear[k]] = x(1 + static_cast<Eigen::Index>(k));
    return (J * x - target).squaredNorm();
  };
  {
    const std::array<double, 9> centres = {-3.0, -2.0, -1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5};
    const std::array<double, 2> widths = {0.4, 0.9};
    std::array<double, P> d{};
    d[kB1 + rom::kDecayLength] = d[kB2 + rom::kDecayLength] = 5.0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < centres.size(); ++a)
      for (std::size_t b = a + 1; b < centres.size(); ++b)
        for (double w1 : widths)
          for (double w2 : widths) {
            d[kB1 + rom::kCentre] = centres[a];
            d[kB2 + rom::kCentre] = centres[b];
            d[kB1 + rom::kWidth] = w1;
            d[kB2 + rom::kWidth] = w2;
            double rho = 1.0;
            const double sse = solve_linear(d, rho);
            if (sse < best) {
              best = sse;
              fit.map = d;
              fit.scale = std::clamp(rho, 0.0, 10.0);
            }
          }
  }
  double sd = 0.0;
  for (const Sample& s : samples) sd += std::pow(s.y - s.base, 2);
  sd = std::sqrt(sd / n);
  if (!(sd > 0.0)) sd = std::max(base_size, 1.0) * 1e-6;

  // 2. rho and d together, robust and bounded; the Huber scale re-estimated once from the residuals.
  const auto lo = quasi_steady_lower_bounds(), hi = quasi_steady_upper_bounds();
  auto solve = [&](double delta) {
    ceres::Problem problem;
    double* rho = &fit.scale;
    double* d = fit.map.data();
    for (const Sample& s : samples)
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<CorrectionResidual, 1, 1, static_cast<int>(P)>(new CorrectionResidual{s}),
                               new ceres::HuberLoss(delta), rho, d);
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<CorrectionRegularisation, kRegularisationResiduals, 1, static_cast<int>(P)>(
                                 new CorrectionRegularisation{std::sqrt(options.regularization * n) * sd, std::max(base_size, 1e-12) / sd}),
                             nullptr, rho, d);
    for (std::size_t j = 0; j < P; ++j) {
      problem.SetParameterLowerBound(d, static_cast<int>(j), lo[j]);
      problem.SetParameterUpperBound(d, static_cast<int>(j), hi[j]);
    }
    problem.SetParameterLowerBound(rho, 0, 0.0);
    problem.SetParameterUpperBound(rho, 0, 10.0);
    if (!options.fit_scale) problem.SetParameterBlockConstant(rho);
    problem.SetManifold(d, new ceres::SubsetManifold(static_cast<int>(P), std::vector<int>(kFixedAtZero.begin(), kFixedAtZero.end())));
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::DENSE_QR;
    so.max_num_iterations = options.max_iterations;
    so.logging_type = ceres::SILENT;
    so.num_threads = 1;
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    fit.report = summary.BriefReport();
  };
  auto residuals = [&](const std::vector<Sample>& of) {
    std::vector<double> r;
    r.reserve(of.size());
    for (const Sample& s : of) r.push_back(s.y - fit.scale * s.base - rom::quasi_steady(fit.map.data(), s.in));
    return r;
  };
  solve(options.huber_scale * sd);
  std::vector<double> abs_residual = residuals(samples);
  for (double& r : abs_residual) r = std::abs(r);
  std::nth_element(abs_residual.begin(), abs_residual.begin() + static_cast<std::ptrdiff_t>(abs_residual.size() / 2), abs_residual.end());
  const double robust_sd = 1.4826 * abs_residual[abs_residual.size() / 2];
  if (robust_sd > 1e-9 * sd) solve(options.huber_scale * robust_sd);

  // Canonical order: bump 1 has the smaller centre.
  if (fit.map[bump(0, rom::kCentre)] > fit.map[bump(1, rom::kCentre)])
    for (std::size_t k = 0; k < rom::kBumpParameters; ++k) std::swap(fit.map[bump(0, k)], fit.map[bump(1, k)]);
  std::vector<Sample> every;
  std::vector<double> before;
  for (std::size_t i = 0; i < n_all; ++i) {
    every.push_back({all_inputs[i], all_base(static_cast<Eigen::Index>(i)), all_y(static_cast<Eigen::Index>(i))});
    before.push_back(every.back().y - every.back().base);
  }
  fit.rms_before = rms(before);
  fit.rms_after = rms(residuals(every));
  return fit;
}

}  // namespace overtake::training
