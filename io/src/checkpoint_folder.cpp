#include "overtake/io/checkpoint_folder.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <sstream>

#include "overtake/base/error.hpp"
#include "overtake/base/input_file.hpp"
#include "overtake/io/hdf5.hpp"

namespace overtake::io {

namespace {

// The first line where two texts differ, as "line N is 'a' there and 'b' here".
std::string first_difference(const std::string& there, const std::string& here) {
  std::istringstream a(there), b(here);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool more_a = static_cast<bool>(std::getline(a, la)), more_b = static_cast<bool>(std::getline(b, lb));
    if (!more_a && !more_b) return "they differ in white space only";
    if (!more_a) la = "(end of configuration)";
    if (!more_b) lb = "(end of configuration)";
    if (!more_a || !more_b || la != lb) return "line " + std::to_string(line) + " is '" + la + "' there and '" + lb + "' here";
  }
}

long step_of(const std::filesystem::path& p, const std::string& prefix) {
  const std::string name = p.filename().string();
  if (name.rfind(prefix, 0) != 0 || name.size() <= prefix.size() + 3 || name.substr(name.size() - 3) != ".h5") return -1;
  const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - 3);
  if (digits.empty() || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) return -1;
  return std::stol(digits);
}

const char* const kPrefixes[] = {"checkpoint-", "segment-", "frame-"};

}  // namespace

std::string configuration_fingerprint(const std::string& text) { return base::to_hex(base::fnv1a64(text)); }

void check_same_configuration(const std::filesystem::path& file, const std::string& there, const std::string& here) {
  if (there == here) return;
  throw base::FileError(file.string(), "was written for another scenario configuration (fingerprint " + configuration_fingerprint(there) +
                                     ", this run's " + configuration_fingerprint(here) + "): " + first_difference(there, here) +
                                     ". Resume with the scenario and overrides it was written for, or run without --resume");
}

CheckpointFolder::CheckpointFolder(std::filesystem::path directory, int keep) : directory_(std::move(directory)), keep_(std::max(1, keep)) {}

std::filesystem::path CheckpointFolder::numbered_path(const std::string& prefix, long step) const {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%09ld", step);
  return directory_ / (prefix + digits + ".h5");
}

std::vector<std::pair<long, std::filesystem::path>> CheckpointFolder::numbered(const std::string& prefix) const {
  std::vector<std::pair<long, std::filesystem::path>> out;
  std::error_code ec;
  if (!std::filesystem::is_directory(directory_, ec)) return out;
  for (const auto& entry : std::filesystem::directory_iterator(directory_)) {
    const long step = step_of(entry.path(), prefix);
    if (step >= 0) out.emplace_back(step, entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::optional<std::filesystem::path> CheckpointFolder::latest_intact(std::vector<std::string>& skipped) const {
  const auto all = checkpoints();
  for (auto it = all.rbegin(); it != all.rend(); ++it) {
    std::string failure;
    try {
      const h5::File f = h5::File::open_any(it->second);
      if (!f.has_attribute("step")) failure = "it has no 'step' attribute";
      else f.verify_arrays();
    } catch (const std::exception& e) {
      failure = e.what();
    }
    if (failure.empty()) return it->second;
    skipped.push_back(it->second.filename().string() + ": " + failure);
  }
  return std::nullopt;
}

void CheckpointFolder::prune() const {
  const auto all = checkpoints();
  for (std::size_t k = 0; k + static_cast<std::size_t>(keep_) < all.size(); ++k) std::filesystem::remove(all[k].second);
}

void CheckpointFolder::discard_after(long step) const {
  for (const char* prefix : kPrefixes)
    for (const auto& [at, path] : numbered(prefix))
      if (at > step) std::filesystem::remove(path);
  // Temporaries of a killed run (h5::File names them <final>.tmp-<pid>).
  std::error_code ec;
  if (!std::filesystem::is_directory(directory_, ec)) return;
  const std::string own = ".tmp-" + std::to_string(::getpid());
  std::vector<std::filesystem::path> stale;
  for (const auto& entry : std::filesystem::directory_iterator(directory_)) {
    const std::string name = entry.path().filename().string();
    if (name.find(".h5.tmp-") != std::string::npos && name.find(own) == std::string::npos) stale.push_back(entry.path());
  }
  for (const auto& p : stale) std::filesystem::remove(p, ec);
}

void CheckpointFolder::remove() const {
  std::error_code ec;
  std::filesystem::remove_all(directory_, ec);
}

}  // namespace overtake::io
