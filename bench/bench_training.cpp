// bench_training: (1) `overtake train` (leave-one-out CV included) on a synthetic campaign of six
// runs differing in crosswind speed and lateral spacing: counter train_seconds (target:
// at most 5 minutes on the default campaign). (2) The streaming SVD of a generated snapshot set
// ten times larger than its memory budget: counters data_gib, budget_gib, svd_peak_gib (the SVD's
// live arrays) and peak_rss_gib (the process's VmHWM). Sizes: OVERTAKE_BENCH_BUDGET_GIB (default
// 0.0625; 1 for the figure) and the data is 10x that.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <unistd.h>

#include "overtake/training/pod.hpp"
#include "overtake/training/synthetic.hpp"
#include "overtake/training/trainer.hpp"

using namespace overtake;

namespace {

double peak_rss_gib() {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == "VmHWM:") {
      double kib = 0;
      in >> kib;
      return kib / 1048576.0;
    }
  }
  return 0.0;
}

// Columns of a rank-8 travelling-wave field plus a little deterministic "noise", made on the fly.
class GeneratedColumns final : public training::ColumnSource {
 public:
  GeneratedColumns(Eigen::Index rows, Eigen::Index cols) : rows_(rows), cols_(cols) {}
  Eigen::Index rows() const override { return rows_; }
  Eigen::Index columns() const override { return cols_; }
  void read(Eigen::Index j, Eigen::Ref<Eigen::VectorXd> out) override {
    const double t = 0.05 * static_cast<double>(j);
    for (Eigen::Index i = 0; i < rows_; ++i) {
      const double x = static_cast<double>(i) / static_cast<double>(rows_);
      double v = 1.0;
      for (int k = 1; k <= 4; ++k) v += std::sin(2.0 * std::numbers::pi * k * (x - 0.1 * t)) / k;
      out(i) = v + 1e-3 * std::sin(12345.678 * static_cast<double>(i * 7 + j * 13));
    }
  }

 private:
  Eigen::Index rows_, cols_;
};

}  // namespace

static void BM_TrainSyntheticCampaign(benchmark::State& state) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("bench_training_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::vector<std::filesystem::path> datasets;
  int seed = 0;
  for (double wind : {6.0, 10.0, 14.0})
    for (double spacing : {0.75, 1.5}) {
      training::SyntheticDatasetOptions o;
      char name[32];
      std::snprintf(name, sizeof name, "w%02d_s%03d", static_cast<int>(wind), static_cast<int>(spacing * 100));
      o.scenario = name;
      o.crosswind_speed = wind;
      o.lateral_spacing = spacing;
      o.coefficient_noise = 0.002;
      o.seed = static_cast<std::uint32_t>(++seed);
      datasets.push_back(dir / (o.scenario + ".h5"));
      training::make_synthetic_dataset(o, datasets.back());
    }
  double seconds = 0.0;
  for (auto _ : state) {
    training::TrainOptions o;
    o.skip_start_seconds = 0.0;  // synthetic data has no start-up transient
    const training::TrainResult r = training::train(datasets, dir / "model.h5", o);
    seconds = r.seconds;
    benchmark::DoNotOptimize(r.model.cars.size());
  }
  state.counters["train_seconds"] = seconds;
  state.counters["runs"] = static_cast<double>(datasets.size());
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_TrainSyntheticCampaign)->Unit(benchmark::kSecond)->Iterations(1);

static void BM_StreamingSvdUnderBudget(benchmark::State& state) {
  const char* env = std::getenv("OVERTAKE_BENCH_BUDGET_GIB");
  const double budget_gib = env ? std::atof(env) : 0.0625;
  // Rows scale with the budget (1 GiB: 2.1 M rows, a 3-field 2D box of 700 k cells).
  const auto rows = static_cast<Eigen::Index>(budget_gib * 1073741824.0 / 512.0);
  const auto bytes_per_column = static_cast<double>(rows) * 8.0;
  const auto cols = static_cast<Eigen::Index>(std::ceil(10.0 * budget_gib * 1073741824.0 / bytes_per_column));
  GeneratedColumns source(rows, cols);
  training::StreamingOptions o;
  o.memory_budget_bytes = budget_gib * 1073741824.0;
  o.max_rank = 16;
  training::StreamingStats stats;
  for (auto _ : state) {
    const training::PodBasis b = training::streaming_pod(source, training::EnergyFraction{0.9999}, o, &stats);
    benchmark::DoNotOptimize(b.modes.data());
  }
  state.counters["data_gib"] = static_cast<double>(cols) * bytes_per_column / 1073741824.0;
  state.counters["budget_gib"] = budget_gib;
  state.counters["svd_peak_gib"] = stats.peak_bytes / 1073741824.0;
  state.counters["peak_rss_gib"] = peak_rss_gib();
  state.counters["chunk_columns"] = static_cast<double>(stats.chunk_columns);
}
BENCHMARK(BM_StreamingSvdUnderBudget)->Unit(benchmark::kSecond)->Iterations(1);

BENCHMARK_MAIN();
