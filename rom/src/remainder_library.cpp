#include "overtake/rom/remainder_library.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace overtake::rom {

void RemainderLibrary::add_to(double x_over_L, double lateral_gap, double apparent_yaw, std::array<double, 6>& c) const {
  if (runs.empty() || points < 2 || !(dx > 0.0)) return;
  const double s = (x_over_L - x0) / dx;
  if (!(s >= 0.0) || s > static_cast<double>(points - 1)) return;  // outside the grid (or NaN)
  const auto k = std::min(static_cast<Eigen::Index>(s), points - 2);
  const double t = s - static_cast<double>(k);
  const auto n = static_cast<Eigen::Index>(runs.size());
  auto at = [&](const Eigen::MatrixXd& m, Eigen::Index row) { return (1.0 - t) * m(row, k) + t * m(row, k + 1); };

  double sum_w = 0.0, d2_min = std::numeric_limits<double>::infinity();
  std::array<double, 6> sum{};
  for (Eigen::Index i = 0; i < n; ++i) {
    if (covered(i, k) < 0.5 || covered(i, k + 1) < 0.5) continue;
    const double dg = (lateral_gap - at(gap, i)) / gap_scale;
    const double dy = (apparent_yaw - at(yaw, i)) / yaw_scale;
    const double d2 = dg * dg + dy * dy;
    d2_min = std::min(d2_min, d2);
    const double w = 1.0 / (d2 + nugget * nugget);
    sum_w += w;
    for (Eigen::Index j = 0; j < 6; ++j) sum[static_cast<std::size_t>(j)] += w * at(values, 6 * i + j);
  }
  if (!(sum_w > 0.0)) return;
  const double fade = std::exp(-d2_min / (2.0 * reach * reach)) / sum_w;
  for (std::size_t j = 0; j < 6; ++j) c[j] += fade * sum[j];
}

}  // namespace overtake::rom
