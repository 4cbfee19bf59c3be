#include "overtake/io/plot.hpp"

#include <plstream.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>

#include "overtake/base/error.hpp"
#include "overtake/io/text_file.hpp"

namespace overtake::io {

Line& Panel::add_line(std::string label, std::vector<double> x, std::vector<double> y, bool dashed) {
  lines.push_back(Line{std::move(label), std::move(x), std::move(y), dashed, false});
  return lines.back();
}

Panel& Figure::add_panel(std::string x_label, std::string y_label, std::string panel_title) {
  panels.push_back(Panel{std::move(x_label), std::move(y_label), std::move(panel_title), {}, false, {}, {}, LegendPlace::best});
  return panels.back();
}

namespace {

// A colour-blind-safe palette (Okabe & Ito 2008), indices 2.. of PLplot's colour map 0.
constexpr int kPalette[][3] = {{0, 114, 178}, {213, 94, 0}, {0, 158, 115}, {204, 121, 167},
                               {230, 159, 0}, {86, 180, 233}, {0, 0, 0}, {240, 228, 66}};
constexpr int kPaletteSize = 8;
constexpr int kGridColour = 10;

// The plot library reports no write errors: a PNG is complete when its last chunk is IEND.
bool complete_png(const std::filesystem::path& file) {
  static const unsigned char kEnd[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  in.seekg(-12, std::ios::end);
  unsigned char tail[12];
  if (!in.read(reinterpret_cast<char*>(tail), 12)) return false;
  return std::equal(std::begin(kEnd), std::end(kEnd), tail);
}

void commit(const std::filesystem::path& tmp, const std::filesystem::path& path) {
  if (!complete_png(tmp)) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw base::FileError(path.string(), "the plot could not be written completely (a full disk or a size limit?)");
  }
  commit_temporary(tmp, path);
}

std::unique_ptr<plstream> open_stream(const std::filesystem::path& tmp, int width, int height) {
  if (!tmp.parent_path().empty()) std::filesystem::create_directories(tmp.parent_path());
  auto pls = std::make_unique<plstream>();
  pls->sdev("pngcairo");
  pls->sfnam(tmp.c_str());
  pls->spage(0, 0, width, height, 0, 0);
  pls->scolbg(255, 255, 255);
  pls->scol0(1, 0, 0, 0);  // axes and text: black
  for (int i = 0; i < kPaletteSize; ++i) pls->scol0(2 + i, kPalette[i][0], kPalette[i][1], kPalette[i][2]);
  pls->scol0(kGridColour, 215, 215, 215);
  pls->init();
  // Colour map 1 for filled maps: viridis key colours (perceptually uniform, colour-blind safe).
  PLFLT pos[5] = {0.0, 0.25, 0.5, 0.75, 1.0};
  PLFLT r[5] = {68 / 255.0, 59 / 255.0, 33 / 255.0, 94 / 255.0, 253 / 255.0};
  PLFLT g[5] = {1 / 255.0, 82 / 255.0, 145 / 255.0, 201 / 255.0, 231 / 255.0};
  PLFLT b[5] = {84 / 255.0, 139 / 255.0, 140 / 255.0, 98 / 255.0, 37 / 255.0};
  pls->scmap1l(true, 5, pos, r, g, b, nullptr);
  return pls;
}

std::pair<double, double> padded(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {0.0, 1.0};
  if (hi - lo < 1e-12 * std::max(1.0, std::fabs(hi))) {
    const double d = std::max(1e-6, 0.05 * std::fabs(hi));
    return {lo - d, hi + d};
  }
  const double pad = 0.05 * (hi - lo);
  return {lo - pad, hi + pad};
}

}  // namespace

LegendPlace legend_corner(const Panel& panel, double x0, double x1, double y0, double y1, double width, double height) {
  constexpr std::array<LegendPlace, 4> corners{LegendPlace::top_right, LegendPlace::top_left, LegendPlace::bottom_right,
                                               LegendPlace::bottom_left};
  std::array<std::size_t, 4> covered{};
  if (!(x1 > x0) || !(y1 > y0)) return corners[0];
  auto count = [&](double x, double y) {
    const double u = (x - x0) / (x1 - x0), v = (y - y0) / (y1 - y0);  // axes fractions, v up
    const bool right = u >= 1.0 - width, left = u <= width, top = v >= 1.0 - height, bottom = v <= height;
    if (top && right) ++covered[0];
    if (top && left) ++covered[1];
    if (bottom && right) ++covered[2];
    if (bottom && left) ++covered[3];
  };
  for (const Line& l : panel.lines) {
    bool have = false;
    double px = 0.0, py = 0.0;
    for (std::size_t i = 0; i < std::min(l.x.size(), l.y.size()); ++i) {
      if (!std::isfinite(l.x[i]) || !std::isfinite(l.y[i]) || (panel.log_y && l.y[i] <= 0.0)) {
        have = false;
        continue;
      }
      const double x = l.x[i], y = panel.log_y ? std::log10(l.y[i]) : l.y[i];
      count(x, y);
      if (have) count(0.5 * (x + px), 0.5 * (y + py));
      px = x;
      py = y;
      have = true;
    }
  }
  std::size_t best = 0;
  for (std::size_t c = 1; c < corners.size(); ++c)
    if (covered[c] < covered[best]) best = c;
  return corners[best];
}

void write_png(const Figure& figure, const std::filesystem::path& path) {
  OVERTAKE_CHECK(!figure.panels.empty(), "a figure needs at least one panel");
  // Every axis says its unit, in brackets ("[N]", "[-]" for a ratio): a reader must never guess.
  for (const Panel& p : figure.panels)
    for (const std::string* label : {&p.x_label, &p.y_label})
      OVERTAKE_CHECK(label->find('[') != std::string::npos && label->find(']') != std::string::npos,
                     "the axis '" + *label + "' of " + path.filename().string() + " names no unit");
  const auto tmp = temporary_path_for(path);
  {
    const int rows = static_cast<int>(figure.panels.size());
    auto pls = open_stream(tmp, figure.width_px, figure.height_px_per_panel * rows);
    pls->ssub(1, rows);
    pls->schr(0.0, 0.8);
    for (std::size_t pi = 0; pi < figure.panels.size(); ++pi) {
      const Panel& p = figure.panels[pi];
      double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
      for (const Line& l : p.lines)
        for (std::size_t i = 0; i < std::min(l.x.size(), l.y.size()); ++i) {
          if (!std::isfinite(l.x[i]) || !std::isfinite(l.y[i])) continue;
          if (p.log_y && l.y[i] <= 0.0) continue;
          xmin = std::min(xmin, l.x[i]);
          xmax = std::max(xmax, l.x[i]);
          const double y = p.log_y ? std::log10(l.y[i]) : l.y[i];
          ymin = std::min(ymin, y);
          ymax = std::max(ymax, y);
        }
      auto [x0, x1] = p.x_range ? *p.x_range : std::pair<double, double>(xmin, xmax);
      if (!p.x_range && std::isfinite(x0)) std::tie(x0, x1) = std::pair<double, double>(x0, x1 > x0 ? x1 : x0 + 1.0);
      auto [y0, y1] = p.y_range ? *p.y_range : padded(ymin, ymax);
      if (!std::isfinite(x0) || !std::isfinite(x1)) std::tie(x0, x1) = std::pair<double, double>(0.0, 1.0);
      pls->adv(0);
      pls->vsta();
      pls->wind(x0, x1, y0, y1);
      pls->col0(kGridColour);
      pls->width(1.0);
      pls->box("g", 0.0, 0, "g", 0.0, 0);
      pls->col0(1);
      pls->box("bcnst", 0.0, 0, p.log_y ? "bcnstlv" : "bcnstv", 0.0, 0);
      std::string title = p.title;
      if (pi == 0 && !figure.title.empty()) title = figure.title + (title.empty() ? "" : " - " + title);
      pls->lab(p.x_label.c_str(), p.y_label.c_str(), title.c_str());
      std::vector<std::string> labels;
      std::vector<PLINT> colours, styles, opts;
      for (std::size_t li = 0; li < p.lines.size(); ++li) {
        const Line& l = p.lines[li];
        const std::size_t slot = l.colour_of >= 0 && static_cast<std::size_t>(l.colour_of) < li ? static_cast<std::size_t>(l.colour_of) : li;
        const int colour = 2 + static_cast<int>(slot % kPaletteSize);
        pls->col0(colour);
        pls->width(2.0);
        pls->lsty(l.dashed ? 2 : 1);
        std::vector<double> xs, ys;
        auto flush = [&] {
          if (xs.size() > 1 && (!l.markers || l.joined)) pls->line(static_cast<PLINT>(xs.size()), xs.data(), ys.data());
          if (!xs.empty() && l.markers) pls->poin(static_cast<PLINT>(xs.size()), xs.data(), ys.data(), 17);
          xs.clear();
          ys.clear();
        };
        for (std::size_t i = 0; i < std::min(l.x.size(), l.y.size()); ++i) {
          const bool ok = std::isfinite(l.x[i]) && std::isfinite(l.y[i]) && (!p.log_y || l.y[i] > 0.0);
          if (!ok) {
            flush();
            continue;
          }
          xs.push_back(l.x[i]);
          ys.push_back(p.log_y ? std::log10(l.y[i]) : l.y[i]);
        }
        flush();
        pls->lsty(1);
        if (l.label.empty()) continue;
        labels.push_back(l.label);
        colours.push_back(colour);
        styles.push_back(l.dashed ? 2 : 1);
        opts.push_back(l.markers ? (l.joined ? PL_LEGEND_SYMBOL | PL_LEGEND_LINE : PL_LEGEND_SYMBOL) : PL_LEGEND_LINE);
      }
      if (!labels.empty() && p.legend != LegendPlace::none) {
        // The legend's size as a fraction of the axes: about a quarter of the width, a line of
        // text per entry (measured on the figures' 1100 x 330 panels).
        const LegendPlace at = p.legend == LegendPlace::best
                                   ? legend_corner(p, x0, x1, y0, y1, 0.27, 0.05 + 0.09 * static_cast<double>(labels.size()))
                                   : p.legend;
        const PLINT place = (at == LegendPlace::top_right || at == LegendPlace::top_left ? PL_POSITION_TOP : PL_POSITION_BOTTOM) |
                            (at == LegendPlace::top_right || at == LegendPlace::bottom_right ? PL_POSITION_RIGHT : PL_POSITION_LEFT) |
                            PL_POSITION_INSIDE;
        std::vector<const char*> texts;
        for (const auto& s : labels) texts.push_back(s.c_str());
        std::vector<PLINT> text_colours(labels.size(), 1), box_colours(labels.size(), 0), box_patterns(labels.size(), 0);
        std::vector<PLFLT> box_scales(labels.size(), 1.0), line_widths(labels.size(), 2.0), box_widths(labels.size(), 1.0);
        std::vector<PLINT> symbol_numbers(labels.size(), 3);
        std::vector<PLFLT> symbol_scales(labels.size(), 1.0);
        std::vector<const char*> symbols(labels.size(), "#(728)");
        PLFLT lw = 0, lh = 0;
        pls->col0(1);
        pls->width(1.0);
        pls->legend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, place,
                    0.01, 0.01, 0.1, 0, 1, 1, 0, 0, static_cast<PLINT>(labels.size()), opts.data(), 1.0, 0.8, 2.0, 0.0,
                    text_colours.data(), texts.data(), box_colours.data(), box_patterns.data(), box_scales.data(),
                    box_widths.data(), colours.data(), styles.data(), line_widths.data(), colours.data(),
                    symbol_scales.data(), symbol_numbers.data(), symbols.data());
      }
    }
  }  // the stream's destructor finishes the PNG
  commit(tmp, path);
}

void write_png(const ColourMap& map, const std::filesystem::path& path) {
  const std::size_t nx = map.x.size(), ny = map.y.size();
  OVERTAKE_CHECK(nx >= 1 && ny >= 1 && map.value.size() == nx * ny, "colour map needs nx * ny values");
  const auto tmp = temporary_path_for(path);
  {
    auto pls = open_stream(tmp, 900, 700);
    pls->schr(0.0, 0.8);
    double vmin = std::numeric_limits<double>::infinity(), vmax = -vmin;
    for (double v : map.value)
      if (std::isfinite(v)) {
        vmin = std::min(vmin, v);
        vmax = std::max(vmax, v);
      }
    if (!std::isfinite(vmin)) vmin = 0.0, vmax = 1.0;
    if (vmax - vmin < 1e-12) vmax = vmin + 1.0;
    // Cell edges halfway between the grid values when they are evenly spaced; otherwise one
    // equal cell per value, at its index, labelled with the value below.
    auto even = [](const std::vector<double>& c) {
      if (c.size() < 3) return true;
      const double step = c[1] - c[0];
      for (std::size_t i = 2; i < c.size(); ++i)
        if (std::fabs((c[i] - c[i - 1]) - step) > 1e-6 * std::max(1.0, std::fabs(step))) return false;
      return true;
    };
    const bool even_x = even(map.x), even_y = even(map.y);
    std::vector<double> at_x = map.x, at_y = map.y;
    if (!even_x)
      for (std::size_t i = 0; i < nx; ++i) at_x[i] = static_cast<double>(i);
    if (!even_y)
      for (std::size_t i = 0; i < ny; ++i) at_y[i] = static_cast<double>(i);
    auto edges = [](const std::vector<double>& c) {
      std::vector<double> e(c.size() + 1);
      if (c.size() == 1) return std::vector<double>{c[0] - 0.5, c[0] + 0.5};
      for (std::size_t i = 1; i < c.size(); ++i) e[i] = 0.5 * (c[i - 1] + c[i]);
      e.front() = c.front() - (e[1] - c.front());
      e.back() = c.back() + (c.back() - e[c.size() - 1]);
      return e;
    };
    const auto ex = edges(at_x), ey = edges(at_y);
    pls->adv(0);
    pls->vpor(0.1, 0.8, 0.22, 0.9);
    pls->wind(ex.front(), ex.back(), ey.front(), ey.back());
    for (std::size_t iy = 0; iy < ny; ++iy)
      for (std::size_t ix = 0; ix < nx; ++ix) {
        const double v = map.value[iy * nx + ix];
        if (!std::isfinite(v)) continue;
        pls->col1((v - vmin) / (vmax - vmin));
        PLFLT px[4] = {ex[ix], ex[ix + 1], ex[ix + 1], ex[ix]};
        PLFLT py[4] = {ey[iy], ey[iy], ey[iy + 1], ey[iy + 1]};
        pls->fill(4, px, py);
      }
    // Marked cells: hatched outside the envelope, lettered for the events.
    bool any_envelope = false, any_contact = false, any_road = false;
    if (map.mark.size() == nx * ny) {
      pls->col0(1);
      for (std::size_t iy = 0; iy < ny; ++iy)
        for (std::size_t ix = 0; ix < nx; ++ix) {
          const std::uint8_t m = map.mark[iy * nx + ix];
          PLFLT px[4] = {ex[ix], ex[ix + 1], ex[ix + 1], ex[ix]};
          PLFLT py[4] = {ey[iy], ey[iy], ey[iy + 1], ey[iy + 1]};
          if (m & kMarkOutsideEnvelope) {
            any_envelope = true;
            pls->psty(3);
            pls->fill(4, px, py);
            pls->psty(0);
          }
          std::string letters;
          if (m & kMarkContact) letters += "C", any_contact = true;
          if (m & kMarkLeftRoad) letters += "R", any_road = true;
          if (letters.empty()) continue;
          // White on the dark end of the colour map, black elsewhere.
          const double v = map.value[iy * nx + ix];
          pls->col0(std::isfinite(v) && (v - vmin) / (vmax - vmin) < 0.4 ? 0 : 1);
          pls->ptex(0.5 * (ex[ix] + ex[ix + 1]), 0.5 * (ey[iy] + ey[iy + 1]), 1.0, 0.0, 0.5, letters.c_str());
          pls->col0(1);
        }
    }
    pls->col0(1);
    pls->box(even_x ? "bcnst" : "bc", 0.0, 0, even_y ? "bcnstv" : "bcv", 0.0, 0);
    char label[32];
    if (!even_x)
      for (std::size_t i = 0; i < nx; ++i) {
        std::snprintf(label, sizeof label, "%g", map.x[i]);
        pls->mtex("b", 1.5, (static_cast<double>(i) + 0.5) / static_cast<double>(nx), 0.5, label);
      }
    if (!even_y)
      for (std::size_t i = 0; i < ny; ++i) {
        std::snprintf(label, sizeof label, "%g", map.y[i]);
        pls->mtex("lv", 1.0, (static_cast<double>(i) + 0.5) / static_cast<double>(ny), 1.0, label);
      }
    pls->lab(map.x_label.c_str(), map.y_label.c_str(), map.title.c_str());
    // The legend of the marks, one per line under the x axis.
    double line = 4.6;
    for (const auto& [shown, text] : {std::pair{any_envelope, "hatched: outside the model's training envelope (extrapolated)"},
                                      std::pair{any_contact, "C: two cars touch (the study ends there)"},
                                      std::pair{any_road, "R: a car leaves the road"}})
      if (shown) {
        pls->mtex("b", line, 0.0, 0.0, text);
        line += 1.3;
      }
    // Colour bar.
    pls->vpor(0.85, 0.88, 0.22, 0.9);
    pls->wind(0.0, 1.0, vmin, vmax);
    const int steps = 64;
    for (int i = 0; i < steps; ++i) {
      const double a = vmin + (vmax - vmin) * i / steps, b = vmin + (vmax - vmin) * (i + 1) / steps;
      pls->col1((i + 0.5) / steps);
      PLFLT px[4] = {0.0, 1.0, 1.0, 0.0};
      PLFLT py[4] = {a, a, b, b};
      pls->fill(4, px, py);
    }
    pls->col0(1);
    pls->box("bc", 0.0, 0, "bcmstv", 0.0, 0);
    pls->mtex("r", 4.5, 0.5, 0.5, map.value_label.c_str());
  }
  commit(tmp, path);
}

}  // namespace overtake::io
