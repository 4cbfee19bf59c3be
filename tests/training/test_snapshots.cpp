// Schema v1 reader and writer (base/snapshots.hpp) round trip, on the synthetic generator's files.
#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "overtake/base/error.hpp"
#include "overtake/io/hdf5.hpp"
#include "overtake/io/snapshots.hpp"
#include "overtake/training/synthetic.hpp"

namespace overtake::training {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("overtake_test_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

TEST(Snapshots, WriterReaderRoundTrip) {
  const fs::path dir = temp_dir("snapshots");
  const fs::path path = dir / "run.h5";
  io::SnapshotRunInfo run;
  run.scenario = "roundtrip";
  run.time_step = 0.01;
  run.snapshot_every_steps = 2;
  run.grid = "tiny";
  run.drag_height = 1.2;
  run.side_height = 0.9;
  run.calibrated = true;
  run.calibration_source = "sedan_2d3d.yaml (grid tiny)";
  io::SnapshotCarInfo car;
  car.name = "sedan";
  car.box = {{-3.0, -2.0}, {0.5, 0.5}, {4, 3}};
  car.stations = Eigen::MatrixXd::Random(5, 2);
  car.has_nu_t = true;
  {
    io::SnapshotWriter w(path, run, {car});
    EXPECT_FALSE(fs::exists(path));  // only the temporary exists until commit
    for (int step = 1; step <= 2000; ++step) {  // more than a chunk of rows
      io::CarStepRow r;
      for (int i = 0; i < 6; ++i) r.loads[static_cast<std::size_t>(i)] = step + 0.1 * i;
      r.coefficients[1] = 0.001 * step;
      r.features[base::kXOverL] = -6.0 + 0.004 * step;
      r.features[base::kHasPartner] = 1.0;
      r.state.assign(11, 0.0);
      r.state[0] = 20.0 * 0.01 * step;
      r.wind = {0.0, 10.0 + step};
      const std::vector<io::CarStepRow> rows{r};
      w.append_step(0.01 * step, rows);
      if (step % 2 == 0 && step <= 20) {
        io::CarSnapshot s;
        s.mask.assign(12, 1);
        s.mask[5] = 0;
        s.u.assign(12, static_cast<float>(step));
        s.v.assign(12, -1.0f);
        s.p.assign(12, 3.5f);
        s.nu_t.assign(12, 1e-3f);
        s.surface_pressure.assign(5, static_cast<float>(2 * step));
        const std::vector<io::CarSnapshot> snaps{s};
        w.append_snapshot(step, 0.01 * step, snaps);
      }
    }
    w.commit();
  }
  ASSERT_TRUE(fs::exists(path));
  const io::SnapshotReader r(path);
  EXPECT_EQ(r.run().scenario, "roundtrip");
  EXPECT_EQ(r.run().status, "complete");
  ASSERT_TRUE(r.run().drag_height.has_value());
  EXPECT_DOUBLE_EQ(*r.run().drag_height, 1.2);
  ASSERT_TRUE(r.run().side_height.has_value());
  EXPECT_DOUBLE_EQ(*r.run().side_height, 0.9);
  EXPECT_FALSE(r.run().yaw_moment_height.has_value());
  EXPECT_TRUE(r.run().calibrated);
  EXPECT_EQ(r.run().calibration_source, "sedan_2d3d.yaml (grid tiny)");
  EXPECT_EQ(r.steps(), 2000);
  ASSERT_EQ(r.cars().size(), 1u);
  EXPECT_EQ(r.cars()[0].box.shape, (std::vector<std::int64_t>{4, 3}));
  EXPECT_EQ(r.cars()[0].state_columns.size(), 11u);
  const Eigen::MatrixXd loads = r.loads(0);
  EXPECT_DOUBLE_EQ(loads(1999, 5), 2000.5);
  EXPECT_DOUBLE_EQ(r.features(0)(999, base::kXOverL), -6.0 + 0.004 * 1000);
  EXPECT_DOUBLE_EQ(r.wind(0)(1999, 1), 2010.0);
  EXPECT_DOUBLE_EQ(r.time()[1999], 20.0);
  EXPECT_EQ(r.snapshots(0), 10);
  EXPECT_EQ(r.snapshot_steps(0)[3], 8);
  io::CarSnapshot s;
  r.read_snapshot(0, 3, s);
  EXPECT_EQ(s.u.size(), 12u);
  EXPECT_FLOAT_EQ(s.u[7], 8.0f);
  EXPECT_EQ(s.mask[5], 0);
  EXPECT_FLOAT_EQ(s.surface_pressure[4], 16.0f);
  EXPECT_FLOAT_EQ(s.nu_t[0], 1e-3f);
  EXPECT_THROW(r.read_snapshot(0, 10, s), base::FileError);
  fs::remove_all(dir);
}

TEST(Snapshots, ReaderRefusesOtherSchemaAndNewerVersion) {
  const fs::path dir = temp_dir("snapshots_schema");
  {
    io::h5::File f = io::h5::File::create(dir / "newer.h5", {io::kSnapshotSchema, io::kSnapshotSchemaVersion + 1, ""});
    f.commit();
    io::h5::File g = io::h5::File::create(dir / "other.h5", {"overtake.rom", 1, ""});
    g.commit();
  }
  EXPECT_THROW(io::SnapshotReader(dir / "newer.h5"), base::FileError);
  EXPECT_THROW(io::SnapshotReader(dir / "other.h5"), base::FileError);
  fs::remove_all(dir);
}

TEST(Snapshots, SyntheticDatasetFollowsTheSchema) {
  const fs::path dir = temp_dir("synthetic");
  SyntheticDatasetOptions o;
  o.time_step = 0.02;
  o.nx = 12;
  o.ny = 6;
  const SyntheticTruth truth = make_synthetic_dataset(o, dir / "s.h5");
  const io::SnapshotReader r(dir / "s.h5");
  EXPECT_EQ(r.cars().size(), 2u);
  EXPECT_EQ(r.steps(), 200);  // X/L -6 to 2 at 10 m/s relative: 4 s
  const Eigen::MatrixXd f = r.features(0);
  EXPECT_NEAR(f(0, base::kXOverL), -6.0 + 10.0 * 0.02 / 5.0, 1e-9);
  EXPECT_NEAR(r.features(1)(0, base::kXOverL), -f(0, base::kXOverL), 1e-9);
  EXPECT_NEAR(f(0, base::kLateralGap), 1.0, 0.05);
  EXPECT_NEAR(f(0, base::kApparentYaw), std::atan(10.0 / 20.0), 0.05);  // docs/conventions.md: 26.6 deg
  EXPECT_EQ(r.snapshots(0), 50);
  EXPECT_EQ(truth.coefficient_map.size(), 2u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace overtake::training
