// Whole text files written atomically: under a temporary name (<file>.tmp-<pid>), then renamed,
// so no file is ever left half-written under its final name.
#pragma once

#include <filesystem>
#include <string>

namespace overtake::io {

/// Writes `text` to `path` atomically; a failed open or write is a FileError naming `path`.
void write_text_file(const std::filesystem::path& path, const std::string& text);

}  // namespace overtake::io
