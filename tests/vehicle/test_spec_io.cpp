// Vehicle spec reading: the shipped sedan loads; bad data gives messages naming file, key, value.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "overtake/base/error.hpp"
#include "overtake/vehicle_io/spec_io.hpp"

using overtake::base::InputError;
using namespace overtake::vehicle;
using namespace overtake::vehicle_io;

namespace {
const std::string kDir = std::string(OVERTAKE_SOURCE_DIR) + "/data/vehicles";

std::string sedan_text() {
  std::ifstream in(kDir + "/sedan.yaml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Replaces the first match of `pattern` in the sedan file and returns the error message.
std::string error_with(const std::string& pattern, const std::string& replacement) {
  const std::string text = std::regex_replace(sedan_text(), std::regex(pattern), replacement,
                                              std::regex_constants::format_first_only);
  EXPECT_NE(text, sedan_text()) << "pattern not found: " << pattern;
  try {
    (void)parse_vehicle_spec(text, "bad_sedan.yaml", kDir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(VehicleSpec, ShippedSedanLoads) {
  const VehicleSpec s = load_vehicle_spec(kDir + "/sedan.yaml");
  EXPECT_DOUBLE_EQ(s.body.wheelbase, 2.85);
  EXPECT_DOUBLE_EQ(s.front.x, 1.425);
  EXPECT_DOUBLE_EQ(s.rear.x, -1.425);
  EXPECT_EQ(s.front.kind, suspension::Template::macpherson);
  EXPECT_EQ(s.rear.kind, suspension::Template::multilink);
  EXPECT_TRUE(s.front.steered);
  EXPECT_TRUE(s.rear.driven);
  EXPECT_EQ(s.front.links.size(), 3u);
  EXPECT_TRUE(s.front.strut.has_value());
  EXPECT_EQ(s.rear.links.size(), 5u);
  EXPECT_NEAR(s.total_mass(), 1600.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.tire.PKY1, -21.92);
}

TEST(VehicleSpec, NegativeMassIsRejected) {
  const std::string m = error_with(R"(mass: 1430\.0)", "mass: -1430.0");
  EXPECT_NE(m.find("bad_sedan.yaml"), std::string::npos) << m;
  EXPECT_NE(m.find("chassis.mass"), std::string::npos) << m;
  EXPECT_NE(m.find("-1430"), std::string::npos) << m;
}

TEST(VehicleSpec, ImpossibleHardpointsAreRejected) {
  // A tie rod whose inner point coincides with its outer point.
  std::string m = error_with(R"(tie_rod_inner: \[-0\.260, -0\.580, 0\.012\])", "tie_rod_inner: [-0.197, -0.205, 0.010]");
  EXPECT_NE(m.find("front_suspension.hardpoints"), std::string::npos) << m;
  // A lateral link that duplicates the toe link leaves the carrier free to move: the five
  // constraints are not independent.
  m = error_with(R"(lateral_inner: \[0\.036, -0\.612, -0\.133\]\n    lateral_outer: \[0\.029, -0\.108, -0\.093\])",
                 "lateral_inner: [-0.257, -0.630, -0.116]\n    lateral_outer: [-0.144, -0.088, -0.056]");
  EXPECT_NE(m.find("rear_suspension.hardpoints"), std::string::npos) << m;
  EXPECT_NE(m.find("impossible suspension geometry"), std::string::npos) << m;
  EXPECT_NE(m.find("singular"), std::string::npos) << m;
}

TEST(VehicleSpec, BadValuesNameTheirKeys) {
  EXPECT_NE(error_with(R"(template: macpherson)", "template: torsion_beam").find("front_suspension.template"),
            std::string::npos);
  EXPECT_NE(error_with(R"(cg: \[0\.15, 0\.0, 0\.22\])", "cg: [1.6, 0.0, 0.22]").find("between the axles"),
            std::string::npos);
  EXPECT_NE(error_with(R"(inertia: \[255\.0, 1138\.0, 1270\.0\])", "inertia: [255.0, 1138.0, 2270.0]").find("triangle"),
            std::string::npos);
  const std::string m = error_with(R"(file: \.\./tires/sedan_pac2002\.tir)", "file: ../tires/missing.tir");
  EXPECT_NE(m.find("tire.file"), std::string::npos) << m;
  EXPECT_NE(error_with(R"(rate: 28000\.0)", "rate: 0.0").find("front_suspension.spring.rate"), std::string::npos);
  EXPECT_NE(error_with(R"(unsprung_mass: 40\.0)", "unsprung_mass: 40.0\n  unsprung_masss: 1").find("unsprung_masss"),
            std::string::npos);
}
