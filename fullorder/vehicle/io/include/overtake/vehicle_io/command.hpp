// `overtake vehicle SCENARIO.yaml`: the vehicle model alone under given loads.
#pragma once

#include "overtake/io/command.hpp"

namespace overtake::vehicle_io {

io::Command add_vehicle_command(CLI::App& parent);

}  // namespace overtake::vehicle_io
