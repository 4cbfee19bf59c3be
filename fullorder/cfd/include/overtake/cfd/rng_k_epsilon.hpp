// The RNG k-epsilon closure (Yakhot & Orszag 1986; Yakhot, Orszag, Thangam, Gatski & Speziale
// 1992, Phys. Fluids A 4) with scalable wall functions (Grotjans & Menter 1998), as the CFD's
// turbulence phase evaluates it per cell:
//
//   dk/dt   + div(u k)   = div((nu + nu_t/sigma_k) grad k)   + P - eps
//   deps/dt + div(u eps) = div((nu + nu_t/sigma_e) grad eps) + C1 (eps/k) P - C2* eps^2/k
//   C2* = C2 + C_mu eta^3 (1 - eta/eta0) / (1 + beta eta^3),  eta = S k / eps
//   P = min(C_mu k^2/eps S^2, 10 eps)   (production limiter, Menter 1994), S^2 = 2 S_ij S_ij
//   nu_t = C_mu k T,  T = min(k/eps, 2 / (3 sqrt(6) C_mu S))   (realizability bound, Durbin 1996)
// Wall cells, at distance d from a surface (Launder & Spalding 1974 for kappa and E):
//   u_k = C_mu^(1/4) sqrt(k),  y* = max(u_k d / nu, 11.06),  tau_w/rho = kappa u_k U_t / ln(E y*)
//   P = (tau_w/rho) u_k / (kappa d),  eps = C_mu^(3/4) k^(3/2) / (kappa d),  nu_w = (tau_w/rho) d / U_t
// The discretization (convection, diffusion, time) is the turbulence phase's
// (fullorder/cfd/src/turbulence/rng_k_epsilon.cpp); these functions are the model.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

namespace overtake::cfd {

/// The model's constants, defaults as REFERENCES.md quotes them for RNG k-epsilon.
struct RngKEpsilonCoefficients {
  double C_mu = 0.0845;       ///< eddy-viscosity coefficient [-]
  double C_1eps = 1.42;       ///< C1: production of epsilon [-]
  double C_2eps = 1.68;       ///< C2: destruction of epsilon, before the RNG term [-]
  double sigma_k = 0.7194;    ///< turbulent Prandtl number of k [-]
  double sigma_eps = 0.7194;  ///< turbulent Prandtl number of epsilon [-]
  double eta_0 = 4.38;        ///< RNG strain parameter where the C2* correction changes sign [-]
  double beta = 0.012;        ///< RNG constant [-]
  double kappa = 0.4187;      ///< von Karman constant of the wall function [-]
  double E = 9.793;           ///< log-law constant of the wall function [-]
  double y_star_limit = 11.06;      ///< the scalable wall function's lower bound of y* [-]
  double production_limit = 10.0;   ///< P <= production_limit eps [-]
  /// One line for the log: "RNG k-epsilon: C_mu 0.0845, C1 1.42, ...".
  std::string describe() const;
};

/// The realizability bound's constant 2 / (3 sqrt 6) [-].
inline const double kRealizabilityBound = 2.0 / (3.0 * std::sqrt(6.0));

/// What the closure gives one cell from its k [m^2/s^2], eps [m^2/s^3] and S^2 [1/s^2].
struct RngCellSources {
  double production = 0.0;  ///< P [m^2/s^3], limited
  double eta = 0.0;         ///< S k / eps [-]
  double c2_star = 0.0;     ///< C2* [-]
};

inline RngCellSources rng_cell_sources(const RngKEpsilonCoefficients& c, double k, double eps, double S2) {
  RngCellSources s;
  const double nut = c.C_mu * k * k / eps;
  s.production = std::min(nut * S2, c.production_limit * eps);
  s.eta = std::sqrt(S2) * k / eps;
  s.c2_star = c.C_2eps + c.C_mu * s.eta * s.eta * s.eta * (1.0 - s.eta / c.eta_0) / (1.0 + c.beta * s.eta * s.eta * s.eta);
  return s;
}

/// The scalable wall function in a cell at distance d [m] from the wall, where the velocity
/// relative to the wall has the tangential magnitude U_t [m/s].
struct WallFunction {
  double u_k = 0.0;         ///< C_mu^(1/4) sqrt(k) [m/s]
  double y_star = 0.0;      ///< [-]
  double wall_stress = 0.0; ///< tau_w / rho [m^2/s^2]
  double production = 0.0;  ///< P in the wall cell [m^2/s^3]
  double viscosity = 0.0;   ///< nu_w that makes the no-slip gradient carry tau_w [m^2/s]; 0 when U_t is 0
};

inline WallFunction scalable_wall_function(const RngKEpsilonCoefficients& c, double k, double d, double nu, double U_t) {
  WallFunction w;
  w.u_k = std::pow(c.C_mu, 0.25) * std::sqrt(k);
  w.y_star = std::max(w.u_k * d / nu, c.y_star_limit);
  w.wall_stress = c.kappa * w.u_k * U_t / std::log(c.E * w.y_star);
  w.production = w.wall_stress * w.u_k / (c.kappa * d);
  if (U_t > 1e-12) w.viscosity = std::max(nu, w.wall_stress * d / U_t);
  return w;
}

/// eps in a wall cell at distance d [m]: C_mu^(3/4) k^(3/2) / (kappa d) [m^2/s^3].
inline double wall_epsilon(const RngKEpsilonCoefficients& c, double k, double d) {
  return std::pow(c.C_mu, 0.75) * std::pow(k, 1.5) / (c.kappa * d);
}

/// nu_t with the realizability bound on the time scale, S = sqrt(S^2) [1/s] [m^2/s].
inline double realizable_nu_t(const RngKEpsilonCoefficients& c, double k, double eps, double S) {
  const double T = std::min(k / eps, kRealizabilityBound / (c.C_mu * std::max(S, 1e-12)));
  return c.C_mu * k * T;
}

/// The equilibrium eddy viscosity C_mu k^2 / eps [m^2/s].
inline double equilibrium_nu_t(const RngKEpsilonCoefficients& c, double k, double eps) { return c.C_mu * k * k / eps; }

/// eps of a stream whose turbulence has the length scale l [m]: C_mu^(3/4) k^(3/2) / l [m^2/s^3].
inline double length_scale_epsilon(const RngKEpsilonCoefficients& c, double k, double l) {
  return std::pow(c.C_mu, 0.75) * std::pow(k, 1.5) / l;
}

}  // namespace overtake::cfd
