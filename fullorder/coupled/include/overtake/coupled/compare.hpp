// Two full-order runs of the same cars side by side (`overtake fom --compare OTHER.h5`): the
// reference study's coupled-against-uncoupled comparison, the exchange-interval check (the same
// scenario at 1 ms and 0.5 ms), or the grid check (the same scenario on two grids). Per car, by
// name:
//   1. the six loads (drag D = -Fx, side force Fy, lift Fz, roll, pitch and yaw moments; body
//      axes at the centre of the four hubs) of both runs after a zero-phase low-pass
//      (base/signal.hpp);
//   2. the other run interpolated in X/L (car 2 relative to car 1) onto this run's steps, so
//      runs with different exchange steps compare;
//   3. the RMS of the difference over the X/L window divided by this run's peak-to-peak there.
// A load whose difference between two grids exceeds kGridSensitiveFraction is grid-sensitive:
// results of the coarser grid on it are marked where they are shown.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "overtake/base/car_series.hpp"

namespace overtake::coupled {

/// The loads a comparison scores, in ISO 8855 body-axis order.
inline constexpr std::array<const char*, 6> kCompareLoads = {"drag", "side force", "lift", "roll moment", "pitch moment", "yaw moment"};
/// The indices of kCompareLoads a plan-view run computes itself (its lift, roll and pitch moments
/// come from its calibration, not from its flow).
inline constexpr std::array<std::size_t, 3> kPlanViewLoads = {0, 1, 5};

struct CarDifference {
  std::string car;
  std::array<double, 6> rms{};  ///< per kCompareLoads: RMS difference / this run's peak-to-peak
  std::array<double, 6> p2p{};  ///< this run's peak-to-peak over the window [N, N, N, N m, N m, N m]
};

/// The grid check's bound: a load whose RMS difference between two grids is more than this
/// fraction of the peak-to-peak is grid-sensitive.
inline constexpr double kGridSensitiveFraction = 0.2;

/// "car: load" for every load among `loads` (indices of kCompareLoads) whose difference is more
/// than `fraction` of its peak-to-peak.
std::vector<std::string> grid_sensitive_loads(const std::vector<CarDifference>& differences, const std::vector<std::size_t>& loads,
                                              double fraction = kGridSensitiveFraction);

struct CompareOptions {
  double lowpass_hz = 3.0;
  double window_min = -2.0, window_max = 2.0;  ///< X/L
};

/// forces_vs_XL.png (drag, side force, yaw moment of every car against X/L) and motion.png (yaw
/// angle and lateral displacement against time) into `out`, for the series `own` (as io::plot_series
/// gives them) of run `name`; with `compare` (a dataset; may be empty) overlaid dashed. The
/// legend names car i `labels[i]` (base::car_label: who overtakes), or its name without labels.
void write_run_plots(const std::string& name, const std::string& coupling, const std::string& grid, const std::vector<base::CarSeries>& own,
                     const std::filesystem::path& compare, const std::filesystem::path& out, const std::vector<std::string>& labels = {});

/// Steps 1-3: `a` is this run, `b` the other; cars matched by name (a car missing in `b` is an
/// InputError naming the file).
std::vector<CarDifference> compare_runs(const std::filesystem::path& a, const std::filesystem::path& b, const CompareOptions& options = {});

}  // namespace overtake::coupled
