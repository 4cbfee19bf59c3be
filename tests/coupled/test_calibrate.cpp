// 2D-to-3D calibration: the file, the fit, and the factors a coupled run applies.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "overtake/base/calibration.hpp"
#include "overtake/io/calibration_io.hpp"
#include "overtake/base/error.hpp"
#include "overtake/io/hdf5.hpp"
#include "overtake/io/scenario_io.hpp"
#include "overtake/io/snapshots.hpp"
#include "overtake/coupled/calibrate.hpp"
#include "overtake/coupled/coupled_run.hpp"

namespace fs = std::filesystem;
using namespace overtake;

namespace {

fs::path temp_root() { return fs::temp_directory_path() / ("overtake_test_calibrate_" + std::to_string(::getpid())); }

fs::path temp_dir(const std::string& name) {
  const fs::path d = temp_root() / name;
  fs::create_directories(d);
  return d;
}

class Cleanup : public ::testing::Environment {
 public:
  void TearDown() override { fs::remove_all(temp_root()); }
};
[[maybe_unused]] const auto* const cleanup = ::testing::AddGlobalTestEnvironment(new Cleanup);

base::Aero3DReference linear_reference() {
  base::Aero3DReference r;
  r.file = "reference.yaml";
  r.status = "typical";
  for (int b = -15; b <= 15; b += 3) r.points.push_back({double(b), 0.3 + 0.0004 * b * b, 0.035 * b, 0.0105 * b});
  return r;
}

}  // namespace

TEST(Calibration, FitRecoversTheHeightsAndLeverOfAnExactlyScaledCurve) {
  // 2D samples made from the reference with known heights h and a known lever x_s:
  // c' = C / h for drag and side, c_Mz' = (C_Mz - x_s / l C_S) / h_y.
  const base::Aero3DReference ref = linear_reference();
  const double hx = 0.31, hy = 0.17, xs = 0.9, l = 2.85;
  std::vector<coupled::CarAloneSample> samples;
  for (double b : {-30.0, -12.0, -9.0, -3.0, 0.0, 3.0, 6.0, 15.0, 25.0}) {  // table nodes inside +-15
    coupled::CarAloneSample s;
    s.grid = "medium";
    s.yaw_deg = b;
    s.wheelbase = l;
    s.outline = "sedan_outline.csv";
    const double cd = 0.3 + 0.0004 * b * b, cs = 0.035 * b, cn = 0.0105 * b;
    s.drag = cd / hx;
    s.side = cs / hy;
    s.yaw_moment = (cn - xs / l * cs) / hy;
    samples.push_back(s);
  }
  coupled::CalibrateOptions o;
  // `overtake calibrate --update`: an earlier file's other grids are kept, its stale entry for the
  // grid fitted now is replaced.
  base::GridCalibration kept, stale;
  kept.drag_height = kept.side_height = kept.yaw_moment_height = 0.5;
  stale.drag_height = stale.side_height = stale.yaw_moment_height = 9.0;
  o.keep_grids = {{"coarse", kept}, {"medium", stale}};
  const base::Calibration2D c = coupled::fit_calibration(samples, ref, o);
  ASSERT_EQ(c.grids.count("coarse"), 1u);
  EXPECT_DOUBLE_EQ(c.grids.at("coarse").side_height, 0.5);
  ASSERT_EQ(c.grids.count("medium"), 1u);
  const base::GridCalibration& g = c.grids.at("medium");
  EXPECT_NEAR(g.drag_height, hx, 1e-12);
  EXPECT_NEAR(g.side_height, hy, 1e-12);
  EXPECT_NEAR(g.yaw_moment_height, hy, 1e-12);
  EXPECT_NEAR(g.yaw_moment_lever, xs, 1e-9);
  EXPECT_LT(g.drag_rms, 1e-12);
  EXPECT_LT(g.side_rms, 1e-12);
  EXPECT_LT(g.yaw_moment_rms, 1e-9);
  ASSERT_EQ(g.curve.size(), samples.size());  // every sampled angle, the fit used |yaw| <= 15 only
  EXPECT_NEAR(g.curve.back().side, 0.035 * 25.0, 1e-12);
}

TEST(Calibration, AFitOfOppositeSignIsRefused) {
  const base::Aero3DReference ref = linear_reference();
  std::vector<coupled::CarAloneSample> samples;
  for (double b : {-10.0, 0.0, 10.0}) {
    coupled::CarAloneSample s;
    s.grid = "coarse";
    s.yaw_deg = b;
    s.wheelbase = 2.85;
    s.drag = 1.0;
    s.side = -0.1 * b;  // side force against the wind: a sign error upstream
    samples.push_back(s);
  }
  EXPECT_THROW(coupled::fit_calibration(samples, ref, {}), base::InputError);
}

namespace {

// A 3D car-alone force file as `overtake fom` writes one for a fixed single body (schema
// overtake.cfd.forces: the effective scenario, q, and rows t, Fx, Fy, Mz, ... in grid axes): the
// car turned by yaw_deg in the grid, the stream blowing toward yaw_deg + 170 deg, so the air comes
// 10 deg off the nose from the car's right; body-axis loads (Fx_b, Fy_b, Mz) rotated into the grid.
fs::path write_3d_car_alone(const fs::path& file, double yaw_deg, double fx_b, double fy_b, double mz, const std::string& status) {
  const std::string yaml = "kind: single_body\nname: sedan_alone_3d\ntime: {step: 0.002, duration: 3}\n"
                           "cfd: {dimension: 3, grid: medium, turbulence: rng_k_epsilon, ground: moving}\n"
                           "body: {geometry: " +
                           (fs::path(OVERTAKE_SOURCE_DIR) / "data/geometry/sedan.stl").string() +
                           ", reference_length: 5.0, reference_area: 2.334, yaw_deg: " + std::to_string(yaw_deg) +
                           "}\nstream: {speed: 20.3085322377, direction_deg: " + std::to_string(yaw_deg + 170.0) + "}\nmotion: {type: fixed}\n";
  io::h5::File f = io::h5::File::create(file, {"overtake.cfd.forces", 1, yaml});
  f.set_attribute("dynamic_pressure", 0.5 * 1.225 * 20.3085322377 * 20.3085322377);
  f.set_attribute("status", status);
  const double a = yaw_deg * std::numbers::pi / 180.0, c = std::cos(a), s = std::sin(a);
  {
    io::h5::TimeSeries ts = f.create_time_series("forces", {"t", "Fx", "Fy", "Mz", "Cd", "Cl", "Cm", "x", "y", "Fz", "Mx", "My", "Cz"},
                                                   std::vector<std::string>(13, "1"));
    for (int k = 0; k <= 150; ++k) {
      const double wobble = 1.0 + 0.01 * std::sin(0.7 * k);  // averages out over the window
      const double row[13] = {0.02 * k, (c * fx_b - s * fy_b) * wobble, (s * fx_b + c * fy_b) * wobble, mz * wobble, 0, 0, 0, 0, 0, 0, 0, 0, 0};
      ts.append(std::span<const double>(row, 13));
    }
    ts.flush();
  }
  f.commit();
  return file;
}

}  // namespace

TEST(Calibration, AThreeDimensionalRunIsReadInBodyAxesOnTheWheelbaseAndDrawnNotFitted) {
  const fs::path dir = temp_dir("three_d");
  const double q = 0.5 * 1.225 * 20.3085322377 * 20.3085322377, qa = q * 2.334;
  // Drag 0.6, side force 0.5, yaw moment 0.04 on the 5 m reference length (0.04 * 5 / 2.85 on the wheelbase).
  const fs::path file = write_3d_car_alone(dir / "forces.h5", 35.0, -0.6 * qa, 0.5 * qa, 0.04 * qa * 5.0, "complete");
  coupled::CarAloneSample s = coupled::car_alone_sample(file, 2.0);
  EXPECT_TRUE(s.three_d);
  EXPECT_EQ(s.grid, "medium");
  EXPECT_NEAR(s.yaw_deg, 10.0, 1e-9);
  EXPECT_NEAR(s.drag, 0.6, 2e-3);
  EXPECT_NEAR(s.side, 0.5, 2e-3);
  EXPECT_NEAR(s.yaw_moment, 0.04, 2e-4);
  EXPECT_GT(s.side_std, 0.0);

  // Beside 2D samples of a 2.85 m wheelbase: the yaw moment goes onto it; the fit uses the 2D ones only.
  const base::Aero3DReference ref = linear_reference();
  std::vector<coupled::CarAloneSample> samples{s};
  for (double b : {-10.0, 0.0, 10.0}) {
    coupled::CarAloneSample t;
    t.grid = "medium";
    t.yaw_deg = b;
    t.wheelbase = 2.85;
    t.drag = (0.3 + 0.0004 * b * b) / 0.3;
    t.side = 0.035 * b / 0.2;
    t.yaw_moment = 0.0105 * b / 0.2;
    samples.push_back(t);
  }
  coupled::share_moment_length(samples);
  EXPECT_NEAR(samples[0].yaw_moment, s.yaw_moment * 5.0 / 2.85, 1e-12);
  EXPECT_DOUBLE_EQ(samples[0].wheelbase, 2.85);
  coupled::CalibrateOptions o;
  o.plots = dir / "plots";
  const base::Calibration2D c = coupled::fit_calibration(samples, ref, o);
  ASSERT_EQ(c.grids.size(), 1u);
  EXPECT_NEAR(c.grids.at("medium").side_height, 0.2, 1e-12);  // the 3D sample did not enter
  EXPECT_EQ(c.grids.at("medium").curve.size(), 3u);
  EXPECT_TRUE(fs::exists(o.plots / "yaw_curves.png"));
  std::ifstream csv(o.plots / "yaw_curves.csv");
  int three_d_rows = 0;
  for (std::string line; std::getline(csv, line);)
    if (line.rfind("3D,medium,", 0) == 0) ++three_d_rows;
  EXPECT_EQ(three_d_rows, 1);  // the run, not its mirror image
  // Written into the file as the 3D car-alone curve of its grid: the run and its mirror image.
  ASSERT_EQ(c.curves_3d.count("medium"), 1u);
  const base::CarAloneCurve3D& cc = c.curves_3d.at("medium");
  EXPECT_DOUBLE_EQ(cc.moment_length, 2.85);
  ASSERT_EQ(cc.curve.size(), 2u);
  EXPECT_TRUE(cc.curve[0].mirrored);
  EXPECT_FALSE(cc.curve[1].mirrored);
  EXPECT_NEAR(cc.curve[0].yaw_deg, -10.0, 1e-9);
  EXPECT_DOUBLE_EQ(cc.curve[0].drag, cc.curve[1].drag);
  EXPECT_DOUBLE_EQ(cc.curve[0].side, -cc.curve[1].side);
  EXPECT_DOUBLE_EQ(cc.curve[0].yaw_moment, -cc.curve[1].yaw_moment);
  io::write_calibration_2d(c, dir / "with_3d.yaml");
  const base::Calibration2D back = io::load_calibration_2d(dir / "with_3d.yaml");
  ASSERT_EQ(back.curves_3d.count("medium"), 1u);
  EXPECT_TRUE(back.curves_3d.at("medium").curve[0].mirrored);
  EXPECT_NEAR(back.curves_3d.at("medium").curve[1].side, cc.curve[1].side, 1e-6);
  EXPECT_DOUBLE_EQ(back.curves_3d.at("medium").moment_length, 2.85);

  // 3D runs alone cannot be fitted, but add their curve to an existing file's grids (--update),
  // their yaw moment left on the runs' own length; an unfinished 3D run is refused, naming the file.
  EXPECT_THROW(coupled::fit_calibration({s}, ref, {}), base::InputError);
  coupled::CalibrateOptions keep;
  keep.keep_grids = back.grids;
  const coupled::CarAloneSample alone = coupled::car_alone_sample(file, 2.0);
  const base::Calibration2D added = coupled::fit_calibration({alone}, ref, keep);
  EXPECT_EQ(added.grids.size(), 1u);
  ASSERT_EQ(added.curves_3d.count("medium"), 1u);
  EXPECT_DOUBLE_EQ(added.curves_3d.at("medium").moment_length, 5.0);
  EXPECT_NEAR(added.curves_3d.at("medium").curve[1].yaw_moment, 0.04, 2e-4);
  // Two runs at one angle (the car turned in the grid, the same 10 deg of apparent yaw) are refused.
  const fs::path turned = write_3d_car_alone(dir / "turned.h5", 20.0, -0.6 * qa, 0.5 * qa, 0.04 * qa * 5.0, "complete");
  EXPECT_THROW(coupled::fit_calibration({alone, coupled::car_alone_sample(turned, 2.0)}, ref, keep), base::InputError);
  const fs::path partial = write_3d_car_alone(dir / "partial.h5", 0.0, -0.6 * qa, 0.0, 0.0, "interrupted");
  try {
    coupled::car_alone_sample(partial, 2.0);
    FAIL() << "an interrupted run must be refused";
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("partial.h5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("interrupted"), std::string::npos) << e.what();
  }
}

TEST(Calibration, FileRoundTripsAndAMissingGridIsAClearError) {
  const fs::path dir = temp_dir("roundtrip");
  base::Calibration2D c;
  c.outline = "sedan_outline.csv";
  c.reference = "sedan_3d_yaw.yaml";
  c.roll_centre_height = 0.75;
  base::GridCalibration g;
  g.drag_height = 0.3;
  g.side_height = 0.16;
  g.yaw_moment_height = 0.16;
  g.yaw_moment_lever = 0.94;
  g.curve = {{-5.0, 0.31, -0.2, -0.06}, {0.0, 0.3, 0.0, 0.0}, {5.0, 0.31, 0.2, 0.06}};
  c.grids["coarse"] = g;
  const fs::path file = dir / "cal.yaml";
  io::write_calibration_2d(c, file);
  const base::Calibration2D back = io::load_calibration_2d(file);
  EXPECT_DOUBLE_EQ(back.roll_centre_height, 0.75);
  ASSERT_EQ(back.grids.count("coarse"), 1u);
  EXPECT_NEAR(back.grids.at("coarse").yaw_moment_lever, 0.94, 1e-9);
  EXPECT_EQ(back.grids.at("coarse").curve.size(), 3u);

  base::BodyDimensions body;
  body.calibration_file = file;
  const base::TwoDToThreeD f = io::factors_for(body, "coarse");
  EXPECT_TRUE(f.calibrated);
  EXPECT_NEAR(f.side_height, 0.16, 1e-9);
  try {
    io::factors_for(body, "fine");
    FAIL() << "a grid without factors must be refused";
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("grids.fine"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("coarse"), std::string::npos) << e.what();
  }
  // A run with prescribed motion (the calibration runs of a new grid) takes unit heights there.
  const base::TwoDToThreeD unit = io::factors_for(body, "fine", false);
  EXPECT_FALSE(unit.calibrated);
  EXPECT_DOUBLE_EQ(unit.side_height, 1.0);
  EXPECT_NE(unit.source.find("fine"), std::string::npos);
  std::ofstream(dir / "bad.yaml") << "type: calibration_2d3d\nroll_centre_height: 0.8\ngrids:\n  coarse: {drag_height: -1, side_height: 0.1, yaw_moment_height: 0.1}\n";
  EXPECT_THROW(io::load_calibration_2d(dir / "bad.yaml"), base::InputError);
  body.calibration_file.clear();
  EXPECT_FALSE(io::factors_for(body, "coarse").calibrated);
}

// The plan-view relaxation changes the section's loads: its factors sit under a key of their own,
// which a run's recorded configuration gives back, so a relaxed run never takes the plain grid's.
TEST(Calibration, ARelaxedPlanViewHasFactorsOfItsOwn) {
  EXPECT_EQ(base::calibration_key("medium", 0.0), "medium");
  EXPECT_EQ(base::calibration_key("medium", 5.0), "medium+relaxation5");
  EXPECT_EQ(base::calibration_key("default", 2.5), "default+relaxation2.5");
  EXPECT_EQ(io::calibration_key_of_run("medium", "cfd:\n  grid: medium\n  plan_view_relaxation_rate: 5\n"), "medium+relaxation5");
  EXPECT_EQ(io::calibration_key_of_run("medium", "cfd:\n  grid: medium\n"), "medium");
  EXPECT_EQ(io::calibration_key_of_run("medium", ""), "medium");

  const fs::path dir = temp_dir("relaxed_key");
  base::Calibration2D c;
  base::GridCalibration g;
  g.drag_height = 0.3;
  g.side_height = 0.16;
  g.yaw_moment_height = 0.16;
  c.grids["medium"] = g;
  io::write_calibration_2d(c, dir / "cal.yaml");
  base::BodyDimensions body;
  body.calibration_file = dir / "cal.yaml";
  try {
    io::factors_for(body, base::calibration_key("medium", 5.0));
    FAIL() << "a relaxed run must not take the plain grid's factors";
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("medium+relaxation5"), std::string::npos) << e.what();
  }
  // Its own entry round-trips through the file beside the plain one.
  g.side_height = 0.145;
  c.grids["medium+relaxation5"] = g;
  io::write_calibration_2d(c, dir / "cal.yaml");
  EXPECT_NEAR(io::factors_for(body, "medium+relaxation5").side_height, 0.145, 1e-9);
  EXPECT_NEAR(io::factors_for(body, "medium").side_height, 0.16, 1e-9);
  // A key that is neither a preset nor a preset with a rate is refused, naming it.
  std::ofstream(dir / "bad_key.yaml") << "type: calibration_2d3d\nroll_centre_height: 0.8\ngrids:\n  medium+wind: {drag_height: 0.3, side_height: 0.1, yaw_moment_height: 0.1}\n";
  try {
    io::load_calibration_2d(dir / "bad_key.yaml");
    FAIL() << "an unknown grid key must be refused";
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("medium+wind"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad_key.yaml"), std::string::npos) << e.what();
  }
}

TEST(Calibration, TheShippedSedanIsCalibratedOnTheCampaignGrids) {
  const base::BodyDimensions body = io::load_body_dimensions(fs::path(OVERTAKE_SOURCE_DIR) / "data/vehicles/sedan.yaml");
  ASSERT_FALSE(body.calibration_file.empty());
  for (const char* grid : {"coarse", "medium", "default", "medium+relaxation5"}) {  // tests, training campaigns, the reference grid
    const base::TwoDToThreeD f = io::factors_for(body, grid);
    EXPECT_TRUE(f.calibrated) << grid;
    // A 2D section over-predicts the 3D loads per metre: the heights are below the car's 1.45 m.
    EXPECT_GT(f.side_height, 0.0) << grid;
    EXPECT_LT(f.side_height, body.height) << grid;
    EXPECT_LT(f.drag_height, body.height) << grid;
  }
}

TEST(Calibration, ACoupledRunScalesThe2DLoadsByItsCarsFactors) {
  // The same uncoupled run (the flow does not see the factors) with two calibration files: the
  // dataset's loads differ exactly by the factors, and the dataset records them.
  const fs::path dir = temp_dir("coupled");
  auto write = [&](const std::string& name, double hx, double hy, double xs) {
    base::Calibration2D c;
    c.roll_centre_height = 0.8;
    base::GridCalibration g;
    g.drag_height = hx;
    g.side_height = hy;
    g.yaw_moment_height = hy;
    g.yaw_moment_lever = xs;
    c.grids["coarse"] = g;
    io::write_calibration_2d(c, dir / name);
    return dir / name;
  };
  const fs::path a = write("a.yaml", 1.0, 1.0, 0.0), b = write("b.yaml", 0.3, 0.2, 0.5);
  auto run = [&](const fs::path& cal, const std::string& name) {
    base::Scenario sc = io::load_scenario(fs::path(OVERTAKE_SOURCE_DIR) / "data/scenarios/paper_overtaking.yaml",
                                            {{"cfd.grid", YAML::Node("coarse"), "test"},
                                             {"time.duration", YAML::Node(0.04), "test"},
                                             {"time.step", YAML::Node(0.004), "test"},
                                             {"coupling", YAML::Node("uncoupled"), "test"},
                                             {"output.plots", YAML::Node(false), "test"},
                                             {"output.directory", YAML::Node((dir / name).string()), "test"}});
    for (auto& car : sc.overtaking.cars) car.body.calibration_file = cal;
    return coupled::run_coupled(sc, {io::ProgressStyle::none, 1}).dataset;
  };
  const io::SnapshotReader ra(run(a, "a")), rb(run(b, "b"));
  ASSERT_TRUE(rb.run().calibrated);
  EXPECT_DOUBLE_EQ(*rb.run().side_height, 0.2);
  EXPECT_DOUBLE_EQ(*rb.run().yaw_moment_lever, 0.5);
  for (std::size_t car = 0; car < 2; ++car) {
    const Eigen::MatrixXd la = ra.loads(car), lb = rb.loads(car);
    const Eigen::Index n = la.rows() - 1;
    ASSERT_GT(std::fabs(la(n, 1)), 1.0);
    EXPECT_NEAR(lb(n, 0), 0.3 * la(n, 0), 1e-9 * std::fabs(la(n, 0)));
    EXPECT_NEAR(lb(n, 1), 0.2 * la(n, 1), 1e-9 * std::fabs(la(n, 1)));
    EXPECT_NEAR(lb(n, 5), 0.2 * la(n, 5) + 0.5 * lb(n, 1), 1e-9 * (std::fabs(la(n, 5)) + std::fabs(lb(n, 1))));
    // Roll moment from the side force acting 0.8 m above the road, about the hub height.
    EXPECT_NEAR(lb(n, 3), -lb(n, 1) * (0.8 - rb.cars()[car].body.reference_height), 1e-9 * std::fabs(lb(n, 1)));
  }
}
