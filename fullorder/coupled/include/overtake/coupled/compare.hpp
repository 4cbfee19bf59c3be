// Two full-order runs of the same cars side by side (`overtake fom --compare OTHER.h5`): the
// reference study's coupled-against-uncoupled comparison, or the exchange-interval check (the
// same scenario at 1 ms and 0.5 ms). Per car, by name:
//   1. drag D = -Fx, side force Fy and yaw moment Mz (body axes, at the centre of the four hubs)
//      of both runs after a zero-phase low-pass (base/signal.hpp);
//   2. the other run interpolated in X/L (car 2 relative to car 1) onto this run's steps, so
//      runs with different exchange steps compare;
//   3. the RMS of the difference over the X/L window divided by this run's peak-to-peak there.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "overtake/base/car_series.hpp"

namespace overtake::coupled {

struct CarDifference {
  std::string car;
  std::array<double, 3> rms{};       ///< drag, side force, yaw moment: RMS difference / peak-to-peak
  std::array<double, 3> p2p{};       ///< this run's peak-to-peak over the window [N, N, N m]
};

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
