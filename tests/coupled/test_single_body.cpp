// Single-body runs through the scenario layer: outputs, coefficients, and clear errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>

#include "overtake/base/error.hpp"
#include "overtake/io/hdf5.hpp"
#include "overtake/io/scenario_io.hpp"
#include "overtake/cfd/flow_solver.hpp"
#include "overtake/coupled/single_body.hpp"

namespace fs = std::filesystem;
using namespace overtake;

namespace {
const fs::path kScenario = fs::path(OVERTAKE_SOURCE_DIR) / "data/scenarios/cylinder_re100.yaml";
fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() / ("overtake_test_single_body_" + std::to_string(::getpid())) / name;
}
}  // namespace

TEST(SingleBody, ShortCoarseRunWritesForcesFieldsAndPlot) {
  const fs::path out = scratch("short");
  const base::Scenario sc = io::load_scenario(kScenario, {{"cfd.grid", YAML::Node("coarse"), "test"},
                                                            {"time.duration", YAML::Node(2.0), "test"},
                                                            {"time.step", YAML::Node(0.02), "test"},
                                                            {"output.field_every_steps", YAML::Node(50), "test"},
                                                            {"output.directory", YAML::Node(out.string()), "test"}});
  const coupled::SingleBodySummary r = coupled::run_single_body(sc, {io::ProgressStyle::none, 1});
  EXPECT_FALSE(r.diverged);
  EXPECT_EQ(r.steps, 100);
  io::h5::File f = io::h5::File::open(out / "forces.h5", "overtake.cfd.forces", 1);
  const Eigen::MatrixXd m = f.read_matrix("forces");
  ASSERT_EQ(m.rows(), 100);
  EXPECT_NEAR(m(99, 0), 2.0, 1e-9);
  // After the impulsive start the drag settles toward the attached-flow value (about 1.3-1.6).
  EXPECT_GT(m(99, 4), 0.8);
  EXPECT_LT(m(99, 4), 2.5);
  EXPECT_EQ(f.attribute_string("status"), "complete");
  EXPECT_NE(f.read_string("configuration").find("cylinder_re100"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "forces.png"));
  EXPECT_TRUE(fs::exists(out / "fields.xmf"));
  io::h5::File fields = io::h5::File::open(out / "fields.h5", "overtake.cfd.fields", 1);
  EXPECT_EQ(fields.group("fields").children().size(), 2u);
  // log.txt: the configuration, a line every output.log_every_steps (default 10) steps, the end.
  std::ifstream in(out / "log.txt");
  const std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(log.find("effective configuration:\n  kind: single_body"), std::string::npos) << log;
  EXPECT_NE(log.find("step 100  t = 2.0000 s  Co = "), std::string::npos) << log;
  EXPECT_NE(log.find("Cd = "), std::string::npos) << log;
  EXPECT_NE(log.find("end: complete after 100 of 100 steps"), std::string::npos) << log;
}

// The surface pressure at the stations (output.surface_pressure_every_steps) of the cylinder at
// Re = 100 before it sheds: C_p near 1 at the front stagnation point (1 + O(1/Re) with p_ref the
// outflow's pressure), suction on the shoulders, the two sides mirror images.
TEST(SingleBody, SurfacePressureOfACylinderHasItsStagnationPointAndMirroredSides) {
  const fs::path out = scratch("cp2d");
  const base::Scenario sc = io::load_scenario(kScenario, {{"cfd.grid", YAML::Node("coarse"), "test"},
                                                            {"time.duration", YAML::Node(4.0), "test"},
                                                            {"time.step", YAML::Node(0.02), "test"},
                                                            {"output.surface_pressure_every_steps", YAML::Node(10), "test"},
                                                            {"output.directory", YAML::Node(out.string()), "test"}});
  coupled::run_single_body(sc, {io::ProgressStyle::none, 1});
  const io::h5::File f = io::h5::File::open(out / "forces.h5", "overtake.cfd.forces", 1);
  const io::h5::Group g = f.group("surface_pressure");
  const Eigen::MatrixXd stations = g.read_matrix("stations"), cp = g.read_matrix("cp");
  const std::vector<double> mean = g.read_doubles("mean_cp"), t = g.read_doubles("time");
  const Eigen::Index n = stations.rows();
  ASSERT_EQ(n, 128);
  ASSERT_EQ(cp.rows(), 20);
  EXPECT_NEAR(t.back(), 4.0, 1e-9);
  ASSERT_EQ(static_cast<Eigen::Index>(mean.size()), n);
  Eigen::Index front = 0;
  for (Eigen::Index m = 0; m < n; ++m) {
    EXPECT_NEAR(stations.row(m).norm(), 0.5, 0.005);  // on the cylinder
    if (stations(m, 0) < stations(front, 0)) front = m;
  }
  EXPECT_EQ(front, n / 2);  // from the foremost (largest x) point: the stream comes from -x
  EXPECT_GT(mean[static_cast<std::size_t>(front)], 0.95);
  EXPECT_LT(mean[static_cast<std::size_t>(front)], 1.15);
  EXPECT_LT(*std::min_element(mean.begin(), mean.end()), -0.5);
  for (Eigen::Index m = 1; m < n / 2; ++m)
    EXPECT_NEAR(mean[static_cast<std::size_t>(m)], mean[static_cast<std::size_t>(n - m)], 0.02) << m;
  EXPECT_TRUE(fs::exists(out / "surface_pressure.png"));
}

TEST(SingleBody, ATimeStepBeyondTheConvectiveLimitIsAClearError) {
  const base::Scenario sc = io::load_scenario(kScenario, {{"time.step", YAML::Node(0.2), "test"},
                                                            {"output.directory", YAML::Node(scratch("bad").string()), "test"}});
  try {
    coupled::run_single_body(sc, {io::ProgressStyle::none, 1});
    FAIL();
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("time.step"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("use time.step <="), std::string::npos) << e.what();
  }
}

TEST(SingleBody, DivergenceIsDetected) {
  cfd::FlowOptions o;
  o.density = 1.0;
  o.viscosity = 0.01;
  o.dt = 0.05;
  o.freestream = Eigen::Vector2d(1.0, 0.0);
  o.max_courant = 0.1;  // the first step's Courant number (about 0.5) is above it
  cfd::FlowSolver s(cfd::make_grid_2d(cfd::Axis::uniform(-5, 10, 60), cfd::Axis::uniform(-5, 5, 40)), o);
  s.initialize_uniform(o.freestream);
  EXPECT_THROW(s.step(), cfd::DivergenceError);
}

namespace {
/// The cylinder of cylinder_re100_moving.yaml at Re = 20 (steady: every drag fluctuation is
/// numerical), moving at 1 m/s through still air for 5 D on the coarse grid (16 cells/D).
coupled::SingleBodySummary moving_steady_cylinder(const std::string& kernel, double dt, const std::string& name) {
  const base::Scenario sc = io::load_scenario(fs::path(OVERTAKE_SOURCE_DIR) / "data/scenarios/cylinder_re100_moving.yaml",
                                                {{"air.kinematic_viscosity", YAML::Node(0.05), "test"},
                                                 {"time.duration", YAML::Node(5.0), "test"},
                                                 {"time.step", YAML::Node(dt), "test"},
                                                 {"cfd.interface_kernel", YAML::Node(kernel), "test"},
                                                 {"output.plots", YAML::Node(false), "test"},
                                                 {"output.directory", YAML::Node(scratch(name).string()), "test"}});
  return coupled::run_single_body(sc, {io::ProgressStyle::none, 1});
}
}  // namespace

TEST(SingleBody, MarkerForcingOfAMovingBodyIsSmoothAndIndependentOfTheStep) {
  // The solid-fraction forcing relaxes each face toward the body's velocity by its fraction per
  // step, so a face that the moving body covers or uncovers snaps to its new state faster as the
  // step shrinks: the drag carries a ripple at the cell-crossing frequency U / h that grows as dt
  // falls (docs/cfd.md, the Galilean check). The marker forcing's constraint does not depend on
  // dt nor on where the body sits in a cell.
  const coupled::SingleBodySummary m2 = moving_steady_cylinder("markers", 0.02, "markers_dt2");
  const coupled::SingleBodySummary m1 = moving_steady_cylinder("markers", 0.01, "markers_dt1");
  const coupled::SingleBodySummary l1 = moving_steady_cylinder("linear", 0.01, "linear_dt1");
  std::printf("moving cylinder Re = 20: markers dt 0.02 Cd %.4f hp %.3f %%, dt 0.01 Cd %.4f hp %.3f %%; linear dt 0.01 Cd %.4f hp %.3f %%\n",
              m2.mean_drag, 100 * m2.drag_highpass_rms, m1.mean_drag, 100 * m1.drag_highpass_rms, l1.mean_drag,
              100 * l1.drag_highpass_rms);
  // The criterion for spikes from uncovered cells: high-pass rms below 0.5 % of the mean.
  EXPECT_LT(m2.drag_highpass_rms, 0.005);
  EXPECT_LT(m1.drag_highpass_rms, 0.005);
  EXPECT_NEAR(m1.mean_drag, m2.mean_drag, 0.005 * m2.mean_drag);
  // The solid fraction at the same step fails it (the test can tell the two apart).
  EXPECT_GT(l1.drag_highpass_rms, 0.005);
}

// The 3D path through the scenario layer: the sphere scenario on the coarse 3D preset writes the
// 3D force columns (vertical force, moments about x and y, C_z) and fields of the grid's full
// size; an outline in a 3D run and a ground in a 2D run are clear errors naming the key.
TEST(SingleBody, ThreeDimensionalSphereRunWritesTheThreeDColumnsAndFields) {
  const fs::path sphere = fs::path(OVERTAKE_SOURCE_DIR) / "data/scenarios/sphere_re100.yaml";
  const fs::path out = scratch("sphere");
  const base::Scenario sc = io::load_scenario(sphere, {{"cfd.grid", YAML::Node("coarse"), "test"},
                                                         {"time.duration", YAML::Node(0.2), "test"},
                                                         {"output.field_every_steps", YAML::Node(5), "test"},
                                                         {"output.surface_pressure_every_steps", YAML::Node(5), "test"},
                                                         {"output.directory", YAML::Node(out.string()), "test"}});
  const coupled::SingleBodySummary r = coupled::run_single_body(sc, {io::ProgressStyle::none, 2});
  EXPECT_FALSE(r.diverged);
  EXPECT_EQ(r.steps, 10);
  io::h5::File f = io::h5::File::open(out / "forces.h5", "overtake.cfd.forces", 1);
  const Eigen::MatrixXd m = f.read_matrix("forces");
  ASSERT_EQ(m.rows(), 10);
  ASSERT_EQ(m.cols(), 13);
  EXPECT_GT(m(9, 4), 0.5);                     // C_D: the sphere drags
  EXPECT_LT(std::fabs(m(9, 12)), 0.05 * m(9, 4));  // C_z: the start-up disturbance is in y only
  io::h5::File fields = io::h5::File::open(out / "fields.h5", "overtake.cfd.fields", 1);
  const std::vector<std::string> frames = fields.group("fields").children();
  ASSERT_EQ(frames.size(), 2u);
  for (const char* name : {"u", "v", "w", "p", "solid", "k", "nu_t"})
    EXPECT_EQ(fields.group("fields").group(frames[0]).read_doubles(name).size(), r.cells) << name;
  // The start-up disturbance is horizontal, but the sphere turns the stream up and down around it.
  const std::vector<double> w = fields.group("fields").group(frames[1]).read_doubles("w");
  EXPECT_GT(*std::max_element(w.begin(), w.end()), 0.05);
  EXPECT_LT(*std::min_element(w.begin(), w.end()), -0.05);
  const std::vector<double> z = fields.group("grid").read_doubles("z");
  EXPECT_GT(z.size(), 20u);
  EXPECT_TRUE(fs::exists(out / "fields.xmf"));
  // Surface pressure along the section y = 0 (x, z): on the sphere, stagnation at the front, and
  // the upper and lower halves alike (the start-up disturbance is horizontal).
  {
    const io::h5::Group g = f.group("surface_pressure");
    const Eigen::MatrixXd st = g.read_matrix("stations"), cp = g.read_matrix("cp");
    ASSERT_EQ(cp.rows(), 2);
    ASSERT_EQ(st.rows(), 128);
    const double zc = 0.0;  // the sphere's centre is the body origin
    Eigen::Index front = 0;
    for (Eigen::Index i = 0; i < st.rows(); ++i) {
      EXPECT_NEAR(std::hypot(st(i, 0), st(i, 1) - zc), 0.5, 0.01);
      if (st(i, 0) < st(front, 0)) front = i;
    }
    EXPECT_GT(cp(1, front), 0.8);
    EXPECT_LT(cp(1, front), 1.3);
    for (Eigen::Index i = 8; i < 56; i += 8) EXPECT_NEAR(cp(1, i), cp(1, 128 - i), 0.05) << i;
  }

  auto refused = [&](const std::vector<io::Override>& o, const std::string& key) {
    try {
      coupled::run_single_body(io::load_scenario(kScenario, o), {io::ProgressStyle::none, 1});
      ADD_FAILURE() << key;
    } catch (const base::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  refused({{"cfd.dimension", YAML::Node(3), "test"}, {"output.directory", YAML::Node(scratch("csv3d").string()), "test"}}, "geometry");
  refused({{"cfd.ground", YAML::Node("wall"), "test"}, {"output.directory", YAML::Node(scratch("ground2d").string()), "test"}}, "cfd.ground");
}

namespace {
/// The moving cylinder (coarse, Re = 20, 60 steps), with field frames every 10 steps and
/// checkpoints every 15.
base::Scenario resumable_cylinder(const fs::path& out, double viscosity = 0.05) {
  return io::load_scenario(fs::path(OVERTAKE_SOURCE_DIR) / "data/scenarios/cylinder_re100_moving.yaml",
                             {{"air.kinematic_viscosity", YAML::Node(viscosity), "test"},
                              {"time.duration", YAML::Node(1.2), "test"},
                              {"output.field_every_steps", YAML::Node(10), "test"},
                              {"output.checkpoint_every_steps", YAML::Node(15), "test"},
                              {"output.surface_pressure_every_steps", YAML::Node(5), "test"},
                              {"output.plots", YAML::Node(false), "test"},
                              {"output.directory", YAML::Node(out.string()), "test"}});
}
}  // namespace

// A single-body run stopped (as by Ctrl-C) and resumed from its checkpoint gives the same force
// rows and field frames, bit for bit, as one that ran through; the interrupted run leaves a
// forces file saying so and its checkpoints; the complete one removes them.
TEST(SingleBody, AResumedRunEqualsAnUninterruptedOneBitForBit) {
  const fs::path whole = scratch("resume_whole"), parts = scratch("resume_parts");
  const coupled::SingleBodySummary a = coupled::run_single_body(resumable_cylinder(whole), {io::ProgressStyle::none, 1});
  ASSERT_FALSE(a.interrupted);
  EXPECT_FALSE(fs::exists(whole / "cylinder_re100_moving.checkpoints"));

  coupled::SingleBodyControl stop{io::ProgressStyle::none, 1};
  stop.stop_after_steps = 25;
  const coupled::SingleBodySummary b1 = coupled::run_single_body(resumable_cylinder(parts), stop);
  EXPECT_TRUE(b1.interrupted);
  EXPECT_EQ(io::h5::File::open(parts / "forces.h5", "overtake.cfd.forces", 1).attribute_string("status"), "interrupted");
  EXPECT_EQ(io::h5::File::open(parts / "forces.h5", "overtake.cfd.forces", 1).read_matrix("forces").rows(), 25);
  const fs::path folder = parts / "cylinder_re100_moving.checkpoints";
  EXPECT_TRUE(fs::exists(folder / "checkpoint-000000015.h5"));
  EXPECT_TRUE(fs::exists(folder / "checkpoint-000000025.h5"));
  EXPECT_TRUE(fs::exists(folder / "frame-000000020.h5"));

  // A different configuration is refused, naming the checkpoint and the line that differs.
  coupled::SingleBodyControl resume{io::ProgressStyle::none, 1};
  resume.resume = true;
  try {
    coupled::run_single_body(resumable_cylinder(parts, 0.04), resume);
    ADD_FAILURE() << "a checkpoint of another configuration was accepted";
  } catch (const base::FileError& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoint-000000025.h5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("kinematic_viscosity"), std::string::npos) << e.what();
  }

  const coupled::SingleBodySummary b2 = coupled::run_single_body(resumable_cylinder(parts), resume);
  EXPECT_EQ(b2.resumed_from, 25);
  EXPECT_FALSE(b2.interrupted);
  EXPECT_EQ(b2.steps, a.steps);
  EXPECT_FALSE(fs::exists(folder));
  const io::h5::File fa = io::h5::File::open(whole / "forces.h5", "overtake.cfd.forces", 1);
  const io::h5::File fb = io::h5::File::open(parts / "forces.h5", "overtake.cfd.forces", 1);
  EXPECT_EQ(fb.attribute_string("status"), "complete");
  const Eigen::MatrixXd ma = fa.read_matrix("forces"), mb = fb.read_matrix("forces");
  ASSERT_EQ(ma.rows(), 60);
  ASSERT_EQ(mb.rows(), ma.rows());
  EXPECT_EQ((ma - mb).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(a.mean_drag, b2.mean_drag);
  const Eigen::MatrixXd cpa = fa.group("surface_pressure").read_matrix("cp"), cpb = fb.group("surface_pressure").read_matrix("cp");
  ASSERT_EQ(cpa.rows(), 12);
  ASSERT_EQ(cpb.rows(), cpa.rows());
  EXPECT_EQ((cpa - cpb).cwiseAbs().maxCoeff(), 0.0);
  const io::h5::File ga = io::h5::File::open(whole / "fields.h5", "overtake.cfd.fields", 1);
  const io::h5::File gb = io::h5::File::open(parts / "fields.h5", "overtake.cfd.fields", 1);
  const std::vector<std::string> frames = ga.group("fields").children();
  ASSERT_EQ(frames.size(), 6u);
  ASSERT_EQ(gb.group("fields").children(), frames);
  for (const std::string& frame : frames)
    for (const char* name : {"u", "v", "p", "nu_t"})
      EXPECT_EQ(ga.group("fields").group(frame).read_doubles(name), gb.group("fields").group(frame).read_doubles(name)) << frame << " " << name;
}

// A 3D body on a prescribed heave, roll and pitch oscillation through the scenario layer: the grid
// covers the swept volume, the motion reaches the forces (the vertical force of the heaving
// sphere follows its acceleration, a fixed sphere's stays near zero), and heave, roll or pitch in
// a 2D run, or an oscillation without an amplitude, are clear errors naming the key.
TEST(SingleBody, AThreeDimensionalBodyHeavesRollsAndPitchesThroughTheScenario) {
  const fs::path sphere = fs::path(OVERTAKE_SOURCE_DIR) / "data/scenarios/sphere_re100.yaml";
  auto run = [&](const std::string& name, const YAML::Node& motion) {
    std::vector<io::Override> o{{"cfd.grid", YAML::Node("coarse"), "test"},
                                  {"time.duration", YAML::Node(0.16), "test"},
                                  {"output.plots", YAML::Node(false), "test"},
                                  {"output.directory", YAML::Node(scratch(name).string()), "test"}};
    if (motion) o.push_back({"motion", motion, "test"});
    coupled::run_single_body(io::load_scenario(sphere, o), {io::ProgressStyle::none, 1});
    return io::h5::File::open(scratch(name) / "forces.h5", "overtake.cfd.forces", 1).read_matrix("forces");
  };
  const Eigen::MatrixXd still = run("sphere_still", YAML::Node());
  const Eigen::MatrixXd moving = run("sphere_heave", YAML::Load("{type: oscillation, frequency: 2.0, heave_amplitude: 0.1, roll_amplitude_deg: 5, pitch_amplitude_deg: 5}"));
  ASSERT_EQ(moving.rows(), 8);
  // The heave acceleration -A w^2 sin(w t) is largest (downward) at t = 0.125 s; the added mass
  // pushes back up: F_z at step 6 (t = 0.12 s) is well above the fixed sphere's.
  const double m_added = 0.5 * std::numbers::pi / 6.0, a = 0.1 * std::pow(4.0 * std::numbers::pi, 2);
  std::printf("heaving sphere: Fz at t = %.3f s: %.4f N (fixed sphere %.4f N; added mass alone %.4f N)\n", moving(5, 0), moving(5, 9),
              still(5, 9), m_added * a);
  EXPECT_GT(moving(5, 9) - still(5, 9), 0.5 * m_added * a);
  EXPECT_LT(std::fabs(still(5, 9)), 0.05 * m_added * a);

  auto refused = [&](const std::string& file, const std::vector<io::Override>& o, const std::string& key) {
    try {
      coupled::run_single_body(io::load_scenario(file, o), {io::ProgressStyle::none, 1});
      ADD_FAILURE() << key;
    } catch (const base::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  refused(kScenario.string(), {{"motion", YAML::Load("{type: oscillation, frequency: 1.0, heave_amplitude: 0.1}"), "test"}}, "motion.heave_amplitude");
  refused(kScenario.string(), {{"motion", YAML::Load("{type: oscillation, frequency: 1.0}"), "test"}}, "amplitude");
}
