// 3D overtaking runs: both cars as closed surfaces over the moving road, two-way with the vehicle
// models, on a tiny stretch of the coarse grid (car 2 starts beside car 1, a few 3 ms steps).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "overtake/base/error.hpp"
#include "overtake/cfd/surface.hpp"
#include "overtake/coupled/coupled_run.hpp"
#include "overtake/io/calibration_io.hpp"
#include "overtake/io/scenario_io.hpp"
#include "overtake/io/snapshots.hpp"
#include "overtake/rom_io/model_file.hpp"
#include "overtake/runtime/study.hpp"
#include "overtake/training/trainer.hpp"
#include "overtake/verify/verify.hpp"
#include "sedan_spec_text.hpp"
#include "xdmf_check.hpp"

namespace fs = std::filesystem;
using namespace overtake;

namespace {

const fs::path kScenario = fs::path(OVERTAKE_SOURCE_DIR) / "data/scenarios/paper_overtaking.yaml";
// Under the test process's scratch folder (TMPDIR, set by the tests' main: not at static initialisation).
const fs::path& root() {
  static const fs::path p = fs::temp_directory_path() / ("overtake_test_3d_" + std::to_string(::getpid()));
  return p;
}

// Car 2 at X/L = -1.2, 8 exchange steps of 3 ms, a snapshot and a checkpoint every 2 steps.
std::vector<io::Override> tiny_overrides(const std::string& name) {
  return {{"cfd.dimension", YAML::Node(3), "test"},
          {"cfd.grid", YAML::Node("coarse"), "test"},
          {"cars[1].x_over_L", YAML::Node(-1.2), "test"},
          {"time.duration", YAML::Node(0.024), "test"},
          {"time.step", YAML::Node(0.003), "test"},
          {"output.snapshot_every_steps", YAML::Node(2), "test"},
          {"output.checkpoint_every_steps", YAML::Node(2), "test"},
          {"output.plots", YAML::Node(false), "test"},
          {"output.directory", YAML::Node((root() / name).string()), "test"}};
}

base::Scenario tiny(const std::string& name, std::vector<io::Override> more = {}) {
  std::vector<io::Override> o = tiny_overrides(name);
  o.insert(o.end(), more.begin(), more.end());
  return io::load_scenario(kScenario, o);
}

coupled::CoupledSummary run(const base::Scenario& sc, int threads = 1, bool resume = false, long stop_after = 0) {
  coupled::CoupledControl c{io::ProgressStyle::none, threads};
  c.resume = resume;
  c.stop_after_steps = stop_after;
  return coupled::run_coupled(sc, c);
}

void expect_identical(const fs::path& a, const fs::path& b) {
  const io::SnapshotReader ra(a), rb(b);
  ASSERT_EQ(ra.steps(), rb.steps());
  for (std::size_t c = 0; c < ra.cars().size(); ++c) {
    EXPECT_EQ(ra.loads(c), rb.loads(c)) << "car " << c;
    EXPECT_EQ(ra.state(c), rb.state(c)) << "car " << c;
    io::CarSnapshot sa, sb;
    ASSERT_EQ(ra.snapshots(c), rb.snapshots(c));
    for (std::int64_t k = 0; k < ra.snapshots(c); ++k) {
      ra.read_snapshot(c, k, sa);
      rb.read_snapshot(c, k, sb);
      EXPECT_EQ(sa.u, sb.u) << "car " << c << " snapshot " << k;
      EXPECT_EQ(sa.w, sb.w);
      EXPECT_EQ(sa.p, sb.p);
      EXPECT_EQ(sa.surface_pressure, sb.surface_pressure);
    }
  }
}

// The uninterrupted run on one thread, computed once.
const fs::path& straight_dataset() {
  static const fs::path path = [] {
    const coupled::CoupledSummary r = run(tiny("straight", {{"output.field_every_steps", YAML::Node(4), "test"}}));
    EXPECT_FALSE(r.diverged || r.interrupted) << r.message;
    return r.dataset;
  }();
  return path;
}

std::string message_of(const base::Scenario& sc) {
  try {
    run(sc);
  } catch (const base::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// A variant of the sedan's spec written to `dir` with its surface replaced (or removed).
fs::path sedan_variant(const std::string& name, const std::string& surface_line) {
  const fs::path dir = root() / name;
  fs::create_directories(dir);
  std::string text = overtake::testing::sedan_spec_text();
  overtake::testing::replace_once(text, "  surface: " + std::string(OVERTAKE_SOURCE_DIR) + "/data/geometry/sedan.stl\n", surface_line);
  std::ofstream(dir / "sedan.yaml") << text;
  return dir / "sedan.yaml";
}

}  // namespace

TEST(Overtaking3D, ATinyTwoWayRunWritesAValidDatasetWithSixLoadsFromTheFlow) {
  const io::SnapshotReader r(straight_dataset());
  EXPECT_EQ(r.run().dimension, 3);
  EXPECT_EQ(r.run().fidelity, "3d");
  EXPECT_EQ(r.run().status, "complete");
  EXPECT_FALSE(r.run().side_height.has_value());  // no 2D-to-3D factors in 3D
  ASSERT_EQ(r.steps(), 8);
  ASSERT_EQ(r.cars().size(), 2u);
  for (std::size_t c = 0; c < 2; ++c) {
    SCOPED_TRACE(c);
    EXPECT_FALSE(r.cars()[c].calibration.has_value());
    const Eigen::MatrixXd loads = r.loads(c);
    ASSERT_TRUE(loads.allFinite());
    // All six come from the flow: none is identically zero (the plan view has no Fz and My).
    for (int k = 0; k < 6; ++k) EXPECT_GT(loads.col(k).cwiseAbs().maxCoeff(), 0.0) << "load " << k;
    // Air on car: drag (-Fx) positive once the flow has started.
    EXPECT_LT(loads(7, 0), 0.0);
    // Snapshots: the mid-height plane with w, and the section's stations.
    EXPECT_EQ(r.snapshots(c), 4);
    io::CarSnapshot s;
    r.read_snapshot(c, 3, s);
    EXPECT_EQ(s.w.size(), s.u.size());
    std::size_t solid = 0;
    for (std::uint8_t m : s.mask) solid += m == 0;
    EXPECT_GT(solid, 10u);   // the body cuts the plane
    EXPECT_LT(solid, s.mask.size() / 2);
    EXPECT_EQ(r.cars()[c].stations.rows(), 128);
  }
  // The vehicle models moved the cars under the loads (two-way): the state is not the straight path.
  EXPECT_NE(r.state(0)(7, 4), 0.0);
  // Fields for ParaView: two frames of the 3D grid, 8 fields each, the XDMF matching the HDF5.
  const fs::path xmf = straight_dataset().parent_path() / "fields.xmf";
  ASSERT_TRUE(fs::exists(xmf));
  EXPECT_EQ(overtake::testing::expect_xdmf_matches_hdf5(xmf), 2 * (3 + 8));
}

TEST(Overtaking3D, AResumedRunEqualsTheUninterruptedOneBitForBit) {
  const base::Scenario sc = tiny("stopped");
  const coupled::CoupledSummary first = run(sc, 1, false, 5);
  ASSERT_TRUE(first.interrupted);
  const coupled::CoupledSummary second = run(sc, 1, true);
  EXPECT_EQ(second.resumed_from, 5);
  ASSERT_FALSE(second.diverged || second.interrupted) << second.message;
  expect_identical(straight_dataset(), second.dataset);
}

TEST(Overtaking3D, OneAndTwoThreadsAgreeBitForBit) {
  const coupled::CoupledSummary r = run(tiny("two_threads"), 2);
  ASSERT_FALSE(r.diverged) << r.message;
  expect_identical(straight_dataset(), r.dataset);
}

TEST(Overtaking3D, BadInputIsRefusedWithTheReason) {
  // A car with its plan-view outline but no surface.
  const fs::path no_surface = sedan_variant("no_surface", "");
  std::string m = message_of(tiny("no_surface_run", {{"cars[0].vehicle", YAML::Node(no_surface.string()), "test"}}));
  EXPECT_NE(m.find("body.surface"), std::string::npos) << m;
  EXPECT_NE(m.find("outline"), std::string::npos) << m;
  // A surface that is not closed: the sedan's with one triangle missing.
  const cfd::Surface sedan = cfd::Surface::load_stl(fs::path(OVERTAKE_SOURCE_DIR) / "data/geometry/sedan.stl");
  auto triangles = sedan.triangle_list();
  triangles.pop_back();
  fs::create_directories(root() / "open");
  cfd::Surface(triangles).save_stl(root() / "open" / "open.stl");
  const fs::path open = sedan_variant("open", "  surface: " + (root() / "open" / "open.stl").string() + "\n");
  m = message_of(tiny("open_run", {{"cars[0].vehicle", YAML::Node(open.string()), "test"}}));
  EXPECT_NE(m.find("not closed"), std::string::npos) << m;
  // The same surface in millimetres.
  auto mm = sedan.triangle_list();
  for (auto& t : mm)
    for (Eigen::Vector3d& p : t) p *= 1000.0;
  fs::create_directories(root() / "mm");
  cfd::Surface(mm).save_stl(root() / "mm" / "mm.stl");
  const fs::path millimetres = sedan_variant("mm", "  surface: " + (root() / "mm" / "mm.stl").string() + "\n");
  m = message_of(tiny("mm_run", {{"cars[0].vehicle", YAML::Node(millimetres.string()), "test"}}));
  EXPECT_NE(m.find("millimetres"), std::string::npos) << m;
  // Cars that start closer than a cell (0.2 m), side by side.
  m = message_of(tiny("close", {{"cars[1].x_over_L", YAML::Node(0.0), "test"}, {"cars[1].gap", YAML::Node(0.1), "test"}}));
  EXPECT_NE(m.find("closer than a cell"), std::string::npos) << m;
  // A grid that does not fit in memory, refused before it is allocated.
  m = message_of(tiny("huge", {{"cfd.grid", YAML::Node("fine"), "test"}, {"time.step", YAML::Node(0.001), "test"},
                               {"time.duration", YAML::Node(60.0), "test"}}));
  EXPECT_NE(m.find("cfd.grid"), std::string::npos) << m;
  EXPECT_NE(m.find("GiB"), std::string::npos) << m;
}

// 3D datasets are training data like the plan view's: a model trained on two tiny 3D runs says it
// stands for the 3D fidelity, its modes live on the runs' mid-height plane, and it runs a study.
TEST(Overtaking3D, TrainingReadsThreeDimensionalDatasets) {
  const coupled::CoupledSummary windier = run(tiny("w12", {{"wind.speed", YAML::Node(12.0), "test"}}));
  ASSERT_FALSE(windier.diverged || windier.interrupted) << windier.message;
  const fs::path model_path = root() / "model3d.h5";
  training::TrainOptions o;
  o.cross_validation = false;
  o.write_report = false;
  o.skip_start_seconds = 0.0;
  training::train({straight_dataset(), windier.dataset}, model_path, o);
  const rom::Model model = rom_io::read_model(model_path);
  EXPECT_EQ(model.fidelity, "3d");
  ASSERT_EQ(model.cars.size(), 2u);
  const std::vector<rom_io::CarModes> modes = rom_io::read_modes(rom_io::modes_path_for(model_path));
  const io::SnapshotReader r(straight_dataset());
  ASSERT_EQ(modes.size(), 2u);
  EXPECT_EQ(modes[0].box_shape, r.cars()[0].box.shape);
  runtime::RomStudy study(tiny("study"), model);
  study.run();
  EXPECT_EQ(study.steps_done(), 8);
  EXPECT_TRUE(std::isfinite(study.car_loads(0).force.y()));
}

// The quasi-steady baseline of a 3D run is the car alone in 3D on the 3D preset of the run's grid
// (the calibration file's curves_3d), with the yaw moment on that curve's length; the plan view's
// curve of a grid of the same name is never taken for it.
TEST(Overtaking3D, TheQuasiSteadyBaselineTakesTheCarAloneIn3DNeverThePlanViewsCurve) {
  const io::SnapshotReader r(straight_dataset());
  base::Scenario sc = tiny("straight");
  base::Calibration2D cal = io::load_calibration_2d(sc.overtaking.cars[0].body.calibration_file);
  ASSERT_EQ(cal.grids.count("coarse"), 1u);  // a plan-view curve under the same name, which must not be used
  cal.curves_3d.clear();
  const fs::path without = root() / "calibration_without_3d.yaml";
  io::write_calibration_2d(cal, without);
  for (base::CarOptions& c : sc.overtaking.cars) c.body.calibration_file = without;
  EXPECT_FALSE(verify::quasi_steady_history(r, sc).has_value());

  // A linear 3D curve over -40..40 deg (the run's apparent yaw is inside), moment on 4 m.
  base::CarAloneCurve3D cc;
  cc.moment_length = 4.0;
  cc.curve = {{-40.0, 0.9, -1.6, -0.2}, {40.0, 0.9, 1.6, 0.2}};
  cal.curves_3d["coarse"] = cc;
  const fs::path with = root() / "calibration_with_3d.yaml";
  io::write_calibration_2d(cal, with);
  ASSERT_EQ(io::load_calibration_2d(with).curves_3d.at("coarse").curve.size(), 2u);
  for (base::CarOptions& c : sc.overtaking.cars) c.body.calibration_file = with;
  const std::optional<verify::History> qs = verify::quasi_steady_history(r, sc);
  ASSERT_TRUE(qs.has_value());
  for (std::size_t i = 0; i < 2; ++i) {
    const Eigen::MatrixXd f = r.features(i);
    const base::BodyDimensions& body = sc.overtaking.cars[i].body;
    const base::CarSeries& c = qs->cars[i];
    ASSERT_EQ(c.t.size(), static_cast<std::size_t>(f.rows()));
    for (Eigen::Index k = 0; k < f.rows(); ++k) {
      const double beta = f(k, base::kApparentYaw) * 180.0 / std::numbers::pi;
      ASSERT_LT(std::fabs(beta), 40.0);
      const double qa = f(k, base::kDynamicPressure) * body.frontal_area;
      EXPECT_NEAR(c.drag[static_cast<std::size_t>(k)], qa * 0.9, 1e-9 * qa);
      EXPECT_NEAR(c.side[static_cast<std::size_t>(k)], qa * 1.6 * beta / 40.0, 1e-9 * qa);
      EXPECT_NEAR(c.yaw_moment[static_cast<std::size_t>(k)], qa * 4.0 * 0.2 * beta / 40.0, 1e-9 * qa);
    }
  }
}
