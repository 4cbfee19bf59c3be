// Reading a vehicle spec file (data/vehicles/*.yaml) into a VehicleSpec, with checks: every bad
// or inconsistent value is a InputError naming the file, the key path, the value and what
// is allowed. The hardpoints are checked by solving the suspension kinematics over the travel
// range; the tire property file is read and checked too.
#pragma once

#include <filesystem>

#include "overtake/vehicle/spec.hpp"

namespace overtake::io {
class YamlDocument;
}

namespace overtake::vehicle_io {

vehicle::VehicleSpec load_vehicle_spec(const std::filesystem::path& path);
/// Same, from YAML text reported as `display_name`, relative paths against `directory` (tests).
vehicle::VehicleSpec parse_vehicle_spec(const std::string& yaml_text, const std::string& display_name,
                               const std::filesystem::path& directory);
vehicle::VehicleSpec read_vehicle_spec(io::YamlDocument& document);

}  // namespace overtake::vehicle_io
