#include "overtake/cfd/grid.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "overtake/base/error.hpp"

namespace overtake::cfd {

Axis::Axis(std::vector<double> faces) : faces_(std::move(faces)) {
  OVERTAKE_CHECK(faces_.size() >= 2, "an axis needs at least one cell");
  for (std::size_t i = 0; i + 1 < faces_.size(); ++i) {
    OVERTAKE_CHECK(faces_[i + 1] > faces_[i], "axis faces must increase");
    centres_.push_back(0.5 * (faces_[i] + faces_[i + 1]));
    sizes_.push_back(faces_[i + 1] - faces_[i]);
  }
}

Axis Axis::uniform(double min, double max, std::size_t cells) {
  std::vector<double> f(cells + 1);
  for (std::size_t i = 0; i <= cells; ++i) f[i] = min + (max - min) * static_cast<double>(i) / static_cast<double>(cells);
  return Axis(std::move(f));
}

Axis Axis::stretched(const AxisSpec& s) {
  OVERTAKE_CHECK(s.min <= s.fine_min && s.fine_min < s.fine_max && s.fine_max <= s.max, "fine zone must lie inside the domain");
  OVERTAKE_CHECK(s.spacing > 0.0 && s.ratio >= 1.0 && s.max_spacing >= s.spacing, "bad stretching parameters");
  // Uniform fine zone, rounded to a whole number of cells.
  const auto n_fine = static_cast<std::size_t>(std::max(1.0, std::round((s.fine_max - s.fine_min) / s.spacing)));
  const double h = (s.fine_max - s.fine_min) / static_cast<double>(n_fine);
  std::vector<double> faces;
  for (std::size_t i = 0; i <= n_fine; ++i) faces.push_back(s.fine_min + h * static_cast<double>(i));
  // Grow outward; the last cell on each side is merged into its neighbour when it would be thin.
  auto grow = [&](double start, double end, double dir) {
    std::vector<double> out;
    double x = start, d = h;
    while (dir * (end - x) > 1e-12) {
      d = std::min(d * s.ratio, s.max_spacing);
      double next = x + dir * d;
      if (dir * (end - next) < 0.5 * d) next = end;
      out.push_back(next);
      x = next;
    }
    return out;
  };
  const std::vector<double> left = grow(s.fine_min, s.min, -1.0);
  const std::vector<double> right = grow(s.fine_max, s.max, +1.0);
  std::vector<double> all(left.rbegin(), left.rend());
  all.insert(all.end(), faces.begin(), faces.end());
  all.insert(all.end(), right.begin(), right.end());
  return Axis(std::move(all));
}

double Axis::min_size() const { return *std::min_element(sizes_.begin(), sizes_.end()); }

std::size_t Axis::locate(double x) const {
  if (x <= faces_.front()) return 0;
  if (x >= faces_.back()) return cells() - 1;
  const auto it = std::upper_bound(faces_.begin(), faces_.end(), x);
  return static_cast<std::size_t>(it - faces_.begin()) - 1;
}

std::string Grid::describe() const {
  std::ostringstream s;
  s << nx() << " x " << ny();
  if (!is_2d()) s << " x " << nz();
  s << " cells (" << cells() << "), min spacing " << x.min_size() << " x " << y.min_size() << " m";
  return s.str();
}

Grid make_grid_2d(Axis x, Axis y) {
  Grid g;
  g.x = std::move(x);
  g.y = std::move(y);
  g.z = Axis::uniform(-0.5, 0.5, 1);
  return g;
}

Grid make_grid_3d(Axis x, Axis y, Axis z) {
  Grid g;
  g.x = std::move(x);
  g.y = std::move(y);
  g.z = std::move(z);
  return g;
}

}  // namespace overtake::cfd
