// The quasi-steady coefficient map of the ROM: a physically shaped function of a car's inputs,
// fitted by the trainer (Ceres, training/src/quasi_steady_fit.cpp) and evaluated by the runtime.
// Written once as a template so that the fit (automatic differentiation) and the runtime evaluate
// the very same expression. Why this form: docs/rom.md, "Quasi-steady map".
//
//   y(f) = c0 + c_beta beta + c_beta2 beta^2 + c_rel (psi_partner - psi_own) h            (isolated car)
//        + h * sum_{j=1,2} A_j(g, beta) exp(-((X/L - mu_j(g)) / sigma_j(g))^2 / 2)      (interaction)
//   A_j   = (a_j + a_beta_j beta) exp(-g+ / lambda_j)     amplitude, decays with the gap g+ = max(g, 0)
//   mu_j  = m_j + m_gap_j g+                              centre of the bump in X/L
//   sigma_j = s_j + s_gap_j g+                            width (s_j >= 0.1 and s_gap_j >= 0 by bounds)
// with beta the apparent yaw angle [rad], g the lateral gap [m], h = has_partner (0 or 1).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

namespace overtake::rom {

inline constexpr std::size_t kIsolatedParameters = 4;
inline constexpr std::size_t kBumpParameters = 7;
inline constexpr std::size_t kBumps = 2;
inline constexpr std::size_t kQuasiSteadyParameters = kIsolatedParameters + kBumps * kBumpParameters;  // 18

/// z^2 beyond which a bump's Gaussian factor is negligible (exp(-40.5) = 2.6e-18).
inline constexpr double kNegligibleBumpZ2 = 81.0;

/// Offsets inside one bump's parameter block.
enum BumpParameter : std::size_t { kAmplitude = 0, kAmplitudeBeta, kDecayLength, kCentre, kCentreGap, kWidth, kWidthGap };

/// Names of the 18 parameters, in storage order (written into the model file).
inline constexpr std::array<const char*, kQuasiSteadyParameters> kQuasiSteadyParameterNames = {
    "c0",       "c_beta",       "c_beta2", "c_rel_yaw", "a1",      "a1_beta",      "lambda1", "mu1",      "mu1_gap",
    "sigma1",   "sigma1_gap",   "a2",      "a2_beta",   "lambda2", "mu2",          "mu2_gap", "sigma2",   "sigma2_gap"};

/// The inputs the map reads (a subset of base::CarFeatures).
struct QuasiSteadyInputs {
  double x_over_L = 0.0;      ///< [-]
  double lateral_gap = 0.0;   ///< [m]
  double apparent_yaw = 0.0;  ///< [rad]
  double relative_yaw = 0.0;  ///< partner minus own yaw [rad]
  double has_partner = 0.0;   ///< 0 or 1
};

/// y(f) for parameters `p` (kQuasiSteadyParameters values). T: double or a Ceres Jet.
template <class T>
T quasi_steady(const T* p, const QuasiSteadyInputs& in) {
  using std::exp;
  const double beta = in.apparent_yaw;
  T y = p[0] + p[1] * beta + p[2] * (beta * beta) + p[3] * (in.relative_yaw * in.has_partner);
  if (in.has_partner <= 0.0) return y;
  const double g = in.lateral_gap > 0.0 ? in.lateral_gap : 0.0;
  for (std::size_t j = 0; j < kBumps; ++j) {
    const T* b = p + kIsolatedParameters + j * kBumpParameters;
    const T centre = b[kCentre] + b[kCentreGap] * g;
    const T width = b[kWidth] + b[kWidthGap] * g;
    const T z = (in.x_over_L - centre) / width;
    // Beyond 9 widths from its centre a bump's factor exp(-z^2 / 2) is below 3e-18: left out (and
    // its two exponentials with it), in the fit and the runtime alike. A study spends most of its
    // steps there, so the map costs about a fifth of the full evaluation then.
    if (z * z > kNegligibleBumpZ2) continue;
    const T amplitude = (b[kAmplitude] + b[kAmplitudeBeta] * beta) * exp(-g / b[kDecayLength]);
    y += amplitude * exp(-0.5 * z * z);
  }
  return y;
}

}  // namespace overtake::rom
