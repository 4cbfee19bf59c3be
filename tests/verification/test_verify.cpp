// `overtake verify` on short coarse-grid full-order runs and a ROM trained on them.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <optional>

#include "overtake/base/error.hpp"
#include "overtake/base/input_file.hpp"
#include "overtake/base/scenario_inputs.hpp"
#include "overtake/io/scenario_io.hpp"
#include "overtake/base/signal.hpp"
#include "overtake/coupled/coupled_run.hpp"
#include "overtake/rom_io/model_file.hpp"
#include "overtake/training/trainer.hpp"
#include "overtake/verify/verify.hpp"

namespace fs = std::filesystem;
using namespace overtake;

namespace {

fs::path work_dir() { return fs::temp_directory_path() / ("overtake_test_verify_" + std::to_string(::getpid())); }

class Cleanup : public ::testing::Environment {
 public:
  void TearDown() override { fs::remove_all(work_dir()); }
};
[[maybe_unused]] const auto* const cleanup = ::testing::AddGlobalTestEnvironment(new Cleanup);

// Car 2 starts at X/L = -4 and closes at 10 m/s: 2.2 s reach X/L = +0.4. The scores use
// -2 <= X/L <= 0, 1 s after the impulsive start.
base::Scenario scenario(double wind, const std::string& name) {
  return io::load_scenario(fs::path(OVERTAKE_SOURCE_DIR) / "data/scenarios/paper_overtaking.yaml",
                             {{"cfd.grid", YAML::Node("coarse"), "test"},
                              {"time.duration", YAML::Node(2.2), "test"},
                              {"time.step", YAML::Node(0.004), "test"},
                              {"wind.speed", YAML::Node(wind), "test"},
                              {"cars[1].x_over_L", YAML::Node(-4.0), "test"},
                              {"output.snapshot_every_steps", YAML::Node(5), "test"},
                              {"output.plots", YAML::Node(false), "test"},
                              {"output.directory", YAML::Node((work_dir() / name).string()), "test"}});
}

verify::VerifyOptions window() {
  verify::VerifyOptions o;
  o.window_min = -2.0;
  o.window_max = 0.0;
  return o;
}

struct Fixture {
  std::vector<fs::path> datasets;
  fs::path model;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture k;
    for (double wind : {8.0, 12.0}) {
      const base::Scenario sc = scenario(wind, "w" + std::to_string(static_cast<int>(wind)));
      const coupled::CoupledSummary s = coupled::run_coupled(sc, {io::ProgressStyle::none, 1});
      EXPECT_FALSE(s.diverged) << s.message;
      k.datasets.push_back(s.dataset);
    }
    k.model = work_dir() / "model.h5";
    training::TrainOptions o;
    o.cross_validation = false;
    o.write_report = false;
    training::train(k.datasets, k.model, o);
    return k;
  }();
  return f;
}

verify::VerifyResult verify_against(const base::Scenario& sc, const fs::path& dataset, const rom::Model& model, const verify::VerifyOptions& o) {
  const io::SnapshotReader fom(dataset);
  verify::check_same_scenario(fom, sc);
  runtime::RomStudy study(sc, model);
  study.run();
  return verify::score(verify::fom_history(fom, sc), verify::rom_history(study), verify::quasi_steady_history(fom, sc), sc.time.step,
                       sc.overtaking.cars.front().body.length, o);
}

}  // namespace

TEST(Lowpass, PassesSlowSignalsWithoutLagAndStopsFastOnes) {
  const double dt = 0.001;
  std::vector<double> slow, fast;
  for (int k = 0; k < 4000; ++k) {
    slow.push_back(std::sin(2.0 * std::numbers::pi * 0.5 * k * dt));
    fast.push_back(std::sin(2.0 * std::numbers::pi * 30.0 * k * dt));
  }
  const std::vector<double> a = base::lowpass(slow, dt, 3.0), b = base::lowpass(fast, dt, 3.0);
  double err = 0.0, amp = 0.0;
  for (int k = 1000; k < 3000; ++k) {  // away from the ends, where the reflection of a sine not ending at zero leaves a transient
    err = std::max(err, std::fabs(a[k] - slow[k]));
    amp = std::max(amp, std::fabs(b[k]));
  }
  // 0.5 Hz: Butterworth gain^2 = 1 / (1 + (f/fc)^4) = 0.9992, no phase (forward-backward).
  EXPECT_LT(err, 2e-3);
  // 30 Hz: gain^2 = 1 / (1 + 10^4): 1e-4 amplitude.
  EXPECT_LT(amp, 2e-4);
}

// An ensemble of replicas whose chaotic parts cancel: three members carry the same slow signal plus
// a 1.5 Hz swing at phases 0, 120 and 240 deg (they sum to zero). A ROM that gives the slow signal
// is exact against the ensemble's mean, while against any single run, and one run against the mean
// of the others, the swing remains.
// A peak's position is the middle of the stretch within 1 % of the peak-to-peak of the extreme:
// a sharp peak is located at its top, a plateau at its middle, not where an arg-max lands on it;
// an extreme whose stretch reaches the window's edge is flagged (not a peak of the window).
TEST(Verify, PeakPositionIsTheMiddleOfThePeakNotAnArgMaxOnAPlateau) {
  const double dt = 0.001;
  std::vector<double> xl, bump, shifted, plateau_up, plateau_down;
  for (int k = 0; k <= 6000; ++k) {
    const double x = -3.0 + 0.001 * k;  // X/L -3 ... 3
    xl.push_back(x);
    bump.push_back(std::exp(-std::pow((x - 0.2) / 0.4, 2)));
    shifted.push_back(std::exp(-std::pow((x - 0.25) / 0.4, 2)));
    // A rise to a plateau over 1 ... 2 that creeps up by 0.3 % (full order) or down by 0.3 % (other).
    const double rise = 0.5 * (1.0 + std::tanh((x - 0.3) / 0.25));
    plateau_up.push_back(rise + 0.003 * std::max(0.0, x - 1.0));
    plateau_down.push_back(rise - 0.003 * std::max(0.0, x - 1.0));
  }
  verify::VerifyOptions o;
  o.lowpass_hz = 50.0;  // leave the shapes as they are
  const verify::ForceScore sharp = verify::score_force(xl, bump, xl, shifted, dt, 10.0, 5.0, o);
  EXPECT_NEAR(sharp.fom_peak_xl, 0.2, 0.02);
  EXPECT_NEAR(sharp.peak_position, 0.05, 0.01);
  EXPECT_FALSE(sharp.fom_peak_at_edge);
  const verify::ForceScore flat = verify::score_force(xl, plateau_up, xl, plateau_down, dt, 10.0, 5.0, o);
  // The arg-maxes sit at the two ends of the plateau (2.0 and about 1.0); the middles agree.
  EXPECT_GT(flat.fom_peak_xl, 1.2);
  EXPECT_LT(flat.fom_peak_xl, 2.0);
  EXPECT_LT(std::fabs(flat.peak_position), 0.1);
  // That plateau reaches the window's edge: not a peak of the window, so not held to the threshold.
  EXPECT_TRUE(flat.fom_peak_at_edge);
}

// A scenario with time.end_at_contact ends in each model at its own step of contact: the two are
// scored over the steps both ran, and the note says which ended where. Without it, or against an
// ensemble, unequal lengths are refused.
TEST(Verify, RunsEndedAtContactAreComparedOverTheStepsBothRan) {
  auto history = [](std::size_t steps) {
    verify::History h;
    h.cars.resize(2);
    for (base::CarSeries& c : h.cars)
      for (std::size_t k = 0; k < steps; ++k) {
        const double t = 0.001 * static_cast<double>(k + 1);
        for (std::vector<double>* v : {&c.drag, &c.side, &c.yaw_moment, &c.yaw, &c.lateral}) v->push_back(t);
        c.t.push_back(t);
        c.xl.push_back(-6.0 + 2.0 * t);
      }
    h.gap.assign(steps, 1.0);
    return h;
  };
  verify::History fom = history(2500), rom = history(4000);
  std::optional<verify::History> baseline = history(2500);
  const std::string note = verify::match_lengths(fom, rom, baseline, true, 1, "fom.h5");
  EXPECT_NE(note.find("the full-order run ended when the cars touched"), std::string::npos) << note;
  EXPECT_NE(note.find("t = 2.500 s, X/L = -1.00"), std::string::npos) << note;
  for (const verify::History* h : {&fom, &rom, &*baseline}) {
    EXPECT_EQ(h->gap.size(), 2500u);
    for (const base::CarSeries& c : h->cars)
      for (const std::vector<double>* v : {&c.t, &c.xl, &c.drag, &c.side, &c.yaw_moment, &c.yaw, &c.lateral}) EXPECT_EQ(v->size(), 2500u);
  }
  EXPECT_EQ(rom.cars[1].t.back(), fom.cars[1].t.back());
  // The ROM's cars touching first: the full-order run is cut.
  verify::History long_fom = history(3000), short_rom = history(2000);
  std::optional<verify::History> none;
  EXPECT_NE(verify::match_lengths(long_fom, short_rom, none, true, 1, "fom.h5").find("the ROM study ended"), std::string::npos);
  EXPECT_EQ(long_fom.cars[0].t.size(), 2000u);
  // Equal lengths: nothing to say.
  verify::History a = history(10), b = history(10);
  EXPECT_EQ(verify::match_lengths(a, b, none, true, 1, "fom.h5"), "");
  // Without time.end_at_contact, or against an ensemble: refused, naming the file.
  for (const auto& [contact, runs] : {std::pair<bool, std::size_t>{false, 1}, std::pair<bool, std::size_t>{true, 3}}) {
    verify::History f = history(2500), r = history(4000);
    try {
      (void)verify::match_lengths(f, r, none, contact, runs, "fom.h5");
      FAIL() << "unequal lengths accepted";
    } catch (const base::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("fom.h5"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("2500 steps, the ROM run 4000"), std::string::npos) << e.what();
    }
  }
}

TEST(Ensemble, TheMeanOfReplicasIsScoredAndEachRunAgainstTheOthers) {
  const double dt = 0.002, pi = std::numbers::pi;
  auto member = [&](double phase) {
    verify::History h;
    h.closing_speed = 10.0;
    h.wall_seconds = 100.0 + phase;
    base::CarSeries c;
    c.car = "car1";
    for (int k = 0; k < 1000; ++k) {
      const double t = k * dt, xl = -3.0 + 2.0 * t;  // X/L from -3 to +1
      const double slow = 200.0 * std::exp(-xl * xl), swing = 60.0 * std::sin(2.0 * pi * 1.5 * t + phase);
      c.t.push_back(t);
      c.xl.push_back(xl);
      c.drag.push_back(300.0 + slow + swing);
      c.side.push_back(-slow + swing);
      c.yaw_moment.push_back(0.5 * slow - swing);
      c.yaw.push_back(0.01 * t + 1e-4 * swing);
      c.lateral.push_back(0.1 * t * t);
    }
    h.cars.push_back(c);
    return h;
  };
  const std::vector<verify::History> members = {member(0.0), member(2.0 * pi / 3.0), member(4.0 * pi / 3.0)};
  verify::History rom = member(0.0);
  for (std::size_t k = 0; k < rom.cars[0].t.size(); ++k) {
    const double xl = rom.cars[0].xl[k], slow = 200.0 * std::exp(-xl * xl);
    rom.cars[0].drag[k] = 300.0 + slow;
    rom.cars[0].side[k] = -slow;
    rom.cars[0].yaw_moment[k] = 0.5 * slow;
    rom.cars[0].yaw[k] = 0.01 * rom.cars[0].t[k];
  }
  const verify::History mean = verify::ensemble_mean(members);
  EXPECT_NEAR(mean.wall_seconds, 100.0 + pi * 2.0 / 3.0, 1e-9);
  for (std::size_t k = 0; k < mean.cars[0].t.size(); k += 97) {
    EXPECT_NEAR(mean.cars[0].side[k], rom.cars[0].side[k], 1e-9) << k;
    EXPECT_NEAR(mean.cars[0].drag[k], (members[0].cars[0].drag[k] + members[1].cars[0].drag[k] + members[2].cars[0].drag[k]) / 3.0, 1e-9);
  }
  verify::VerifyOptions o;
  o.window_max = 1.0;
  verify::VerifyResult r = verify::score(mean, rom, std::nullopt, dt, 5.0, o);
  verify::score_ensemble(members, rom, dt, 5.0, o, r);
  EXPECT_EQ(r.ensemble_size, 3);
  const verify::CarScore& c = r.cars[0];
  EXPECT_LT(c.side.rms, 1e-6);
  EXPECT_LT(c.yaw_moment.rms, 1e-6);
  // Against one run alone: the swing, RMS 60 / sqrt(2) over a peak-to-peak of about 200 + 2 x 60 (low-passed, 1.5 Hz passes).
  EXPECT_GT(c.single_side.rms, 0.08);
  EXPECT_LT(c.single_side.rms, 0.2);
  // One run against the mean of the other two: its swing minus theirs (half of it, in anti-phase) = 1.5 x the swing.
  EXPECT_GT(c.member_side.rms, 1.3 * c.single_side.rms);
  EXPECT_LT(c.member_side.rms, 1.7 * c.single_side.rms);
  // Members of another length are refused.
  std::vector<verify::History> bad = members;
  bad[2].cars[0].t.pop_back();
  EXPECT_THROW(verify::ensemble_mean(bad), base::InputError);
}

// The four checks share one fixture (two full-order runs and a model trained on them), and ctest
// runs every TEST in its own process: so they are sections of one test.
TEST(Verify, EndToEndOnShortCoarseRuns) {
  {
    SCOPED_TRACE("OnItsOwnTrainingRunTheRomBeatsTheQuasiSteadyBaseline");
    const Fixture& f = fixture();
    const rom::Model model = rom_io::read_model(f.model);
    const verify::VerifyResult r = verify_against(scenario(8.0, "w8"), f.datasets[0], model, window());
    ASSERT_EQ(r.cars.size(), 2u);
    ASSERT_TRUE(r.baseline_available);
    for (const verify::CarScore& c : r.cars) {
      EXPECT_LT(c.side.rms, c.qs_side.rms) << c.name;
      EXPECT_LT(c.yaw_moment.rms, c.qs_yaw_moment.rms) << c.name;
    }
  }
  {
    // Issue #8: a model verified against the very runs it was trained on is within 2 %. The remainder
    // library (rom/remainder_library.hpp) carries what the quasi-steady map leaves of each training run
    // (before it, with a DMDc remainder, this measured 7-52 %: the 2D shedding passes the 3 Hz filter).
    SCOPED_TRACE("AModelAgainstTheRunsItWasTrainedOnIsWithinTwoPercent");
    const Fixture& f = fixture();
    const rom::Model model = rom_io::read_model(f.model);
    for (std::size_t run = 0; run < 2; ++run) {
      const double wind = run == 0 ? 8.0 : 12.0;
      const verify::VerifyResult r = verify_against(scenario(wind, "w" + std::to_string(static_cast<int>(wind))), f.datasets[run], model, window());
      for (const verify::CarScore& c : r.cars) {
        EXPECT_LT(c.drag.rms, 0.02) << c.name << " wind " << wind;
        EXPECT_LT(c.side.rms, 0.02) << c.name << " wind " << wind;
        EXPECT_LT(c.yaw_moment.rms, 0.02) << c.name << " wind " << wind;
      }
    }
  }
  {
    // The flow field the live page draws, rebuilt from the model's POD modes, against the full
    // order's snapshots at three X/L of the 8 m/s run: the error reported (on this model of two
    // short coarse runs with a shedding, unrelaxed wake, 19-63 % of the flow's RMS velocity), and
    // the modes with the ROM's amplitudes closer to the full order than the modes' mean alone
    // over the three.
    SCOPED_TRACE("TheRebuiltFlowFieldAgainstTheFullOrdersSnapshots");
    const Fixture& f = fixture();
    const rom::Model model = rom_io::read_model(f.model);
    const std::vector<rom_io::CarModes> modes = rom_io::read_modes(rom_io::modes_path_for(f.model));
    const std::vector<verify::FieldError> e =
        verify::field_errors(io::SnapshotReader(f.datasets[0]), scenario(8.0, "w8"), model, modes, {-2.0, -1.0, 0.0});
    ASSERT_EQ(e.size(), 6u);  // 3 X/L x 2 cars
    double rom = 0.0, mean = 0.0;
    for (const verify::FieldError& x : e) {
      std::printf("rebuilt field, %s at X/L = %.2f (step %ld): velocity RMS error %.4f of the full order's RMS (the modes' mean alone %.4f)\n",
                  x.car.c_str(), x.x_over_L, x.step, x.rom, x.mean_only);
      EXPECT_TRUE(std::isfinite(x.rom) && std::isfinite(x.mean_only));
      rom += x.rom;
      mean += x.mean_only;
    }
    EXPECT_LT(rom, mean);
  }
  {
    SCOPED_TRACE("APerturbedFullOrderResultFails");
    const Fixture& f = fixture();
    const rom::Model model = rom_io::read_model(f.model);
    const base::Scenario sc = scenario(8.0, "w8");
    const io::SnapshotReader fom(f.datasets[0]);
    verify::History h = verify::fom_history(fom, sc);
    runtime::RomStudy study(sc, model);
    study.run();
    const verify::History rom = verify::rom_history(study);
    // Thresholds the unperturbed result meets: loose everywhere, car 1's side force just above its score.
    verify::VerifyOptions o = window();
    o.thresholds = {1e9, 1e9, 1e9, 1e9, 1e9, 1e9, 1e9, 1e9};
    const verify::VerifyResult r0 = verify::score(h, rom, std::nullopt, sc.time.step, 5.0, o);
    ASSERT_TRUE(r0.passed());
    o.thresholds.side_force = 1.1 * std::max(r0.cars[0].side.rms, r0.cars[1].side.rms);
    ASSERT_TRUE(verify::score(h, rom, std::nullopt, sc.time.step, 5.0, o).passed());
    // Car 1's side force of the full-order run with the wrong sign (a body-axis sign slip).
    for (double& fy : h.cars[0].side) fy = -fy;
    const verify::VerifyResult r = verify::score(h, rom, std::nullopt, sc.time.step, 5.0, o);
    EXPECT_FALSE(r.passed());
    ASSERT_EQ(r.failures.size(), 1u);
    EXPECT_NE(r.failures.front().find("car1 side force RMS error"), std::string::npos) << r.failures.front();
  }
  {
    // --fom-replica: the full-order model against itself. An identical rerun differs by nothing;
    // another scenario's run (wind 12 against 8 m/s) by much, and the difference names the key.
    SCOPED_TRACE("AFullOrderReplicaIsScoredLikeTheRom");
    const Fixture& f = fixture();
    const rom::Model model = rom_io::read_model(f.model);
    const base::Scenario sc = scenario(8.0, "w8");
    const io::SnapshotReader fom(f.datasets[0]), other(f.datasets[1]);
    verify::VerifyResult r = verify_against(sc, f.datasets[0], model, window());
    const verify::History fh = verify::fom_history(fom, sc);
    verify::score_replica(fh, fh, sc.time.step, 5.0, window(), r);
    ASSERT_TRUE(r.replica_available);
    for (const verify::CarScore& c : r.cars) {
      EXPECT_EQ(c.replica_drag.rms, 0.0);
      EXPECT_EQ(c.replica_side.rms, 0.0);
      EXPECT_EQ(c.replica_yaw_moment.rms, 0.0);
    }
    EXPECT_EQ(verify::scenario_difference(fom, sc), "");
    verify::score_replica(fh, verify::fom_history(other, sc), sc.time.step, 5.0, window(), r);
    for (const verify::CarScore& c : r.cars) EXPECT_GT(c.replica_side.rms, 0.01) << c.name;
    EXPECT_NE(verify::scenario_difference(other, sc).find("speed"), std::string::npos) << verify::scenario_difference(other, sc);
    // A replica (`replica: k`, a millimetre's offset) is the same scenario: its run is accepted.
    base::Scenario replica = io::load_scenario(sc.source_file, {{"cfd.grid", YAML::Node("coarse"), "test"},
                                                                   {"time.duration", YAML::Node(2.2), "test"},
                                                                   {"time.step", YAML::Node(0.004), "test"},
                                                                   {"wind.speed", YAML::Node(8.0), "test"},
                                                                   {"cars[1].x_over_L", YAML::Node(-4.0), "test"},
                                                                   {"replica", YAML::Node(2), "test"}});
    EXPECT_NEAR(replica.overtaking.cars[1].y - sc.overtaking.cars[1].y, -1.0e-3, 1e-12);
    EXPECT_EQ(verify::scenario_difference(fom, replica), "");
  }
  {
    SCOPED_TRACE("AFullOrderResultOfAnotherScenarioIsRefused");
    const Fixture& f = fixture();
    const io::SnapshotReader fom(f.datasets[0]);  // wind 8 m/s
    try {
      verify::check_same_scenario(fom, scenario(12.0, "w12"));
      FAIL() << "a full-order result of another scenario must be refused";
    } catch (const base::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("speed"), std::string::npos) << e.what();
    }
    // Another grid too.
    base::Scenario other = scenario(8.0, "w8");
    other.cfd.grid = "medium";
    EXPECT_THROW(verify::check_same_scenario(fom, other), base::InputError);
  }
  {
    SCOPED_TRACE("TheCommandExitsWithTheDocumentedStatus");
    const Fixture& f = fixture();
    const fs::path dir = work_dir() / "cli";
    fs::create_directories(dir);
    // The scenario file of the w8 run, as the dataset records it, verified with thresholds no model can meet.
    const io::SnapshotReader fom(f.datasets[0]);
    const fs::path scenario_file = dir / "w8.yaml";
    {
      std::ofstream out(scenario_file);
      out << fom.run().configuration;
    }
    const std::string base_cmd = std::string(OVERTAKE_BINARY) + " verify " + scenario_file.string() + " --rom " + f.model.string() + " --fom " +
                                 f.datasets[0].string() + " --report " + (dir / "report").string() + " --progress none";
    const int strict = std::system((base_cmd + " --max-side 1e-9 > " + (dir / "strict.log").string() + " 2>&1").c_str());
    ASSERT_TRUE(WIFEXITED(strict));
    EXPECT_EQ(WEXITSTATUS(strict), 5);
    EXPECT_TRUE(fs::exists(dir / "report" / "verify_report.md"));
    EXPECT_TRUE(fs::exists(dir / "report" / "verify_report.json"));
    EXPECT_TRUE(fs::exists(dir / "report" / "forces_car1.png"));
    // The same run given twice: an ensemble of two identical members, which differ by nothing.
    const int twice = std::system((base_cmd + " --overwrite --fom " + f.datasets[0].string() +
                                  " --max-drag 9 --max-side 9 --max-yaw-moment 9 --max-peak-shift 9 --max-peak-yaw 9 --max-peak-lateral 9 > " + (dir / "twice.log").string() + " 2>&1").c_str());
    ASSERT_TRUE(WIFEXITED(twice));
    EXPECT_EQ(WEXITSTATUS(twice), 0);
    {
      std::ifstream in(dir / "report" / "verify_report.md");
      const std::string md((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      EXPECT_NE(md.find("The full-order ensemble"), std::string::npos);
      EXPECT_NE(md.find("| car1 | side force |"), std::string::npos);
      EXPECT_NE(md.find("| 0.0 % | 0.000 |"), std::string::npos) << "identical members differ by nothing";
    }
    // Another scenario's result: bad input.
    const std::string other = std::string(OVERTAKE_BINARY) + " verify " + scenario_file.string() + " --rom " + f.model.string() + " --fom " +
                              f.datasets[1].string() + " --report " + (dir / "report2").string() + " --progress none > " +
                              (dir / "other.log").string() + " 2>&1";
    const int refused = std::system(other.c_str());
    ASSERT_TRUE(WIFEXITED(refused));
    EXPECT_EQ(WEXITSTATUS(refused), 2);
    // A model that stands for the 3D fidelity refuses a plan-view dataset, and so does a plan-view
    // model asked for --fidelity 3d; --across-fidelities compares them.
    rom::Model m3 = rom_io::read_model(f.model);
    m3.fidelity = "3d";
    const fs::path m3_path = dir / "model_3d.h5";
    fs::copy_file(rom_io::modes_path_for(f.model), rom_io::modes_path_for(m3_path));
    rom_io::write_model(m3, m3_path);
    auto exit_of = [&](const std::string& rom, const std::string& extra, const std::string& log) {
      const int st = std::system((std::string(OVERTAKE_BINARY) + " verify " + scenario_file.string() + " --rom " + rom + " --fom " + f.datasets[0].string() +
                                  " --report " + (dir / ("report_" + log)).string() + " --progress none " + extra + " > " + (dir / (log + ".log")).string() + " 2>&1")
                                     .c_str());
      return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    };
    auto log_of = [&](const std::string& log) {
      std::ifstream in(dir / (log + ".log"));
      return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    };
    EXPECT_EQ(exit_of(m3_path.string(), "", "model3d"), 2);
    EXPECT_NE(log_of("model3d").find("of the 'plan-view-2d' fidelity, the verification of '3d'"), std::string::npos) << log_of("model3d");
    EXPECT_EQ(exit_of(f.model.string(), "--fidelity 3d", "ask3d"), 2);
    EXPECT_NE(log_of("ask3d").find("fidelity"), std::string::npos) << log_of("ask3d");
    EXPECT_EQ(exit_of(m3_path.string(), "--across-fidelities --max-drag 9 --max-side 9 --max-yaw-moment 9 --max-peak-shift 9 --max-peak-yaw 9 --max-peak-lateral 9",
                      "across"),
              0)
        << log_of("across");
    EXPECT_EQ(exit_of(f.model.string(), "--fidelity 2d", "badfidelity"), 2);
  }
  {
    // A one-minus-cosine gust: the full order runs it (its inflow carries the scenario's wind
    // field, tests/cfd/test_ambient_wind.cpp), so verify reruns the runtime's what-if. The gust:
    // 8 m/s mean, +4 m/s over 0.3 s from t = 1.3 s (X/L -1.4 to -0.8).
    SCOPED_TRACE("AGustScenarioIsVerifiedAgainstItsFullOrderRerun");
    const Fixture& f = fixture();
    const rom::Model model = rom_io::read_model(f.model);
    base::Scenario gust = io::load_scenario(fs::path(OVERTAKE_SOURCE_DIR) / "data/scenarios/paper_overtaking.yaml",
                                            {{"cfd.grid", YAML::Node("coarse"), "test"},
                                             {"time.duration", YAML::Node(2.2), "test"},
                                             {"time.step", YAML::Node(0.004), "test"},
                                             {"wind.speed", YAML::Node(8.0), "test"},
                                             {"wind.profile", YAML::Load("{type: one_minus_cosine, start: 1.3, rise_time: 0.3, amplitude: 4.0}"), "test"},
                                             {"cars[1].x_over_L", YAML::Node(-4.0), "test"},
                                             {"output.snapshot_every_steps", YAML::Node(5), "test"},
                                             {"output.plots", YAML::Node(false), "test"},
                                             {"output.directory", YAML::Node((work_dir() / "gust").string()), "test"}});
    const coupled::CoupledSummary s = coupled::run_coupled(gust, {io::ProgressStyle::none, 1});
    ASSERT_FALSE(s.diverged) << s.message;
    const io::SnapshotReader fom(s.dataset), steady(f.datasets[0]);
    const verify::History hg = verify::fom_history(fom, gust), hs = verify::fom_history(steady, scenario(8.0, "w8"));
    // Over the gust (t = 1.3 to 1.9 s) the crosswind pushes car 1, the windward car ahead, harder
    // toward +y than the constant wind does at the same instants (measured +79 N; car 2, in car 1's
    // lee, -17 N: the stronger crossflow deepens the shelter it sits in).
    for (std::size_t c = 0; c < 2; ++c) {
      double sum = 0.0;
      int n = 0;
      for (std::size_t k = 0; k < hg.cars[c].t.size(); ++k)
        if (hg.cars[c].t[k] >= 1.3 && hg.cars[c].t[k] <= 1.9) sum += hg.cars[c].side[k] - hs.cars[c].side[k], ++n;
      std::printf("car %zu: mean side force over the gust %+.1f N above the constant wind's\n", c + 1, sum / n);
      if (c == 0) {
        EXPECT_GT(sum / n, 20.0);
      }
    }
    // The model records its runs' scenario inputs from their datasets (crosswind across the road
    // 8 and 12 m/s, no gust), and the gust scenario lies beyond what its campaign covers.
    ASSERT_EQ(model.sources.size(), 2u);
    ASSERT_EQ(model.sources[0].inputs.size(), base::kScenarioInputs);
    EXPECT_NEAR(model.sources[0].inputs[0], 8.0, 1e-9);
    EXPECT_NEAR(model.sources[1].inputs[0], 12.0, 1e-9);
    EXPECT_EQ(model.sources[0].inputs[5], 0.0);
    runtime::RomStudy gust_study(gust, model);
    gust_study.run();
    const runtime::StudySummary summary = gust_study.summary();
    ASSERT_TRUE(summary.coverage.available);
    EXPECT_EQ(summary.coverage.nearest, 0u);
    EXPECT_FALSE(summary.coverage.covered);
    ASSERT_EQ(summary.coverage.beyond_range.size(), 1u);
    EXPECT_EQ(summary.coverage.beyond_range.front(), "gust_amplitude");
    verify::VerifyOptions o = window();
    o.window_min = -1.6;  // the gust's part of the pass
    const verify::VerifyResult r = verify_against(gust, s.dataset, model, o);
    ASSERT_TRUE(r.baseline_available);
    for (const verify::CarScore& c : r.cars) {
      std::printf("%s gust: side RMS %.3f (quasi-steady %.3f), yaw moment %.3f (%.3f), drag %.3f (%.3f)\n", c.name.c_str(), c.side.rms,
                  c.qs_side.rms, c.yaw_moment.rms, c.qs_yaw_moment.rms, c.drag.rms, c.qs_drag.rms);
      EXPECT_TRUE(std::isfinite(c.side.rms) && std::isfinite(c.yaw_moment.rms)) << c.name;
    }
    {
      // `overtake verify --campaign --record`: the held-out scores go into the model file, and
      // `overtake model info` shows them; a run the model was trained on is refused as held out.
      // The gust run is held out from the fixture's model; its 12 m/s run is one of its training runs.
      SCOPED_TRACE("HeldOutScoresAreRecordedInTheModelAndARunItWasTrainedOnIsRefused");
      const fs::path dir = work_dir() / "held_out";
      fs::create_directories(dir / "runs" / "gust");
      fs::create_directories(dir / "runs" / "w12");
      fs::copy_file(s.dataset, dir / "runs" / "gust" / "held_gust.h5");
      fs::copy_file(f.datasets[1], dir / "runs" / "w12" / "held_w12.h5");
      const fs::path model_file = dir / "model.h5";
      fs::copy_file(f.model, model_file);
      fs::copy_file(rom_io::modes_path_for(f.model), rom_io::modes_path_for(model_file));
      const auto campaign = [&](const std::string& name, const std::string& runs) {
        const fs::path file = dir / (name + ".yaml");
        std::ofstream out(file);
        out << "kind: campaign\nname: held\nbase: " << (fs::path(OVERTAKE_SOURCE_DIR) / "data/scenarios/paper_overtaking.yaml").string()
            << "\nset:\n  cfd.grid: coarse\n  time.duration: 2.2\n  time.step: 0.004\n  cars[1].x_over_L: -4.0\n"
               "  output.snapshot_every_steps: 5\n  output.plots: false\nruns:\n" << runs;
        return file;
      };
      const fs::path held = campaign("held", "  - name: gust\n    set:\n      wind.speed: 8.0\n"
                                             "      wind.profile: {type: one_minus_cosine, start: 1.3, rise_time: 0.3, amplitude: 4.0}\n");
      const fs::path trained = campaign("trained", "  - name: w12\n    set:\n      wind.speed: 12.0\n");
      const auto run = [&](const std::string& args, const std::string& log) {
        const int st = std::system((std::string(OVERTAKE_BINARY) + " " + args + " > " + (dir / log).string() + " 2>&1").c_str());
        std::ifstream in(dir / log);
        return std::make_pair(WIFEXITED(st) ? WEXITSTATUS(st) : -1, std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()));
      };
      const std::string verify_args = " --rom " + model_file.string() + " --fom-dir " + (dir / "runs").string() +
                                      " --window-min -1.6 --window-max 0 --progress none --record";
      const auto rec = run("verify --campaign " + held.string() + verify_args + " --report " + (dir / "report").string(), "record.log");
      ASSERT_TRUE(rec.first == 0 || rec.first == 5) << rec.second;
      EXPECT_NE(rec.second.find("recorded 1 held-out run in"), std::string::npos) << rec.second;
      const rom::Model recorded = rom_io::read_model(model_file);
      ASSERT_EQ(recorded.held_out.runs.size(), 1u);
      const rom::HeldOutVerification::Run& hr = recorded.held_out.runs.front();
      EXPECT_EQ(recorded.held_out.campaign, "held");
      EXPECT_EQ(hr.name, "gust");
      ASSERT_EQ(hr.cars.size(), 2u);
      // The recorded scores are verify's: those of the function above, and the report's table.
      for (std::size_t c = 0; c < 2; ++c) {
        EXPECT_NEAR(hr.cars[c][1], r.cars[c].side.rms, 1e-12) << c;
        EXPECT_NEAR(hr.cars[c][2], r.cars[c].yaw_moment.rms, 1e-12) << c;
        EXPECT_NEAR(hr.cars[c][4], r.cars[c].qs_side.rms, 1e-12) << c;
      }
      {
        std::ifstream in(dir / "report" / "summary.md");
        const std::string md((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        char cell[32];
        std::snprintf(cell, sizeof cell, "| %.1f %% |", 100 * hr.cars[0][1]);
        EXPECT_NE(md.find(cell), std::string::npos) << cell << " in\n" << md;
      }
      EXPECT_EQ(recorded.held_out.window_min, -1.6);
      // The model's training provenance survives the rewrite, and what it computes is unchanged.
      const rom::Model original = rom_io::read_model(f.model);
      EXPECT_EQ(recorded.trained_utc, original.trained_utc);
      EXPECT_EQ(recorded.trained_build_version, original.trained_build_version);
      EXPECT_EQ(recorded.modes_fnv1a64, original.modes_fnv1a64);
      // The body's surface the datasets were run with is the model's, for the runtime to compare.
      EXPECT_EQ(original.cars[1].surface_fnv1a64, base::file_fingerprint(fs::path(OVERTAKE_SOURCE_DIR) / "data/geometry/sedan.stl"));
      EXPECT_EQ(recorded.cars[0].coefficient_map, original.cars[0].coefficient_map);
      const auto info = run("model info " + model_file.string(), "info.log");
      EXPECT_EQ(info.first, 0) << info.second;
      EXPECT_NE(info.second.find("held-out verification: campaign held, 1 run the model was not trained on"), std::string::npos) << info.second;
      EXPECT_NE(info.second.find("    gust "), std::string::npos) << info.second;
      const auto plain = run("model info " + f.model.string(), "plain.log");
      EXPECT_NE(plain.second.find("held-out verification: none recorded"), std::string::npos) << plain.second;
      // A run the model was trained on is not held out: refused, and the model is left as it was.
      const auto refused = run("verify --campaign " + trained.string() + verify_args + " --report " + (dir / "report2").string(), "refused.log");
      EXPECT_EQ(refused.first, 2) << refused.second;
      EXPECT_NE(refused.second.find("training run"), std::string::npos) << refused.second;
      EXPECT_EQ(rom_io::read_model(model_file).held_out.runs.front().name, "gust");
      // --record without --campaign: bad input.
      EXPECT_EQ(run("verify " + held.string() + " --rom " + model_file.string() + " --record", "one.log").first, 2);
    }
  }
}

