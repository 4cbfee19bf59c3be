// Plots are written as real PNG files, atomically; the progress bar reports fraction and ETA.
#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "overtake/io/plot.hpp"
#include "overtake/io/progress.hpp"

namespace fs = std::filesystem;
using namespace overtake::io;

namespace {
fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("overtake_test_plot_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}
bool is_png(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  return in && sig[0] == '\x89' && sig[1] == 'P' && sig[2] == 'N' && sig[3] == 'G';
}
}  // namespace

TEST(Plot, WritesAPngWithSeveralPanels) {
  Figure fig;
  fig.title = "test";
  std::vector<double> x, y1, y2;
  for (int i = 0; i < 200; ++i) {
    x.push_back(-6.0 + 0.04 * i);
    y1.push_back(std::sin(x.back()));
    y2.push_back(std::exp(-x.back() * x.back()));
  }
  Panel& p = fig.add_panel("X/L [-]", "F [N]");
  p.add_line("two-way", x, y1);
  p.add_line("uncoupled", x, y2, true);
  Panel& q = fig.add_panel("mode number [-]", "sigma [-]");
  q.log_y = true;
  q.add_line("energy", x, y2);
  const fs::path out = scratch("fig.png");
  write_png(fig, out);
  EXPECT_TRUE(is_png(out));
  EXPECT_GT(fs::file_size(out), 5000u);
  for (const auto& e : fs::directory_iterator(out.parent_path())) EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos);
  // An axis without its unit is a programming error, caught before anything is written.
  Figure bare;
  bare.add_panel("t [s]", "side force").add_line("car1", x, y1);
  EXPECT_THROW(write_png(bare, scratch("bare.png")), std::logic_error);
  EXPECT_FALSE(fs::exists(scratch("bare.png")));
}

// The legend goes where the lines are not: a curve that rises to the right leaves the top left and
// the bottom right free (top left first), one that falls leaves the top right.
TEST(Plot, TheLegendTakesTheCornerTheLinesLeaveFree) {
  std::vector<double> x, up, down;
  for (int i = 0; i <= 100; ++i) {
    x.push_back(0.01 * i);
    up.push_back(x.back() * x.back());
    down.push_back(1.0 - x.back() * x.back());
  }
  Panel p;
  p.add_line("rising", x, up);
  EXPECT_EQ(legend_corner(p, 0.0, 1.0, 0.0, 1.0, 0.27, 0.25), LegendPlace::top_left);
  Panel q;
  q.add_line("falling", x, down);
  EXPECT_EQ(legend_corner(q, 0.0, 1.0, 0.0, 1.0, 0.27, 0.25), LegendPlace::top_right);
  // Nothing in any corner: the first, top right.
  Panel r;
  r.add_line("flat", x, std::vector<double>(x.size(), 0.5));
  EXPECT_EQ(legend_corner(r, 0.0, 1.0, 0.0, 1.0, 0.27, 0.25), LegendPlace::top_right);
}

TEST(Plot, WritesAColourMap) {
  ColourMap m{"risk", "wind speed [m/s]", "direction [deg]", "clearance [m]", {0, 5, 10}, {-90, 90}, {1, 0.9, 0.7, 1.1, 1.0, 0.8}, {}};
  const fs::path out = scratch("map.png");
  write_png(m, out);
  EXPECT_TRUE(is_png(out));
}

TEST(Progress, JsonLinesCarryFractionFieldsAndEta) {
  const fs::path path = scratch("progress.txt");
  FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  {
    ProgressBar bar("fom", 100, ProgressStyle::json, f);
    bar.update(25, {{"X/L", -3.5, ""}});
    bar.finish({{"X/L", 2.0, ""}});
  }
  std::fclose(f);
  std::ifstream in(path);
  std::string first, last;
  std::getline(in, first);
  std::getline(in, last);
  EXPECT_NE(first.find("\"task\":\"fom\""), std::string::npos) << first;
  EXPECT_NE(first.find("\"fraction\":0.25"), std::string::npos) << first;
  EXPECT_NE(first.find("\"X/L\":-3.5"), std::string::npos) << first;
  EXPECT_NE(last.find("\"final\":true"), std::string::npos) << last;
}

// Written to a file (a log, a batch job's output), the bar is plain lines, not redraws: no
// carriage return, and not one line per update.
TEST(Progress, ABarIntoAFileIsPlainLines) {
  const fs::path path = scratch("bar.txt");
  FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  {
    ProgressBar bar("fom", 1000, ProgressStyle::bar, f);
    for (int k = 1; k <= 1000; ++k) bar.update(k, {{"t", 0.001 * k, "s"}});
    bar.finish();
  }
  std::fclose(f);
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.find('\r'), std::string::npos) << text;
  const auto lines = std::count(text.begin(), text.end(), '\n');
  EXPECT_GE(lines, 2) << text;  // the first update and the last line
  EXPECT_LE(lines, 3) << text;  // not 1000: one line per ProgressBar::kPlainLineSeconds
  EXPECT_NE(text.find("100.0%"), std::string::npos) << text;
}

TEST(Progress, EtaIsUnknownBeforeAnyProgressAndFormatsDurations) {
  ProgressBar bar("x", 10, ProgressStyle::none);
  EXPECT_LT(bar.eta_seconds(0), 0.0);
  EXPECT_EQ(format_duration(-1.0), "--:--");
  EXPECT_EQ(format_duration(75.0), "01:15");
  EXPECT_EQ(format_duration(3725.0), "1:02:05");
}
