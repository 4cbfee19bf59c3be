#include "overtake/base/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <tuple>
#include <vector>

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

namespace {
constexpr std::uint64_t kFnvOffsetBasis = 14695981039346656037ull;
constexpr std::uint64_t kFnvPrime = 1099511628211ull;
}  // namespace

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = kFnvOffsetBasis;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= kFnvPrime;
  }
  return h;
}

std::uint64_t fnv1a64_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BadFile(path.string(), "cannot open to compute its checksum");
  std::uint64_t h = kFnvOffsetBasis;
  std::vector<char> block(1 << 20);
  while (in) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= static_cast<unsigned char>(block[static_cast<std::size_t>(i)]);
      h *= kFnvPrime;
    }
  }
  return h;
}

std::string file_fingerprint(const std::filesystem::path& path) {
  struct Key {
    std::string path;
    std::uintmax_t size;
    std::filesystem::file_time_type time;
    bool operator<(const Key& o) const { return std::tie(path, size, time) < std::tie(o.path, o.size, o.time); }
  };
  static std::mutex mutex;
  static std::map<Key, std::string> known;
  std::error_code ec;
  const Key key{std::filesystem::absolute(path, ec).string(), std::filesystem::file_size(path, ec), std::filesystem::last_write_time(path, ec)};
  if (ec) throw BadFile(path.string(), "cannot read to compute its checksum: " + ec.message());
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (const auto it = known.find(key); it != known.end()) return it->second;
  }
  std::string hex = to_hex(fnv1a64_file(path));
  const std::lock_guard<std::mutex> lock(mutex);
  return known.emplace(key, std::move(hex)).first->second;
}

std::string to_hex(std::uint64_t value) {
  static constexpr const char* kDigits = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, value >>= 4) s[static_cast<std::size_t>(i)] = kDigits[value & 0xf];
  return s;
}

}  // namespace overtake::base
