// Stretched axes and body outlines: closed forms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "overtake/base/error.hpp"
#include "overtake/cfd/grid.hpp"
#include "overtake/cfd/outline.hpp"

using namespace overtake::cfd;

TEST(Grid, StretchedAxisKeepsTheFineZoneUniformAndGrowsOutside) {
  AxisSpec s{-20.0, 40.0, -1.0, 3.0, 0.05, 1.1, 1.0};
  const Axis a = Axis::stretched(s);
  EXPECT_DOUBLE_EQ(a.min(), -20.0);
  EXPECT_DOUBLE_EQ(a.max(), 40.0);
  EXPECT_NEAR(a.min_size(), 0.05, 1e-12);
  double largest = 0.0;
  for (std::size_t i = 1; i < a.cells(); ++i) {
    largest = std::max(largest, a.size(i));
    const double ratio = a.size(i) / a.size(i - 1);
    EXPECT_LT(std::max(ratio, 1.0 / ratio), 1.6) << "cell " << i;  // smooth except the merged end cells
  }
  EXPECT_LE(largest, 1.0 + 0.5);
  EXPECT_EQ(a.locate(0.02), a.locate(0.0));
  EXPECT_LT(a.cells(), 200u);
}

TEST(Outline, CircleAreaCentroidDistance) {
  const Outline c = Outline::circle(1.0, 720);
  EXPECT_NEAR(c.area(), std::numbers::pi / 4, 1e-4);
  EXPECT_NEAR(c.centroid().norm(), 0.0, 1e-12);
  EXPECT_NEAR(c.signed_distance(Eigen::Vector2d(1.0, 0.0)), 0.5, 1e-4);
  EXPECT_NEAR(c.signed_distance(Eigen::Vector2d(0.0, 0.1)), -0.4, 1e-4);
  EXPECT_NEAR(c.polar_moment(), std::numbers::pi / 32, 1e-5);  // pi d^4 / 32
}

TEST(Outline, LoadsTheShippedCylinderAndRejectsBadFiles) {
  const Outline c = Outline::load(std::filesystem::path(OVERTAKE_SOURCE_DIR) / "data/geometry/cylinder_d1.csv");
  EXPECT_EQ(c.vertices().size(), 360u);
  EXPECT_NEAR(c.area(), std::numbers::pi / 4, 1e-4);
  const auto bad = std::filesystem::temp_directory_path() / "overtake_bad_outline.csv";
  std::ofstream(bad) << "0,0\n1,0\n1,abc\n";
  try {
    Outline::load(bad);
    FAIL();
  } catch (const overtake::base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
}

// The straight-wall area fraction against a direct midpoint integration over the rectangle.
TEST(WallAreaFraction, MatchesTheIntegratedAreaForAnyWallDirectionAndPosition) {
  const double dx = 0.1, dy = 0.06;
  constexpr int kSub = 600;
  for (double angle_deg : {0.0, 7.0, 30.0, 45.0, 63.0, 90.0, 135.0, 200.0}) {
    const double th = angle_deg * std::numbers::pi / 180.0;
    const double nx = std::cos(th), ny = std::sin(th);
    for (double d : {-0.08, -0.05, -0.03, -0.01, 0.0, 0.004, 0.02, 0.045, 0.07}) {
      int inside = 0;
      for (int i = 0; i < kSub; ++i)
        for (int j = 0; j < kSub; ++j) {
          const double rx = ((i + 0.5) / kSub - 0.5) * dx, ry = ((j + 0.5) / kSub - 0.5) * dy;
          if (d + nx * rx + ny * ry < 0.0) ++inside;  // the wall's signed distance at the point
        }
      const double integrated = static_cast<double>(inside) / (kSub * kSub);
      EXPECT_NEAR(wall_area_fraction(d, std::fabs(nx) * dx, std::fabs(ny) * dy), integrated, 2.5e-3)
          << "wall normal at " << angle_deg << " deg, d = " << d;
    }
  }
  EXPECT_DOUBLE_EQ(wall_area_fraction(0.0, 0.0, 0.1), 0.5);
  EXPECT_DOUBLE_EQ(wall_area_fraction(-1.0, 0.05, 0.1), 1.0);
  EXPECT_DOUBLE_EQ(wall_area_fraction(1.0, 0.05, 0.1), 0.0);
}

// The discrete volume sum(alpha h^2) of a circle on a square lattice as it moves across a cell:
// with the area fraction it stays put (the Galilean check's drag noise follows its changes,
// docs/cfd.md); with the one-cell linear ramp 1/2 - d/h it does not.
TEST(WallAreaFraction, KeepsACircleDiscreteVolumeAsItCrossesTheCells) {
  const double h = 1.0 / 16.0, radius = 0.5;
  auto volume = [&](double x0, bool area) {
    double total = 0.0;
    for (int i = -12; i <= 12; ++i)
      for (int j = -12; j <= 12; ++j) {
        const double rx = i * h - x0, ry = (j + 0.5) * h, rn = std::hypot(rx, ry);
        const double d = rn - radius;
        const double alpha = area ? wall_area_fraction(d, std::fabs(rx / rn) * h, std::fabs(ry / rn) * h)
                                  : std::clamp(0.5 - d / h, 0.0, 1.0);
        total += alpha * h * h;
      }
    return total;
  };
  auto spread = [&](bool area) {
    double lo = 1e9, hi = -1e9;
    for (int m = 0; m <= 16; ++m) {
      const double v = volume(m * h / 16.0, area);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    return (hi - lo) / (0.5 * (hi + lo));
  };
  const double exact = std::numbers::pi * radius * radius;
  EXPECT_NEAR(volume(0.3 * h, true), exact, 2e-3 * exact);
  const double with_area = spread(true), with_ramp = spread(false);
  EXPECT_LT(with_area, 5e-4);
  EXPECT_LT(with_area, 0.1 * with_ramp) << "area " << with_area << ", ramp " << with_ramp;
}
