// Coupled full-order runs on the coarse grid: outputs, repeatability and the coupling modes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>

#include "overtake/io/scenario_io.hpp"
#include "sedan_spec_text.hpp"
#include "xdmf_check.hpp"
#include "overtake/io/snapshots.hpp"
#include "overtake/coupled/compare.hpp"
#include "overtake/coupled/coupled_run.hpp"

namespace fs = std::filesystem;
using namespace overtake;

namespace {
const fs::path kScenario = fs::path(OVERTAKE_SOURCE_DIR) / "data/scenarios/paper_overtaking.yaml";

base::Scenario coarse(const std::string& name, const std::string& coupling, double duration = 0.2) {
  const fs::path out = fs::temp_directory_path() / ("overtake_test_coupled_" + std::to_string(::getpid())) / name;
  return io::load_scenario(kScenario, {{"cfd.grid", YAML::Node("coarse"), "test"},
                                         {"time.duration", YAML::Node(duration), "test"},
                                         {"time.step", YAML::Node(0.004), "test"},
                                         {"coupling", YAML::Node(coupling), "test"},
                                         {"output.snapshot_every_steps", YAML::Node(25), "test"},
                                         {"output.directory", YAML::Node(out.string()), "test"}});
}
}  // namespace

TEST(Coupled, TwoWayRunWritesAValidDatasetAndIsRepeatable) {
  const base::Scenario a = coarse("two_way_a", "two-way");
  const coupled::CoupledSummary ra = coupled::run_coupled(a, {io::ProgressStyle::none, 1});
  ASSERT_FALSE(ra.diverged) << ra.message;
  EXPECT_EQ(ra.steps, 50);
  io::SnapshotReader reader(ra.dataset);
  EXPECT_EQ(reader.steps(), 50);
  ASSERT_EQ(reader.cars().size(), 2u);
  EXPECT_EQ(reader.snapshots(0), 2);
  const Eigen::MatrixXd loads = reader.loads(0), features = reader.features(1);
  EXPECT_TRUE(loads.allFinite());
  // The crosswind toward +y pushes car 1 to the left (positive side force) once the flow is set up.
  EXPECT_GT(loads(49, 1), 0.0);
  // Car 2 starts at X/L = -6 relative to car 1, which it sees at +6.
  EXPECT_NEAR(features(0, base::kXOverL), 6.0, 0.05);
  EXPECT_TRUE(fs::exists(ra.dataset.parent_path() / "forces_vs_XL.png"));
  EXPECT_TRUE(fs::exists(ra.dataset.parent_path() / "motion.png"));
  // The same run again gives the same forces, bit for bit.
  const base::Scenario b = coarse("two_way_b", "two-way");
  const coupled::CoupledSummary rb = coupled::run_coupled(b, {io::ProgressStyle::none, 1});
  const Eigen::MatrixXd loads_b = io::SnapshotReader(rb.dataset).loads(0);
  EXPECT_EQ((loads - loads_b).cwiseAbs().maxCoeff(), 0.0);

  // fom --compare: identical runs differ by nothing; the uncoupled run of the same scenario does.
  coupled::CompareOptions co;
  co.window_min = -7.0;  // this short run covers X/L -6 to -5.8
  co.window_max = 0.0;
  for (const coupled::CarDifference& d : coupled::compare_runs(ra.dataset, rb.dataset, co))
    for (double v : d.rms) EXPECT_EQ(v, 0.0) << d.car;
  const coupled::CoupledSummary ru = coupled::run_coupled(coarse("uncoupled_cmp", "uncoupled"), {io::ProgressStyle::none, 1});
  bool differs = false;
  for (const coupled::CarDifference& d : coupled::compare_runs(ra.dataset, ru.dataset, co))
    for (double v : d.rms) differs = differs || v > 1e-6;
  EXPECT_TRUE(differs);
}

TEST(Coupled, TheGridCheckNamesTheLoadsBeyondItsBound) {
  // Two cars' differences (fractions of the peak-to-peak, kCompareLoads order); the plan view's
  // three loads, then all six.
  std::vector<coupled::CarDifference> d(2);
  d[0].car = "car1";
  d[0].rms = {0.05, 0.25, 0.9, 0.1, 0.3, 0.2};
  d[1].car = "car2";
  d[1].rms = {0.21, 0.01, 0.0, 0.0, 0.0, 0.19};
  const std::vector<std::size_t> plan(coupled::kPlanViewLoads.begin(), coupled::kPlanViewLoads.end());
  EXPECT_EQ(coupled::grid_sensitive_loads(d, plan), (std::vector<std::string>{"car1: side force", "car2: drag"}));
  EXPECT_EQ(coupled::grid_sensitive_loads(d, {0, 1, 2, 3, 4, 5}),
            (std::vector<std::string>{"car1: side force", "car1: lift", "car1: pitch moment", "car2: drag"}));
  EXPECT_TRUE(coupled::grid_sensitive_loads(d, plan, 0.3).empty());
}

TEST(Coupled, UncoupledCarsFollowTheirStraightPaths) {
  const base::Scenario sc = coarse("uncoupled", "uncoupled", 0.1);
  const coupled::CoupledSummary r = coupled::run_coupled(sc, {io::ProgressStyle::none, 1});
  io::SnapshotReader reader(r.dataset);
  const Eigen::MatrixXd st = reader.state(1);
  EXPECT_NEAR(st(st.rows() - 1, 0), -30.0 + 30.0 * 0.1, 1e-9);  // x = x0 + V t
  EXPECT_NEAR(st(st.rows() - 1, 1), sc.overtaking.cars[1].y, 1e-12);
  EXPECT_DOUBLE_EQ(st(st.rows() - 1, 2), 0.0);
}

// A mixed pair: the van overtaken by the sedan. Each car's body and 2D-to-3D factors are its own
// (the van's file has no coarse-grid factors, so uncoupled its loads stay the raw 2D ones), and
// the dataset records them per car, with no shared /calibration.
TEST(Coupled, AMixedPairRunsWithEachCarsOwnBodyAndFactors) {
  const fs::path out = fs::temp_directory_path() / ("overtake_test_coupled_" + std::to_string(::getpid())) / "mixed";
  const base::Scenario sc = io::load_scenario(kScenario, {{"cfd.grid", YAML::Node("coarse"), "test"},
                                                          {"time.duration", YAML::Node(0.1), "test"},
                                                          {"time.step", YAML::Node(0.004), "test"},
                                                          {"coupling", YAML::Node("uncoupled"), "test"},
                                                          {"cars[0].vehicle", YAML::Node("../vehicles/van.yaml"), "test"},
                                                          {"output.directory", YAML::Node(out.string()), "test"}});
  const coupled::CoupledSummary r = coupled::run_coupled(sc, {io::ProgressStyle::none, 1});
  ASSERT_FALSE(r.diverged) << r.message;
  io::SnapshotReader reader(r.dataset);
  ASSERT_EQ(reader.cars().size(), 2u);
  EXPECT_DOUBLE_EQ(reader.cars()[0].body.height, 1.98);
  EXPECT_DOUBLE_EQ(reader.cars()[1].body.height, 1.45);
  ASSERT_TRUE(reader.cars()[0].calibration && reader.cars()[1].calibration);
  EXPECT_FALSE(reader.cars()[0].calibration->calibrated);
  EXPECT_TRUE(reader.cars()[1].calibration->calibrated);
  EXPECT_NE(reader.cars()[0].calibration->side_height, reader.cars()[1].calibration->side_height);
  EXPECT_FALSE(reader.run().side_height.has_value());
  EXPECT_TRUE(reader.loads(0).allFinite());
  EXPECT_NE(reader.cars()[0].surface_fingerprint, reader.cars()[1].surface_fingerprint);
}

// output.field_every_steps in an overtaking run: frames of the plan view's grid in fields.h5,
// described by fields.xmf (what ParaView opens; `pvpython scripts/check_fields.py` reads it with
// ParaView's own reader where ParaView is installed).
TEST(Coupled, FieldFramesAreWrittenWithAnXdmfThatMatchesTheirFile) {
  base::Scenario sc = coarse("fields", "two-way", 0.1);
  sc.output.field_every_steps = 10;
  const coupled::CoupledSummary r = coupled::run_coupled(sc, {io::ProgressStyle::none, 1});
  ASSERT_FALSE(r.diverged) << r.message;
  const fs::path xmf = r.dataset.parent_path() / "fields.xmf";
  ASSERT_TRUE(fs::exists(xmf));
  EXPECT_EQ(overtake::testing::expect_xdmf_matches_hdf5(xmf), 2 * (3 + 7));  // 25 steps: frames at 10 and 20
}

TEST(Coupled, OneWayRecordsTheVehiclesMotionWhileTheFlowSeesStraightPaths) {
  const base::Scenario sc = coarse("one_way", "one-way", 0.1);
  const coupled::CoupledSummary r = coupled::run_coupled(sc, {io::ProgressStyle::none, 1});
  io::SnapshotReader reader(r.dataset);
  const Eigen::MatrixXd st = reader.state(0), f = reader.features(0);
  const Eigen::Index last = st.rows() - 1;
  // The loads drive the vehicle: it leaves the straight path ...
  EXPECT_NE(st(last, 4), 0.0);  // vy
  // ... but the flow, and so the features, see the car on it.
  EXPECT_DOUBLE_EQ(f(last, base::kOwnLateralVelocity), 0.0);
  EXPECT_DOUBLE_EQ(f(last, base::kOwnYaw), 0.0);
}

TEST(Coupled, ContactBetweenTheCarsIsReportedWithItsTime) {
  // Side by side 0.1 m apart, car 2 forced to sway 0.3 m toward car 1: the footprints overlap once
  // its sway passes -0.1 m (sin(2 pi 2.5 t) = -1/3 at t = 0.2216 s), and the run says when.
  const fs::path out = fs::temp_directory_path() / ("overtake_test_coupled_" + std::to_string(::getpid())) / "contact";
  const base::Scenario sc = io::load_scenario(
      kScenario, {{"cfd.grid", YAML::Node("coarse"), "test"},
                  {"time.duration", YAML::Node(0.3), "test"},
                  {"time.step", YAML::Node(0.004), "test"},
                  {"coupling", YAML::Node("forced"), "test"},
                  {"cars[0].forced.sway_amplitude", YAML::Node(0.0), "test"},
                  {"cars[1].x_over_L", YAML::Node(0.0), "test"},
                  {"cars[1].gap", YAML::Node(0.1), "test"},
                  {"cars[1].forced.sway_amplitude", YAML::Node(0.3), "test"},
                  {"cars[1].forced.sway_frequency", YAML::Node(2.5), "test"},
                  {"output.snapshot_every_steps", YAML::Node(25), "test"},
                  {"output.directory", YAML::Node(out.string()), "test"}});
  const coupled::CoupledSummary r = coupled::run_coupled(sc, {io::ProgressStyle::none, 1});
  ASSERT_FALSE(r.diverged) << r.message;
  ASSERT_FALSE(std::isnan(r.contact_time));
  EXPECT_NEAR(r.contact_time, 0.2216, 0.0041);  // within one exchange step
  EXPECT_EQ(r.contact_cars, "car1 and car2");
  EXPECT_LT(r.min_clearance, 0.0);
  EXPECT_FALSE(r.ended_at_contact);
  // time.end_at_contact: the same run, complete at the step of contact, its rows the first run's.
  base::Scenario ending = sc;
  ending.time.end_at_contact = true;
  ending.output.directory = out / "ending";
  const coupled::CoupledSummary e = coupled::run_coupled(ending, {io::ProgressStyle::none, 1});
  ASSERT_FALSE(e.diverged) << e.message;
  EXPECT_TRUE(e.ended_at_contact);
  EXPECT_DOUBLE_EQ(e.contact_time, r.contact_time);
  EXPECT_EQ(e.steps, std::lround(r.contact_time / 0.004));
  const io::SnapshotReader ended(e.dataset), whole(r.dataset);
  EXPECT_EQ(ended.run().status, "complete");
  ASSERT_EQ(ended.steps(), e.steps);
  const Eigen::MatrixXd loads_whole = whole.loads(1);
  EXPECT_EQ(ended.loads(1), loads_whole.topRows(e.steps));
  // Without the sway toward car 1 they never touch.
  const base::Scenario apart = io::load_scenario(
      kScenario, {{"cfd.grid", YAML::Node("coarse"), "test"},
                  {"time.duration", YAML::Node(0.05), "test"},
                  {"time.step", YAML::Node(0.004), "test"},
                  {"cars[1].x_over_L", YAML::Node(0.0), "test"},
                  {"cars[1].gap", YAML::Node(0.1), "test"},
                  {"coupling", YAML::Node("uncoupled"), "test"},
                  {"output.directory", YAML::Node((out / "apart").string()), "test"}});
  EXPECT_TRUE(std::isnan(coupled::run_coupled(apart, {io::ProgressStyle::none, 1}).contact_time));
}

TEST(Coupled, MinimumFlowSubstepsRefineTheFlowStepAtTheSameExchangeStep) {
  // The coarse grid at a 4 ms exchange needs about 3 flow steps per exchange by its Courant
  // number; asking for at least 5 gives 5 or more in every exchange step.
  base::Scenario sc = coarse("substeps", "two-way", 0.04);
  sc.time.min_flow_substeps = 5;
  const coupled::CoupledSummary r = coupled::run_coupled(sc, {io::ProgressStyle::none, 1});
  ASSERT_FALSE(r.diverged) << r.message;
  EXPECT_GE(r.mean_substeps, 5.0);
  const coupled::CoupledSummary plain = coupled::run_coupled(coarse("substeps_plain", "two-way", 0.04), {io::ProgressStyle::none, 1});
  EXPECT_LT(plain.mean_substeps, r.mean_substeps);
}

// log.txt beside the dataset, as a CFD case keeps one: the effective configuration, the turbulence
// model's constants, a line every output.log_every_steps steps with the Courant number, the
// continuity residual and each car's loads, and the end with its status; a resumed run appends.
TEST(Coupled, TheRunKeepsALogBesideItsDataset) {
  base::Scenario sc = coarse("log", "two-way", 0.2);
  sc.output.log_every_steps = 10;
  sc.output.checkpoint_every_steps = 20;
  coupled::CoupledControl stop{io::ProgressStyle::none, 1};
  stop.stop_after_steps = 30;
  const coupled::CoupledSummary first = coupled::run_coupled(sc, stop);
  ASSERT_TRUE(first.interrupted);
  coupled::CoupledControl resume{io::ProgressStyle::none, 1};
  resume.resume = true;
  const coupled::CoupledSummary rest = coupled::run_coupled(sc, resume);
  ASSERT_EQ(rest.steps, 50) << rest.message;
  std::ifstream in(sc.output.directory / "log.txt");
  ASSERT_TRUE(in.good());
  const std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(log.find("overtake fom paper_overtaking"), std::string::npos) << log;
  EXPECT_NE(log.find("effective configuration:\n  kind: overtaking"), std::string::npos) << log;
  EXPECT_NE(log.find("RNG k-epsilon: C_mu 0.0845"), std::string::npos) << log;
  EXPECT_NE(log.find("step 10  t = 0.0400 s"), std::string::npos) << log;
  EXPECT_NE(log.find("max|div u| = "), std::string::npos) << log;
  EXPECT_NE(log.find("| car2 Fx = "), std::string::npos) << log;
  EXPECT_NE(log.find("end: interrupted after 30 of 50 steps"), std::string::npos) << log;
  EXPECT_NE(log.find("resumed from the checkpoint at step 30"), std::string::npos) << log;
  EXPECT_NE(log.find("step 50  t = 0.2000 s"), std::string::npos) << log;
  EXPECT_NE(log.find("end: complete after 50 of 50 steps"), std::string::npos) << log;
  EXPECT_EQ(log.find("step 35 "), std::string::npos) << "a line only every 10 steps";
}

// The outline must be the car's: a spec 7 m long with the 5 m sedan's outline is refused, naming
// the spec file, the key and both sizes.
TEST(Coupled, AnOutlineOfAnotherSizeThanTheSpecIsRefused) {
  std::string text = overtake::testing::sedan_spec_text();
  overtake::testing::replace_once(text, "length: 5.0", "length: 7.0");
  const fs::path dir = fs::temp_directory_path() / ("overtake_test_coupled_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "long_car.yaml") << text;
  base::Scenario sc = coarse("outline", "two-way", 0.02);
  sc.overtaking.cars[1].vehicle_file = dir / "long_car.yaml";
  sc.overtaking.cars[1].body.length = 7.0;
  try {
    coupled::run_coupled(sc, {io::ProgressStyle::none, 1});
    FAIL() << "the outline of another size was accepted";
  } catch (const base::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("long_car.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("body.outline"), std::string::npos) << m;
    EXPECT_NE(m.find("the spec's body 7.0"), std::string::npos) << m;
  }
}

TEST(Coupled, TurbulentWindAndAZoneWithWindAlongTheRoadAreRefusedWithTheReason) {
  // The NotAvailable message of `sc`, or "accepted".
  auto refusal = [](const base::Scenario& sc) -> std::string {
    try {
      coupled::check_overtaking_available(sc);
    } catch (const base::NotAvailable& e) {
      return e.what();
    }
    return "accepted";
  };
  base::Scenario sc = coarse("wind_refused", "two-way", 0.02);
  sc.overtaking.wind.zone = base::WindZoneOptions{0.0, 100.0, 10.0};
  EXPECT_EQ(refusal(sc), "accepted");  // perpendicular: taken
  sc.overtaking.wind.blows_toward_rad = 60.0 * std::numbers::pi / 180.0;
  EXPECT_NE(refusal(sc).find("wind.zone"), std::string::npos) << refusal(sc);
  EXPECT_NE(refusal(sc).find("perpendicular"), std::string::npos) << refusal(sc);
  sc.overtaking.wind.zone.reset();
  EXPECT_EQ(refusal(sc), "accepted");  // a uniform wind at 60 deg: taken
  sc.overtaking.wind.turbulence = base::TurbulentWindOptions{};
  EXPECT_NE(refusal(sc).find("wind.turbulence"), std::string::npos) << refusal(sc);
  EXPECT_NE(refusal(sc).find("too coarse"), std::string::npos) << refusal(sc);
}
