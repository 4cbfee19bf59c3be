// `overtake train` end to end on four small synthetic datasets differing in crosswind speed and
// lateral spacing: a model, its modes, a report with leave-one-out errors for every run.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "overtake/base/input_file.hpp"
#include "overtake/base/error.hpp"
#include "overtake/rom_io/model_file.hpp"
#include "overtake/training/command.hpp"
#include "overtake/training/synthetic.hpp"
#include "overtake/training/trainer.hpp"

namespace overtake::training {
namespace {

namespace fs = std::filesystem;

struct Campaign {
  fs::path dir;
  std::vector<fs::path> datasets;
};

fs::path campaign_dir() { return fs::temp_directory_path() / ("overtake_test_train_" + std::to_string(::getpid())); }

// Removes the campaign once every test has run.
class CampaignCleanup : public ::testing::Environment {
 public:
  void TearDown() override { fs::remove_all(campaign_dir()); }
};
[[maybe_unused]] const auto* const cleanup = ::testing::AddGlobalTestEnvironment(new CampaignCleanup);

// A small synthetic run named wind<w>_gap<10 x spacing>.
SyntheticDatasetOptions small_dataset(double wind, double spacing, std::uint32_t seed) {
  SyntheticDatasetOptions o;
  o.scenario = "wind" + std::to_string(static_cast<int>(wind)) + "_gap" + std::to_string(static_cast<int>(spacing * 10));
  o.crosswind_speed = wind;
  o.lateral_spacing = spacing;
  o.time_step = 0.02;
  o.snapshot_every_steps = 4;
  o.nx = 16;
  o.ny = 8;
  o.n_stations = 24;
  o.coefficient_noise = 0.002;
  o.seed = seed;
  return o;
}

const Campaign& campaign() {
  static const Campaign c = [] {
    Campaign k;
    k.dir = campaign_dir();
    fs::create_directories(k.dir);
    int i = 0;
    for (double wind : {8.0, 12.0})
      for (double spacing : {0.8, 1.4}) {
        const SyntheticDatasetOptions o = small_dataset(wind, spacing, static_cast<std::uint32_t>(++i));
        k.datasets.push_back(k.dir / (o.scenario + ".h5"));
        make_synthetic_dataset(o, k.datasets.back());
      }
    return k;
  }();
  return c;
}

TEST(Train, LeaveOneOutOnFourRuns) {
  const Campaign& c = campaign();
  TrainOptions o;
  o.skip_start_seconds = 0.0;  // synthetic data has no start-up transient
  o.truncation = EnergyFraction{0.9999};
  const fs::path model_path = c.dir / "model.h5";
  const TrainResult r = train(c.datasets, model_path, o);
  ASSERT_TRUE(fs::exists(model_path));
  ASSERT_TRUE(fs::exists(r.modes_path));
  ASSERT_TRUE(fs::exists(r.report_path));
  EXPECT_LT(fs::file_size(model_path), rom_io::kMaxModelBytes);
  ASSERT_EQ(r.cross_validation.size(), 8u);  // 4 runs x 2 cars
  for (const RunError& e : r.cross_validation) {
    // The closed forms lie in the model's span: held-out errors are small fractions of the range.
    EXPECT_LT(e.normalised[0], 0.08) << e.scenario << " " << e.car << " drag";
    EXPECT_LT(e.normalised[1], 0.08) << e.scenario << " " << e.car << " side";
    EXPECT_LT(e.normalised[2], 0.08) << e.scenario << " " << e.car << " yaw";
    EXPECT_LT(e.field_error, 0.05) << e.scenario << " " << e.car;
  }
  // The file loads back and knows where it came from.
  const rom::Model m = rom_io::read_model(model_path);
  ASSERT_EQ(m.cars.size(), 2u);
  ASSERT_EQ(m.sources.size(), 4u);
  EXPECT_EQ(m.sources[0].fnv1a64, base::fnv1a64_file(c.datasets[0]));
  // Each run's cross-validated errors are recorded with it, per car in order (the coverage and
  // `overtake campaign suggest` read them), over the campaign's range of each load: one range for
  // all runs (the RMS errors over the recorded ones share one ratio per car and load), at least
  // the run's own (so at most the report's run-normalised error). The synthetic runs record no
  // scenario inputs.
  std::array<std::array<double, 3>, 2> ratio{};
  for (const RunError& e : r.cross_validation) {
    const auto source = std::find_if(m.sources.begin(), m.sources.end(), [&](const rom::SourceDataset& s) { return s.scenario == e.scenario; });
    ASSERT_NE(source, m.sources.end()) << e.scenario;
    ASSERT_EQ(source->cross_validation_error.size(), 6u);
    const std::size_t car = e.car == m.cars[0].name ? 0 : 1;
    for (std::size_t k = 0; k < 3; ++k) {
      const double recorded = source->cross_validation_error[3 * car + k];
      EXPECT_LE(recorded, e.normalised[k] * (1.0 + 1e-12)) << e.scenario << " " << e.car;
      const double range = e.rms[k] / recorded;
      if (ratio[car][k] == 0.0) ratio[car][k] = range;
      EXPECT_NEAR(range, ratio[car][k], 1e-9 * range) << e.scenario << " " << e.car << " " << k;
    }
  }
  EXPECT_TRUE(m.sources[0].inputs.empty());
  EXPECT_LE(m.cars[0].field_amplitude_map.rows(), 6);
  EXPECT_GE(m.cars[0].field_energy, 0.999);
  EXPECT_NEAR(m.cars[0].envelope.min[base::kXOverL], -6.0, 0.05);
  for (Eigen::Index i = 0; i < m.cars[0].eigenvalues.size(); ++i) EXPECT_LE(std::abs(m.cars[0].eigenvalues(i)), 1.0);
  EXPECT_EQ(rom_io::read_modes(r.modes_path).size(), 2u);
  // The report holds the table and the plots.
  std::ifstream in(r.report_path);
  std::stringstream text;
  text << in.rdbuf();
  for (const auto& ds : c.datasets) EXPECT_NE(text.str().find(ds.stem().string()), std::string::npos);
  EXPECT_NE(text.str().find("C_Mz rms"), std::string::npos);
  EXPECT_TRUE(fs::exists(r.report_path.parent_path() / "pod_energy.png"));
  EXPECT_TRUE(fs::exists(r.report_path.parent_path() / "heldout_0.png"));

  // The folds fitted two at a time give the same model and the same cross-validation, in order.
  TrainOptions two = o;
  two.threads = 2;
  const TrainResult r2 = train(c.datasets, c.dir / "model_two_threads.h5", two);
  ASSERT_EQ(r2.cross_validation.size(), r.cross_validation.size());
  for (std::size_t i = 0; i < r.cross_validation.size(); ++i) {
    EXPECT_EQ(r2.cross_validation[i].scenario, r.cross_validation[i].scenario);
    EXPECT_EQ(r2.cross_validation[i].car, r.cross_validation[i].car);
    EXPECT_EQ(r2.cross_validation[i].rms, r.cross_validation[i].rms) << i;
    EXPECT_EQ(r2.cross_validation[i].field_error, r.cross_validation[i].field_error) << i;
  }
  const rom::Model m2 = rom_io::read_model(c.dir / "model_two_threads.h5");
  for (std::size_t car = 0; car < 2; ++car) {
    EXPECT_EQ(m2.cars[car].coefficient_map, m.cars[car].coefficient_map) << car;
    EXPECT_EQ(m2.cars[car].field_amplitude_map, m.cars[car].field_amplitude_map) << car;
    EXPECT_EQ(m2.cars[car].field_singular_values, m.cars[car].field_singular_values) << car;
  }
}

// A replica (the same scenario, `replica: k`) is held out with its run: the fold that predicts a
// run is trained without its replicas, or a replica would predict its sibling. Here the replica's
// data are the run's own, so a fold that kept it would score the run near zero; the fold without
// both is the one that {A, B} alone give A.
TEST(Train, ReplicasAreHeldOutTogether) {
  const Campaign& c = campaign();
  SyntheticDatasetOptions o = small_dataset(8.0, 0.8, 1);  // campaign()'s first run, datasets[0]
  o.scenario += "_r1";
  o.replica = 1;
  const fs::path replica = c.dir / "wind8_gap8_r1.h5";
  make_synthetic_dataset(o, replica);
  TrainOptions t;
  t.skip_start_seconds = 0.0;
  t.truncation = EnergyFraction{0.9999};
  t.write_report = false;
  const TrainResult with = train({c.datasets[0], replica, c.datasets[3]}, c.dir / "with_replica.h5", t);
  const TrainResult without = train({c.datasets[0], c.datasets[3]}, c.dir / "without_replica.h5", t);
  ASSERT_EQ(with.cross_validation.size(), 6u);  // every run scored, its group held out
  ASSERT_EQ(without.cross_validation.size(), 4u);
  for (std::size_t car = 0; car < 2; ++car) {
    const RunError& a = with.cross_validation[car];         // run A, fold without A and its replica
    const RunError& a_r1 = with.cross_validation[2 + car];  // the replica, same fold
    const RunError& alone = without.cross_validation[car];  // run A, fold of B alone
    EXPECT_EQ(a.scenario, "wind8_gap8");
    EXPECT_EQ(a_r1.scenario, "wind8_gap8_r1");
    for (std::size_t q = 0; q < 3; ++q) {
      EXPECT_NEAR(a.normalised[q], alone.normalised[q], 1e-12) << a.car << " " << q;
      EXPECT_NEAR(a_r1.normalised[q], alone.normalised[q], 1e-12) << a.car << " " << q;
    }
    EXPECT_GT(a.normalised[1], 1e-3) << "held out, the run is predicted by B alone, not by its replica";
  }
  // All replicas of one scenario leave nothing to cross-validate against.
  EXPECT_THROW(train({c.datasets[0], replica}, c.dir / "only_replicas.h5", t), base::InputError);
}

TEST(Train, CommandLineWithManifestAndStreaming) {
  const Campaign& c = campaign();
  const fs::path manifest = c.dir / "campaign.txt";
  {
    std::ofstream m(manifest);
    m << "# synthetic campaign\n";
    for (const auto& d : c.datasets) m << d.filename().string() << "\n";
  }
  const fs::path model_path = c.dir / "cli_model.h5";
  // The registered subcommand, parsed and run in-process (as app/main.cpp dispatches it).
  auto run_cli = [](std::vector<std::string> args) {
    CLI::App app("overtake");
    const io::Command cmd = add_train_command(app);
    std::reverse(args.begin(), args.end());
    app.parse(args);
    return cmd.run();
  };
  ASSERT_EQ(run_cli({"train", manifest.string(), "--out", model_path.string(), "--rank", "4", "--memory-budget", "0.001",
                     "--no-cross-validation", "--progress", "none"}),
            0);
  const rom::Model m = rom_io::read_model(model_path);
  EXPECT_EQ(m.cars[0].field_amplitude_map.rows(), 4);
  EXPECT_EQ(m.sources.size(), 4u);
  EXPECT_EQ(run_cli({"train", (c.dir / "missing.h5").string(), "--out", (c.dir / "x.h5").string()}), 2);
  EXPECT_THROW(run_cli({"train", manifest.string(), "--out", "y.h5", "--rank", "3", "--energy", "0.9"}), CLI::ParseError);
}

TEST(Train, QuasiSteadyMapAloneAndStartUpInTheEnvelope) {
  const Campaign& c = campaign();
  TrainOptions o;
  o.skip_start_seconds = 0.5;  // left out of the fit, kept in the envelope
  o.cross_validation = false;
  o.write_report = false;
  o.remainder = RemainderModel::none;
  const fs::path model_path = c.dir / "map_only.h5";
  train(c.datasets, model_path, o);
  const rom::Model m = rom_io::read_model(model_path);
  for (const rom::CarModel& car : m.cars) {
    EXPECT_EQ(car.A.norm(), 0.0);
    EXPECT_EQ(car.B.norm(), 0.0);
  }
  // The synthetic runs start at X/L = -6 (car 1 seeing car 2 behind it, car 2 seeing car 1 ahead); the
  // first 0.5 s (one car length at the 10 m/s closing speed) are not fitted but are in the envelope.
  EXPECT_NEAR(m.cars[0].envelope.min[base::kXOverL], -6.0, 0.05);
  EXPECT_NEAR(m.cars[1].envelope.max[base::kXOverL], 6.0, 0.05);
  // With no remainder a step is the quasi-steady map itself, whatever the motion.
  base::CarFeatures f;
  f.has_partner = true;
  f.x_over_L = -0.5;
  f.lateral_gap = 1.0;
  f.apparent_yaw = 0.45;
  f.apparent_speed = 22.0;
  f.own_lateral_velocity = 0.8;
  rom::RomState state = m.make_state(0);
  for (int k = 0; k < 3; ++k) {
    const base::AeroCoefficients step = m.step(0, f, state);
    const base::AeroCoefficients map = m.quasi_steady_coefficients(0, f);
    EXPECT_EQ(step.side, map.side);
    EXPECT_EQ(step.yaw, map.yaw);
  }
  EXPECT_NE(m.settings.find("remainder: none"), std::string::npos);
}

TEST(Train, RowsAfterTheCarsTouchAreLeftOut) {
  const Campaign& c = campaign();
  // A run whose cars overlap across (spacing -0.3 m): they touch once car 2 is within a car length.
  SyntheticDatasetOptions so;
  so.scenario = "touching";
  so.crosswind_speed = 10.0;
  so.lateral_spacing = -0.3;
  so.time_step = 0.02;
  so.snapshot_every_steps = 4;
  so.nx = 16;
  so.ny = 8;
  so.n_stations = 24;
  so.seed = 11;
  so.coupling = "two-way";  // as a coupled run's, so that the remainder library takes it
  std::vector<fs::path> datasets = c.datasets;
  datasets.push_back(c.dir / "touching.h5");
  make_synthetic_dataset(so, datasets.back());
  TrainOptions o;
  o.skip_start_seconds = 0.0;
  o.cross_validation = false;
  o.write_report = false;
  const TrainResult r = train(datasets, c.dir / "touching_model.h5", o);
  bool named = false;
  for (const std::string& w : r.warnings) named = named || (w.find("'touching'") != std::string::npos && w.find("touch at t") != std::string::npos);
  EXPECT_TRUE(named) << "no warning names the run whose cars touch";
  // The touching run's rows stop before car 2 comes within a car length of car 1 (X/L = -1):
  // the library's coverage of that run ends there.
  const rom::Model m = rom_io::read_model(c.dir / "touching_model.h5");
  const rom::RemainderLibrary& l = m.cars[0].library;
  const auto it = std::find(l.runs.begin(), l.runs.end(), "touching");
  ASSERT_NE(it, l.runs.end());
  const auto i = static_cast<Eigen::Index>(it - l.runs.begin());
  double last = -1e9;
  for (Eigen::Index k = 0; k < l.points; ++k)
    if (l.covered(i, k) > 0.5) last = l.x0 + static_cast<double>(k) * l.dx;
  EXPECT_LT(last, -1.0 + 1e-9);
  EXPECT_GT(last, -1.5);
}

// Which runs the remainder library takes: two-way runs always, forced-motion runs never (the
// campaign's four synthetic runs are "forced"), and runs on straight prescribed paths (uncoupled,
// one-way) when it is keyed on the gap's drift (the default): keyed on the start alone they would
// blend with the two-way run of the same start, so then they teach the map only.
TEST(Train, WhichRunsTheRemainderLibraryTakes) {
  const Campaign& c = campaign();
  std::vector<fs::path> datasets = c.datasets;
  for (const std::string mode : {"uncoupled", "one-way", "two-way"}) {
    SyntheticDatasetOptions so = small_dataset(10.0, 1.1, 21);
    so.scenario = "straight_" + mode;
    so.coupling = mode;
    datasets.push_back(c.dir / (so.scenario + ".h5"));
    make_synthetic_dataset(so, datasets.back());
  }
  for (const double drift_scale : {0.5, 0.0}) {
    TrainOptions o;
    o.skip_start_seconds = 0.0;
    o.cross_validation = false;
    o.write_report = false;
    o.library.drift_scale = drift_scale;
    train(datasets, c.dir / "library_runs_model.h5", o);
    const rom::Model m = rom_io::read_model(c.dir / "library_runs_model.h5");
    ASSERT_EQ(m.sources.size(), datasets.size());  // every run was read (and fitted by the map)
    for (const rom::CarModel& car : m.cars) {
      const auto has = [&](const std::string& run) { return std::find(car.library.runs.begin(), car.library.runs.end(), run) != car.library.runs.end(); };
      EXPECT_EQ(car.library.drift_scale, drift_scale);
      EXPECT_EQ(has("straight_uncoupled"), drift_scale > 0.0) << car.name << ", drift scale " << drift_scale;
      EXPECT_EQ(has("straight_one-way"), drift_scale > 0.0) << car.name << ", drift scale " << drift_scale;
      EXPECT_TRUE(has("straight_two-way")) << car.name;
      for (const fs::path& d : c.datasets) EXPECT_FALSE(has(d.stem().string())) << d.stem() << " (forced)";
      if (drift_scale > 0.0) {
        EXPECT_EQ(car.library.drift.rows(), static_cast<Eigen::Index>(car.library.runs.size()));
      }
    }
  }
}
}  // namespace
}  // namespace overtake::training
