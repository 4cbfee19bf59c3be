// Progress of long work on stderr: a bar with the fraction done, named figures and an ETA, or
// one JSON object per line for scripts (--progress json), or nothing (--progress none).
//
//   ProgressBar bar("fom", total_steps, ProgressStyle::bar);
//   bar.update(step, {{"t", t, "s"}, {"X/L", xl, ""}, {"Co", courant, ""}});
//   bar.finish();
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace overtake::io {

enum class ProgressStyle { bar, json, none };

struct ProgressField {
  std::string name;
  double value = 0.0;
  std::string unit;
};

/// Progress on `out`. The bar redraws in place only on a terminal; written to a file or a pipe
/// (a log, a batch job) it becomes plain lines, one every kPlainLineSeconds.
class ProgressBar {
 public:
  static constexpr double kPlainLineSeconds = 10.0;
  ProgressBar(std::string label, std::int64_t total, ProgressStyle style, std::FILE* out = stderr);
  /// Reports `done` of `total` units; redraws at most 5 times a second (JSON: once a second,
  /// plain lines: once every kPlainLineSeconds).
  void update(std::int64_t done, const std::vector<ProgressField>& fields = {});
  /// Units already done when the work was resumed (they do not count toward the rate).
  void set_resumed_from(std::int64_t done) { resumed_from_ = done; }
  void finish(const std::vector<ProgressField>& fields = {});
  /// Seconds left at the current rate (negative when unknown).
  double eta_seconds(std::int64_t done) const;

 private:
  void draw(std::int64_t done, const std::vector<ProgressField>& fields, bool final);
  std::string label_;
  std::int64_t total_;
  std::int64_t resumed_from_ = 0;
  ProgressStyle style_;
  std::FILE* out_;
  bool terminal_;  // out_ is a terminal: the bar redraws in place
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  bool drawn_ = false;
};

std::string format_duration(double seconds);

}  // namespace overtake::io
