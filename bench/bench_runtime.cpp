// bench_runtime: the ROM runtime on the shipped default model (data/rom/default.h5: quasi-steady
// maps and the remainder library of its training campaign), or, when that file is absent, on a
// model trained here from synthetic datasets at the 1 ms exchange step. Counters (targets):
//   realtime_factor  one 10 s two-car study, simulated / wall time of the steps (>= 100)
//   scenarios_per_s  a sweep of five-second two-car scenarios on 2 threads, construction included
//                    (>= 16.7, i.e. 1000 scenarios in 60 s)
// Each at the model's 1 ms exchange step and at 4 ms (the runtime's faster path: a whole multiple
// of the model's step, the ROM and the vehicle models stepped a quarter as often; its answers
// against 1 ms: tests/runtime, docs/runtime.md), the last argument in ms.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "overtake/io/scenario_io.hpp"
#include "overtake/runtime/output.hpp"
#include "overtake/runtime/study.hpp"
#include "overtake/runtime/sweep.hpp"
#include "overtake/training/synthetic.hpp"
#include "overtake/training/trainer.hpp"

using namespace overtake;
namespace fs = std::filesystem;

namespace {

fs::path bench_dir() { return fs::temp_directory_path() / ("overtake_bench_runtime_" + std::to_string(::getpid())); }

const rom::Model& model() {
  static const rom::Model m = [] {
    fs::create_directories(bench_dir());
    const fs::path shipped = fs::path(OVERTAKE_SOURCE_DIR) / "data/rom/default.h5";
    if (fs::exists(shipped)) {
      std::fprintf(stderr, "bench_runtime: model %s\n", shipped.c_str());
      return runtime::load_model(shipped);
    }
    std::fprintf(stderr, "bench_runtime: %s absent, a model trained on synthetic datasets\n", shipped.c_str());
    std::vector<fs::path> datasets;
    int i = 0;
    for (const auto& [wind, spacing] : {std::pair{6.0, 0.8}, std::pair{14.0, 1.4}}) {
      training::SyntheticDatasetOptions o;
      o.scenario = "bench" + std::to_string(i);
      o.crosswind_speed = wind;
      o.lateral_spacing = spacing;
      o.time_step = 1e-3;
      o.snapshot_every_steps = 40;
      o.nx = 12;
      o.ny = 6;
      o.n_stations = 16;
      o.seed = static_cast<std::uint32_t>(++i);
      datasets.push_back(bench_dir() / (o.scenario + ".h5"));
      training::make_synthetic_dataset(o, datasets.back());
    }
    training::TrainOptions t;
    t.skip_start_seconds = 0.0;  // synthetic data has no start-up transient
    t.cross_validation = false;
    t.write_report = false;
    training::train(datasets, bench_dir() / "model.h5", t);
    rom::Model trained = runtime::load_model(bench_dir() / "model.h5");
    // The synthetic remainder's input matrix B is identified per exchange step; at 1 ms its
    // feedback through the vehicles' own lateral motion is ten times the per-second gain of the
    // 10 ms datasets and drives the cars off the road. B = 0 keeps the cost of every step (the
    // product A r + B u is still evaluated) and keeps the cars on the road.
    for (rom::CarModel& car : trained.cars) car.B.setZero();
    return trained;
  }();
  return m;
}

std::string scenario_yaml(double duration, double step, const char* coupling = "two-way") {
  const std::string sedan = std::string(OVERTAKE_SOURCE_DIR) + "/data/vehicles/sedan.yaml";
  std::ostringstream s;
  s << "kind: overtaking\nname: bench\ntime: {step: " << step << ", duration: " << duration << "}\ncoupling: " << coupling << "\n"
    << "wind: {speed: 10.0, blows_toward_deg: 90, profile: {type: constant}}\ncars:\n"
    << "  - {name: car1, vehicle: " << sedan << ", speed: 20.0, y: 0.0, driver: {mode: lane_keeping}}\n"
    << "  - {name: car2, vehicle: " << sedan << ", speed: 30.0, x_over_L: -6.0, gap: 1.0, side: left, driver: {mode: lane_keeping}}\n"
    << "output: {directory: " << (bench_dir() / "out").string() << "}\n";
  return s.str();
}

}  // namespace

static void BM_TwoCarStudyTenSeconds(benchmark::State& state) {
  // range(0) = 1: uncoupled (no vehicle models), the runtime's own cost per step; range(1): the
  // exchange step [ms].
  const double step = 1e-3 * static_cast<double>(state.range(1));
  const base::Scenario sc =
      io::parse_scenario(scenario_yaml(10.0, step, state.range(0) ? "uncoupled" : "two-way"), "bench.yaml", bench_dir());
  (void)model();  // trained once, outside the timings
  double wall = 0.0, construct = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    const auto c0 = std::chrono::steady_clock::now();
    runtime::RomStudy study(sc, model());  // construction (specs, static equilibrium) not timed
    construct += std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
    state.ResumeTiming();
    const auto start = std::chrono::steady_clock::now();
    study.run();
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    benchmark::DoNotOptimize(study.car_state(0).y);
  }
  const double steps = std::round(10.0 / step) * static_cast<double>(state.iterations());
  state.counters["realtime_factor"] = 10.0 * static_cast<double>(state.iterations()) / wall;
  state.counters["us_per_step"] = 1e6 * wall / steps;
  state.counters["construct_ms"] = 1e3 * construct / static_cast<double>(state.iterations());
}
BENCHMARK(BM_TwoCarStudyTenSeconds)
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({0, 4})
    ->Args({1, 4})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

// The parts of one exchange step, per car: the ROM evaluation alone (quasi-steady coefficients,
// POD amplitudes and the DMDc remainder).
static void BM_RomStepPerCar(benchmark::State& state) {
  rom::RomState s = model().make_state(0);
  base::CarFeatures f;
  f.has_partner = true;
  f.x_over_L = -1.0;
  f.lateral_gap = 1.0;
  f.apparent_speed = 22.0;
  f.apparent_yaw = 0.45;
  f.dynamic_pressure = 300.0;
  double x = 0.0;
  for (auto _ : state) {
    f.x_over_L += 1e-6;
    x += model().step(0, f, s).side;
  }
  benchmark::DoNotOptimize(x);
}
BENCHMARK(BM_RomStepPerCar);

static void BM_SweepFiveSecondScenarios(benchmark::State& state) {
  (void)model();
  const fs::path dir = bench_dir() / ("sweep" + std::to_string(state.range(0)));
  fs::create_directories(dir);
  std::ofstream(dir / "base.yaml") << scenario_yaml(5.0, 1e-3 * static_cast<double>(state.range(0)));
  std::ofstream(dir / "sweep.yaml") << "kind: sweep\nname: bench\nbase: base.yaml\ngrid:\n"
                                       "  wind.speed: [4.0, 6.0, 8.0, 10.0, 12.0]\n  wind.blows_toward_deg: [60, 75, 90, 105]\n";
  const io::Study study = io::load_study(dir / "sweep.yaml");
  double wall = 0.0;
  long runs = 0, failed = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const auto rows = runtime::run_sweep(study, model(), 2);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    runs += static_cast<long>(rows.size());
    for (const auto& r : rows) {
      failed += r.error.empty() ? 0 : 1;
      if (!r.error.empty() && failed == 1) std::fprintf(stderr, "%s: %s\n", r.name.c_str(), r.error.c_str());
    }
    benchmark::DoNotOptimize(rows.data());
  }
  state.counters["scenarios_per_s"] = static_cast<double>(runs) / wall;
  state.counters["failed_runs"] = static_cast<double>(failed);
}
BENCHMARK(BM_SweepFiveSecondScenarios)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  fs::remove_all(bench_dir());
  return 0;
}
