// Multi-fidelity training: 2D plan-view runs give the map and remainder, a few runs of the 3D
// fidelity with a discrepancy planted into their coefficients give the correction (synthetic
// closed forms, training/synthetic.hpp), and the corrected model recovers the discrepancy on a 3D
// scenario it was not trained on, where the 2D-only answer misses it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "overtake/base/error.hpp"
#include "overtake/base/relative_state.hpp"
#include "overtake/io/snapshots.hpp"
#include "overtake/rom_io/model_file.hpp"
#include "overtake/training/synthetic.hpp"
#include "overtake/training/trainer.hpp"

namespace overtake::training {
namespace {

namespace fs = std::filesystem;

fs::path dir() { return fs::temp_directory_path() / ("overtake_test_multifidelity_" + std::to_string(::getpid())); }

class Cleanup : public ::testing::Environment {
 public:
  void TearDown() override { fs::remove_all(dir()); }
};
[[maybe_unused]] const auto* const cleanup = ::testing::AddGlobalTestEnvironment(new Cleanup);

// The planted discrepancy: scales per coefficient and offsets, plus on the side force and yaw
// moment an interaction bump at X/L = -0.5 that decays with the gap over 3 m.
constexpr std::array<double, 6> kScale = {0.90, 1.15, 1.00, 1.05, 0.95, 1.10};
Eigen::MatrixXd planted_map() {
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(6, static_cast<Eigen::Index>(rom::kQuasiSteadyParameters));
  const std::array<double, 6> offset = {0.02, -0.01, 0.03, 0.0, 0.005, 0.004};
  for (Eigen::Index c = 0; c < 6; ++c) {
    d(c, 0) = offset[static_cast<std::size_t>(c)];
    for (std::size_t j = 0; j < rom::kBumps; ++j) {
      const auto b = static_cast<Eigen::Index>(rom::kIsolatedParameters + j * rom::kBumpParameters);
      d(c, b + rom::kDecayLength) = j == 0 ? 3.0 : 5.0;
      d(c, b + rom::kCentre) = j == 0 ? -0.5 : 1.0;
      d(c, b + rom::kWidth) = 0.5;
    }
  }
  const auto a1 = static_cast<Eigen::Index>(rom::kIsolatedParameters + rom::kAmplitude);
  d(1, a1) = 0.06;   // side force
  d(5, a1) = -0.02;  // yaw moment
  return d;
}

SyntheticDatasetOptions run(double wind, double spacing, std::uint32_t seed, bool high) {
  SyntheticDatasetOptions o;
  o.scenario = std::string(high ? "3d" : "2d") + "_wind" + std::to_string(static_cast<int>(wind)) + "_gap" + std::to_string(static_cast<int>(spacing * 10));
  o.crosswind_speed = wind;
  o.lateral_spacing = spacing;
  o.time_step = 0.02;
  o.nx = 16;
  o.ny = 8;
  o.n_stations = 24;
  o.coefficient_noise = 0.001;
  o.seed = seed;
  if (high) {
    o.fidelity = "3d";
    o.discrepancy_scale.assign(kScale.begin(), kScale.end());
    o.discrepancy_map = planted_map();
  }
  return o;
}

struct Datasets {
  std::vector<fs::path> low, high;
  fs::path held_out;  ///< a 3D scenario not in training
  fs::path held_out_2d;  ///< the same scenario in 2D
};

const Datasets& datasets() {
  static const Datasets d = [] {
    Datasets k;
    fs::create_directories(dir());
    std::uint32_t seed = 0;
    auto make = [&](double wind, double spacing, bool high) {
      const SyntheticDatasetOptions o = run(wind, spacing, ++seed, high);
      const fs::path p = dir() / (o.scenario + ".h5");
      make_synthetic_dataset(o, p);
      return p;
    };
    for (double wind : {7.0, 13.0})
      for (double spacing : {0.7, 1.5}) k.low.push_back(make(wind, spacing, false));
    k.high = {make(8.0, 0.8, true), make(12.0, 1.4, true), make(10.0, 1.1, true)};
    k.held_out = make(11.0, 0.9, true);
    k.held_out_2d = make(11.0, 0.9, false);
    return k;
  }();
  return d;
}

TrainOptions options() {
  TrainOptions o;
  o.skip_start_seconds = 0.0;  // synthetic data have no start-up transient
  o.truncation = EnergyFraction{0.9999};
  o.remainder = RemainderModel::none;  // the map alone: the base model in two seconds
  return o;
}

// RMS error over the range of coefficient `c` along `dataset`, car `car`, of `model` run open loop
// on the dataset's features with its correction on or off.
double error_on(const rom::Model& model, const fs::path& dataset, std::size_t car, Eigen::Index c, bool correction) {
  const io::SnapshotReader r(dataset);
  const Eigen::MatrixXd f = r.features(car), truth = r.coefficients(car);
  rom::RomState state = model.make_state(car);
  state.correction = correction;
  double sse = 0.0;
  for (Eigen::Index k = 0; k < f.rows(); ++k) {
    const Eigen::RowVectorXd row = f.row(k);
    const base::AeroCoefficients a = model.step(car, base::from_feature_row(std::span<const double>(row.data(), static_cast<std::size_t>(row.size()))), state);
    const std::array<double, 6> v = {a.drag, a.side, a.lift, a.roll, a.pitch, a.yaw};
    sse += std::pow(v[static_cast<std::size_t>(c)] - truth(k, c), 2);
  }
  return std::sqrt(sse / static_cast<double>(f.rows())) / (truth.col(c).maxCoeff() - truth.col(c).minCoeff());
}

TEST(MultiFidelity, TheCorrectionRecoversAPlantedDiscrepancy) {
  const Datasets& d = datasets();
  std::vector<fs::path> all = d.low;
  all.insert(all.end(), d.high.begin(), d.high.end());
  const fs::path path = dir() / "corrected.h5";
  const TrainResult r = train(all, path, options());
  const rom::Model m = rom_io::read_model(path);
  EXPECT_EQ(m.fidelity, "3d");
  EXPECT_EQ(m.base_fidelity, "plan-view-2d");
  ASSERT_EQ(m.sources.size(), 4u);
  ASSERT_EQ(m.correction_sources.size(), 3u);
  // The 2D runs' cross-validation as without the 3D runs; the correction's own: one per 3D run and car.
  EXPECT_EQ(r.cross_validation.size(), 8u);
  ASSERT_EQ(r.correction_cross_validation.size(), 6u);
  for (const rom::SourceDataset& s : m.correction_sources) EXPECT_EQ(s.cross_validation_error.size(), 12u) << s.scenario;
  for (std::size_t car = 0; car < 2; ++car) {
    const rom::FidelityCorrection& k = m.cars[car].correction;
    ASSERT_FALSE(k.empty());
    // The file holds what training made.
    EXPECT_EQ(k.scale, r.model.cars[car].correction.scale);
    EXPECT_EQ(k.map, r.model.cars[car].correction.map);
    // (Its scale alone is not identifiable: rho C_S,base and the discrepancy's apparent-yaw slope
    // are nearly collinear, so only their sum is held to the truth, below.)
    EXPECT_NEAR(k.envelope.min[base::kXOverL], car == 0 ? -6.0 : -2.0, 4.05);
    // On a 3D scenario it was not trained on: the corrected model as close as the 2D-only model is
    // to the same scenario's 2D twin (the base's own error, which the correction cannot remove,
    // plus 2 % of the range), the 2D-only answer off by the planted discrepancy.
    for (const Eigen::Index c : {Eigen::Index{1}, Eigen::Index{5}}) {
      const double corrected = error_on(m, d.held_out, car, c, true);
      const double base_only = error_on(m, d.held_out, car, c, false);
      const double base_own = error_on(m, d.held_out_2d, car, c, false);
      EXPECT_LT(corrected, base_own + 0.02) << "car " << car << " coefficient " << c;
      EXPECT_GT(base_only, 0.10) << "car " << car << " coefficient " << c;
      EXPECT_LT(corrected, 0.25 * base_only) << "car " << car << " coefficient " << c;
    }
  }
  // Without its correction the model is the 2D-only model of the same 2D runs, step for step.
  const fs::path plain = dir() / "plain.h5";
  TrainOptions quiet = options();
  quiet.write_report = false;
  train(d.low, plain, quiet);
  const rom::Model p = rom_io::read_model(plain);
  EXPECT_EQ(p.fidelity, "plan-view-2d");
  EXPECT_FALSE(p.corrected());
  for (std::size_t car = 0; car < 2; ++car)
    EXPECT_EQ(error_on(m, d.held_out, car, 1, false), error_on(p, d.held_out, car, 1, true)) << "car " << car;
  // The report says what the correction does.
  std::ifstream in(r.report_path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("## Fidelity correction"), std::string::npos);
  EXPECT_NE(text.str().find("3d_wind10_gap11"), std::string::npos);
}

TEST(MultiFidelity, RunsOfAFidelityWithoutACorrectionAreRefused) {
  const Datasets& d = datasets();
  SyntheticDatasetOptions o = run(9.0, 1.0, 99, false);
  o.fidelity = "les";
  const fs::path other = dir() / "les.h5";
  make_synthetic_dataset(o, other);
  TrainOptions quiet = options();
  quiet.write_report = false;
  try {
    train({d.low[0], d.low[1], other}, dir() / "refused.h5", quiet);
    FAIL() << "a third fidelity was accepted";
  } catch (const base::NotAvailable& e) {
    EXPECT_NE(std::string(e.what()).find("'les'"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir() / "refused.h5"));
}

}  // namespace
}  // namespace overtake::training
