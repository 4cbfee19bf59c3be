#include "overtake/base/scenario_inputs.hpp"

#include <cmath>
#include <limits>

#include "overtake/base/error.hpp"

namespace overtake::base {

ScenarioInputs scenario_inputs(const ScenarioInputSource& s) {
  ScenarioInputs x{};
  x[0] = s.wind_speed * std::sin(s.wind_toward_rad);
  x[1] = s.wind_speed * std::cos(s.wind_toward_rad);
  if (std::fabs(x[1]) < 1e-9 * std::max(1.0, s.wind_speed)) x[1] = 0.0;  // a perpendicular wind exactly
  x[2] = s.car1_speed;
  x[3] = s.car2_speed;
  x[4] = s.gap;
  x[5] = s.gust ? s.gust_amplitude : 0.0;
  const double closing = s.car2_speed - s.car1_speed;
  x[6] = s.gust && s.gust_amplitude != 0.0 ? s.car2_x_over_L + s.gust_start * closing / s.length
                                           : std::numeric_limits<double>::quiet_NaN();
  return x;
}

ScenarioInputs scenario_inputs(const Scenario& sc) {
  OVERTAKE_CHECK(sc.kind == ScenarioKind::overtaking && sc.overtaking.cars.size() >= 2, "scenario inputs: an overtaking scenario of two cars");
  const OvertakingOptions& ot = sc.overtaking;
  const CarOptions &a = ot.cars[0], &b = ot.cars[1];
  ScenarioInputSource s;
  s.wind_speed = ot.wind.speed;
  s.wind_toward_rad = ot.wind.blows_toward_rad;
  s.gust = ot.wind.temporal == WindTemporal::one_minus_cosine;
  s.gust_amplitude = ot.wind.gust_amplitude;
  s.gust_start = ot.wind.gust_start;
  s.car1_speed = a.speed;
  s.car2_speed = b.speed;
  s.car2_x_over_L = b.x_over_L;
  s.length = a.body.length;
  s.gap = std::fabs(b.y - a.y) - 0.5 * (a.body.width + b.body.width);
  return scenario_inputs(s);
}

}  // namespace overtake::base
