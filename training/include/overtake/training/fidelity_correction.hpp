// Fits one coefficient's fidelity correction (rom::FidelityCorrection) to samples of a few
// high-fidelity runs: the base model's answer along each run's features and the run's own
// coefficient, by robust, bounded, regularised nonlinear least squares with Ceres:
//
//   min_{rho, d}  sum_i h( y_i - rho b_i - Q(f_i; d) )  +  w N sd^2 ((rho - 1)^2 b^2 / sd^2 + sum_{j in R} d_j^2 + sum_j 1 / lambda_j^2)
//
// h the Huber loss of scale huber_scale x (a robust estimate of the noise), b_i the base model,
// y_i the high-fidelity coefficient (b the RMS of b_i, sd that of y_i - b_i), Q the quasi-steady
// template (rom/quasi_steady.hpp) as the discrepancy, R its apparent-yaw slope and its shape terms
// (as in the map's fit, quasi_steady_fit.hpp) so that a
// discrepancy the few runs cannot tell apart stays at its simplest, and rho pulled toward 1
// (the base model's scale) by the same weight. The autoregressive form is Kennedy & O'Hagan's
// (2000, Biometrika 87(1)); the discrepancy is parametric here instead of a Gaussian process,
// because it runs inside every ROM step. Start: for a grid of bump centres and widths, the linear
// parameters (rho, the offset, the apparent-yaw slope, the bump amplitudes) by least squares.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "overtake/rom/quasi_steady.hpp"
#include "overtake/training/quasi_steady_fit.hpp"

namespace overtake::training {

struct CorrectionFitOptions {
  double huber_scale = 2.0;       ///< Huber delta in units of the robust noise estimate
  double regularization = 1e-2;   ///< w, per sample: the pull of rho toward 1 and of the slope and shape terms toward 0
  int max_iterations = 80;
  std::size_t max_samples = 3000; ///< evenly subsampled above this
  bool fit_scale = true;          ///< false: rho = 1, the additive discrepancy alone
};

struct CorrectionFit {
  double scale = 1.0;  ///< rho
  std::array<double, rom::kQuasiSteadyParameters> map{};  ///< d
  double rms_before = 0.0;  ///< RMS of y - b: the base model's error on these samples
  double rms_after = 0.0;   ///< RMS of y - rho b - Q(f; d)
  std::string report;       ///< Ceres' brief report
};

CorrectionFit fit_fidelity_correction(const std::vector<rom::QuasiSteadyInputs>& inputs, const Eigen::VectorXd& base, const Eigen::VectorXd& y,
                                      const CorrectionFitOptions& options = {});

}  // namespace overtake::training
