// `overtake campaign design DESIGN.yaml --out CAMPAIGN.yaml`.
#pragma once

#include <CLI/CLI.hpp>

#include "overtake/io/command.hpp"

namespace overtake::design {

/// Adds `design` under the `campaign` subcommand.
io::Command add_design_command(CLI::App& campaign);
/// Adds `suggest` under the `campaign` subcommand.
io::Command add_suggest_command(CLI::App& campaign);

}  // namespace overtake::design
