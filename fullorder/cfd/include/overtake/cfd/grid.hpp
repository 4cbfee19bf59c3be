// Stretched Cartesian grids for the staggered (MAC) finite-volume solver.
//
// An axis is a list of cell faces. A stretched axis has a uniform fine zone [fine_min, fine_max]
// with spacing h, and cells that grow geometrically by `ratio` outward from it, capped at
// `max_spacing`, out to the domain ends. A 2D grid is a 3D grid with one cell in z (the plan
// view); the solver keeps one code path and skips the z terms when nz == 1.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace overtake::cfd {

/// How to build one stretched axis [m].
struct AxisSpec {
  double min = 0.0;          ///< domain start
  double max = 1.0;          ///< domain end
  double fine_min = 0.0;     ///< start of the uniform fine zone
  double fine_max = 1.0;     ///< end of the uniform fine zone
  double spacing = 0.1;      ///< cell size in the fine zone
  double ratio = 1.05;       ///< growth of the cell size per cell outside it (1 = uniform)
  double max_spacing = 1.0;  ///< cap of the cell size
};

/// Cell faces along one axis (strictly increasing), and the derived centres and sizes.
class Axis {
 public:
  Axis() = default;
  explicit Axis(std::vector<double> faces);
  static Axis uniform(double min, double max, std::size_t cells);
  static Axis stretched(const AxisSpec& spec);

  std::size_t cells() const { return centres_.size(); }
  double face(std::size_t i) const { return faces_[i]; }       ///< i in [0, cells]
  double centre(std::size_t i) const { return centres_[i]; }   ///< i in [0, cells)
  double size(std::size_t i) const { return sizes_[i]; }       ///< cell i's width
  /// Distance between centres i-1 and i (i in [1, cells)).
  double centre_gap(std::size_t i) const { return centres_[i] - centres_[i - 1]; }
  double min() const { return faces_.front(); }
  double max() const { return faces_.back(); }
  double min_size() const;
  /// Index of the cell containing x (clamped to the axis).
  std::size_t locate(double x) const;
  const std::vector<double>& faces() const { return faces_; }

 private:
  std::vector<double> faces_, centres_, sizes_;
};

/// A Cartesian grid of nx x ny x nz cells. 2D: nz == 1 (unit depth, z terms skipped).
struct Grid {
  Axis x, y, z;
  std::size_t nx() const { return x.cells(); }
  std::size_t ny() const { return y.cells(); }
  std::size_t nz() const { return z.cells(); }
  bool is_2d() const { return z.cells() == 1; }
  std::size_t cells() const { return nx() * ny() * nz(); }
  std::string describe() const;  ///< "nx x ny (x nz) cells, min spacing ..."
};

/// A 2D grid with unit depth.
Grid make_grid_2d(Axis x, Axis y);
/// A 3D grid (z needs at least 4 cells; one cell is the plan view).
Grid make_grid_3d(Axis x, Axis y, Axis z);

}  // namespace overtake::cfd
