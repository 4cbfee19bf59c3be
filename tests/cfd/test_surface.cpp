// The shipped sedan surface: dimensions and frontal area of the reference study, and the shipped
// plan-view outline equal to the slice of the surface at half the car height.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "overtake/base/error.hpp"
#include "overtake/cfd/surface.hpp"

namespace fs = std::filesystem;
using namespace overtake::cfd;

namespace {
const fs::path kGeometry = fs::path(OVERTAKE_SOURCE_DIR) / "data/geometry";
}

TEST(Surface, ShippedSedanHasTheReferenceDimensions) {
  const Surface s = Surface::load_stl(kGeometry / "sedan.stl");
  EXPECT_NEAR(s.upper().x() - s.lower().x(), 5.0, 1e-3);
  EXPECT_NEAR(s.upper().y() - s.lower().y(), 1.85, 1e-3);
  EXPECT_NEAR(s.upper().z(), 1.45, 1e-3);
  EXPECT_NEAR(s.lower().z(), 0.15, 1e-3);
  EXPECT_NEAR(s.upper().x(), 2.375, 1e-3);  // the front end, 2.375 m ahead of the reference point
  // Reference study: frontal area 2.334 m^2.
  EXPECT_NEAR(s.frontal_area(500), 2.334, 0.01 * 2.334);
}

TEST(Surface, ShippedOutlineIsTheSliceAtHalfHeight) {
  const Surface s = Surface::load_stl(kGeometry / "sedan.stl");
  const Outline sliced = s.slice(0.725);
  const Outline shipped = Outline::load(kGeometry / "sedan_outline.csv");
  EXPECT_NEAR(sliced.area(), shipped.area(), 0.01 * shipped.area());
  double worst = 0.0;
  for (const auto& p : shipped.vertices()) worst = std::max(worst, std::fabs(sliced.signed_distance(p)));
  EXPECT_LT(worst, 0.01);  // within 1 cm everywhere
  EXPECT_GT(shipped.upper().x() - shipped.lower().x(), 4.7);
  EXPECT_NEAR(shipped.upper().y() - shipped.lower().y(), 1.85, 0.02);
}

TEST(Surface, BadFilesAndMissedPlanesAreClearErrors) {
  const fs::path bad = fs::temp_directory_path() / "overtake_bad.stl";
  std::ofstream(bad) << "not an stl";
  EXPECT_THROW(Surface::load_stl(bad), overtake::base::InputError);
  const Surface s = Surface::load_stl(kGeometry / "sedan.stl");
  try {
    s.slice(3.0, "sedan.stl");
    FAIL();
  } catch (const overtake::base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("does not cut the surface"), std::string::npos) << e.what();
  }
}

// data/geometry/sphere_d1.stl is Surface::sphere(1, 3) written by save_stl: the shipped file
// and the generator agree (to the file's single precision), and a write-read round trip keeps
// every vertex.
TEST(Surface, ShippedSphereIsTheGeneratedOneAndSurvivesARoundTrip) {
  const Surface shipped = Surface::load_stl(kGeometry / "sphere_d1.stl");
  const Surface made = Surface::sphere(1.0, 3);
  ASSERT_EQ(shipped.triangles(), 1280u);
  ASSERT_EQ(shipped.triangles(), made.triangles());
  double worst = 0.0;
  for (std::size_t k = 0; k < made.triangles(); ++k)
    for (std::size_t v = 0; v < 3; ++v) {
      worst = std::max(worst, (shipped.triangle_list()[k][v] - made.triangle_list()[k][v]).norm());
      EXPECT_NEAR(made.triangle_list()[k][v].norm(), 0.5, 1e-12);
    }
  EXPECT_LT(worst, 1e-7);
  const fs::path file = fs::temp_directory_path() / "overtake_sphere_roundtrip.stl";
  made.save_stl(file);
  const Surface back = Surface::load_stl(file);
  ASSERT_EQ(back.triangles(), made.triangles());
  EXPECT_LT((back.lower() - made.lower()).norm(), 1e-7);
  EXPECT_LT((back.upper() - made.upper()).norm(), 1e-7);
  fs::remove(file);
}
