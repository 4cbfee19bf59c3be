#include "overtake/base/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "overtake/base/error.hpp"

namespace overtake::base {

namespace {

std::string size_text(std::uintmax_t bytes) {
  if (bytes >= (1u << 20)) return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

// Opens without blocking (a FIFO with no writer would block a plain open) and checks the kind.
int open_regular(const std::filesystem::path& path, const std::string& what, struct stat& st) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    if (error == ENOENT) throw InputError(path.string(), "", "no such " + what);
    throw InputError(path.string(), "", "cannot open the " + what + ": " + std::strerror(error));
  }
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    const bool folder = S_ISDIR(st.st_mode);
    ::close(fd);
    throw InputError(path.string(), "", std::string(folder ? "is a folder" : "is not a regular file (a FIFO, socket or device)") +
                                            ", expected a " + what);
  }
  return fd;
}

}  // namespace

std::string read_input_file(const std::filesystem::path& path, const std::string& what, std::uintmax_t max_bytes) {
  struct stat st {};
  const int fd = open_regular(path, what, st);
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) {
    ::close(fd);
    throw InputError(path.string(), "", "the " + what + " is " + size_text(static_cast<std::uintmax_t>(st.st_size)) +
                                            ", more than the " + size_text(max_bytes) + " allowed");
  }
  std::string text;
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      throw InputError(path.string(), "", "cannot read the " + what + ": " + std::strerror(error));
    }
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > max_bytes) {  // a file that grows while it is read
      ::close(fd);
      throw InputError(path.string(), "", "the " + what + " is larger than the " + size_text(max_bytes) + " allowed");
    }
  }
  ::close(fd);
  return text;
}

void check_input_file(const std::filesystem::path& path, const std::string& what) {
  struct stat st {};
  ::close(open_regular(path, what, st));
}

std::string input_file_problem(const std::filesystem::path& path, const std::string& what) {
  try {
    check_input_file(path, what);
  } catch (const InputError& e) {
    const std::string m = e.what();
    const std::string prefix = path.string() + ": ";
    return m.rfind(prefix, 0) == 0 ? m.substr(prefix.size()) : m;
  }
  return {};
}

}  // namespace overtake::base
