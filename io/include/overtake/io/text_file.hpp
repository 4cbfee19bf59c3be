// Whole text files written atomically: under a temporary name (<file>.tmp-<pid>), then renamed,
// so no file is ever left half-written under its final name.
#pragma once

#include <filesystem>
#include <string>

namespace overtake::io {

/// Writes `text` to `path` atomically; a failed open or write is a FileError naming `path`.
void write_text_file(const std::filesystem::path& path, const std::string& text);

/// A CSV column's header: its name and its unit in brackets, "car1.Fy [N]", "yaw [rad]",
/// "C_S [-]". Every CSV of series that the tools write names its columns so.
inline std::string csv_header(const std::string& name, const std::string& unit) { return name + " [" + (unit.empty() ? "-" : unit) + "]"; }

}  // namespace overtake::io
