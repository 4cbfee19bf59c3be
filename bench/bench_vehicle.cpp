// bench_vehicle: one car, 10 s of driving at 20 m/s with the aero load updated every exchange
// step: 1 ms (the coupled solver's and the model's step) and 4 ms (the runtime's faster path, one
// integration step of the sedan's max_step per exchange). The argument is the step in ms. Counter
// realtime_factor = simulated time / wall time. Target: >= 200 on one core.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>

#include "overtake/vehicle_io/spec_io.hpp"
#include "overtake/vehicle/vehicle.hpp"

using namespace overtake;

static void BM_VehicleTenSeconds(benchmark::State& state) {
  const vehicle::VehicleSpec spec =
      vehicle_io::load_vehicle_spec(std::string(OVERTAKE_SOURCE_DIR) + "/data/vehicles/sedan.yaml");
  vehicle::VehicleOptions options;
  options.speed = 20.0;
  const double duration = 10.0, dt = 1e-3 * static_cast<double>(state.range(0));
  options.exchange_step = dt;
  const long steps = std::lround(duration / dt);
  double wall = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    vehicle::Vehicle car(spec, options);  // construction and static equilibrium not timed
    state.ResumeTiming();
    const auto start = std::chrono::steady_clock::now();
    for (long n = 0; n < steps; ++n) {
      base::AeroLoads loads;  // a time-varying side force and yaw moment, as a CFD would send
      const double t = static_cast<double>(n) * dt;
      loads.force.y() = 800.0 * std::sin(2.0 * t);
      loads.moment.z() = 300.0 * std::sin(2.0 * t);
      car.set_aero_loads(loads);
      car.advance(dt);
    }
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    benchmark::DoNotOptimize(car.state());
  }
  state.counters["realtime_factor"] = duration * static_cast<double>(state.iterations()) / wall;
  state.counters["us_per_exchange"] = 1e6 * wall / (static_cast<double>(state.iterations()) * static_cast<double>(steps));
}
BENCHMARK(BM_VehicleTenSeconds)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
