#include "overtake/rom/remainder_library.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace overtake::rom {

namespace {
// A run enters and leaves the blend over kTaper (in X/L) at the ends of its coverage instead of at
// once: its weight and its share of the fade go linearly to zero there, and its distance for the
// fade grows by kTaperDistance2 (scaled units squared). Without this the blend jumps where a run's
// coverage ends: the runs of a campaign end at slightly different X/L, and runs stopped at contact
// much earlier. An end on the grid's boundary is not tapered (there the grid was cut to the runs:
// every run starts on it, and nothing lies beyond).
constexpr double kTaper = 0.1;
constexpr double kTaperDistance2 = 4.0;

// How far (in grid points) the covered stretch of row `i` around the interval [k, k + 1] reaches
// past s toward each end, as a factor in [0, 1]: 1 when it reaches a window beyond s or the grid's
// boundary. Coverage is one stretch per run (the trainer's), so one probe a window away usually
// settles it.
double coverage_taper(const Eigen::MatrixXd& covered, Eigen::Index i, Eigen::Index k, double s, double taper_points, Eigen::Index window) {
  const Eigen::Index points = covered.cols();
  double taper = 1.0;
  const Eigen::Index up = k + 1 + window;
  if (up > points - 1 || covered(i, up) < 0.5) {
    Eigen::Index last = k + 1;
    while (last + 1 < points && last + 1 < up && covered(i, last + 1) >= 0.5) ++last;
    if (last < points - 1) taper = std::min(taper, (static_cast<double>(last) - s) / taper_points);
  }
  const Eigen::Index down = k - window;
  if (down < 0 || covered(i, down) < 0.5) {
    Eigen::Index first = k;
    while (first - 1 >= 0 && first - 1 > down && covered(i, first - 1) >= 0.5) --first;
    if (first > 0) taper = std::min(taper, (s - static_cast<double>(first)) / taper_points);
  }
  return std::clamp(taper, 0.0, 1.0);
}
}  // namespace

void RemainderLibrary::add_to(double x_over_L, double gap_start, double yaw_start, double gap, std::array<double, 6>& c) const {
  if (runs.empty() || points < 2 || !(dx > 0.0)) return;
  const double s = (x_over_L - x0) / dx;
  if (!(s >= 0.0) || s > static_cast<double>(points - 1)) return;  // outside the grid (or NaN)
  const auto k = std::min(static_cast<Eigen::Index>(s), points - 2);
  const double t = s - static_cast<double>(k);
  const auto n = static_cast<Eigen::Index>(runs.size());
  const double taper_points = std::max(1.0, kTaper / dx);
  const auto window = static_cast<Eigen::Index>(std::ceil(taper_points));

  double sum_w = 0.0, d2_min = std::numeric_limits<double>::infinity(), most_taper = 0.0, own_taper = 0.0;
  std::array<double, 6> sum{};
  for (Eigen::Index i = 0; i < n; ++i) {
    if (covered(i, k) < 0.5 || covered(i, k + 1) < 0.5) continue;
    const double taper = coverage_taper(covered, i, k, s, taper_points, window);
    const double dg = (gap_start - gap0(i)) / gap_scale;
    const double dy = (yaw_start - yaw0(i)) / yaw_scale;
    const double d2_start = dg * dg + dy * dy;
    double d2 = d2_start;
    if (drift_scale > 0.0) {
      const double dd = ((gap - gap_start) - ((1.0 - t) * drift(i, k) + t * drift(i, k + 1))) / drift_scale;
      d2 += dd * dd;
    }
    d2_min = std::min(d2_min, d2 + kTaperDistance2 * (1.0 - taper));
    most_taper = std::max(most_taper, taper);
    if (d2_start < 1e-12) own_taper = std::max(own_taper, taper);
    const double w = taper / (d2 + nugget * nugget);
    sum_w += w;
    for (Eigen::Index j = 0; j < 6; ++j)
      sum[static_cast<std::size_t>(j)] += w * ((1.0 - t) * values(6 * i + j, k) + t * values(6 * i + j, k + 1));
  }
  if (!(sum_w > 0.0)) return;
  const double fade = reach > 0.0 ? std::exp(-d2_min / (2.0 * reach * reach)) * most_taper : own_taper;
  for (std::size_t j = 0; j < 6; ++j) c[j] += fade * sum[j] / sum_w;
}

}  // namespace overtake::rom
