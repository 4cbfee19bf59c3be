// Errors and exit codes shared by every module.
//
// Bad user input throws InputError, whose message names the file, the key path, the bad value
// and what is allowed, e.g.
//   data/scenarios/x.yaml: wind.speed (line 12): expected a finite number >= 0, got '-3'
// Internal invariants that guard data use OVERTAKE_CHECK, which stays on in release builds.
#pragma once

#include <stdexcept>
#include <string>

namespace overtake::base {

/// Process exit status of the `overtake` executable and its subcommands.
enum class ExitCode : int {
  ok = 0,
  failure = 1,          ///< a run failed for a reason other than the ones below
  bad_input = 2,        ///< bad command line, scenario, spec or model file
  not_available = 3,    ///< what was asked for is not available yet (NotAvailable); nothing was run
  diverged = 4,         ///< a simulation diverged; its last good checkpoint is kept
  check_failed = 5,     ///< verification errors beyond their thresholds
  interrupted = 130,    ///< stopped by SIGINT/SIGTERM after writing a checkpoint
};

constexpr int to_int(ExitCode code) { return static_cast<int>(code); }

/// Bad user input: a file, a key path inside it, and what was expected.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string key_path, std::string message);
  const std::string& file() const { return file_; }
  const std::string& key_path() const { return key_path_; }

 private:
  std::string file_;
  std::string key_path_;
};

/// An I/O failure on a named file (HDF5, CSV, PNG).
class FileError : public std::runtime_error {
 public:
  FileError(std::string file, std::string message);
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

/// An input file that cannot be used: unreadable, not a regular file, corrupt (a failed
/// checksum, non-finite values), of another kind or inconsistent. Exit status 2 (bad input),
/// where a FileError on an output (a full disk) is 1.
class BadFile : public FileError {
 public:
  using FileError::FileError;
};

/// A valid request for what the product cannot do yet (a 3D overtaking run, say): exit status 3,
/// nothing run. The message says what is not available and what can be done instead.
class NotAvailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A broken internal invariant (a bug, not bad input).
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] void fail_check(const char* expression, const char* file, int line, const std::string& what);

}  // namespace overtake::base

/// Always-on invariant check (never compiled out, unlike assert).
#define OVERTAKE_CHECK(cond, what)                                              \
  do {                                                                          \
    if (!(cond)) ::overtake::base::fail_check(#cond, __FILE__, __LINE__, (what)); \
  } while (false)
