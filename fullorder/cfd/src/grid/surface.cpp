#include "overtake/cfd/surface.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "overtake/base/error.hpp"
#include "overtake/base/input_file.hpp"

namespace overtake::cfd {

Surface::Surface(std::vector<std::array<Eigen::Vector3d, 3>> triangles) : triangles_(std::move(triangles)) {
  OVERTAKE_CHECK(!triangles_.empty(), "a surface needs triangles");
  lower_ = upper_ = triangles_.front()[0];
  for (const auto& t : triangles_)
    for (const auto& p : t) {
      lower_ = lower_.cwiseMin(p);
      upper_ = upper_.cwiseMax(p);
    }
}

Surface Surface::sphere(double diameter, int subdivisions, const Eigen::Vector3d& centre) {
  OVERTAKE_CHECK(diameter > 0.0 && subdivisions >= 0 && subdivisions <= 6, "a sphere needs a positive diameter and 0 to 6 subdivisions");
  const double r = 0.5 * diameter, g = 0.5 * (1.0 + std::sqrt(5.0));
  // The icosahedron's 12 vertices (0, +-1, +-g) cyclically, and its 20 faces, counter-clockwise
  // seen from outside.
  std::vector<Eigen::Vector3d> v = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                                    {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  std::vector<std::array<int, 3>> faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                           {11, 10, 2}, {10, 7, 6}, {7, 1, 8},   {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                                           {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  std::vector<std::array<Eigen::Vector3d, 3>> tris;
  for (const auto& f : faces) tris.push_back({v[f[0]].normalized(), v[f[1]].normalized(), v[f[2]].normalized()});
  for (int level = 0; level < subdivisions; ++level) {
    std::vector<std::array<Eigen::Vector3d, 3>> finer;
    finer.reserve(4 * tris.size());
    for (const auto& t : tris) {
      const Eigen::Vector3d a = (t[0] + t[1]).normalized(), b = (t[1] + t[2]).normalized(), c = (t[2] + t[0]).normalized();
      finer.push_back({t[0], a, c});
      finer.push_back({a, t[1], b});
      finer.push_back({c, b, t[2]});
      finer.push_back({a, b, c});
    }
    tris = std::move(finer);
  }
  for (auto& t : tris)
    for (auto& p : t) p = centre + r * p;
  return Surface(std::move(tris));
}

void Surface::save_stl(const std::filesystem::path& file, const std::string& header) const {
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw base::InputError(file.string(), "", "cannot write the STL file");
    char head[80] = {};
    std::memcpy(head, header.data(), std::min<std::size_t>(header.size(), 79));
    out.write(head, 80);
    const auto n = static_cast<std::uint32_t>(triangles_.size());
    out.write(reinterpret_cast<const char*>(&n), 4);
    for (const auto& t : triangles_) {
      const Eigen::Vector3d normal = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
      float rec[12];
      for (int c = 0; c < 3; ++c) rec[c] = static_cast<float>(normal[c]);
      for (int v = 0; v < 3; ++v)
        for (int c = 0; c < 3; ++c) rec[3 + 3 * v + c] = static_cast<float>(t[static_cast<std::size_t>(v)][c]);
      out.write(reinterpret_cast<const char*>(rec), sizeof rec);
      const std::uint16_t attribute = 0;
      out.write(reinterpret_cast<const char*>(&attribute), 2);
    }
    out.close();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw base::FileError(file.string(), "writing the STL file failed (a full disk or a size limit?)");
    }
  }
  std::filesystem::rename(tmp, file);
}

Surface Surface::load_stl(const std::filesystem::path& file) {
  const std::string content = base::read_input_file(file, "STL file", base::kMaxMeshInputBytes);
  const std::vector<char> bytes(content.begin(), content.end());
  std::vector<std::array<Eigen::Vector3d, 3>> tris;
  // Binary: 80-byte header, uint32 count, 50 bytes per triangle. ASCII files start with "solid"
  // but so do some binary ones, so the size decides.
  if (bytes.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (bytes.size() == 84 + 50 * static_cast<std::size_t>(n) && n > 0) {
      for (std::uint32_t k = 0; k < n; ++k) {
        const char* rec = bytes.data() + 84 + 50 * static_cast<std::size_t>(k) + 12;
        std::array<Eigen::Vector3d, 3> t;
        for (int v = 0; v < 3; ++v) {
          float xyz[3];
          std::memcpy(xyz, rec + 12 * v, 12);
          t[static_cast<std::size_t>(v)] = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
          if (!t[static_cast<std::size_t>(v)].allFinite())
            throw base::InputError(file.string(), "triangle " + std::to_string(k), "non-finite vertex coordinates");
        }
        tris.push_back(t);
      }
      return Surface(std::move(tris));
    }
  }
  const std::string text(bytes.begin(), bytes.end());
  if (text.compare(0, 5, "solid") != 0)
    throw base::InputError(file.string(), "", "neither a binary STL (size does not match its triangle count) nor an ASCII one");
  std::istringstream s(text);
  std::string word;
  std::array<Eigen::Vector3d, 3> t;
  int v = 0;
  while (s >> word) {
    if (word != "vertex") continue;
    double x, y, z;
    if (!(s >> x >> y >> z)) throw base::InputError(file.string(), "", "malformed 'vertex' line");
    t[static_cast<std::size_t>(v++)] = Eigen::Vector3d(x, y, z);
    if (v == 3) {
      tris.push_back(t);
      v = 0;
    }
  }
  if (tris.empty() || v != 0) throw base::InputError(file.string(), "", "no complete triangles in the ASCII STL");
  return Surface(std::move(tris));
}

double Surface::frontal_area(int cells) const {
  const double y0 = lower_.y(), y1 = upper_.y(), z0 = lower_.z(), z1 = upper_.z();
  const double hy = (y1 - y0) / cells, hz = (z1 - z0) / cells;
  std::vector<char> covered(static_cast<std::size_t>(cells * cells), 0);
  for (const auto& t : triangles_) {
    const Eigen::Vector2d a(t[0].y(), t[0].z()), b(t[1].y(), t[1].z()), c(t[2].y(), t[2].z());
    const double area2 = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (std::fabs(area2) < 1e-14) continue;
    const int i0 = std::max(0, static_cast<int>((std::min({a.x(), b.x(), c.x()}) - y0) / hy));
    const int i1 = std::min(cells - 1, static_cast<int>((std::max({a.x(), b.x(), c.x()}) - y0) / hy));
    const int j0 = std::max(0, static_cast<int>((std::min({a.y(), b.y(), c.y()}) - z0) / hz));
    const int j1 = std::min(cells - 1, static_cast<int>((std::max({a.y(), b.y(), c.y()}) - z0) / hz));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const Eigen::Vector2d p(y0 + (i + 0.5) * hy, z0 + (j + 0.5) * hz);
        const double w0 = ((b - p).x() * (c - p).y() - (b - p).y() * (c - p).x()) / area2;
        const double w1 = ((c - p).x() * (a - p).y() - (c - p).y() * (a - p).x()) / area2;
        const double w2 = 1.0 - w0 - w1;
        if (w0 >= 0 && w1 >= 0 && w2 >= 0) covered[static_cast<std::size_t>(j * cells + i)] = 1;
      }
  }
  return static_cast<double>(std::count(covered.begin(), covered.end(), 1)) * hy * hz;
}

namespace {

// The largest closed loop of the plane x[axis] = value through the triangles, in the plane's
// coordinates (x, y for axis 2; x, z for axis 1). `what` names the plane in errors.
Outline plane_section(const std::vector<std::array<Eigen::Vector3d, 3>>& triangles, int axis, double value, const std::string& source,
                      const std::string& key, const std::string& what) {
  using Key = std::pair<long long, long long>;
  const double q = 1e-7;  // endpoints closer than 0.1 um are the same point
  auto key_of = [&](const Eigen::Vector2d& p) { return Key{std::llround(p.x() / q), std::llround(p.y() / q)}; };
  const int other = axis == 2 ? 1 : 2;  // the plane's second coordinate
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segments;
  for (const auto& t : triangles) {
    std::vector<Eigen::Vector2d> pts;
    for (int e = 0; e < 3; ++e) {
      const Eigen::Vector3d& a = t[static_cast<std::size_t>(e)];
      const Eigen::Vector3d& b = t[static_cast<std::size_t>((e + 1) % 3)];
      const double da = a(axis) - value, db = b(axis) - value;
      if ((da < 0) != (db < 0)) {
        const double f = da / (da - db);
        pts.emplace_back(a.x() + f * (b.x() - a.x()), a(other) + f * (b(other) - a(other)));
      }
    }
    if (pts.size() == 2 && (pts[0] - pts[1]).norm() > 1e-9) segments.emplace_back(pts[0], pts[1]);
  }
  if (segments.empty()) throw base::InputError(source, key, "the plane " + what + " does not cut the surface");
  std::multimap<Key, std::size_t> by_point;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    by_point.emplace(key_of(segments[k].first), k);
    by_point.emplace(key_of(segments[k].second), k);
  }
  std::vector<char> used(segments.size(), 0);
  Outline best;
  double best_area = 0.0;
  for (std::size_t start = 0; start < segments.size(); ++start) {
    if (used[start]) continue;
    std::vector<Eigen::Vector2d> loop{segments[start].first};
    Eigen::Vector2d cur = segments[start].second;
    used[start] = 1;
    bool closed = false;
    for (std::size_t guard = 0; guard < segments.size(); ++guard) {
      if (key_of(cur) == key_of(loop.front())) {
        closed = true;
        break;
      }
      loop.push_back(cur);
      auto [lo, hi] = by_point.equal_range(key_of(cur));
      std::size_t next = segments.size();
      for (auto it = lo; it != hi; ++it)
        if (!used[it->second]) next = it->second;
      if (next == segments.size()) break;
      used[next] = 1;
      cur = key_of(segments[next].first) == key_of(cur) ? segments[next].second : segments[next].first;
    }
    if (!closed || loop.size() < 3) continue;
    Outline o(loop);
    if (o.area() > best_area) {
      best_area = o.area();
      best = o;
    }
  }
  if (best_area <= 0.0) throw base::InputError(source, key, "the section " + what + " has no closed loop (is the surface watertight?)");
  return best;
}

}  // namespace

Outline Surface::slice(double height, const std::string& source) const {
  return plane_section(triangles_, 2, height, source, "slice height", "z = " + std::to_string(height) + " m");
}

Outline Surface::section_y(double y, const std::string& source) const {
  return plane_section(triangles_, 1, y, source, "section", "y = " + std::to_string(y) + " m");
}

std::size_t Surface::open_edges(double weld) const {
  // Vertices welded on a grid of `weld`; an edge is the ordered pair of its welded vertex keys.
  using Key = std::array<long long, 3>;
  auto key = [&](const Eigen::Vector3d& v) {
    return Key{std::llround(v.x() / weld), std::llround(v.y() / weld), std::llround(v.z() / weld)};
  };
  std::map<std::pair<Key, Key>, int> edges;
  for (const auto& t : triangles_)
    for (int e = 0; e < 3; ++e) {
      Key a = key(t[static_cast<std::size_t>(e)]), b = key(t[static_cast<std::size_t>((e + 1) % 3)]);
      if (a == b) continue;  // a degenerate edge
      if (b < a) std::swap(a, b);
      ++edges[{a, b}];
    }
  std::size_t open = 0;
  for (const auto& [edge, count] : edges)
    if (count != 2) ++open;
  return open;
}

}  // namespace overtake::cfd
