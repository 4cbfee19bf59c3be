// 2D-to-3D factors of a car's plan-view outline (docs/cfd.md, "2D-to-3D calibration").
//
// The 2D solver gives loads per metre of height on the plan-view slice: Fx', Fy' [N/m] and Mz'
// [N m/m] about the reference point (body axes, ISO 8855). The coupled runs hand the vehicle
// model 3D loads at the same point:
//   Fx = h_x Fx',  Fy = h_y Fy',  Mz = h_n Mz' + x_s Fy, (h: calibrated heights [m])
//   Mx = -(z_cp - z_ref) Fy                               (side force acting at z_cp above the road)
//   Fz = My = 0                                           (a plan view carries no lift)
// The heights are fitted per grid preset, by `overtake calibrate`, to a 3D coefficient table
// over the apparent-wind yaw angle: they absorb the 3D relief (flow over the roof and under the
// floor) that a 2D section lacks, and the grid's own resolution error. The yaw moment takes the
// side force's height (h_n = h_y: the whole side-pressure distribution is scaled alike) and a
// fitted centre-of-pressure shift x_s [m]: the plan view's mean yaw moment is small and carries
// the shedding of its blunt rear, so scaling it alone cannot reach the 3D moment.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "overtake/base/scenario.hpp"

namespace overtake::base {

/// The factors one run uses.
struct TwoDToThreeD {
  double drag_height = 1.0;        ///< h_x [m]: Fx = h_x Fx'
  double side_height = 1.0;        ///< h_y [m]: Fy = h_y Fy'
  double yaw_moment_height = 1.0;  ///< h_n [m]: Mz = h_n Mz' + x_s Fy
  double yaw_moment_lever = 0.0;   ///< x_s [m], positive ahead of the reference point
  double roll_centre_height = 0.8; ///< z_cp [m] above the road: Mx = -(z_cp - z_ref) Fy
  bool calibrated = false;         ///< false: unit heights (raw per-metre loads), for calibration runs
  std::string source;              ///< "FILE (grid PRESET)" or "uncalibrated"
};

/// One car-alone yaw curve point: time-mean 3D-scaled coefficients (docs/conventions.md).
struct YawCurvePoint {
  double yaw_deg = 0.0;    ///< apparent-wind yaw angle [deg]
  double drag = 0.0;       ///< C_D = -Fx / (q A)
  double side = 0.0;       ///< C_S = Fy / (q A)
  double yaw_moment = 0.0; ///< C_Mz = Mz / (q A l)
  bool mirrored = false;   ///< not run: the mirror image (-yaw, drag, -side, -yaw_moment) of a run of a symmetric car
};

/// Factors and fit quality on one grid preset.
struct GridCalibration {
  double drag_height = 0.0, side_height = 0.0, yaw_moment_height = 0.0;  ///< [m]
  double yaw_moment_lever = 0.0;  ///< x_s [m]
  /// RMS of (fitted - reference) over the fitted angles, as a fraction of the reference's max |C|.
  double drag_rms = 0.0, side_rms = 0.0, yaw_moment_rms = 0.0;
  std::vector<YawCurvePoint> curve;  ///< the calibrated car-alone curve of this grid
};

/// The car alone over yaw in 3D on one 3D grid preset: the time-mean coefficients of single-body 3D
/// runs (not fitted, not scaled), the quasi-steady baseline of 3D overtaking runs in `overtake
/// verify`. Angles of one sign only are completed by their mirror images (the outline is
/// left-right symmetric), marked as such.
struct CarAloneCurve3D {
  double moment_length = 0.0;        ///< l of C_Mz [m] (the wheelbase when written beside 2D runs)
  std::vector<YawCurvePoint> curve;  ///< sorted by yaw
};

/// A calibration file (`type: calibration_2d3d`).
struct Calibration2D {
  std::filesystem::path file;
  std::string outline;             ///< outline file name the factors belong to (informative)
  std::string reference;           ///< the 3D table they were fitted to (informative)
  double fit_range_deg = 15.0;     ///< |yaw| range of the fit [deg]
  double roll_centre_height = 0.8; ///< z_cp [m]
  std::map<std::string, GridCalibration> grids;  ///< by grid preset name
  std::map<std::string, CarAloneCurve3D> curves_3d;  ///< by 3D grid preset name (optional)
};


/// Where a grid's factors sit in a calibration file: the grid preset, and with the plan-view
/// relaxation (cfd.plan_view_relaxation_rate) its rate after a '+': "medium", "medium+relaxation5".
/// The relaxation changes a section's loads as much as a grid does, so it has factors of its own.
std::string calibration_key(const std::string& preset, double plan_view_relaxation_rate);
/// Between a preset and its plan-view relaxation rate in a calibration key.
inline constexpr std::string_view kRelaxationTag = "+relaxation";


/// A 3D coefficient table over yaw (`type: aero_3d_reference`), body axes at the reference point.
struct Aero3DReference {
  std::filesystem::path file;
  std::string status;   ///< "measured" or "typical" (textbook ranges, not a measurement of this shape)
  std::string source;
  std::vector<YawCurvePoint> points;  ///< sorted by yaw
  /// Linear interpolation at `yaw_deg`; nullopt outside the table.
  std::optional<YawCurvePoint> at(double yaw_deg) const;
};

}  // namespace overtake::base
