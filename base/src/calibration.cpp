#include "overtake/base/calibration.hpp"

#include <algorithm>
#include <cstdio>

namespace overtake::base {

std::string calibration_key(const std::string& preset, double plan_view_relaxation_rate) {
  if (!(plan_view_relaxation_rate > 0.0)) return preset;
  char rate[32];
  std::snprintf(rate, sizeof rate, "%g", plan_view_relaxation_rate);
  return preset + std::string(kRelaxationTag) + rate;
}

std::optional<YawCurvePoint> Aero3DReference::at(double yaw_deg) const {
  if (points.empty() || yaw_deg < points.front().yaw_deg - 1e-9 || yaw_deg > points.back().yaw_deg + 1e-9) return std::nullopt;
  std::size_t k = 1;
  while (k + 1 < points.size() && points[k].yaw_deg < yaw_deg) ++k;
  if (points.size() == 1) return points.front();
  const YawCurvePoint& a = points[k - 1];
  const YawCurvePoint& b = points[k];
  const double w = std::clamp((yaw_deg - a.yaw_deg) / (b.yaw_deg - a.yaw_deg), 0.0, 1.0);
  return YawCurvePoint{yaw_deg, a.drag + w * (b.drag - a.drag), a.side + w * (b.side - a.side),
                       a.yaw_moment + w * (b.yaw_moment - a.yaw_moment)};
}

}  // namespace overtake::base
