#include "overtake/io/output_claim.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "overtake/base/error.hpp"

namespace overtake::io {

namespace fs = std::filesystem;

namespace {

bool matches(const std::string& file, const std::string& output) {
  if (!output.empty() && output.back() == '*') return file.rfind(output.substr(0, output.size() - 1), 0) == 0;
  return file == output;
}

// A temporary of a running or killed writer ("<name>.tmp-<pid>") is not an output.
bool temporary(const std::string& file) { return file.find(".tmp-") != std::string::npos; }

}  // namespace

OutputClaim::OutputClaim(fs::path folder, const std::string& name, std::vector<std::string> outputs, bool overwrite)
    : folder_(std::move(folder)), outputs_(std::move(outputs)) {
  std::error_code ec;
  fs::create_directories(folder_, ec);
  if (ec) throw base::FileError(folder_.string(), "cannot create the output folder: " + ec.message());
  const fs::path lock = folder_ / ".overtake.lock";
  fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw base::FileError(lock.string(), std::string("cannot create the lock of the outputs: ") + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char pid[32] = {};
    const ssize_t n = ::pread(fd_, pid, sizeof pid - 1, 0);
    ::close(fd_);
    fd_ = -1;
    throw base::InputError("command line", "--out",
                           folder_.string() + ": another overtake process" + (n > 0 ? " (pid " + std::string(pid) + ")" : std::string()) +
                               " is writing there now: wait for it to end, or choose another folder");
  }
  const std::string me = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, me.data(), me.size(), 0) < 0) {
    // The pid is only for the message of a refused second process.
  }
  const std::vector<fs::path> found = existing();
  if (found.empty()) return;
  if (!overwrite) {
    std::string list = found.front().filename().string();
    if (found.size() > 1) list += " and " + std::to_string(found.size() - 1) + " more";
    ::close(fd_);
    fd_ = -1;
    throw base::InputError("command line", "--out",
                           folder_.string() + " already holds " + list + " of '" + name +
                               "': give --overwrite to replace them, or choose another folder");
  }
  for (const fs::path& p : found) {
    fs::remove_all(p, ec);
    if (ec) throw base::FileError(p.string(), "cannot remove the earlier output (--overwrite): " + ec.message());
  }
}

OutputClaim::~OutputClaim() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

std::vector<fs::path> OutputClaim::existing() const {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder_, ec)) {
    const std::string file = entry.path().filename().string();
    if (file.empty() || file.front() == '.' || temporary(file)) continue;
    if (std::any_of(outputs_.begin(), outputs_.end(), [&](const std::string& o) { return matches(file, o); })) out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace overtake::io
