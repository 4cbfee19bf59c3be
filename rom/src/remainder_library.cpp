#include "overtake/rom/remainder_library.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace overtake::rom {

void RemainderLibrary::add_to(double x_over_L, double gap_start, double yaw_start, std::array<double, 6>& c) const {
  if (runs.empty() || points < 2 || !(dx > 0.0)) return;
  const double s = (x_over_L - x0) / dx;
  if (!(s >= 0.0) || s > static_cast<double>(points - 1)) return;  // outside the grid (or NaN)
  const auto k = std::min(static_cast<Eigen::Index>(s), points - 2);
  const double t = s - static_cast<double>(k);
  const auto n = static_cast<Eigen::Index>(runs.size());

  double sum_w = 0.0, d2_min = std::numeric_limits<double>::infinity();
  std::array<double, 6> sum{};
  for (Eigen::Index i = 0; i < n; ++i) {
    if (covered(i, k) < 0.5 || covered(i, k + 1) < 0.5) continue;
    const double dg = (gap_start - gap0(i)) / gap_scale;
    const double dy = (yaw_start - yaw0(i)) / yaw_scale;
    const double d2 = dg * dg + dy * dy;
    d2_min = std::min(d2_min, d2);
    const double w = 1.0 / (d2 + nugget * nugget);
    sum_w += w;
    for (Eigen::Index j = 0; j < 6; ++j)
      sum[static_cast<std::size_t>(j)] += w * ((1.0 - t) * values(6 * i + j, k) + t * values(6 * i + j, k + 1));
  }
  if (!(sum_w > 0.0)) return;
  const double fade = reach > 0.0 ? std::exp(-d2_min / (2.0 * reach * reach)) : (d2_min < 1e-12 ? 1.0 : 0.0);
  for (std::size_t j = 0; j < 6; ++j) c[j] += fade * sum[j] / sum_w;
}

}  // namespace overtake::rom
