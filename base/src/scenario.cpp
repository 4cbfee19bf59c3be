#include "overtake/base/scenario.hpp"

#include <cstdio>

namespace overtake::base {

std::string to_string(ScenarioKind kind) {
  switch (kind) {
    case ScenarioKind::overtaking: return "overtaking";
    case ScenarioKind::single_body: return "single_body";
    case ScenarioKind::vehicle_only: return "vehicle_only";
  }
  return "?";
}

std::string to_string(CouplingMode mode) {
  switch (mode) {
    case CouplingMode::two_way: return "two-way";
    case CouplingMode::one_way: return "one-way";
    case CouplingMode::uncoupled: return "uncoupled";
    case CouplingMode::forced: return "forced";
  }
  return "?";
}

double replica_gap_offset(int k) {
  const double step = 1.0e-3 * static_cast<double>((k + 1) / 2);
  return k % 2 == 1 ? step : -step;
}

std::string car_label(const OvertakingOptions& ot, std::size_t car) {
  const CarOptions& me = ot.cars.at(car);
  bool overtaking = false, overtaken = false;
  for (const CarOptions& other : ot.cars) {
    if (&other == &me) continue;
    overtaking = overtaking || (other.x > me.x && me.speed > other.speed);
    overtaken = overtaken || (other.x < me.x && other.speed > me.speed);
  }
  const std::string role = overtaking && overtaken ? "overtaking and overtaken, " : overtaking ? "overtaking, " : overtaken ? "overtaken, " : "";
  char speed[32];
  std::snprintf(speed, sizeof speed, "%.4g m/s", me.speed);
  return me.name + " (" + role + speed + ")";
}

}  // namespace overtake::base
