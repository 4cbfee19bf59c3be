// `overtake verify`: a ROM run cross-checked against a full-order run of the same scenario.
#pragma once

#include <filesystem>
#include <functional>

#include "overtake/base/scenario.hpp"
#include "overtake/io/command.hpp"
#include "overtake/io/progress.hpp"

namespace overtake::verify {

/// Runs the full-order model on a scenario (into its output directory) and returns the dataset;
/// throws when the run does not complete. Verify reads datasets; the executable hands it the
/// full-order driver for the scenarios it must rerun.
using FullOrderRun = std::function<std::filesystem::path(const base::Scenario& scenario, io::ProgressStyle progress)>;

io::Command add_verify_command(CLI::App& parent, FullOrderRun run_full_order);

}  // namespace overtake::verify
