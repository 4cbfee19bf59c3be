// The tests' main: every test process works in a scratch folder of its own, set as TMPDIR (which
// std::filesystem::temp_directory_path and the CLI processes the tests start both read), removed
// when all its tests pass and kept, its path printed, when one fails.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  namespace fs = std::filesystem;
  const char* parent = std::getenv("TMPDIR");
  const fs::path scratch = fs::path(parent && *parent ? parent : "/tmp") / ("overtake_tests_" + std::to_string(::getpid()));
  std::error_code ec;
  fs::create_directories(scratch, ec);
  if (ec) {
    std::fprintf(stderr, "cannot create the tests' scratch folder %s: %s\n", scratch.c_str(), ec.message().c_str());
    return 1;
  }
  ::setenv("TMPDIR", scratch.c_str(), 1);
  const int rc = RUN_ALL_TESTS();
  if (rc == 0)
    fs::remove_all(scratch, ec);
  else
    std::fprintf(stderr, "the failed tests' files are kept in %s\n", scratch.c_str());
  return rc;
}
