// Whole files written atomically: under a temporary name (<file>.tmp-<pid>), then renamed, so no
// file is ever left half-written under its final name, and a failed write (a full disk, a size
// limit) is an error naming the file that leaves no temporary behind.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace overtake::io {

/// The temporary a file is written under until it is complete: "<path>.tmp-<pid>".
std::filesystem::path temporary_path_for(const std::filesystem::path& path);

/// One output file being written. stream() takes the content; commit() closes it, checks that
/// every byte reached the disk and renames it to its final name. Destroyed without commit()
/// (an exception on the way), it removes its temporary.
class OutputFile {
 public:
  explicit OutputFile(std::filesystem::path path, bool binary = false);
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();

  std::ostream& stream() { return out_; }
  /// Throws base::FileError naming the final path and the system's reason when a write failed.
  void commit();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::filesystem::path temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Writes `text` to `path` atomically; a failed open or write is a FileError naming `path`.
void write_text_file(const std::filesystem::path& path, const std::string& text);

/// Renames a finished temporary to its final name; a failure is a FileError naming `path` (the
/// temporary is removed).
void commit_temporary(const std::filesystem::path& temporary, const std::filesystem::path& path);

/// A CSV column's header: its name and its unit in brackets, "car1.Fy [N]", "yaw [rad]",
/// "C_S [-]". Every CSV of series that the tools write names its columns so.
inline std::string csv_header(const std::string& name, const std::string& unit) { return name + " [" + (unit.empty() ? "-" : unit) + "]"; }

}  // namespace overtake::io
