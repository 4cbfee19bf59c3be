// What the `overtake` executable needs from a module: each module registers its own subcommand
// (options, help text and action) and the executable only dispatches.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "overtake/io/progress.hpp"
#include "overtake/io/scenario_io.hpp"

namespace overtake::io {

/// A registered subcommand: its CLI11 node and the action run when it was the one parsed.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

/// The overrides every scenario-reading subcommand accepts; they win over the scenario file.
struct CommonOverrides {
  std::string grid;                 ///< --grid PRESET -> cfd.grid
  std::optional<double> duration;   ///< --duration SECONDS -> time.duration
  std::string out;                  ///< --out DIR -> output.directory
  std::vector<std::string> set;     ///< --set key.path=value (repeatable)
};

void add_common_overrides(CLI::App& command, CommonOverrides& overrides, bool with_grid = true);
/// Throws InputError for a malformed --set.
std::vector<Override> to_overrides(const CommonOverrides& overrides);

/// --progress bar|json|none
void add_progress_option(CLI::App& command, ProgressStyle& style);

/// `overtake check FILE`: validates a scenario, campaign or sweep file and prints the effective
/// configuration and the derived initial state.
/// `deep_check`: what the runs check beyond the scenario file (vehicles, the time step against
/// the grid), run on the scenario and on every run of a campaign or sweep.
Command add_check_command(CLI::App& parent, std::function<void(const base::Scenario&)> deep_check = {});

}  // namespace overtake::io
