// The checkpoint folder of a long run, shared by the coupled runs and the single-body runs
// (docs/snapshot-schema.md, "Checkpoints and restart").
//
// The folder holds numbered HDF5 files, <prefix><step>.h5 with the step in nine digits:
//   checkpoint-<step>.h5  what the run carries past step <step>; the last K are kept
//   segment-<first>.h5    the output rows from step <first> (1-based) up to the next checkpoint
//   frame-<step>.h5       a field frame written after step <step> (single-body runs)
// Every file is written under a temporary name and renamed when complete (h5::File), so a file
// with its final name is always whole.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace overtake::io {

/// Where a run named `name` writing into `output` keeps its checkpoints: <output>/<name>.checkpoints
/// (the one spelling of that rule: the runs, `overtake fom --resume` and the campaign use it).
inline std::filesystem::path checkpoint_folder_path(const std::filesystem::path& output, const std::string& name) {
  return output / (name + ".checkpoints");
}

/// FNV-1a (64 bit) of `text` in hex: a short fingerprint of a configuration for messages.
std::string configuration_fingerprint(const std::string& text);

/// Throws FileError naming `file` when the configuration it was written for (`there`) is not
/// this run's (`here`): the message gives both fingerprints and the first line that differs.
void check_same_configuration(const std::filesystem::path& file, const std::string& there, const std::string& here);

class CheckpointFolder {
 public:
  CheckpointFolder(std::filesystem::path directory, int keep);
  const std::filesystem::path& directory() const { return directory_; }
  std::filesystem::path checkpoint_path(long step) const { return numbered_path("checkpoint-", step); }
  std::filesystem::path segment_path(long first_step) const { return numbered_path("segment-", first_step); }
  std::filesystem::path frame_path(long step) const { return numbered_path("frame-", step); }
  std::filesystem::path numbered_path(const std::string& prefix, long step) const;
  /// (step, path) of the files named <prefix><step>.h5, ascending.
  std::vector<std::pair<long, std::filesystem::path>> numbered(const std::string& prefix) const;
  std::vector<std::pair<long, std::filesystem::path>> checkpoints() const { return numbered("checkpoint-"); }
  std::vector<std::pair<long, std::filesystem::path>> segments() const { return numbered("segment-"); }
  std::vector<std::pair<long, std::filesystem::path>> frames() const { return numbered("frame-"); }
  /// The newest checkpoint that opens and whose every array reads back against its checksum;
  /// each newer one that does not is named in `skipped` with the reason.
  std::optional<std::filesystem::path> latest_intact(std::vector<std::string>& skipped) const;
  /// Removes all but the last `keep` checkpoints.
  void prune() const;
  /// Resuming from `step`: removes the checkpoints, segments and frames after it, and the
  /// temporaries that a killed run left.
  void discard_after(long step) const;
  void remove() const;

 private:
  std::filesystem::path directory_;
  int keep_ = 3;
};

}  // namespace overtake::io
