// `overtake vehicle SCENARIO.yaml`: the vehicle model alone under given loads.
#pragma once

#include "overtake/io/command.hpp"

namespace overtake::vehicle_io {

io::Command add_vehicle_command(CLI::App& parent);

/// What a run of `scenario` checks of its vehicles before it starts, for `overtake check`: every
/// car's vehicle spec and tire property file read and its vehicle model built (the static
/// equilibrium found). Throws InputError naming the file and the cause.
void check_vehicles(const base::Scenario& scenario);

}  // namespace overtake::vehicle_io
