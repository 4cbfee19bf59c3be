// The remainder library (rom/remainder_library.hpp): near-exact on a training run, a blend between
// runs, fading far from them, nothing outside its X/L range; in the model file and its step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <unistd.h>

#include "overtake/base/error.hpp"
#include "overtake/rom_io/model_file.hpp"
#include "overtake/rom/remainder_library.hpp"

namespace overtake::rom {
using namespace overtake::rom_io;
namespace {

namespace fs = std::filesystem;

// Two runs started at gaps 0.5 and 1.5 m and the same apparent yaw 0.3 rad, over X/L -1..1 (21
// points); run i's remainder of coefficient c is (i + 1) (c + 1) everywhere, run 1 covers X/L >= 0 only.
RemainderLibrary two_runs() {
  RemainderLibrary l;
  l.x0 = -1.0;
  l.dx = 0.1;
  l.points = 21;
  l.runs = {"near", "far"};
  l.gap0 = Eigen::Vector2d(0.5, 1.5);
  l.yaw0 = Eigen::Vector2d(0.3, 0.3);
  l.covered = Eigen::MatrixXd::Ones(2, l.points);
  l.covered.row(1).head(10).setZero();
  l.values = Eigen::MatrixXd(12, l.points);
  for (int i = 0; i < 2; ++i)
    for (int c = 0; c < 6; ++c) l.values.row(6 * i + c).setConstant((i + 1.0) * (c + 1.0));
  return l;
}

std::array<double, 6> at(const RemainderLibrary& l, double x, double gap, double yaw) {
  std::array<double, 6> c{};
  l.add_to(x, gap, yaw, gap, c);  // keyed on the start alone (drift_scale 0): the current gap is not read
  return c;
}

TEST(RemainderLibrary, ExactOnARunBlendedBetweenFadingAway) {
  const RemainderLibrary l = two_runs();
  // On run 0 (where both runs cover X/L): w0 / (w0 + w1) = (1 / e^2) / (1 / e^2 + 1 / (4 + e^2)) > 0.999.
  const auto on0 = at(l, 0.5, 0.5, 0.3);
  EXPECT_NEAR(on0[1], 2.0, 2.0 * 1.5e-3);
  EXPECT_GT(on0[1], 2.0);  // pulled slightly toward run 1's 4.0
  // Midway both weigh the same: the mean 1.5 (c + 1), faded by exp(-1 / 2) (d_min = 1 scaled step).
  const auto mid = at(l, 0.5, 1.0, 0.3);
  for (int c = 0; c < 6; ++c) EXPECT_NEAR(mid[static_cast<std::size_t>(c)], 1.5 * (c + 1.0) * std::exp(-0.5), 1e-12);
  // Where run 1 has not passed, run 0 alone answers.
  EXPECT_NEAR(at(l, -0.5, 1.5, 0.3)[0], 1.0 * std::exp(-4.0 / 2.0), 1e-12);  // d = 2 scaled steps from run 0
  // Far in apparent yaw (the crosswind from the other side, d = 6 scaled steps): nothing left.
  EXPECT_LT(std::abs(at(l, 0.5, 0.5, -0.6)[5]), 1e-6);
  // Outside the X/L grid, or NaN: nothing added.
  for (double x : {-1.5, 1.2, std::nan("")}) EXPECT_EQ(at(l, x, 0.5, 0.3)[0], 0.0);
  // Linear in X/L between grid points.
  RemainderLibrary ramp = two_runs();
  for (Eigen::Index k = 0; k < ramp.points; ++k) ramp.values(0, k) = static_cast<double>(k);
  ramp.covered.row(1).setZero();
  EXPECT_NEAR(at(ramp, -1.0 + 0.1 * 3.25, 0.5, 0.3)[0], 3.25, 1e-12);
  // Reach 0: the training scenarios themselves, nothing between them.
  RemainderLibrary own = two_runs();
  own.reach = 0.0;
  EXPECT_GT(at(own, 0.5, 1.5, 0.3)[0], 1.99);
  EXPECT_EQ(at(own, 0.5, 1.0, 0.3)[0], 0.0);
}

// Where a run's coverage ends the blend does not jump: the run leaves over 0.1 X/L (one grid step
// here) at either end of its coverage; at the grid's boundary nothing changes.
TEST(RemainderLibrary, ARunLeavesTheBlendContinuously) {
  RemainderLibrary l = two_runs();
  l.covered.row(1).setZero();
  l.covered.row(1).segment(3, 12).setOnes();  // run 1 covers X/L -0.7 .. 0.4 (points 3-14)
  const double gap = 1.0;                     // midway: both runs weigh the same
  double largest_step = 0.0, previous = at(l, -0.9, gap, 0.3)[0];
  for (double x = -0.9 + 1e-3; x < 0.7; x += 1e-3) {
    const double now = at(l, x, gap, 0.3)[0];
    largest_step = std::max(largest_step, std::abs(now - previous));
    previous = now;
  }
  // The blend moves between 1.5 exp(-1/2) (both runs) and 1.0 exp(-1/2) (run 0 alone) over 0.1
  // X/L, 100 samples: steps of about 0.3 / 100 (a run dropping out at once: 0.3 in one step).
  EXPECT_LT(largest_step, 0.02);
  EXPECT_NEAR(at(l, 0.2, gap, 0.3)[0], 1.5 * std::exp(-0.5), 1e-12);   // inside: untouched
  EXPECT_NEAR(at(l, -0.55, gap, 0.3)[0], 1.5 * std::exp(-0.5), 1e-12);
  EXPECT_NEAR(at(l, 0.45, gap, 0.3)[0], 1.0 * std::exp(-0.5), 1e-12);  // past its end: run 0 alone
  EXPECT_NEAR(at(l, -0.75, gap, 0.3)[0], 1.0 * std::exp(-0.5), 1e-12);
  // Run 0 covers the whole grid: no taper at the grid's boundary.
  EXPECT_NEAR(at(l, 1.0, 0.5, 0.3)[0], 1.0, 1e-12);
  EXPECT_NEAR(at(l, -1.0, 0.5, 0.3)[0], 1.0, 1e-12);
}

// Keyed on the gap's drift too: two runs from the same start, a two-way one whose gap
// grows by 2 m from X/L -1 to 1 and a straight one (uncoupled) that keeps it; remainders 1 and 2.
// A study that drifts as the two-way run did gets the two-way run's remainder, one on the straight
// path the straight run's; keyed on the start alone both got their mean.
TEST(RemainderLibrary, TheGapsDriftTellsTwoWayFromStraightPaths) {
  RemainderLibrary l = two_runs();
  l.runs = {"two-way", "uncoupled"};
  l.gap0 = Eigen::Vector2d(1.0, 1.0);
  l.covered = Eigen::MatrixXd::Ones(2, l.points);
  l.drift_scale = 0.5;
  l.drift = Eigen::MatrixXd::Zero(2, l.points);
  for (Eigen::Index k = 0; k < l.points; ++k) l.drift(0, k) = static_cast<double>(k) * 0.1;  // 0 .. 2 m
  auto blend = [&](const RemainderLibrary& lib, double x, double gap) {
    std::array<double, 6> c{};
    lib.add_to(x, 1.0, 0.3, gap, c);
    return c[0];
  };
  // At X/L 0.5 the two-way run has drifted 1.5 m: d = 3 scaled steps between the two runs there.
  const double w_far = 1.0 / (9.0 + l.nugget * l.nugget), w_own = 1.0 / (l.nugget * l.nugget);
  EXPECT_NEAR(blend(l, 0.5, 2.5), (w_own * 1.0 + w_far * 2.0) / (w_own + w_far), 1e-12);
  EXPECT_NEAR(blend(l, 0.5, 1.0), (w_own * 2.0 + w_far * 1.0) / (w_own + w_far), 1e-12);
  EXPECT_LT(blend(l, 0.5, 2.5), 1.01);
  EXPECT_GT(blend(l, 0.5, 1.0), 1.99);
  // At the start both runs are where the study is: their mean, as without the drift key.
  EXPECT_NEAR(blend(l, -1.0, 1.0), 1.5, 1e-12);
  RemainderLibrary start_only = l;
  start_only.drift_scale = 0.0;
  EXPECT_NEAR(blend(start_only, 0.5, 2.5), 1.5, 1e-12);
  EXPECT_NEAR(blend(start_only, 0.5, 1.0), 1.5, 1e-12);
  // A study drifting 0.75 m by X/L 0.5, halfway between the two: 1.5 scaled steps from each, so
  // their mean, faded by exp(-1.5^2 / 2) at reach 1.
  EXPECT_NEAR(blend(l, 0.5, 1.75), 1.5 * std::exp(-1.125), 1e-12);
}

TEST(RemainderLibrary, InTheModelFileAndItsStep) {
  const fs::path dir = fs::temp_directory_path() / ("overtake_test_library_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  Model m;
  m.time_step = 0.001;
  CarModel car;
  car.name = "car1";
  car.coefficient_map = Eigen::MatrixXd::Zero(6, static_cast<Eigen::Index>(kQuasiSteadyParameters));
  for (Eigen::Index i = 0; i < 6; ++i)
    for (std::size_t j = 0; j < kBumps; ++j) {
      const auto b = static_cast<Eigen::Index>(kIsolatedParameters + j * kBumpParameters);
      car.coefficient_map(i, b + kDecayLength) = 2.0;
      car.coefficient_map(i, b + kWidth) = 0.5;
    }
  car.field_amplitude_map = car.coefficient_map.topRows(1);
  car.surface_amplitude_map = car.coefficient_map.topRows(1);
  car.A = Eigen::MatrixXd::Zero(6, 6);
  car.B = Eigen::MatrixXd::Zero(6, 2);
  car.eigenvalues = Eigen::VectorXcd::Zero(6);
  car.field_singular_values = Eigen::VectorXd::Ones(1);
  car.surface_singular_values = Eigen::VectorXd::Ones(1);
  car.library = two_runs();
  m.cars.push_back(car);
  const fs::path path = dir / "library.h5";
  write_model(m, path);
  const Model back = read_model(path);
  const RemainderLibrary& l = back.cars[0].library;
  ASSERT_EQ(l.runs, car.library.runs);
  EXPECT_EQ(l.points, 21);
  EXPECT_EQ(l.values, car.library.values);
  EXPECT_EQ(l.covered, car.library.covered);

  // The step adds the library to the (zero) map for a car with a partner, keyed on the state of the
  // study's first step (that it allocates nothing is ModelFile.StepAllocatesNothing's).
  base::CarFeatures f;
  f.has_partner = true;
  f.x_over_L = 0.5;
  f.lateral_gap = 0.5;
  f.apparent_yaw = 0.3;
  f.apparent_speed = 25.0;
  RomState s = back.make_state(0);
  const base::AeroCoefficients c = back.step(0, f, s);
  EXPECT_NEAR(c.side, 2.0, 3e-3);
  f.lateral_gap = 1.5;  // the cars drift apart: without a drift key the key stays the start
  EXPECT_EQ(back.step(0, f, s).side, c.side);
  f.has_partner = false;
  EXPECT_EQ(back.step(0, f, s).side, 0.0);

  // A library keyed on the drift as well keeps its table and scale through the file, and the step
  // reads the current gap: the same start, drifted as run "far" is tabulated, blends toward it.
  Model drifting = m;
  RemainderLibrary& dl = drifting.cars[0].library;
  dl.gap0 = Eigen::Vector2d(0.5, 0.5);
  dl.covered = Eigen::MatrixXd::Ones(2, dl.points);
  dl.drift_scale = 0.5;
  dl.drift = Eigen::MatrixXd::Zero(2, dl.points);
  dl.drift.row(1).setConstant(1.0);
  write_model(drifting, dir / "drift.h5");
  const Model dback = read_model(dir / "drift.h5");
  EXPECT_EQ(dback.cars[0].library.drift_scale, 0.5);
  EXPECT_EQ(dback.cars[0].library.drift, dl.drift);
  f.has_partner = true;
  f.lateral_gap = 0.5;
  RomState ds = dback.make_state(0);
  EXPECT_NEAR(dback.step(0, f, ds).side, 2.0, 3e-3);  // run "near" (remainder 2 on C_S), no drift
  f.lateral_gap = 1.5;                                 // drifted 1 m: run "far" (remainder 4)
  EXPECT_NEAR(dback.step(0, f, ds).side, 4.0, 6e-3);

  // A library whose tables disagree with its run list is a corrupt file, named as such.
  Model bad = m;
  bad.cars[0].library.values = Eigen::MatrixXd::Zero(6, 21);
  const fs::path damaged = dir / "damaged.h5";
  write_model(bad, damaged);
  try {
    (void)read_model(damaged);
    FAIL() << "no error";
  } catch (const base::FileError& e) {
    EXPECT_NE(std::string(e.what()).find("/cars/car0/library/values"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace overtake::rom
