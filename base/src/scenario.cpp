#include "overtake/base/scenario.hpp"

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

}  // namespace overtake::base
