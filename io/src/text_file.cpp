#include "overtake/io/text_file.hpp"

#include <unistd.h>

#include <fstream>

#include "overtake/base/error.hpp"

namespace overtake::io {

void write_text_file(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp);
    if (!out) throw base::FileError(path.string(), "cannot write");
    out << text;
    if (!out) throw base::FileError(path.string(), "write failed");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace overtake::io
