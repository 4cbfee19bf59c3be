// Line plots written as PNG files (PLplot's cairo driver), for the pictures engineers look at:
// force and motion histories, singular-value decay, ROM-versus-full-order overlays, risk maps.
//
//   Figure fig{"Car 1 side force"};
//   Panel& p = fig.add_panel("X/L [-]", "Fy [N]");
//   p.add_line("two-way", xs, ys);
//   write_png(fig, "out/side_force.png");   // atomic: temporary name, then rename
#pragma once

#include <filesystem>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

namespace overtake::io {

struct Line {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
  bool dashed = false;
  bool markers = false;  ///< points instead of a line
  bool joined = false;   ///< with markers: the points joined by a line too
  int colour_of = -1;    ///< >= 0: drawn in the colour of that earlier line of the panel (an ensemble's members)
};
// A line with an empty label gets no legend entry.

/// Where a panel puts its legend (inside the axes); best: the corner that covers the fewest of the
/// panel's points (legend_corner); none: no legend (e.g. panels sharing one).
enum class LegendPlace { best, top_right, top_left, bottom_right, bottom_left, none };

struct Panel {
  std::string x_label;
  std::string y_label;
  std::string title;
  std::vector<Line> lines;
  bool log_y = false;
  std::optional<std::pair<double, double>> x_range;
  std::optional<std::pair<double, double>> y_range;
  LegendPlace legend = LegendPlace::best;
  Line& add_line(std::string label, std::vector<double> x, std::vector<double> y, bool dashed = false);
};

/// The corner for a legend `width` x `height` (fractions of the axes) over the axes
/// [x0, x1] x [y0, y1] (log10 of y on a log panel) that covers the fewest of the panel's points
/// (the midpoints of its segments counted too); ties in the order top right, top left, bottom
/// right, bottom left.
LegendPlace legend_corner(const Panel& panel, double x0, double x1, double y0, double y1, double width, double height);

/// A filled map of `value[iy * nx + ix]` over a regular grid (risk maps).
/// What makes a map cell's result one not to trust at face value: flags, or-ed.
enum CellMark : std::uint8_t {
  kMarkNone = 0,
  kMarkOutsideEnvelope = 1,  ///< drawn hatched: the model extrapolated
  kMarkContact = 2,          ///< "C": two cars touched (the study ended there)
  kMarkLeftRoad = 4,         ///< "R": a car left the road
};

/// A map of one value over two grid keys. Grid values that are not evenly spaced are drawn as
/// equal cells, each labelled with its value (no cell spans values that were not run).
struct ColourMap {
  std::string title, x_label, y_label, value_label;
  std::vector<double> x;      ///< nx grid values
  std::vector<double> y;      ///< ny grid values
  std::vector<double> value;  ///< ny * nx
  std::vector<std::uint8_t> mark;  ///< ny * nx CellMark flags (empty: none); a legend says what they mean
};

struct Figure {
  std::string title;
  std::deque<Panel> panels{};  ///< stacked top to bottom (a deque: add_panel keeps earlier references valid)
  int width_px = 1100;
  int height_px_per_panel = 330;
  /// Both labels name their unit in brackets ("side force Fy [N]", "C_D [-]"): write_png checks.
  Panel& add_panel(std::string x_label, std::string y_label, std::string title = "");
};

/// Writes `figure` to `path` (PNG). Throws FileError when the file cannot be written.
void write_png(const Figure& figure, const std::filesystem::path& path);
void write_png(const ColourMap& map, const std::filesystem::path& path);

}  // namespace overtake::io
