// `overtake sweep`: the runs of a sweep file (io::load_study: grid and explicit runs), each an
// independent RomStudy, on std::thread workers that take the next run index from an atomic
// counter. Results do not depend on the number of threads: each run reads only its own
// scenario and the shared, read-only model, and rows are kept in run order.
#pragma once

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "overtake/io/plot.hpp"
#include "overtake/io/scenario_io.hpp"
#include "overtake/rom/model.hpp"
#include "overtake/runtime/study.hpp"

namespace overtake::runtime {

/// The metrics of one run, in the results table's units.
struct SweepRow {
  std::string name;
  std::vector<std::string> varied;  ///< values of the study's grid keys (empty: not set by this run)
  double min_clearance = 0.0;              ///< [m]
  double peak_yaw_rate = 0.0;              ///< [deg/s]
  double peak_yaw = 0.0;                   ///< [deg]
  double peak_lateral_displacement = 0.0;  ///< [m]
  double min_edge_clearance = 0.0;         ///< [m]
  long envelope_steps_outside = 0;
  double contact_time = std::numeric_limits<double>::quiet_NaN();    ///< first contact [s] (NaN: none); the run ended there
  double left_road_time = std::numeric_limits<double>::quiet_NaN();  ///< first step off the road [s] (NaN: none)
  std::string error;  ///< set when the run could not be run (bad scenario, does not fit the model)
};

/// An axis label for a varied scenario key: what it is and its unit, then the key itself,
/// "crosswind speed [m/s] (wind.speed)", "car 2's lateral gap [m] (cars[1].gap)"; an unknown key
/// as it is.
std::string key_label(const std::string& key);

/// Metrics of one finished study.
SweepRow sweep_row(const StudySummary& summary);

/// Runs every run of `study` on `threads` workers (0: hardware concurrency).
std::vector<SweepRow> run_sweep(const io::Study& study, const rom::Model& model, int threads);

struct SweepFiles {
  std::filesystem::path csv;
  std::vector<std::filesystem::path> maps;
};
/// One risk map per `maps` entry of the study, with its file name: a cell holds the worst run at
/// its (x, y) and is marked (io::CellMark) when any of them left the model's envelope, ended at a
/// contact or left the road.
std::vector<std::pair<std::string, io::ColourMap>> risk_maps(const io::Study& study, const std::vector<SweepRow>& rows);

/// The results table (CSV, one row per run in run order) and one risk map (PNG) per `maps` entry.
SweepFiles write_sweep_outputs(const io::Study& study, const std::vector<SweepRow>& rows, const std::filesystem::path& directory);

/// A metric of a row by its name in the table ("min_clearance", ...); throws InputError for others.
double metric(const SweepRow& row, const std::string& name, const std::string& file);

}  // namespace overtake::runtime
