// Triangulated body surfaces (STL, binary or ASCII) and their plan-view slices.
//
// The 2D solver sees a car as its plan-view outline at a stated height: slice() intersects the
// surface with the plane z = height and chains the segments into closed loops; the loop enclosing
// the largest area is the outline. Coordinates as in the file [m]: for the shipped sedan, body
// axes with the origin on the ground below the reference point.
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "overtake/cfd/outline.hpp"

namespace overtake::cfd {

class Surface {
 public:
  /// Reads an STL file; throws base::InputError naming the file on a bad or truncated one.
  static Surface load_stl(const std::filesystem::path& file);
  /// Writes a binary STL (single-precision vertices, facet normals from the vertex order), under a
  /// temporary name first; throws base::InputError naming the file when it cannot be written.
  void save_stl(const std::filesystem::path& file, const std::string& header = "overtake surface") const;
  explicit Surface(std::vector<std::array<Eigen::Vector3d, 3>> triangles);
  /// A sphere centred on `centre`: an icosahedron subdivided `subdivisions` times (20 x 4^n
  /// triangles, outward normals) with its vertices on the sphere (validation cases).
  static Surface sphere(double diameter, int subdivisions, const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());

  std::size_t triangles() const { return triangles_.size(); }
  const std::vector<std::array<Eigen::Vector3d, 3>>& triangle_list() const { return triangles_; }
  Eigen::Vector3d lower() const { return lower_; }
  Eigen::Vector3d upper() const { return upper_; }
  /// Area of the surface's projection on the y-z plane (frontal area), by rasterizing the
  /// triangles on a grid of `cells` x `cells` [m^2].
  double frontal_area(int cells = 400) const;
  /// Edges not shared by exactly two triangles, vertices welded within `weld` [m]: 0 for a closed
  /// (watertight) surface, which the immersed-boundary forcing and the slices need.
  std::size_t open_edges(double weld = 1e-6) const;
  /// The plan-view outline at z = height (largest closed loop). Throws base::InputError when the
  /// plane misses the surface or the loops do not close.
  Outline slice(double height, const std::string& source = "") const;
  /// The section of the plane y = `y` (for a car in body axes, y = 0: its symmetry line), as an
  /// outline in (x, z): the largest closed loop, counter-clockwise in the x-z plane.
  Outline section_y(double y, const std::string& source = "") const;

 private:
  std::vector<std::array<Eigen::Vector3d, 3>> triangles_;
  Eigen::Vector3d lower_ = Eigen::Vector3d::Zero(), upper_ = Eigen::Vector3d::Zero();
};

}  // namespace overtake::cfd
