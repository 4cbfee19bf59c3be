// The ROM file: round trip, clear errors for corrupt / truncated / wrong-version files, and an
// evaluation step that allocates nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "counting_allocator.hpp"

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>

#include "overtake/base/input_file.hpp"
#include "overtake/base/error.hpp"
#include "overtake/io/hdf5.hpp"
#include "overtake/rom_io/model_file.hpp"


namespace overtake::rom {
using namespace overtake::rom_io;
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("overtake_test_rom_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

Model example_model() {
  Model m;
  m.time_step = 0.01;
  m.reference_length = 5.0;
  m.settings = "training:\n  truncation: {rank: 3}\n";
  for (int c = 0; c < 2; ++c) {
    CarModel car;
    car.name = "car" + std::to_string(c + 1);
    car.coefficient_map = Eigen::MatrixXd::Random(6, static_cast<Eigen::Index>(kQuasiSteadyParameters));
    // Widths and decay lengths must be positive for a sensible map.
    for (Eigen::Index i = 0; i < 6; ++i)
      for (std::size_t j = 0; j < kBumps; ++j) {
        const auto b = static_cast<Eigen::Index>(kIsolatedParameters + j * kBumpParameters);
        car.coefficient_map(i, b + kDecayLength) = 2.0;
        car.coefficient_map(i, b + kWidth) = 0.5;
        car.coefficient_map(i, b + kWidthGap) = 0.0;
      }
    car.field_amplitude_map = car.coefficient_map.topRows(3);
    car.surface_amplitude_map = car.coefficient_map.topRows(2);
    car.A = 0.5 * Eigen::MatrixXd::Identity(6, 6);
    car.B = Eigen::MatrixXd::Constant(6, 2, 0.1);
    car.eigenvalues = Eigen::VectorXcd::Constant(6, {0.5, 0.0});
    car.field_dofs = 300;
    car.surface_dofs = 32;
    car.field_singular_values = Eigen::VectorXd::LinSpaced(5, 5.0, 1.0);
    car.surface_singular_values = Eigen::VectorXd::LinSpaced(4, 4.0, 1.0);
    car.field_energy = 0.99;
    car.surface_energy = 0.98;
    base::FeatureRow row{};
    car.envelope.include(row);
    row.fill(1.0);
    car.envelope.include(row);
    m.cars.push_back(car);
  }
  // Its scenario inputs (a NaN: the gust position of a run without a gust) and its
  // cross-validated errors, 3 per car.
  m.sources.push_back({"/data/run1.h5", "run1", 0x0123456789abcdefull, 1234, {10.0, 0.0, 20.0, 30.0, 1.0, 0.0, std::nan("")},
                       {0.01, 0.02, 0.03, 0.04, 0.05, 0.06}});
  return m;
}

// A car beside its partner, 0.3 L behind it, in a 22 m/s apparent wind from 0.4 rad.
base::CarFeatures example_features() {
  base::CarFeatures f;
  f.has_partner = true;
  f.x_over_L = -0.3;
  f.lateral_gap = 1.0;
  f.apparent_yaw = 0.4;
  f.apparent_speed = 22.0;
  f.own_lateral_velocity = 0.3;
  return f;
}

TEST(ModelFile, RoundTripKeepsEverything) {
  const fs::path path = temp_dir() / "model.h5";
  const Model m = example_model();
  write_model(m, path);
  EXPECT_LT(fs::file_size(path), kMaxModelBytes);
  const Model r = read_model(path);
  EXPECT_DOUBLE_EQ(r.time_step, m.time_step);
  EXPECT_EQ(r.settings, m.settings);
  ASSERT_EQ(r.cars.size(), 2u);
  EXPECT_EQ(r.cars[1].name, "car2");
  EXPECT_TRUE(r.cars[0].coefficient_map.isApprox(m.cars[0].coefficient_map, 0.0) ||
              (r.cars[0].coefficient_map - m.cars[0].coefficient_map).norm() == 0.0);
  EXPECT_EQ((r.cars[0].A - m.cars[0].A).norm(), 0.0);
  EXPECT_EQ((r.cars[0].B - m.cars[0].B).norm(), 0.0);
  EXPECT_EQ(r.cars[0].field_amplitude_map.rows(), 3);
  EXPECT_EQ(r.cars[0].envelope.max[3], 1.0);
  ASSERT_EQ(r.sources.size(), 1u);
  EXPECT_EQ(r.sources[0].fnv1a64, 0x0123456789abcdefull);
  ASSERT_EQ(r.sources[0].inputs.size(), 7u);
  for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(r.sources[0].inputs[k], m.sources[0].inputs[k]);
  EXPECT_TRUE(std::isnan(r.sources[0].inputs[6]));
  EXPECT_EQ(r.sources[0].cross_validation_error, m.sources[0].cross_validation_error);
  EXPECT_EQ(base::to_hex(0x0123456789abcdefull), "0123456789abcdef");

  const base::CarFeatures f = example_features();
  RomState s1 = m.make_state(0), s2 = r.make_state(0);
  for (int k = 0; k < 5; ++k) {
    const auto a = m.step(0, f, s1), b = r.step(0, f, s2);
    EXPECT_EQ(a.drag, b.drag);
    EXPECT_EQ(a.yaw, b.yaw);
  }
}

// A model corrected from the 2D plan view to 3D: the correction, its envelope and its runs come
// back, the step applies C = rho C_base + Q(f; d) (and the base alone with the correction off),
// and a model whose cars disagree about being corrected is not usable.
TEST(ModelFile, AFidelityCorrectionRoundTripsAndIsApplied) {
  const fs::path path = temp_dir() / "corrected.h5";
  Model m = example_model();
  m.fidelity = "3d";
  m.base_fidelity = "plan-view-2d";
  for (CarModel& car : m.cars) {
    car.correction.scale = Eigen::VectorXd::LinSpaced(6, 0.9, 1.15);
    car.correction.map = car.coefficient_map * 0.1;
    base::FeatureRow row{};
    row.fill(-0.5);
    car.correction.envelope.include(row);
    row.fill(0.5);
    car.correction.envelope.include(row);
  }
  m.correction_sources.push_back({"/data/run3d.h5", "run3d", 0xfedcba9876543210ull, 99, {}, std::vector<double>(12, 0.02)});
  write_model(m, path);
  const Model r = read_model(path);
  EXPECT_EQ(r.fidelity, "3d");
  EXPECT_EQ(r.base_fidelity, "plan-view-2d");
  ASSERT_EQ(r.correction_sources.size(), 1u);
  EXPECT_EQ(r.correction_sources[0].fnv1a64, 0xfedcba9876543210ull);
  EXPECT_EQ(r.correction_sources[0].cross_validation_error, m.correction_sources[0].cross_validation_error);
  EXPECT_EQ(r.sources.size(), 1u);
  for (std::size_t c = 0; c < 2; ++c) {
    EXPECT_EQ(r.cars[c].correction.scale, m.cars[c].correction.scale);
    EXPECT_EQ(r.cars[c].correction.map, m.cars[c].correction.map);
    EXPECT_EQ(r.cars[c].correction.envelope.min[4], -0.5);
    EXPECT_EQ(r.cars[c].correction.envelope.max[4], 0.5);
  }
  const base::CarFeatures f = example_features();
  RomState on = r.make_state(0), off = r.make_state(0);
  off.correction = false;
  const base::AeroCoefficients a = r.step(0, f, on), b = r.step(0, f, off);
  const QuasiSteadyInputs in = quasi_steady_inputs(f);
  const Eigen::RowVectorXd d = r.cars[0].correction.map.row(1);
  EXPECT_DOUBLE_EQ(a.side, r.cars[0].correction.scale(1) * b.side + quasi_steady(d.data(), in));
  // Corrected without a correction on every car: not usable, never written.
  Model half = m;
  half.cars[1].correction = {};
  EXPECT_NE(model_problem(half).find("has no correction"), std::string::npos) << model_problem(half);
  Model unnamed = m;
  unnamed.base_fidelity.clear();
  EXPECT_NE(model_problem(unnamed).find("names no base fidelity"), std::string::npos) << model_problem(unnamed);
}

TEST(ModelFile, ADmdcOfLowerRankThanItsOperatorLoads) {
  // Rank-deficient remainders give fewer reduced eigenvalues than A has rows (seen on the first
  // coarse full-order campaign: 4 eigenvalues for a 6 x 6 A).
  const fs::path path = temp_dir() / "low_rank.h5";
  Model m = example_model();
  m.cars[0].eigenvalues = Eigen::VectorXcd::Constant(4, {0.5, 0.0});
  write_model(m, path);
  const Model r = read_model(path);
  EXPECT_EQ(r.cars[0].eigenvalues.size(), 4);
  m.cars[0].eigenvalues = Eigen::VectorXcd::Constant(7, {0.5, 0.0});  // more than A's 6: corrupt
  write_model(m, path);
  EXPECT_THROW(read_model(path), base::FileError);
}

TEST(ModelFile, StepAllocatesNothing) {
  Model m = example_model();
  // With a remainder library of two runs over X/L -6..2 as well.
  RemainderLibrary& l = m.cars[1].library;
  l.x0 = -6.0;
  l.dx = 0.01;
  l.points = 801;
  l.runs = {"a", "b"};
  l.gap0 = Eigen::Vector2d(1.0, 1.5);
  l.yaw0 = Eigen::Vector2d(0.4, 0.4);
  l.covered = Eigen::MatrixXd::Ones(2, l.points);
  l.values = Eigen::MatrixXd::Random(12, l.points);
  RomState s = m.make_state(1);
  base::CarFeatures f;
  f.has_partner = true;
  f.apparent_speed = 25.0;
  f.own_lateral_velocity = 0.2;
  double sum = 0.0;
  const long before = overtake::test::allocation_count();
  for (int k = 0; k < 1000; ++k) {
    f.x_over_L = -6.0 + 0.008 * k;
    sum += m.step(1, f, s).side;
  }
  EXPECT_EQ(overtake::test::allocation_count(), before);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(ModelFile, FnvOfKnownBytes) {
  const fs::path path = temp_dir() / "bytes.bin";
  { std::ofstream(path, std::ios::binary) << "a"; }
  EXPECT_EQ(base::fnv1a64_file(path), 0xaf63dc4c8601ec8cull);  // FNV-1a 64 of "a" (reference value)
}

void expect_error(const fs::path& path, const std::string& needle) {
  try {
    (void)read_model(path);
    FAIL() << "no error for " << path;
  } catch (const base::FileError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
    EXPECT_NE(what.find(needle), std::string::npos) << what;
  }
}

TEST(ModelFile, CorruptTruncatedAndWrongVersionGiveClearErrors) {
  const fs::path dir = temp_dir();
  const fs::path good = dir / "good.h5";
  write_model(example_model(), good);

  const fs::path garbage = dir / "garbage.h5";
  { std::ofstream(garbage, std::ios::binary) << "this is not an HDF5 file at all"; }
  expect_error(garbage, "not an HDF5 file");

  const fs::path truncated = dir / "truncated.h5";
  {
    std::ifstream in(good, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  EXPECT_THROW((void)read_model(truncated), base::FileError);

  const fs::path newer = dir / "newer.h5";
  {
    io::h5::File f = io::h5::File::create(newer, {kModelSchema, kModelSchemaVersion + 1, ""});
    f.commit();
  }
  expect_error(newer, "version");

  const fs::path other = dir / "other.h5";
  {
    io::h5::File f = io::h5::File::create(other, {"overtake.snapshots", 1, ""});
    f.commit();
  }
  expect_error(other, "overtake.rom");

  // A valid HDF5 file of the right schema with a damaged array.
  const fs::path damaged = dir / "damaged.h5";
  {
    Model m = example_model();
    m.cars[0].A = Eigen::MatrixXd::Identity(4, 4);
    write_model(m, damaged);
  }
  expect_error(damaged, "/cars/car0/A");
  fs::remove_all(dir);
}

}  // namespace

// A study whose exchange step is K model steps steps the DMDc remainder K times at once, the
// inputs held: with the same features its remainder after one exchange equals K single steps'.
// An exchange step that is not a whole multiple of the model's is told apart.
TEST(ModelFile, AWholeMultipleOfTheStepAdvancesTheRemainderKStepsAtOnce) {
  Model m = example_model();
  m.cars[0].A = Eigen::MatrixXd::Random(6, 6) * 0.3;
  m.cars[0].B = Eigen::MatrixXd::Random(6, 2);
  EXPECT_EQ(m.steps_per_exchange(0.01), 1);
  EXPECT_EQ(m.steps_per_exchange(0.04), 4);
  EXPECT_EQ(m.steps_per_exchange(0.04 + 1e-13), 4);
  EXPECT_EQ(m.steps_per_exchange(0.015), 0);
  EXPECT_EQ(m.steps_per_exchange(0.005), 0);
  EXPECT_EQ(m.steps_per_exchange(0.0), 0);
  base::CarFeatures f = example_features();
  f.partner_lateral_velocity = -0.2;
  RomState one = m.make_state(0), four = m.make_state(0, 4);
  ASSERT_TRUE(four.dynamic_remainder);
  for (int exchange = 0; exchange < 3; ++exchange) {
    const base::AeroCoefficients c4 = m.step(0, f, four);
    base::AeroCoefficients c1{};
    for (int k = 0; k < 4; ++k) {
      const base::AeroCoefficients c = m.step(0, f, one);
      if (k == 0) c1 = c;
    }
    // The coefficients at the exchange's start, and the remainder after it.
    EXPECT_NEAR(c4.side, c1.side, 1e-12);
    EXPECT_NEAR(c4.yaw, c1.yaw, 1e-12);
    ASSERT_EQ(four.remainder.size(), one.remainder.size());
    EXPECT_LT((four.remainder - one.remainder).norm(), 1e-12 * std::max(1.0, one.remainder.norm()));
  }
  EXPECT_GT(one.remainder.norm(), 1e-3);  // the remainder moved
}

}  // namespace overtake::rom
