#include "overtake/base/car_series.hpp"

#include <numbers>

namespace overtake::base {

CarSeries plotted(const CarSeries& s, double from) {
  CarSeries v;
  v.car = s.car;
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (s.t[k] < from) continue;
    for (const CarSeriesColumn& c : kCarSeriesColumns)
      if (!(s.*c.values).empty()) (v.*c.values).push_back((s.*c.values)[k]);
    if (!s.yaw.empty()) v.yaw.back() = s.yaw[k] * 180.0 / std::numbers::pi;
  }
  return v;
}

}  // namespace overtake::base
