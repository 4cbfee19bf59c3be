// What `overtake run` leaves behind: the time series (HDF5 schema "overtake.runtime" v1 and CSV),
// the summary (stdout), and the plots (forces against X/L, motion against time). Also the model
// loading with the runtime's errors (a missing or unreadable model file is bad input, exit 2).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "overtake/rom/model.hpp"
#include "overtake/runtime/study.hpp"

namespace overtake::runtime {

inline constexpr const char* kRunSchema = "overtake.runtime";
inline constexpr int kRunSchemaVersion = 1;
/// Where `overtake run` and `overtake sweep` look for the model when --rom is not given (relative
/// to the working directory: the repository root).
inline constexpr const char* kDefaultModelPath = "data/rom/default.h5";

/// Reads a model file; throws base::InputError naming the file (and, for the default path, where
/// the shipped default model lies) when it is missing, and naming what is wrong
/// when it is corrupt, truncated or of another schema.
rom::Model load_model(const std::filesystem::path& path, const std::string& option = "--rom");

struct RunFiles {
  std::filesystem::path hdf5, csv, forces_png, motion_png;
};

/// Writes the series, envelope report and summary of `study` into `directory`.
RunFiles write_run_outputs(const RomStudy& study, const std::filesystem::path& model_path, const std::filesystem::path& directory,
                           bool plots);

/// The summary as text lines (peaks and minima with their times and cars, envelope warnings).
std::string summary_text(const StudySummary& summary);

/// The study's warnings, one sentence each (what summary_text warns of: the envelopes left, another
/// vehicle than the model's, a scenario outside the campaign's region, contact, leaving the road),
/// for the live page and the Python module.
std::vector<std::string> study_warnings(const StudySummary& summary);

}  // namespace overtake::runtime
