// The shipped sedan's spec as text, its relative paths made absolute, for tests that write a
// variant of it elsewhere (another vehicle's size); and a replacement that must find its text.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

namespace overtake::testing {

inline std::string sedan_spec_text() {
  std::ifstream in(std::string(OVERTAKE_SOURCE_DIR) + "/data/vehicles/sedan.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t at = text.find("../"); at != std::string::npos; at = text.find("../", at))
    text.replace(at, 3, std::string(OVERTAKE_SOURCE_DIR) + "/data/");
  return text;
}

inline void replace_once(std::string& text, const std::string& what, const std::string& with) {
  const std::size_t at = text.find(what);
  EXPECT_NE(at, std::string::npos) << what;
  if (at != std::string::npos) text.replace(at, what.size(), with);
}

}  // namespace overtake::testing
