// `overtake calibrate`: fits the 2D-to-3D factors of a car outline (base/calibration.hpp) to a 3D
// coefficient table over the apparent-wind yaw angle.
//
// 1. Car-alone samples: every dataset of the calibration campaign (one car, uncoupled, steady
//    crosswind: data/scenarios/calibration_yaw.yaml) gives the time means, after `skip_seconds`,
//    of its 2D loads per metre of height (the stored loads divided by the stored heights) as
//    per-metre coefficients c' = F' / (q A) [1/m] (C_Mz' = Mz' / (q A l)), at its mean yaw angle.
// 2. Per grid preset, each height is the least-squares scale from c' to the table's coefficient
//    over the samples with |yaw| <= fit_range_deg that the table covers:
//      h = sum(c'_i C_i) / sum(c'_i^2),
//    and its misfit the RMS of (h c'_i - C_i) as a fraction of the table's max |C|. The yaw moment keeps
//    the side force's height and fits the centre-of-pressure shift x_s (base/calibration.hpp):
//      C_Mz = h_y c_Mz' + (x_s / l) h_y c_S'.
// 3. The calibrated curves (h c' at every sampled yaw angle) go into the file beside the heights:
//    they are the single-car curves of that grid (the quasi-steady baseline of `overtake verify`).
// 4. 3D runs of the car alone among the inputs (the force files of
//    data/scenarios/calibration_yaw_3d.yaml: single_body, dimension 3, fixed) are not fitted: their
//    time-mean body-axis coefficients are printed, tabulated and drawn beside the table and the
//    calibrated 2D curves, one curve per 3D grid preset ("3D <grid>"), and written into the file's
//    `curves_3d` (base::CarAloneCurve3D), completed by mirror images where only one sign was run:
//    the quasi-steady baseline of 3D overtaking runs. 3D runs alone add their curves to an existing
//    file (`--update`), keeping its 2D factors.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "overtake/base/calibration.hpp"
#include "overtake/io/command.hpp"

namespace overtake::coupled {

struct CalibrateOptions {
  double skip_seconds = 2.0;      ///< start-up left out of the means [s]
  double fit_range_deg = 15.0;    ///< |yaw| range of the fit [deg]
  double roll_centre_height = 0.8;///< z_cp [m] written into the file (not fitted: a plan view has no roll moment)
  std::filesystem::path plots;    ///< folder for yaw_curves.png and .csv; empty: none
  /// Grids kept from an earlier file (`overtake calibrate --update`): written and drawn beside the
  /// fitted ones, unless these runs fit the same grid again.
  std::map<std::string, base::GridCalibration> keep_grids;
  std::map<std::string, base::CarAloneCurve3D> keep_curves_3d;  ///< likewise for the 3D curves
};

/// One car-alone run: time means of its per-metre coefficients [1/m] at its mean yaw angle
/// (a 3D run: of its coefficients [1]).
struct CarAloneSample {
  std::filesystem::path dataset;
  std::string grid;
  bool three_d = false;  ///< a 3D run: coefficients, not fitted
  double yaw_deg = 0.0;
  double drag = 0.0, side = 0.0, yaw_moment = 0.0;          ///< c' [1/m] (3D: C [1])
  double drag_std = 0.0, side_std = 0.0, yaw_moment_std = 0.0;  ///< their standard deviations over time
  std::string outline;  ///< the car's outline file
  double wheelbase = 0.0;  ///< l [m], the moment reference length
};

/// Step 1 for one dataset (a 2D snapshot dataset or a 3D run's force file, told apart by their
/// schema); refuses one with more than one car, a moving 3D body, or too short for `skip_seconds`.
CarAloneSample car_alone_sample(const std::filesystem::path& dataset, double skip_seconds);

/// Puts the 3D samples' yaw moments on the moment length of the 2D ones, the wheelbase of their
/// vehicle (docs/conventions.md; a 3D run's coefficients use its own reference_length):
/// C_Mz = C_Mz,run l_run / l. Refuses 2D samples of different wheelbases; no 2D samples: unchanged.
void share_moment_length(std::vector<CarAloneSample>& samples);

/// Step 4's curve of one 3D grid from its runs (sorted by yaw): their coefficients as they are, and
/// the mirror image (-yaw, C_D, -C_S, -C_Mz, marked `mirrored`) of every angle whose opposite was not
/// run. Refuses 2D samples, two runs at one angle, runs of different moment lengths, a single angle.
base::CarAloneCurve3D car_alone_curve_3d(const std::string& grid, const std::vector<CarAloneSample>& runs);

/// Steps 2 to 4 (3D samples are left out of the fit); with `options.plots`, yaw_curves.png and
/// yaw_curves.csv (every curve: table, calibrated 2D per grid, 3D per grid) go there.
base::Calibration2D fit_calibration(const std::vector<CarAloneSample>& samples, const base::Aero3DReference& reference,
                                    const CalibrateOptions& options);

io::Command add_calibrate_command(CLI::App& parent);

}  // namespace overtake::coupled
