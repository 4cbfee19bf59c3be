// `overtake model info MODEL.h5`: what a model file is, and what it may be trusted for.
//
// Printed from the file itself: its checksum, schema, the code version and date that wrote it;
// the exchange step and reference length; the training runs (scenario, size, checksum) and,
// where a run's dataset is still at its recorded path, its grid, coupling and dimension and
// whether it is unchanged; the training settings; per car slot the body it was trained for
// (frontal area, wheelbase), its training envelope (every input's range, with units), the POD
// ranks and energies, the remainder library and its leave-one-run-out scores; and where the
// training report (cross-validation tables) lies.
#pragma once

#include <filesystem>
#include <string>

#include "overtake/io/command.hpp"

namespace overtake::runtime {

/// The text `overtake model info` prints. Throws base::FileError or base::InputError naming the
/// file when it is not a readable model.
std::string describe_model(const std::filesystem::path& model_file);
/// Rewrites the model `from` (of any version this build reads) and its modes file as `to` and
/// its modes file in the current schema versions; refuses when `to` or its modes file exists.
/// `vehicle` (may be empty): the spec the model was trained for, whose body dimensions are recorded.
void upgrade_model(const std::filesystem::path& from, const std::filesystem::path& to, const std::filesystem::path& vehicle = {});

/// `overtake model info MODEL.h5`.
io::Command add_model_command(CLI::App& parent);

}  // namespace overtake::runtime
