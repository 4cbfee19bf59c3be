// Driving the vehicle alone under prescribed loads (scenario kind vehicle_only) and writing its
// time series: HDF5 (schema "overtake.vehicle"), CSV and a PNG of yaw, roll and lateral
// displacement. Used by `overtake vehicle SCENARIO.yaml`.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "overtake/base/conventions.hpp"
#include "overtake/base/scenario.hpp"
#include "overtake/vehicle/vehicle.hpp"

namespace overtake::vehicle_io {

/// The prescribed load at time t [s] (sum of the scenario's load components, body axes).
base::AeroLoads prescribed_loads(const std::vector<base::LoadOptions>& loads, double t);

struct VehicleRunSummary {
  std::filesystem::path hdf5, csv, png;
  long steps = 0;
  double wall_seconds = 0.0;
  double final_yaw = 0.0, final_roll = 0.0, final_pitch = 0.0, final_lateral = 0.0;  ///< [rad], [m]
  double max_abs_yaw = 0.0, max_abs_roll = 0.0, max_abs_lateral = 0.0;
  vehicle::EquilibriumReport equilibrium;
  vehicle::IntegratorStats stats;
};

/// Runs a vehicle_only scenario into `scenario.output.directory`.
VehicleRunSummary run_vehicle_only(const base::Scenario& scenario);

/// Column names and units of the time series, in row order.
const std::vector<std::string>& time_series_columns();
const std::vector<std::string>& time_series_units();

}  // namespace overtake::vehicle_io
