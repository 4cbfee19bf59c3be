#include "overtake/io/progress.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <unistd.h>

namespace overtake::io {

ProgressBar::ProgressBar(std::string label, std::int64_t total, ProgressStyle style, std::FILE* out)
    : label_(std::move(label)), total_(std::max<std::int64_t>(total, 1)), style_(style), out_(out),
      terminal_(out != nullptr && ::isatty(::fileno(out)) == 1), start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

double ProgressBar::eta_seconds(std::int64_t done) const {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double progressed = static_cast<double>(done - resumed_from_);
  if (progressed <= 0.0 || elapsed <= 0.0) return -1.0;
  return elapsed / progressed * static_cast<double>(total_ - done);
}

std::string format_duration(double s) {
  if (s < 0.0 || !std::isfinite(s)) return "--:--";
  const auto total = static_cast<long long>(std::llround(s));
  char buf[32];
  if (total >= 3600) std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", total / 3600, (total / 60) % 60, total % 60);
  else std::snprintf(buf, sizeof buf, "%02lld:%02lld", total / 60, total % 60);
  return buf;
}

void ProgressBar::update(std::int64_t done, const std::vector<ProgressField>& fields) {
  if (style_ == ProgressStyle::none) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_draw_).count();
  const double period = style_ == ProgressStyle::json ? 1.0 : terminal_ ? 0.2 : kPlainLineSeconds;
  if (drawn_ && since < period) return;
  last_draw_ = now;
  draw(done, fields, false);
}

void ProgressBar::finish(const std::vector<ProgressField>& fields) {
  if (style_ == ProgressStyle::none) return;
  draw(total_, fields, true);
}

void ProgressBar::draw(std::int64_t done, const std::vector<ProgressField>& fields, bool final) {
  drawn_ = true;
  const double frac = std::clamp(static_cast<double>(done) / static_cast<double>(total_), 0.0, 1.0);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta = final ? 0.0 : eta_seconds(done);
  std::ostringstream s;
  if (style_ == ProgressStyle::json) {
    s << "{\"task\":\"" << label_ << "\",\"done\":" << done << ",\"total\":" << total_ << ",\"fraction\":" << frac
      << ",\"elapsed_s\":" << elapsed << ",\"eta_s\":" << eta;
    for (const auto& f : fields) s << ",\"" << f.name << "\":" << (std::isfinite(f.value) ? f.value : 0.0);
    s << ",\"final\":" << (final ? "true" : "false") << "}\n";
  } else {
    const int width = 28;
    const int filled = static_cast<int>(frac * width);
    s << (terminal_ ? "\r" : "") << label_ << " [" << std::string(static_cast<std::size_t>(filled), '#')
      << std::string(static_cast<std::size_t>(width - filled), '.') << "] ";
    char pct[16];
    std::snprintf(pct, sizeof pct, "%5.1f%%", 100.0 * frac);
    s << pct;
    for (const auto& f : fields) {
      char buf[64];
      std::snprintf(buf, sizeof buf, " %s=%.4g%s", f.name.c_str(), f.value, f.unit.c_str());
      s << buf;
    }
    s << " elapsed " << format_duration(elapsed) << " ETA " << format_duration(eta);
    if (terminal_) s << "   ";
    if (final || !terminal_) s << "\n";
  }
  const std::string text = s.str();
  std::fwrite(text.data(), 1, text.size(), out_);
  std::fflush(out_);
}

}  // namespace overtake::io
