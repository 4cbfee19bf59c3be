// The ROM runtime: a tiny model trained once per test binary from synthetic datasets, then
// determinism, sweep rows against the same scenarios run one by one, the envelope check, the
// errors for missing, corrupt and unfitting models, the command line, and a step that allocates
// nothing (a counting global operator new replaces the default one in this executable).
#include <gtest/gtest.h>

#include "counting_allocator.hpp"
#include "sedan_spec_text.hpp"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>
#include <sstream>
#include <unistd.h>

#include "overtake/base/error.hpp"
#include "overtake/io/hdf5.hpp"
#include "overtake/io/scenario_io.hpp"
#include "overtake/runtime/model_info.hpp"
#include "overtake/runtime/output.hpp"
#include "overtake/runtime/study.hpp"
#include "overtake/runtime/sweep.hpp"
#include "overtake/training/synthetic.hpp"
#include "overtake/training/trainer.hpp"


namespace overtake::runtime {
namespace {

namespace fs = std::filesystem;

constexpr double kStep = 0.01;  // the synthetic datasets' exchange step: the model's time_step

fs::path work_dir() { return fs::temp_directory_path() / ("overtake_test_runtime_" + std::to_string(::getpid())); }

class Cleanup : public ::testing::Environment {
 public:
  void TearDown() override { fs::remove_all(work_dir()); }
};
[[maybe_unused]] const auto* const cleanup = ::testing::AddGlobalTestEnvironment(new Cleanup);

// Two synthetic runs (crosswind 8 and 12 m/s, spacing 0.8 and 1.4 m), trained without CV.
const fs::path& model_path() {
  static const fs::path path = [] {
    const fs::path dir = work_dir() / "campaign";
    fs::create_directories(dir);
    std::vector<fs::path> datasets;
    int i = 0;
    for (const auto& [wind, spacing] : {std::pair{8.0, 0.8}, std::pair{12.0, 1.4}}) {
      training::SyntheticDatasetOptions o;
      o.scenario = "synthetic" + std::to_string(i);
      o.crosswind_speed = wind;
      o.lateral_spacing = spacing;
      o.time_step = kStep;
      o.snapshot_every_steps = 8;
      o.nx = 12;
      o.ny = 6;
      o.n_stations = 16;
      o.seed = static_cast<std::uint32_t>(++i);
      datasets.push_back(dir / (o.scenario + ".h5"));
      training::make_synthetic_dataset(o, datasets.back());
    }
    training::TrainOptions t;
    t.skip_start_seconds = 0.0;  // synthetic data has no start-up transient
    t.cross_validation = false;
    t.write_report = false;
    const fs::path model = dir / "model.h5";
    training::train(datasets, model, t);
    return model;
  }();
  return path;
}

const rom::Model& model() {
  static const rom::Model m = load_model(model_path());
  return m;
}

std::string sedan() { return std::string(OVERTAKE_SOURCE_DIR) + "/data/vehicles/sedan.yaml"; }

std::string scenario_yaml(double wind = 10.0, const std::string& coupling = "two-way", int cars = 2, double duration = 2.0) {
  std::ostringstream s;
  s << "kind: overtaking\nname: rt\ntime: {step: " << kStep << ", duration: " << duration << "}\ncoupling: " << coupling
    << "\nroad: {lane_width: 3.5, lanes: 2, right_edge_y: -1.75}\n"
    << "wind: {speed: " << wind << ", blows_toward_deg: 90, profile: {type: constant}}\ncars:\n"
    << "  - {name: car1, vehicle: " << sedan() << ", speed: 20.0, y: 0.0}\n"
    << "  - {name: car2, vehicle: " << sedan() << ", speed: 30.0, x_over_L: -6.0, gap: 1.0, side: left}\n";
  if (cars > 2) s << "  - {name: car3, vehicle: " << sedan() << ", speed: 25.0, x_over_L: -12.0, gap: 1.0, side: left}\n";
  s << "output: {directory: " << (work_dir() / "out").string() << "}\n";
  return s.str();
}

base::Scenario scenario(double wind = 10.0, const std::string& coupling = "two-way", int cars = 2, double duration = 2.0) {
  return io::parse_scenario(scenario_yaml(wind, coupling, cars, duration), "test.yaml", work_dir());
}

TEST(Runtime, RunIsDeterministic) {
  const base::Scenario sc = scenario();
  RomStudy a(sc, model()), b(sc, model());
  a.run();
  b.run();
  ASSERT_EQ(a.steps_done(), 200);
  const std::size_t cols = a.columns().size();
  for (long n = 0; n < a.steps_done(); ++n)
    for (std::size_t c = 0; c < cols; ++c) ASSERT_EQ(a.series_row(n)[c], b.series_row(n)[c]) << a.columns()[c] << " step " << n;
  // The crosswind toward +y pushes car 1 sideways and turns it: the loads act on the vehicles.
  const StudySummary s = a.summary();
  EXPECT_GT(s.peak_lateral_displacement.value, 1e-4);
  EXPECT_GT(s.peak_yaw_rate.value, 1e-5);
  EXPECT_TRUE(std::isfinite(s.min_clearance.value));
  EXPECT_GT(s.min_edge_clearance.value, 0.0);
}

TEST(Runtime, PlanarStateMatchesVehicleOutputs) {
  RomStudy st(scenario(12.0), model());
  for (int n = 0; n < 80; ++n) st.step();
  for (std::size_t i = 0; i < st.car_count(); ++i) {
    ASSERT_NE(st.vehicle_model(i), nullptr);
    const vehicle::VehicleOutputs o = st.vehicle_model(i)->outputs();
    const base::CarPlanarState& s = st.car_state(i);
    EXPECT_NEAR(s.x, o.position.x(), 1e-12);
    EXPECT_NEAR(s.y, o.position.y(), 1e-12);
    EXPECT_NEAR(s.yaw, o.yaw, 1e-12);
    EXPECT_NEAR(s.vx, o.velocity.x(), 1e-10);
    EXPECT_NEAR(s.vy, o.velocity.y(), 1e-10);
    EXPECT_NEAR(s.yaw_rate, o.yaw_rate, 1e-12);
  }
}

TEST(Runtime, CouplingModes) {
  for (const char* mode : {"one-way", "uncoupled"}) {
    RomStudy st(scenario(10.0, mode, 2, 0.5), model());
    st.run();
    const StudySummary s = st.summary();
    const std::size_t c0 = st.car_column(0);
    // Loads from the ROM in every mode; in uncoupled mode the cars keep their straight paths.
    EXPECT_NE(st.series_row(st.steps_done() - 1)[c0 + kFy], 0.0) << mode;
    if (std::string(mode) == "uncoupled") EXPECT_EQ(s.peak_lateral_displacement.value, 0.0);
    else EXPECT_GT(s.peak_lateral_displacement.value, 0.0) << mode;
  }
}

// Cars on paths that overlap (car 2 1.5 m left of car 1, which is 1.85 m wide, from X/L = -1.6) touch once
// alongside: the study says when; with time.end_at_contact it ends at that step, as the full-order
// run does (base::footprints_overlap for both).
TEST(Runtime, ContactIsReportedAndEndsTheStudyWhenAsked) {
  std::string yaml = scenario_yaml(10.0, "uncoupled", 2, 1.0);
  const std::string path = "x_over_L: -6.0, gap: 1.0, side: left";
  ASSERT_NE(yaml.find(path), std::string::npos);
  yaml.replace(yaml.find(path), path.size(), "x_over_L: -1.6, y: 1.5");
  StudyOptions going_on;
  going_on.end_at_contact = false;  // what `overtake run --continue-after-contact` and verify ask for
  RomStudy on(io::parse_scenario(yaml, "test.yaml", work_dir()), model(), going_on);
  on.run();
  const StudySummary s = on.summary();
  ASSERT_FALSE(std::isnan(s.contact_time)) << "the cars never touched";
  EXPECT_EQ(s.contact_cars, "car1 and car2");
  EXPECT_FALSE(s.ended_at_contact);
  EXPECT_EQ(on.steps_done(), on.total_steps());
  EXPECT_LT(s.min_clearance.value, 0.0);
  EXPECT_NE(summary_text(s).find("touch at t = "), std::string::npos) << summary_text(s);

  // By default the study ends at contact, as the scenario's time.end_at_contact makes it do.
  RomStudy by_default(io::parse_scenario(yaml, "test.yaml", work_dir()), model());
  by_default.run();
  EXPECT_TRUE(by_default.summary().ended_at_contact);
  EXPECT_EQ(by_default.steps_done(), std::lround(s.contact_time / kStep));
  const std::string time = "duration: 1";
  ASSERT_NE(yaml.find(time), std::string::npos);
  yaml.insert(yaml.find(time) + time.size(), ", end_at_contact: true");
  RomStudy ending(io::parse_scenario(yaml, "test.yaml", work_dir()), model(), going_on);  // the scenario's flag wins
  ending.run();
  const StudySummary e = ending.summary();
  EXPECT_TRUE(e.ended_at_contact);
  EXPECT_TRUE(ending.finished());
  EXPECT_EQ(e.contact_time, s.contact_time);
  EXPECT_EQ(ending.steps_done(), std::lround(s.contact_time / kStep));  // the step of contact is the last
  EXPECT_LT(ending.steps_done(), on.steps_done());
  EXPECT_NE(summary_text(e).find("the study ended there"), std::string::npos) << summary_text(e);
}

TEST(Runtime, SweepRowsEqualRunsOneByOne) {
  const fs::path dir = work_dir() / "sweep";
  fs::create_directories(dir);
  {
    std::ofstream(dir / "base.yaml") << scenario_yaml(10.0, "two-way", 2, 1.0);
    std::ofstream(dir / "sweep.yaml") << "kind: sweep\nname: sw\nbase: base.yaml\ngrid:\n  wind.speed: [8.0, 12.0]\n"
                                         "  cars[1].gap: [0.8, 1.2]\nmaps:\n  - {x: wind.speed, y: \"cars[1].gap\", metric: min_clearance}\n";
  }
  const io::Study study = io::load_study(dir / "sweep.yaml");
  ASSERT_EQ(study.runs.size(), 4u);
  const std::vector<SweepRow> two = run_sweep(study, model(), 2);
  const std::vector<SweepRow> one = run_sweep(study, model(), 1);
  for (std::size_t i = 0; i < study.runs.size(); ++i) {
    ASSERT_TRUE(study.runs[i].scenario) << study.runs[i].error;
    ASSERT_TRUE(two[i].error.empty()) << two[i].error;
    RomStudy alone(*study.runs[i].scenario, model());
    alone.run();
    const SweepRow r = sweep_row(alone.summary());
    for (const SweepRow* row : {&two[i], &one[i]}) {
      EXPECT_EQ(row->name, study.runs[i].name);
      EXPECT_EQ(row->min_clearance, r.min_clearance);
      EXPECT_EQ(row->peak_yaw_rate, r.peak_yaw_rate);
      EXPECT_EQ(row->peak_yaw, r.peak_yaw);
      EXPECT_EQ(row->peak_lateral_displacement, r.peak_lateral_displacement);
    }
  }
  const SweepFiles files = write_sweep_outputs(study, two, dir / "out");
  EXPECT_TRUE(fs::exists(files.csv));
  ASSERT_EQ(files.maps.size(), 1u);
  EXPECT_TRUE(fs::exists(files.maps[0]));
  std::ifstream csv(files.csv);
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("run,wind.speed,cars[1].gap,min_clearance [m],peak_yaw_rate [deg/s],peak_yaw [deg],peak_lateral_displacement [m]", 0), 0u)
      << header;
  EXPECT_NE(header.find(",contact_time [s],left_road_time [s],error"), std::string::npos) << header;
}

// `overtake model info`: provenance, the body and the envelope of every car slot, from the file.
TEST(Runtime, ModelInfoSaysWhatTheModelWasTrainedOnAndForWhat) {
  const std::string info = describe_model(model_path());
  for (const char* part : {"fnv1a64 ", "schema overtake.rom", "trained by overtake ", "exchange step 0.01 s", "2 car slots",
                           "car slot 0 'car1'", "car slot 1 'car2'", "frontal area 2.334 m^2", "training envelope",
                           "apparent_yaw [rad]: ", "lateral_gap [m]: ", "training runs (2):", "synthetic0", "synthetic1",
                           "training settings:", "no report beside the model"})
    EXPECT_NE(info.find(part), std::string::npos) << part << " missing from:\n" << info;
  // The envelope printed is the model's own: car 1's lateral gap range, as read.
  const rom::Envelope& e = model().cars[0].envelope;
  char range[96];
  std::snprintf(range, sizeof range, "lateral_gap [m]: %.4g .. %.4g", e.min[base::kLateralGap], e.max[base::kLateralGap]);
  EXPECT_NE(info.find(range), std::string::npos) << range << "\n" << info;
  // The training datasets are still there: their grid and coupling are read from them.
  EXPECT_NE(info.find("2D plan view"), std::string::npos) << info;
  EXPECT_THROW(describe_model(work_dir() / "no_such_model.h5"), std::exception);
}

// The shipped reference scenario on the shipped model, as the README describes it: without drivers
// (the reference study's fixed steering wheels) car 2 is pushed off the road; with lane-keeping
// drivers both cars stay in their lanes, inside the model's training envelope.
TEST(Runtime, TheReferenceScenarioDriftsOffTheRoadWithoutDriversAndStaysWithThem) {
  const rom::Model shipped = load_model(fs::path(OVERTAKE_SOURCE_DIR) / "data/rom/default.h5");
  const fs::path scenarios = fs::path(OVERTAKE_SOURCE_DIR) / "data/scenarios";
  const std::vector<io::Override> out{{"output.directory", YAML::Node((work_dir() / "reference").string()), "test"}};
  RomStudy open_loop(io::load_scenario(scenarios / "paper_overtaking.yaml", out), shipped);
  open_loop.run();
  RomStudy drivers(io::load_scenario(scenarios / "paper_overtaking_lane_keeping.yaml", out), shipped);
  drivers.run();
  const StudySummary a = open_loop.summary(), b = drivers.summary();
  EXPECT_GT(a.peak_lateral_displacement.value, 3.0);
  EXPECT_LT(a.min_edge_clearance.value, 0.0) << "the open-loop car 2 should leave the road";
  // Leaving the road is an event with its time and edge: car 2, over the left edge (it drifts toward +y).
  ASSERT_FALSE(std::isnan(a.left_road_time));
  EXPECT_EQ(a.left_road, "car2 left edge");
  EXPECT_GT(a.left_road_time, 1.0);
  EXPECT_LE(a.left_road_time, a.min_edge_clearance.time);
  EXPECT_NE(summary_text(a).find("car2 leaves the road (its footprint crosses the left edge) at t = "), std::string::npos) << summary_text(a);
  EXPECT_TRUE(std::isnan(b.left_road_time)) << b.left_road;
  EXPECT_LT(b.peak_lateral_displacement.value, 1.0);
  EXPECT_GT(b.min_edge_clearance.value, 0.0);
  EXPECT_GT(b.min_clearance.value, 0.5);
  EXPECT_FALSE(b.envelope.left()) << b.envelope.describe().front();
}

// Another vehicle than the model's: the sedan's spec with a van's height and frontal area.
fs::path van_spec() {
  std::string text = overtake::testing::sedan_spec_text();
  overtake::testing::replace_once(text, "frontal_area: 2.334", "frontal_area: 4.2");
  overtake::testing::replace_once(text, "height: 1.45", "height: 2.4");  // a van's: 1.85 x 2.4 m holds 4.2 m^2
  fs::create_directories(work_dir());
  const fs::path path = work_dir() / "van.yaml";
  std::ofstream(path) << text;
  return path;
}

// A car whose body is not the one its model car slot was trained for is refused, saying what
// differs; with allow_other_vehicle (`overtake run --allow-other-vehicle`) it runs and every
// output says so.
TEST(Runtime, AnotherVehicleThanTheModelsIsRefusedOrMarked) {
  std::string yaml = scenario_yaml();
  const std::string car2 = "  - {name: car2, vehicle: " + sedan();
  ASSERT_NE(yaml.find(car2), std::string::npos);
  yaml.replace(yaml.find(car2), car2.size(), "  - {name: car2, vehicle: " + van_spec().string());
  const base::Scenario sc = io::parse_scenario(yaml, "test.yaml", work_dir());
  try {
    RomStudy refused(sc, model());
    FAIL() << "another vehicle was accepted";
  } catch (const base::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("van.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("car 'car2'"), std::string::npos) << m;
    EXPECT_NE(m.find("frontal area 4.2 m^2 (the model's 2.334 m^2)"), std::string::npos) << m;
    EXPECT_NE(m.find("--allow-other-vehicle"), std::string::npos) << m;
  }
  StudyOptions o;
  o.allow_other_vehicle = true;
  RomStudy marked(sc, model(), o);
  marked.run();
  const StudySummary s = marked.summary();
  ASSERT_EQ(s.other_vehicles.size(), 1u);
  EXPECT_NE(s.other_vehicles[0].find("car2: frontal area 4.2"), std::string::npos) << s.other_vehicles[0];
  EXPECT_NE(summary_text(s).find("not the vehicle the model was trained for"), std::string::npos) << summary_text(s);
}

// Risk-map axes say what the key is and its unit.
TEST(Runtime, SweepAxesNameTheirQuantityAndUnit) {
  EXPECT_EQ(key_label("wind.speed"), "crosswind speed [m/s] (wind.speed)");
  EXPECT_EQ(key_label("cars[1].gap"), "car 2's lateral gap [m] (cars[1].gap)");
  EXPECT_EQ(key_label("cars[0].speed"), "car 1's speed [m/s] (cars[0].speed)");
  EXPECT_EQ(key_label("air.density"), "air.density");
}

TEST(Runtime, LeavingTheEnvelopeIsFlagged) {
  RomStudy inside(scenario(10.0, "uncoupled"), model()), outside(scenario(25.0, "uncoupled"), model());
  inside.run();
  outside.run();
  const StudySummary si = inside.summary(), so = outside.summary();
  ASSERT_TRUE(so.envelope.left());
  // 25 m/s against the trained 8-12 m/s: apparent yaw and speed leave the envelope on every step.
  EXPECT_EQ(so.envelope.steps_outside[0][base::kApparentYaw], so.steps);
  EXPECT_GT(so.envelope.steps_outside[0][base::kApparentYaw], si.envelope.steps_outside[0][base::kApparentYaw]);
  EXPECT_NE(summary_text(so).find("training envelope"), std::string::npos);
  EXPECT_NE(summary_text(so).find("apparent_yaw"), std::string::npos);
  const RunFiles files = write_run_outputs(outside, model_path(), work_dir() / "envelope_out", false);
  const io::h5::File f = io::h5::File::open(files.hdf5, kRunSchema, kRunSchemaVersion);
  EXPECT_EQ(f.group("envelope").attribute_int("steps_any_outside"), so.envelope.steps_any_outside);
  EXPECT_NE(f.group("envelope").attribute_string("warning").find("apparent_yaw"), std::string::npos);
  EXPECT_EQ(f.group("envelope").read_int64("steps_outside").size(), 2 * base::kFeatureCount);
}

TEST(Runtime, ClearErrors) {
  // Missing file; a missing default model says where the shipped one lies.
  try {
    (void)load_model(work_dir() / "nope.h5");
    FAIL();
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nope.h5"), std::string::npos) << e.what();
  }
  try {
    (void)load_model(work_dir() / kDefaultModelPath);  // as from a working directory other than the repository's
    FAIL();
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("repository root"), std::string::npos) << e.what();
  }
  // Corrupt file.
  const fs::path corrupt = work_dir() / "corrupt.h5";
  std::ofstream(corrupt) << "not an HDF5 file";
  EXPECT_THROW((void)load_model(corrupt), base::InputError);
  // More cars than the model's slots; another time step than the model's.
  try {
    RomStudy st(scenario(10.0, "two-way", 3), model());
    FAIL();
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("trained for 2"), std::string::npos) << e.what();
  }
  // A step that is not a whole multiple of the model's.
  for (double step : {0.001, 0.015}) {
    base::Scenario other = scenario();
    other.time.step = step;
    try {
      RomStudy st(other, model());
      FAIL() << step;
    } catch (const base::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("whole multiple"), std::string::npos) << e.what();
    }
  }
}

// The faster path: the shipped reference scenario on the shipped model at 4 ms exchanges (the ROM
// and the vehicle models stepped a quarter as often) against the model's 1 ms. Bounds: yaw angle
// and lateral displacement within 0.5 % of their peaks, the six loads within 1 % of their peaks,
// compared at the common instants, and the peaks after the first 0.1 s likewise (the first 20 ms
// hold the loads' start-up overshoot, whose top falls between the 4 ms instants).
TEST(Runtime, TheFasterPathAtFourMillisecondsGivesTheOneMillisecondAnswers) {
  const rom::Model shipped = load_model(fs::path(OVERTAKE_SOURCE_DIR) / "data/rom/default.h5");
  const fs::path reference = fs::path(OVERTAKE_SOURCE_DIR) / "data/scenarios/paper_overtaking.yaml";
  auto run_at = [&](double step) {
    RomStudy s(io::load_scenario(reference, {{"output.directory", YAML::Node((work_dir() / "faster").string()), "test"},
                                             {"time.step", YAML::Node(step), "test"}}),
               shipped);
    s.run();
    return std::vector<base::CarSeries>{s.car_series(0), s.car_series(1)};
  };
  const std::vector<base::CarSeries> fine = run_at(0.001), fast = run_at(0.004);
  for (std::size_t car = 0; car < 2; ++car) {
    SCOPED_TRACE(fine[car].car);
    const base::CarSeries &a = fine[car], &b = fast[car];
    ASSERT_EQ(a.t.size(), 4000u);
    ASSERT_EQ(b.t.size(), 1000u);
    struct Channel {
      const char* name;
      std::vector<double> base::CarSeries::*values;
      double bound;  // of the 1 ms peak
    };
    const Channel channels[] = {{"yaw", &base::CarSeries::yaw, 0.005},       {"lateral", &base::CarSeries::lateral, 0.005},
                                {"drag", &base::CarSeries::drag, 0.01},      {"side", &base::CarSeries::side, 0.01},
                                {"lift", &base::CarSeries::lift, 0.01},      {"roll", &base::CarSeries::roll_moment, 0.01},
                                {"pitch", &base::CarSeries::pitch_moment, 0.01}, {"yaw moment", &base::CarSeries::yaw_moment, 0.01}};
    for (const Channel& c : channels) {
      const std::vector<double> &ya = a.*c.values, &yb = b.*c.values;
      double peak_a = 0.0, late_a = 0.0, late_b = 0.0, diff = 0.0;
      for (std::size_t k = 0; k < ya.size(); ++k) {
        peak_a = std::max(peak_a, std::fabs(ya[k]));
        if (a.t[k] >= 0.1) late_a = std::max(late_a, std::fabs(ya[k]));
      }
      for (std::size_t k = 0; k < yb.size(); ++k) {
        ASSERT_NEAR(b.t[k], a.t[4 * k + 3], 1e-9);  // 4 ms step k ends where 1 ms step 4k + 3 does
        if (b.t[k] >= 0.1) late_b = std::max(late_b, std::fabs(yb[k]));
        diff = std::max(diff, std::fabs(yb[k] - ya[4 * k + 3]));
      }
      ASSERT_GT(peak_a, 0.0) << c.name;
      EXPECT_LT(diff, c.bound * peak_a) << c.name << ": max difference " << diff << " against a peak of " << peak_a;
      EXPECT_LT(std::fabs(late_b - late_a), c.bound * late_a) << c.name << ": peaks " << late_b << " against " << late_a;
    }
  }
}

TEST(Runtime, StepAllocatesNothing) {
  RomStudy st(scenario(), model());
  for (int i = 0; i < 5; ++i) st.step();
  const long before = overtake::test::allocation_count();
  for (int i = 0; i < 100; ++i) st.step();
  EXPECT_EQ(overtake::test::allocation_count() - before, 0);
}

int run_cli(const std::string& args, const fs::path& cwd, std::string* output = nullptr) {
  const fs::path log = work_dir() / "cli.log";
  const std::string cmd = "cd '" + cwd.string() + "' && '" + std::string(OVERTAKE_BINARY) + "' " + args + " > '" + log.string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  if (output) {
    std::ifstream in(log);
    std::stringstream ss;
    ss << in.rdbuf();
    *output = ss.str();
  }
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

TEST(Runtime, CommandLine) {
  const fs::path dir = work_dir() / "cli";
  fs::create_directories(dir);
  std::ofstream(dir / "scenario.yaml") << scenario_yaml(10.0, "two-way", 2, 0.5);
  std::string out;
  // Run outside the repository root, the default model is not found: a clear message and exit status 2.
  EXPECT_EQ(run_cli("run scenario.yaml", dir, &out), 2) << out;
  EXPECT_NE(out.find("data/rom/default.h5"), std::string::npos) << out;
  EXPECT_NE(out.find("repository root"), std::string::npos) << out;
  // With a model: files and the summary.
  EXPECT_EQ(run_cli("run scenario.yaml --rom '" + model_path().string() + "' --out res", dir, &out), 0) << out;
  EXPECT_NE(out.find("peak yaw rate"), std::string::npos) << out;
  EXPECT_NE(out.find("min clearance between cars"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(dir / "res" / "rt_rom.h5"));
  EXPECT_TRUE(fs::exists(dir / "res" / "rt_rom.csv"));
  {
    // The CSV's header carries every column's unit.
    std::ifstream csv(dir / "res" / "rt_rom.csv");
    std::string header;
    std::getline(csv, header);
    EXPECT_EQ(header.rfind("time [s],car1.x [m],car1.y [m],car1.yaw [rad],", 0), 0u) << header;
    for (const char* column : {"car1.Fy [N]", "car2.Mz [N m]", "car1.C_S [-]", "car1.feature.dynamic_pressure [Pa]", "X_over_L [-]", "clearance [m]"})
      EXPECT_NE(header.find(column), std::string::npos) << column << " in " << header;
    EXPECT_EQ(header.find("[]"), std::string::npos) << header;
  }
  EXPECT_TRUE(fs::exists(dir / "res" / "forces_vs_XL.png"));
  EXPECT_TRUE(fs::exists(dir / "res" / "motion.png"));
  // Real-time pace: JSON lines on stdout, paced to the wall clock.
  EXPECT_EQ(run_cli("run scenario.yaml --rom '" + model_path().string() + "' --out res2 --duration 0.2 --pace realtime", dir, &out), 0)
      << out;
  EXPECT_NE(out.find("{\"t\":0.010000,\"cars\":[{\"name\":\"car1\""), std::string::npos) << out;
  EXPECT_NE(out.find("\"deadlines_missed\""), std::string::npos) << out;
  // A sweep: results table and risk map.
  std::ofstream(dir / "sweep.yaml") << "kind: sweep\nname: clisweep\nbase: scenario.yaml\ngrid:\n  wind.speed: [8.0, 12.0]\n"
                                       "  wind.blows_toward_deg: [80, 90]\nmaps:\n"
                                       "  - {x: wind.speed, y: wind.blows_toward_deg, metric: peak_yaw_rate}\n";
  EXPECT_EQ(run_cli("sweep sweep.yaml --rom '" + model_path().string() + "' --out sw --parallel 2", dir, &out), 0) << out;
  EXPECT_TRUE(fs::exists(dir / "sw" / "clisweep_results.csv")) << out;
  EXPECT_TRUE(fs::exists(dir / "sw" / "clisweep_peak_yaw_rate_wind.speed_wind.blows_toward_deg.png")) << out;
  EXPECT_EQ(run_cli("sweep sweep.yaml", dir, &out), 2) << out;
}

// Risk maps mark what is not to be trusted at face value: a cell whose run left the model's
// envelope is hatched, one that ended at a contact or left the road is lettered; an uneven grid
// (here -90, -60, 60, 90 deg) is drawn as equal cells of its values.
TEST(Runtime, RiskMapsMarkOutOfEnvelopeContactAndLeavingTheRoad) {
  const fs::path dir = work_dir() / "marks";
  fs::create_directories(dir);
  std::ofstream(dir / "base.yaml") << scenario_yaml(10.0, "two-way", 2, 1.0);
  std::ofstream(dir / "sweep.yaml") << "kind: sweep\nname: marks\nbase: base.yaml\ngrid:\n  wind.blows_toward_deg: [-90, -60, 60, 90]\n"
                                       "  cars[1].gap: [0.8, 1.2]\nmaps:\n  - {x: wind.blows_toward_deg, y: \"cars[1].gap\", metric: min_clearance}\n";
  const io::Study study = io::load_study(dir / "sweep.yaml");
  ASSERT_EQ(study.runs.size(), 8u);
  std::vector<SweepRow> rows(8);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    rows[i].name = study.runs[i].name;
    for (const io::Override& o : study.runs[i].overrides) rows[i].varied.push_back(YAML::Dump(o.value));
    rows[i].min_clearance = 0.5;
  }
  rows[0].envelope_steps_outside = 12;  // -90 deg, 0.8 m
  rows[3].contact_time = 1.2;           // -60 deg, 1.2 m
  rows[3].envelope_steps_outside = 3;
  rows[6].left_road_time = 2.5;         // 90 deg, 0.8 m
  const auto maps = risk_maps(study, rows);
  ASSERT_EQ(maps.size(), 1u);
  const io::ColourMap& m = maps[0].second;
  ASSERT_EQ(m.x, (std::vector<double>{-90, -60, 60, 90}));
  ASSERT_EQ(m.mark.size(), 8u);
  auto mark = [&](std::size_t ix, std::size_t iy) { return m.mark[iy * m.x.size() + ix]; };
  EXPECT_EQ(mark(0, 0), io::kMarkOutsideEnvelope);
  EXPECT_EQ(mark(1, 1), io::kMarkOutsideEnvelope | io::kMarkContact);
  EXPECT_EQ(mark(3, 0), io::kMarkLeftRoad);
  EXPECT_EQ(mark(2, 0), io::kMarkNone);
  const SweepFiles files = write_sweep_outputs(study, rows, dir / "out");
  ASSERT_EQ(files.maps.size(), 1u);
  EXPECT_GT(fs::file_size(files.maps[0]), 1000u);
}

}  // namespace
}  // namespace overtake::runtime
