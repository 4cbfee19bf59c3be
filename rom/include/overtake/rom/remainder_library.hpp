// The remainder library of the ROM: what the quasi-steady map Q(f) leaves of each training run's
// coefficients, r = C - Q(f), low-passed and kept as a function of X/L, then blended at run time
// between the runs nearest to the current state.
//
// Why: the interaction loads of two cars passing in a crosswind carry features the smooth map cannot
// make (a wake vortex meeting car 2 at X/L = -1.3, a second side-force dip), and they move with the
// lateral gap and the apparent yaw angle in a way no low-order formula captures. The full-order
// runs hold them; a library interpolates them. At X/L = x, for every run i that covers x:
//
//   d_i^2 = ((g - g_i(x)) / s_g)^2 + ((beta - beta_i(x)) / s_beta)^2          (scaled distance)
//   w_i   = 1 / (d_i^2 + e^2)                                                (inverse distance)
//   r(x)  = exp(-d_min^2 / (2 R^2)) * sum_i w_i r_i(x) / sum_i w_i
//
// with g_i(x), beta_i(x) run i's own lateral gap and apparent yaw at x, s_g and s_beta the spacing
// of the campaign (one step between runs is d = 1), e a small nugget (the blend is near-exact on a
// training run, smooth between runs) and R the reach: far from every run the remainder fades to
// zero and the map alone remains. Inverse-distance (Shepard) weights interpolate the runs
// themselves; between them they blend, which is only as good as the runs' features are coherent
// over the parameters (measured: docs/rom.md, leave-one-out). Car pairs only (has_partner).
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace overtake::rom {

struct RemainderLibrary {
  /// X/L grid: x0 + k dx, k < points.
  double x0 = 0.0;
  double dx = 0.0;
  Eigen::Index points = 0;
  double gap_scale = 0.5;   ///< s_g [m]
  double yaw_scale = 0.15;  ///< s_beta [rad]
  double nugget = 0.05;     ///< e [-]
  double reach = 1.0;       ///< R [-]
  double cutoff_hz = 5.0;   ///< low-pass of the remainders before they were tabulated [Hz]
  std::vector<std::string> runs;  ///< scenario of each row block
  Eigen::MatrixXd gap;       ///< [runs, points] g_i(x) [m]
  Eigen::MatrixXd yaw;       ///< [runs, points] beta_i(x) [rad]
  Eigen::MatrixXd covered;   ///< [runs, points] 1 where run i passed x, else 0
  Eigen::MatrixXd values;    ///< [6 runs, points]: row 6 i + c is coefficient c of run i

  bool empty() const { return runs.empty(); }
  /// Adds the blended remainder at (x_over_L, gap, apparent_yaw) to c[0..5]. Allocates nothing.
  void add_to(double x_over_L, double lateral_gap, double apparent_yaw, std::array<double, 6>& c) const;
};

}  // namespace overtake::rom
