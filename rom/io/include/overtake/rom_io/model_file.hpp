// The reduced-order model file, schema "overtake.rom" version 1 (docs/rom.md, "Model file"), and
// its companion file of POD field modes, schema "overtake.rom.modes" version 1.
//
// Reading checks the schema and version, then every array's shape against the sizes it declares;
// a corrupt, truncated, wrong-schema or wrong-version file throws base::FileError naming the file
// and what is wrong.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "overtake/rom/model.hpp"

namespace overtake::rom_io {

/// Schema name and the newest version this build reads.
inline constexpr const char* kModelSchema = "overtake.rom";
/// 2: the optional remainder library; 3: array checksums, the fidelity and the modes file's
/// checksum (docs/file-formats.md). Older files are read as before, without those checks.
inline constexpr int kModelSchemaVersion = 3;
inline constexpr const char* kModesSchema = "overtake.rom.modes";
inline constexpr int kModesSchemaVersion = 2;  ///< 2: array checksums
/// The largest model file the runtime accepts [bytes] (a model of the campaign sizes is well under it).
inline constexpr std::uintmax_t kMaxModelBytes = 20'000'000;

/// POD modes of one car: mean and modes as columns, for the flow field (u, v, p stacked, box
/// cells row-major) and the surface pressure (stations).
struct CarModes {
  std::string name;
  std::vector<std::int64_t> box_shape;  ///< [nx, ny]
  Eigen::VectorXd field_mean;
  Eigen::MatrixXd field_modes;
  Eigen::VectorXd surface_mean;
  Eigen::MatrixXd surface_modes;
};

/// The companion modes file of the model file `model_path`: "<stem>.modes.h5" beside it.
std::filesystem::path modes_path_for(const std::filesystem::path& model_path);

/// Writes `model` to `path` atomically. Throws FileError when the result exceeds kMaxModelBytes.
void write_model(const rom::Model& model, const std::filesystem::path& path);
/// Reads and checks the model file: every array against its checksum, shape and finiteness, and
/// (schema version 3) its modes file's bytes against the checksum the model records. A failure is
/// base::BadFile naming the file and what is wrong.
rom::Model read_model(const std::filesystem::path& path);

void write_modes(const std::vector<CarModes>& modes, const std::filesystem::path& path, const std::string& settings);
std::vector<CarModes> read_modes(const std::filesystem::path& path);


}  // namespace overtake::rom_io
