// Scenario parsing of the shipped files and of command-line overrides.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "overtake/io/scenario_io.hpp"

namespace fs = std::filesystem;
using namespace overtake::base;
using namespace overtake::io;

namespace {
const fs::path kData = fs::path(OVERTAKE_SOURCE_DIR) / "data";
constexpr double kDeg = std::numbers::pi / 180.0;
}  // namespace

TEST(Scenario, EveryShippedFileParses) {
  int parsed = 0;
  for (const auto& entry : fs::directory_iterator(kData / "scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const std::string kind = peek_kind(entry.path());
    if (kind == "design") continue;  // tests/design: each writes the campaign shipped beside it
    if (kind == "campaign" || kind == "sweep") {
      const Study st = load_study(entry.path());
      for (const StudyRun& r : st.runs) EXPECT_TRUE(r.scenario.has_value()) << r.error;
    } else {
      EXPECT_NO_THROW(load_scenario(entry.path()));
    }
    ++parsed;
  }
  EXPECT_GE(parsed, 5);
}

TEST(Scenario, PaperOvertakingIsTheReferenceStudy) {
  const Scenario sc = load_scenario(kData / "scenarios/paper_overtaking.yaml");
  ASSERT_EQ(sc.kind, ScenarioKind::overtaking);
  EXPECT_EQ(sc.name, "paper_overtaking");
  EXPECT_DOUBLE_EQ(sc.time.step, 1e-3);
  EXPECT_EQ(sc.overtaking.coupling, CouplingMode::two_way);
  ASSERT_EQ(sc.overtaking.cars.size(), 2u);
  const CarOptions& c1 = sc.overtaking.cars[0];
  const CarOptions& c2 = sc.overtaking.cars[1];
  EXPECT_DOUBLE_EQ(c1.speed, 20.0);
  EXPECT_DOUBLE_EQ(c2.speed, 30.0);
  EXPECT_DOUBLE_EQ(c2.x_over_L, -6.0);
  EXPECT_DOUBLE_EQ(c2.x, -6.0 * c1.body.length);
  // Gap 1 m between the facing sides, car 2 on the left (+y).
  EXPECT_NEAR(c2.y - c1.y - 0.5 * (c1.body.width + c2.body.width), 1.0, 1e-12);
  EXPECT_GT(c2.y, c1.y);
  // Wind 10 m/s toward +y.
  EXPECT_DOUBLE_EQ(sc.overtaking.wind.speed, 10.0);
  EXPECT_NEAR(sc.overtaking.wind.blows_toward_rad, 90.0 * kDeg, 1e-12);
  // The run ends at X/L = +2.
  const double xl_end = c2.x_over_L + (c2.speed - c1.speed) * sc.time.duration / c1.body.length;
  EXPECT_NEAR(xl_end, 2.0, 1e-9);
  EXPECT_DOUBLE_EQ(sc.overtaking.road.friction, 0.7);
  EXPECT_DOUBLE_EQ(c1.body.frontal_area, 2.334);
}

// Plots and reports say who overtakes whom, and at what speed.
TEST(Scenario, CarLabelsSayWhoOvertakes) {
  const Scenario sc = load_scenario(kData / "scenarios/paper_overtaking.yaml");
  EXPECT_EQ(car_label(sc.overtaking, 0), "car1 (overtaken, 20 m/s)");
  EXPECT_EQ(car_label(sc.overtaking, 1), "car2 (overtaking, 30 m/s)");
  OvertakingOptions side_by_side = sc.overtaking;
  side_by_side.cars[1].speed = 20.0;
  EXPECT_EQ(car_label(side_by_side, 1), "car2 (20 m/s)");
}

TEST(Scenario, EffectiveConfigurationHoldsDefaults) {
  const Scenario sc = load_scenario(kData / "scenarios/vehicle_step_side_force.yaml");
  // air is not in the file: its defaults must be echoed.
  EXPECT_NE(sc.effective_yaml.find("density: 1.225"), std::string::npos) << sc.effective_yaml;
  EXPECT_NE(sc.effective_yaml.find("kinematic_viscosity"), std::string::npos);
  EXPECT_NE(sc.effective_yaml.find("hold_speed: true"), std::string::npos);
  ASSERT_EQ(sc.vehicle_only.loads.size(), 1u);
  EXPECT_EQ(sc.vehicle_only.loads[0].component, LoadComponent::Fy);
  EXPECT_DOUBLE_EQ(sc.vehicle_only.loads[0].value, 1000.0);
}

TEST(Scenario, KeysAddedLaterAreLeftOutOfTheConfigurationAtTheirOldDefault) {
  // So that datasets and checkpoints written before a key existed still record the same scenario
  // (verify, resume); a non-default value is recorded.
  const fs::path file = kData / "scenarios/paper_overtaking.yaml";
  const Scenario plain = load_scenario(file);
  EXPECT_EQ(plain.effective_yaml.find("min_flow_substeps"), std::string::npos) << plain.effective_yaml;
  EXPECT_EQ(plain.effective_yaml.find("interface_kernel"), std::string::npos);
  EXPECT_EQ(plain.effective_yaml.find("interface_width_cells"), std::string::npos);
  EXPECT_EQ(plain.effective_yaml.find("surface_pressure_every_steps"), std::string::npos);
  EXPECT_NE(plain.effective_yaml.find("turbulence: rng_k_epsilon"), std::string::npos);  // other defaults stay
  const Scenario set = load_scenario(file, {{"time.min_flow_substeps", YAML::Node(2), "test"},
                                            {"cfd.interface_kernel", YAML::Node("smooth"), "test"},
                                            {"cfd.interface_width_cells", YAML::Node(1.5), "test"}});
  EXPECT_NE(set.effective_yaml.find("min_flow_substeps: 2"), std::string::npos) << set.effective_yaml;
  EXPECT_NE(set.effective_yaml.find("interface_kernel: smooth"), std::string::npos);
  EXPECT_NE(set.effective_yaml.find("interface_width_cells: 1.5"), std::string::npos);
  EXPECT_EQ(set.time.min_flow_substeps, 2);
}

TEST(Scenario, OverridesTakePrecedenceAndAreChecked) {
  const fs::path file = kData / "scenarios/paper_overtaking.yaml";
  const Scenario sc = load_scenario(file, {{"time.duration", YAML::Node(1.5), "test"},
                                           {"cfd.grid", YAML::Node("coarse"), "test"},
                                           {"output.directory", YAML::Node("/tmp/x"), "test"},
                                           {"cars[1].gap", YAML::Node(2.0), "test"}});
  EXPECT_DOUBLE_EQ(sc.time.duration, 1.5);
  EXPECT_EQ(sc.cfd.grid, "coarse");
  EXPECT_EQ(sc.output.directory, fs::path("/tmp/x"));
  const auto& cars = sc.overtaking.cars;
  EXPECT_NEAR(cars[1].y - 0.5 * (cars[0].body.width + cars[1].body.width), 2.0, 1e-12);
  try {
    load_scenario(file, {{"time.duration", YAML::Node(-1.0), "command line --duration"}});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("time.duration"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_scenario(file, {{"cars[7].gap", YAML::Node(1.0), "test"}}), InputError);
}

TEST(Scenario, RelativePathsResolveAgainstTheFile) {
  const Scenario sc = load_scenario(kData / "scenarios/cylinder_re100.yaml");
  EXPECT_TRUE(fs::exists(sc.single_body.geometry_file));
  EXPECT_EQ(sc.single_body.geometry_file.filename(), "cylinder_d1.csv");
  EXPECT_EQ(sc.cfd.turbulence, TurbulenceModel::laminar);
  EXPECT_DOUBLE_EQ(sc.single_body.stream_speed * sc.single_body.reference_length / sc.air.kinematic_viscosity, 100.0);
}
