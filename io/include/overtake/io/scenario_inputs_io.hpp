// The scenario inputs (base/scenario_inputs.hpp) of a dataset, from the configuration it records.
#pragma once

#include "overtake/base/scenario_inputs.hpp"
#include "overtake/io/snapshots.hpp"

namespace overtake::io {

/// From the dataset's /configuration (wind, cars' speeds and start) and its cars' widths; throws
/// base::BadFile naming the dataset when the configuration lacks what the inputs need.
base::ScenarioInputs dataset_scenario_inputs(const SnapshotReader& dataset);

}  // namespace overtake::io
