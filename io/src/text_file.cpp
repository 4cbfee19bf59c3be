#include "overtake/io/text_file.hpp"

#include <sys/resource.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "overtake/base/error.hpp"

namespace overtake::io {

namespace {

// The stream library does not keep the system's reason for a failed write: it is found again
// from the file system's free space and the process's file-size limit.
std::string system_reason(int error, const std::filesystem::path& file) {
  if (error == ENOSPC) return "no space left on the device";
  if (error == EFBIG) return "the file would exceed the size limit";
  struct statvfs fs {};
  const std::filesystem::path folder = file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
  if (::statvfs(folder.c_str(), &fs) == 0 && static_cast<double>(fs.f_bavail) * static_cast<double>(fs.f_frsize) < 1 << 20)
    return "no space left on the device";
  struct rlimit limit {};
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY && !ec && size + 65536 >= limit.rlim_cur)
    return "the file would exceed the size limit";
  return error ? std::strerror(error) : "the write did not complete";
}

}  // namespace

std::filesystem::path temporary_path_for(const std::filesystem::path& path) {
  std::filesystem::path tmp = path;
  tmp += ".tmp-" + std::to_string(::getpid());
  return tmp;
}

OutputFile::OutputFile(std::filesystem::path path, bool binary) : path_(std::move(path)), temporary_(temporary_path_for(path_)) {
  if (!path_.parent_path().empty()) {
    std::error_code ec;
    std::filesystem::create_directories(path_.parent_path(), ec);
    if (ec) throw base::FileError(path_.string(), "cannot create its folder: " + ec.message());
  }
  errno = 0;
  out_.open(temporary_, binary ? std::ios::out | std::ios::binary | std::ios::trunc : std::ios::out | std::ios::trunc);
  if (!out_) throw base::FileError(path_.string(), "cannot write (" + system_reason(errno, temporary_) + ")");
}

OutputFile::~OutputFile() {
  if (committed_) return;
  out_.close();
  std::error_code ec;
  std::filesystem::remove(temporary_, ec);
}

void OutputFile::commit() {
  errno = 0;
  out_.flush();
  const bool written = static_cast<bool>(out_);
  const int error = errno;
  out_.close();
  if (!written || !out_) {
    const std::string reason = system_reason(error, temporary_);
    std::error_code ec;
    std::filesystem::remove(temporary_, ec);
    committed_ = true;  // nothing left to remove
    throw base::FileError(path_.string(), "write failed: " + reason);
  }
  committed_ = true;
  commit_temporary(temporary_, path_);
}

void commit_temporary(const std::filesystem::path& temporary, const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw base::FileError(path.string(), "cannot rename from " + temporary.filename().string() + ": " + ec.message());
  }
}

void write_text_file(const std::filesystem::path& path, const std::string& text) {
  OutputFile file(path);
  file.stream() << text;
  file.commit();
}

}  // namespace overtake::io
