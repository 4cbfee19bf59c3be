// The remainder library of the ROM: what the quasi-steady map Q(f) leaves of each training run's
// coefficients, r = C - Q(f), low-passed and kept as a function of X/L, then blended at run time
// between the runs nearest to the current state.
//
// Why: the interaction loads of two cars passing in a crosswind carry features the smooth map cannot
// make (a wake vortex meeting car 2 at X/L = -1.3, a second side-force dip), and they move with the
// scenario in a way no low-order formula captures. The full-order runs hold them; the library
// interpolates them over the scenarios, a parametric ROM in the sense of Amsallem & Farhat (2008)
// with the run's start (lateral gap g0, apparent yaw beta0 of each car) and the gap's change since
// the start as its parameters. At X/L = x, for every run i that passed x:
//
//   d_i^2 = ((g0 - g0_i) / s_g)^2 + ((beta0 - beta0_i) / s_beta)^2           (scaled distance)
//         + ((dg(x) - dg_i(x)) / s_d)^2                                       (drift, s_d > 0)
//   w_i   = 1 / (d_i^2 + e^2)                                                (inverse distance)
//   r(x)  = exp(-d_min^2 / (2 R^2)) * sum_i w_i r_i(x) / sum_i w_i
//
// with s_g and s_beta the campaign's spacing (one step between runs is d = 1), e a small nugget and
// R the reach: far from every run the remainder fades and the map alone remains; R = 0 keeps the
// library to the training scenarios' starts. dg(x) = g(x) - g0 is how far the gap has drifted since
// the start (the cars' own motion: 2-3 m by X/L = 1.5 in a two-way run, none on straight paths):
// with s_d > 0 a two-way study blends the two-way runs and a study on straight paths (uncoupled,
// one-way) the straight-path runs of the same start, where keyed on the start alone (s_d = 0, as
// older model files are) both would get the two-way runs' remainders. A run enters and leaves the
// blend gradually over 0.1 X/L at the ends of its coverage (its weight and its share of the fade
// taper to zero there; not at the grid's boundary), so the blend is continuous in X/L where runs
// end. The start, not the current gap, is the main key so that a rerun of a training scenario
// finds its own run nearest however its motion differs (a few centimetres of drift against s_d).
// The trainer picks R by leave-one-run-out (how far the runs' features carry over to their
// neighbours); measured: docs/rom.md. Car pairs only (has_partner).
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
  double reach = 1.0;       ///< R [-] (0: the training scenarios only)
  double cutoff_hz = 5.0;   ///< low-pass of the remainders before they were tabulated [Hz]
  std::vector<std::string> runs;  ///< scenario of each run
  Eigen::VectorXd gap0;      ///< [runs] g0_i: the run's lateral gap at its first step [m]
  Eigen::VectorXd yaw0;      ///< [runs] beta0_i: its apparent yaw at its first step [rad]
  /// s_d [m]: the scale of the gap's drift since the start in the distance; 0: the blend is keyed
  /// on the start alone (as in older model files, which have no drift key).
  double drift_scale = 0.0;
  Eigen::MatrixXd drift;     ///< [runs, points] dg_i(x) = g_i(x) - g0_i [m] (empty when drift_scale is 0)
  Eigen::MatrixXd covered;   ///< [runs, points] 1 where run i passed x, else 0
  Eigen::MatrixXd values;    ///< [6 runs, points]: row 6 i + c is coefficient c of run i
  /// Leave-one-run-out score of each reach tried by the trainer: [candidates, 2] (R, mean RMS error
  /// over the range of C_D, C_S and C_Mz for -2 <= X/L <= 2 after a 3 Hz low-pass); may be empty.
  Eigen::MatrixXd reach_scores;

  bool empty() const { return runs.empty(); }
  /// Adds the blended remainder at X/L for a study that started at (gap0, yaw0) and whose gap is
  /// `gap` now to c[0..5]. Allocates nothing.
  void add_to(double x_over_L, double gap0, double yaw0, double gap, std::array<double, 6>& c) const;
};

}  // namespace overtake::rom
