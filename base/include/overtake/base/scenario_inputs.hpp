// The inputs a user varies between overtaking scenarios, as one vector: what a campaign covers
// and what a model's coverage (how near a scenario is to its training runs) is measured in.
//
//   crosswind_across   W sin(direction) [m/s]: + toward +y (both sides of the road in one input)
//   crosswind_along    W cos(direction) [m/s]
//   car1_speed, car2_speed   [m/s] (the first two cars: the overtaken and the overtaking one)
//   gap                the initial lateral gap between their facing sides [m]
//   gust_amplitude     the one-minus-cosine gust's peak [m/s] (0: none)
//   gust_x_over_L      car 2's X/L relative to car 1 when the gust starts; NaN without a gust
//
// A NaN input (not applicable) is left out of a distance.
#pragma once

#include <array>
#include <string>

#include "overtake/base/scenario.hpp"

namespace overtake::base {

inline constexpr std::size_t kScenarioInputs = 7;
inline constexpr std::array<const char*, kScenarioInputs> kScenarioInputNames = {
    "crosswind_across", "crosswind_along", "car1_speed", "car2_speed", "gap", "gust_amplitude", "gust_x_over_L"};
inline constexpr std::array<const char*, kScenarioInputs> kScenarioInputUnits = {"m/s", "m/s", "m/s", "m/s", "m", "m/s", "-"};
using ScenarioInputs = std::array<double, kScenarioInputs>;

/// What the inputs are made from (a scenario, or a dataset's recorded configuration).
struct ScenarioInputSource {
  double wind_speed = 0.0, wind_toward_rad = 0.0;
  bool gust = false;
  double gust_amplitude = 0.0, gust_start = 0.0;
  double car1_speed = 0.0, car2_speed = 0.0;
  double car2_x_over_L = 0.0;  ///< at t = 0
  double length = 5.0;         ///< car 1's length, the L of X/L [m]
  double gap = 0.0;            ///< initial lateral gap [m]
};

ScenarioInputs scenario_inputs(const ScenarioInputSource& s);
/// Of an overtaking scenario with at least two cars.
ScenarioInputs scenario_inputs(const Scenario& sc);

}  // namespace overtake::base
