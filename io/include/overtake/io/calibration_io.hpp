// Calibration files (`type: calibration_2d`, `type: aero_3d_reference`; docs/cfd.md,
// "2D-to-3D calibration"): reading and writing them, and the factors of a car from its file.
#pragma once

#include <filesystem>
#include <string>

#include "overtake/base/calibration.hpp"
#include "overtake/base/scenario.hpp"

namespace overtake::io {

/// Reads a calibration file; bad or missing fields are InputErrors naming the file and key.
base::Calibration2D load_calibration_2d(const std::filesystem::path& file);
/// Writes one atomically (temporary name, then rename).
void write_calibration_2d(const base::Calibration2D& calibration, const std::filesystem::path& file);

/// The same of a dataset: its grid and the rate in its recorded configuration (absent: 0).
std::string calibration_key_of_run(const std::string& preset, const std::string& configuration_yaml);

/// The factors of `body` on grid `preset`: from its `body.calibration_2d` file, or unit heights
/// (uncalibrated) when the body has none. A file without that grid is an InputError listing the
/// grids it has, unless `required` is false: runs whose motion is prescribed (uncoupled, forced)
/// never feed the factors back into the flow, so they run with unit heights there (that is how a
/// new grid's calibration runs start).
base::TwoDToThreeD factors_for(const base::BodyDimensions& body, const std::string& preset, bool required = true);

/// Reads a 3D coefficient table over yaw (base::Aero3DReference).
base::Aero3DReference load_aero_3d_reference(const std::filesystem::path& file);

}  // namespace overtake::io
