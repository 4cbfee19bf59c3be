// One command's claim on its outputs in a folder: no two processes write the same outputs at
// once, and nothing is replaced without --overwrite.
//
// The claim is an exclusive lock (flock) on `<folder>/.overtake.lock`, held while the command runs
// and released when it ends, however it ends (the kernel drops the lock of a killed process). A
// second command writing into the same folder is refused at once, naming the process that holds
// it (a campaign's runs each write into a folder of their own). Outputs already there are refused unless the command was given
// --overwrite, and then removed before the new ones are written: no figure of an earlier run
// stays beside the new results.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace overtake::io {

class OutputClaim {
 public:
  /// `name`: what is written (a scenario, a sweep, a model), for the messages. `outputs`: the
  /// names the command writes in `folder`, each an exact name or a prefix ending
  /// in '*' ("paper_rom*"). Throws base::InputError (key "--out") when another process holds the
  /// claim, or when an output exists and `overwrite` is false.
  OutputClaim(std::filesystem::path folder, const std::string& name, std::vector<std::string> outputs, bool overwrite);
  OutputClaim(const OutputClaim&) = delete;
  OutputClaim& operator=(const OutputClaim&) = delete;
  ~OutputClaim();

  /// The outputs of the claim that exist now, in name order.
  std::vector<std::filesystem::path> existing() const;

 private:
  std::filesystem::path folder_;
  std::vector<std::string> outputs_;
  int fd_ = -1;
};

/// The help text of every command's --overwrite flag.
inline constexpr const char* kOverwriteHelp =
    "Replace the outputs of an earlier run of the same name in the output folder (without it they are kept and the "
    "command refuses)";

}  // namespace overtake::io
