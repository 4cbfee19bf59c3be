#include "overtake/training/trainer.hpp"

#include <hdf5.h>

#include <algorithm>
#include <numeric>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "overtake/base/input_file.hpp"
#include "overtake/base/error.hpp"
#include "overtake/io/plot.hpp"
#include "overtake/io/text_file.hpp"
#include "overtake/io/scenario_io.hpp"
#include "overtake/base/signal.hpp"
#include "overtake/base/scenario_inputs.hpp"
#include "overtake/io/scenario_inputs_io.hpp"
#include "overtake/io/snapshots.hpp"
#include "overtake/rom_io/model_file.hpp"

namespace overtake::training {

namespace {

// --- 1. Datasets -----------------------------------------------------------------------------

struct CarRun {
  Eigen::MatrixXd features;      // [n_steps, 11]
  Eigen::MatrixXd coefficients;  // [n_steps, 6]
  std::vector<std::int64_t> snapshot_steps;  // 1-based rows of the trimmed series
  std::int64_t snapshot_offset = 0;           // snapshots left out at the start (reader index = k + offset)
  // The start-up rows left out of the map's fit. They still count in the training envelope, since
  // every scenario of the campaign starts there and a runtime run of it should not be flagged for
  // that, and they are in the remainder library: the vehicles of the full-order runs felt the
  // start-up transient (through the load ramp), and a ROM run from the same start should too.
  Eigen::MatrixXd startup_features;
  Eigen::MatrixXd startup_coefficients;
  // The snapshots decoded once, as SnapshotColumns delivers them (field columns masked and
  // pressure-scaled, surface columns), when train() finds that the campaign's fit in
  // kSnapshotCacheBytes: cross-validation reads every run's snapshots four times per fold (field
  // and surface POD, their amplitudes), and HDF5's per-snapshot reads were a fifth of a training.
  bool cached = false;
  mutable bool filled = false;
  mutable Eigen::MatrixXd field_cache, surface_cache;  // [3 cells (u; v; p unscaled), n], [stations, n]
};

constexpr double kSnapshotCacheBytes = 4.0 * 1073741824.0;

struct Run {
  std::filesystem::path path;
  std::string scenario;
  // Runs of one scenario, replicas included (io::comparable_configuration): they are held out
  // together in cross-validation and in the remainder library's choice of reach, since a replica
  // left in would predict its sibling. A run without a recorded configuration is its own group.
  std::string group;
  std::unique_ptr<io::SnapshotReader> reader;
  std::vector<CarRun> cars;
  std::vector<double> time;
};

// The first step at which two cars touch: footprints overlapping across (lateral gap <= 0) within
// a car length of each other (|X/L| < 1). The full-order solver has no contact model, so nothing
// after it is aerodynamics; the rows from it on are left out. n_steps when they never touch.
std::int64_t first_contact(const io::SnapshotReader& r, std::int64_t n_steps) {
  std::int64_t first = n_steps;
  for (std::size_t c = 0; c < r.cars().size(); ++c) {
    const Eigen::MatrixXd f = r.features(c);
    for (Eigen::Index k = 0; k < std::min<Eigen::Index>(f.rows(), first); ++k)
      if (f(k, base::kHasPartner) > 0.5 && f(k, base::kLateralGap) <= 0.0 && std::abs(f(k, base::kXOverL)) < 1.0) {
        first = std::min<std::int64_t>(first, k);
        break;
      }
  }
  return first;
}

std::vector<Run> read_runs(const std::vector<std::filesystem::path>& paths, double skip_start_seconds, std::vector<std::string>& warnings) {
  std::vector<Run> runs;
  for (const auto& p : paths) {
    Run r;
    r.path = p;
    r.reader = std::make_unique<io::SnapshotReader>(p);
    r.scenario = r.reader->run().scenario;
    // A run that ended early at a recorded contact is complete; one that diverged, was
    // interrupted or is one segment of a run still in progress is not training data.
    if (const std::string& status = r.reader->run().status; status != "complete")
      throw base::InputError(p.string(), "status",
                             "the run's status is '" + status + "', expected 'complete': " +
                                 (status == "segment" ? std::string("this is one segment of a run in progress (train on its dataset when it ends)")
                                                      : std::string("resume or rerun it, or leave it out")));
    r.group = r.reader->run().configuration.empty() ? "file:" + p.string() : io::comparable_configuration(r.reader->run().configuration);
    r.time = r.reader->time();
    const auto all_steps = static_cast<std::int64_t>(r.time.size());
    const std::int64_t keep = first_contact(*r.reader, all_steps);
    if (keep < all_steps) {
      warnings.push_back("run '" + r.scenario + "' (" + p.string() + "): the cars touch at t = " +
                         std::to_string(r.time[static_cast<std::size_t>(keep)]) + " s; its " + std::to_string(all_steps - keep) +
                         " steps from there on are left out (the full-order solver has no contact model)");
      r.time.resize(static_cast<std::size_t>(keep));
    }
    // Leave out the start-up: the rows with t <= skip_start_seconds and their snapshots.
    std::int64_t skip = 0;
    while (skip < static_cast<std::int64_t>(r.time.size()) && r.time[static_cast<std::size_t>(skip)] <= skip_start_seconds + 1e-12) ++skip;
    if (skip >= static_cast<std::int64_t>(r.time.size()))
      throw base::InputError(p.string(), "/time", "the run is not longer than the start-up that training leaves out (" +
                                                     std::to_string(skip_start_seconds) + " s)");
    r.time.erase(r.time.begin(), r.time.begin() + skip);
    for (std::size_t c = 0; c < r.reader->cars().size(); ++c) {
      CarRun cr;
      const Eigen::MatrixXd f = r.reader->features(c), co = r.reader->coefficients(c);
      cr.features = f.middleRows(skip, keep - skip);
      cr.startup_features = f.topRows(skip);
      cr.startup_coefficients = co.topRows(skip);
      cr.coefficients = co.middleRows(skip, keep - skip);
      for (std::int64_t step : r.reader->snapshot_steps(c)) {
        if (step > keep) break;
        if (step <= skip) {
          ++cr.snapshot_offset;
          continue;
        }
        cr.snapshot_steps.push_back(step - skip);
      }
      r.cars.push_back(std::move(cr));
    }
    if (!runs.empty()) {
      const Run& first = runs.front();
      if (r.cars.size() != first.cars.size())
        throw base::InputError(p.string(), "/cars", "has " + std::to_string(r.cars.size()) + " cars, but " +
                                                        first.path.string() + " has " + std::to_string(first.cars.size()));
      if (std::abs(r.reader->run().time_step - first.reader->run().time_step) > 1e-12)
        throw base::InputError(p.string(), "time_step", "differs from " + first.path.string() + "'s: one exchange step per model");
      for (std::size_t c = 0; c < r.cars.size(); ++c)
        if (r.reader->run().fidelity != first.reader->run().fidelity && r.reader->cars()[c].name != first.reader->cars()[c].name)
          throw base::InputError(p.string(), "/cars", "its car " + std::to_string(c + 1) + " is '" + r.reader->cars()[c].name + "', " +
                                                          first.path.string() + "'s '" + first.reader->cars()[c].name + "': one car per slot");
      // The POD is of the runs of one fidelity (the base runs where there are two): their boxes.
      const auto same_fidelity = std::find_if(runs.begin(), runs.end(), [&](const Run& o) { return o.reader->run().fidelity == r.reader->run().fidelity; });
      if (same_fidelity != runs.end())
        for (std::size_t c = 0; c < r.cars.size(); ++c)
          if (r.reader->cars()[c].box.shape != same_fidelity->reader->cars()[c].box.shape ||
              r.reader->cars()[c].stations.rows() != same_fidelity->reader->cars()[c].stations.rows())
            throw base::InputError(p.string(), "/cars/" + r.reader->cars()[c].name + "/snapshots/box",
                                   "differs from " + same_fidelity->path.string() + "'s: the POD needs one sampling box per car");
    }
    runs.push_back(std::move(r));
  }
  return runs;
}

// --- 2. Snapshot columns ---------------------------------------------------------------------

// The snapshots of car `car` in the runs `which`, one column each; flow field or surface pressure.
class SnapshotColumns final : public ColumnSource {
 public:
  enum class Kind { field, surface };
  SnapshotColumns(const std::vector<Run>& runs, const std::vector<std::size_t>& which, std::size_t car, Kind kind,
                  double pressure_scale)
      : runs_(runs), car_(car), kind_(kind), pressure_scale_(pressure_scale) {
    for (std::size_t r : which)
      for (std::size_t k = 0; k < runs[r].cars[car].snapshot_steps.size(); ++k) index_.emplace_back(r, static_cast<std::int64_t>(k));
    const io::SnapshotCarInfo& info = runs[which.front()].reader->cars()[car];
    cells_ = static_cast<Eigen::Index>(info.box.cells());
    rows_ = kind == Kind::field ? 3 * cells_ : static_cast<Eigen::Index>(info.stations.rows());
  }
  Eigen::Index rows() const override { return rows_; }
  Eigen::Index columns() const override { return static_cast<Eigen::Index>(index_.size()); }
  void read(Eigen::Index j, Eigen::Ref<Eigen::VectorXd> out) override {
    const auto [r, k] = index_[static_cast<std::size_t>(j)];
    const CarRun& cr = runs_[r].cars[car_];
    const double scale = kind_ == Kind::field ? pressure_scale_ : 1.0;
    if (!cr.cached) {
      runs_[r].reader->read_snapshot(car_, k + cr.snapshot_offset, buffer_);
      decode(out, kind_, scale);
      return;
    }
    fill(r);
    if (kind_ == Kind::surface) {
      out = cr.surface_cache.col(k);
      return;
    }
    out = cr.field_cache.col(k);
    out.tail(cells_) *= scale;
  }
  /// Decodes every cached run of these columns now (each run's HDF5 read once), so that later
  /// reads touch memory only and may come from several threads.
  void fill_cache() {
    for (const auto& [r, k] : index_)
      if (runs_[r].cars[car_].cached) fill(r);
  }
  /// (run, step row) of column j.
  std::pair<std::size_t, std::int64_t> step_of(Eigen::Index j) const {
    const auto [r, k] = index_[static_cast<std::size_t>(j)];
    return {r, runs_[r].cars[car_].snapshot_steps[static_cast<std::size_t>(k)] - 1};
  }

 private:
  /// Run r's cache of this car, both kinds at once (the field's pressure unscaled), unless filled.
  void fill(std::size_t r) {
    const CarRun& cr = runs_[r].cars[car_];
    if (cr.filled) return;
    const auto n = static_cast<Eigen::Index>(cr.snapshot_steps.size());
    cr.field_cache.resize(3 * cells_, n);
    cr.surface_cache.resize(static_cast<Eigen::Index>(runs_[r].reader->cars()[car_].stations.rows()), n);
    for (Eigen::Index c = 0; c < n; ++c) {
      runs_[r].reader->read_snapshot(car_, c + cr.snapshot_offset, buffer_);
      decode(cr.field_cache.col(c), Kind::field, 1.0);
      decode(cr.surface_cache.col(c), Kind::surface, 1.0);
    }
    cr.filled = true;
  }
  /// The column of `kind` from the snapshot in buffer_.
  void decode(Eigen::Ref<Eigen::VectorXd> out, Kind kind, double scale) const {
    if (kind == Kind::surface) {
      for (Eigen::Index i = 0; i < out.size(); ++i) out(i) = buffer_.surface_pressure[static_cast<std::size_t>(i)];
      return;
    }
    for (Eigen::Index i = 0; i < cells_; ++i) {
      const auto s = static_cast<std::size_t>(i);
      const double m = buffer_.mask[s] ? 1.0 : 0.0;
      out(i) = m * buffer_.u[s];
      out(cells_ + i) = m * buffer_.v[s];
      out(2 * cells_ + i) = m * buffer_.p[s] * scale;
    }
  }
  const std::vector<Run>& runs_;
  std::size_t car_;
  Kind kind_;
  double pressure_scale_;
  std::vector<std::pair<std::size_t, std::int64_t>> index_;
  Eigen::Index cells_ = 0, rows_ = 0;
  io::CarSnapshot buffer_;
};

PodBasis pod_of(SnapshotColumns& source, const TrainOptions& o, bool may_stream) {
  if (may_stream && o.memory_budget_gib > 0.0) {
    StreamingOptions so;
    so.memory_budget_bytes = o.memory_budget_gib * 1073741824.0;
    so.max_rank = o.max_streaming_rank;
    return streaming_pod(source, o.truncation, so);
  }
  Eigen::MatrixXd X(source.rows(), source.columns());
  for (Eigen::Index j = 0; j < X.cols(); ++j) source.read(j, X.col(j));
  RandomizedOptions ro = o.randomized;
  ro.rank = o.max_streaming_rank;
  if (o.svd == SvdMethod::randomized || (o.svd == SvdMethod::automatic && randomized_pays(X.rows(), X.cols(), ro)))
    return randomized_pod(std::move(X), o.truncation, ro);
  return pod(X, o.truncation);
}

// Amplitudes of every column, and the (run, step) they belong to.
Eigen::MatrixXd amplitudes_of(SnapshotColumns& source, const PodBasis& basis) {
  Eigen::MatrixXd a(basis.rank(), source.columns());
  Eigen::VectorXd x(source.rows());
  for (Eigen::Index j = 0; j < source.columns(); ++j) {
    source.read(j, x);
    a.col(j) = basis.modes.transpose() * (x - basis.mean);
  }
  return a;
}

// --- 3-4. One car's model on a set of runs ---------------------------------------------------

struct CarFit {
  rom::CarModel model;
  rom_io::CarModes modes;
  std::vector<std::string> warnings;
};

Eigen::MatrixXd fit_map(const std::vector<rom::QuasiSteadyInputs>& in, const Eigen::MatrixXd& targets /*[n, k]*/,
                        const QuasiSteadyFitOptions& options) {
  Eigen::MatrixXd map(targets.cols(), static_cast<Eigen::Index>(rom::kQuasiSteadyParameters));
  for (Eigen::Index i = 0; i < targets.cols(); ++i) {
    const QuasiSteadyFit f = fit_quasi_steady(in, targets.col(i), options);
    for (std::size_t j = 0; j < rom::kQuasiSteadyParameters; ++j) map(i, static_cast<Eigen::Index>(j)) = f.parameters[j];
  }
  return map;
}

// The remainder library (rom/remainder_library.hpp) of one car slot from the runs `which`: each
// run's remainder C - Q(f) (start-up included), low-passed, resampled over X/L, keyed on the run's
// start and its gap's drift since. Forced-motion runs are left out (their remainder holds the
// response to a motion no other scenario has); so are runs on straight prescribed paths (uncoupled,
// one-way) when the library is keyed on the start alone (o.drift_scale = 0): such a run starts where
// the two-way run of its scenario starts, and the blend would average the two. So are runs without
// a partner or whose X/L does not move monotonically. The reach is chosen by leave-one-run-out
// among o.reach and the candidates below.
bool enters_library(const std::string& coupling, const LibraryOptions& o) {
  if (coupling == base::to_string(base::CouplingMode::two_way)) return true;
  if (coupling == base::to_string(base::CouplingMode::forced)) return false;
  return o.drift_scale > 0.0;  // uncoupled, one-way: the flow saw the straight paths
}

// One run's part of a car's remainder library, along its X/L (build_library).
struct LibrarySeries {
  std::string scenario, group;
  double dt = 0.0;
  std::vector<double> x;
  Eigen::MatrixXd features, coefficients;  // rows in time order
  Eigen::MatrixXd q;                       // the map Q(f) along the features [n, 6], time order
  std::array<std::vector<double>, 6> r;    // remainders, in increasing X/L
  std::vector<double> drift;               // gap minus the gap at the first step, in increasing X/L
};

// Run `run`'s series for car `car`'s library: its features and coefficients with the start-up,
// the map along them and the low-passed remainders; nullopt when the run does not enter the
// library (prescribed motion, no partner, X/L not monotone: then with a warning).
std::optional<LibrarySeries> library_series(const Run& run, std::size_t car, const Eigen::MatrixXd& map, const LibraryOptions& o,
                                            std::vector<std::string>& warnings) {
  const CarRun& cr = run.cars[car];
  const Eigen::Index n0 = cr.startup_features.rows(), n = n0 + cr.features.rows();
  LibrarySeries s;
  s.features.resize(n, cr.features.cols());
  s.coefficients.resize(n, cr.coefficients.cols());
  s.features << cr.startup_features, cr.features;
  s.coefficients << cr.startup_coefficients, cr.coefficients;
  if (!enters_library(run.reader->run().coupling, o) || n < 2) return std::nullopt;
  if (s.features.col(base::kHasPartner).minCoeff() < 0.5) return std::nullopt;
  s.scenario = run.scenario;
  s.group = run.group;
  s.dt = run.reader->run().time_step;
  for (Eigen::Index k = 0; k < n; ++k) s.x.push_back(s.features(k, base::kXOverL));
  const bool rising = s.x.back() > s.x.front();
  bool monotone = std::abs(s.x.back() - s.x.front()) > 0.1;
  for (Eigen::Index k = 1; k < n && monotone; ++k) {
    const double d = s.x[static_cast<std::size_t>(k)] - s.x[static_cast<std::size_t>(k - 1)];
    monotone = rising ? d > 0.0 : d < 0.0;
  }
  if (!monotone) {
    warnings.push_back("car '" + run.reader->cars()[car].name + "': run '" + run.scenario +
                       "' left out of the remainder library: its X/L does not move monotonically");
    return std::nullopt;
  }
  s.q.resize(n, 6);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::RowVectorXd row = s.features.row(k);
    const rom::QuasiSteadyInputs in = rom::quasi_steady_inputs(std::span<const double>(row.data(), static_cast<std::size_t>(row.size())));
    for (Eigen::Index c = 0; c < 6; ++c) {
      const Eigen::RowVectorXd p = map.row(c);
      s.q(k, c) = rom::quasi_steady(p.data(), in);
    }
  }
  for (std::size_t c = 0; c < 6; ++c) {
    const auto cc = static_cast<Eigen::Index>(c);
    std::vector<double> r(static_cast<std::size_t>(n));
    for (Eigen::Index k = 0; k < n; ++k) r[static_cast<std::size_t>(k)] = s.coefficients(k, cc) - s.q(k, cc);
    s.r[c] = base::lowpass(r, s.dt, o.cutoff_hz);
    if (!rising) std::reverse(s.r[c].begin(), s.r[c].end());
  }
  for (Eigen::Index k = 0; k < n; ++k) s.drift.push_back(s.features(k, base::kLateralGap) - s.features(0, base::kLateralGap));
  if (!rising) {
    std::reverse(s.drift.begin(), s.drift.end());
    std::reverse(s.x.begin(), s.x.end());
  }
  return s;
}

// The library of the kept runs on a grid in X/L of spacing o.dx: per run its start (gap, apparent
// yaw), where it covers, its six remainders and its drift there.
rom::RemainderLibrary assemble_library(const std::vector<LibrarySeries>& kept, const LibraryOptions& o) {
  rom::RemainderLibrary l;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const LibrarySeries& s : kept) {
    lo = std::min(lo, s.x.front());
    hi = std::max(hi, s.x.back());
  }
  l.dx = o.dx;
  l.x0 = std::floor(lo / o.dx) * o.dx;
  l.points = static_cast<Eigen::Index>(std::ceil((hi - l.x0) / o.dx)) + 1;
  l.gap_scale = o.gap_scale;
  l.yaw_scale = o.yaw_scale;
  l.nugget = o.nugget;
  l.drift_scale = o.drift_scale;
  l.reach = o.reach >= 0.0 ? o.reach : 0.0;
  l.cutoff_hz = o.cutoff_hz;
  const auto nr = static_cast<Eigen::Index>(kept.size());
  l.gap0.resize(nr);
  l.yaw0.resize(nr);
  l.covered = Eigen::MatrixXd::Zero(nr, l.points);
  l.values = Eigen::MatrixXd::Zero(6 * nr, l.points);
  if (l.drift_scale > 0.0) l.drift = Eigen::MatrixXd::Zero(nr, l.points);
  for (Eigen::Index i = 0; i < nr; ++i) {
    const LibrarySeries& s = kept[static_cast<std::size_t>(i)];
    l.runs.push_back(s.scenario);
    l.gap0(i) = s.features(0, base::kLateralGap);
    l.yaw0(i) = s.features(0, base::kApparentYaw);
    for (Eigen::Index k = 0; k < l.points; ++k) {
      const double x = l.x0 + static_cast<double>(k) * l.dx;
      if (x < s.x.front() || x > s.x.back()) continue;
      l.covered(i, k) = 1.0;
      for (Eigen::Index c = 0; c < 6; ++c) l.values(6 * i + c, k) = base::interpolate(s.x, s.r[static_cast<std::size_t>(c)], x);
      if (l.drift_scale > 0.0) l.drift(i, k) = base::interpolate(s.x, s.drift, x);
    }
  }
  return l;
}

// Leave one run out (with its replicas): how well do its neighbours' remainders, at each reach,
// predict its loads (the map plus the blend, along its own features)? Scored as the verification
// scores: RMS over the range of C_D, C_S and C_Mz for -2 <= X/L <= 2 after a 3 Hz low-pass, mean
// over the runs. Sets l.reach to the best candidate and l.reach_scores to every candidate's score.
void choose_reach(const std::vector<LibrarySeries>& kept, rom::RemainderLibrary& l) {
  const auto nr = static_cast<Eigen::Index>(kept.size());
  const std::array<double, 6> candidates{0.0, 0.25, 0.5, 1.0, 2.0, 4.0};
  const std::array<Eigen::Index, 3> cols{0, 1, 5};  // C_D, C_S, C_Mz
  std::vector<std::array<std::vector<double>, 3>> truth(kept.size());  // the runs' filtered coefficients
  for (std::size_t i = 0; i < kept.size(); ++i)
    for (std::size_t q = 0; q < 3; ++q) {
      const Eigen::VectorXd col = kept[i].coefficients.col(cols[q]);
      truth[i][q] = base::lowpass(std::vector<double>(col.data(), col.data() + col.size()), kept[i].dt, 3.0);
    }
  l.reach_scores.resize(static_cast<Eigen::Index>(candidates.size()), 2);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t ci = 0; ci < candidates.size(); ++ci) {
    double total = 0.0;
    int scored = 0;
    for (Eigen::Index i = 0; i < nr; ++i) {
      const LibrarySeries& s = kept[static_cast<std::size_t>(i)];
      rom::RemainderLibrary without = l;
      for (Eigen::Index j = 0; j < nr; ++j)
        if (kept[static_cast<std::size_t>(j)].group == s.group) without.covered.row(j).setZero();
      without.reach = candidates[ci];
      const Eigen::Index n = s.features.rows();
      std::array<std::vector<double>, 3> pred;
      for (Eigen::Index k = 0; k < n; ++k) {
        std::array<double, 6> c{};
        for (Eigen::Index j = 0; j < 6; ++j) c[static_cast<std::size_t>(j)] = s.q(k, j);
        without.add_to(s.features(k, base::kXOverL), l.gap0(i), l.yaw0(i), s.features(k, base::kLateralGap), c);
        for (std::size_t q = 0; q < 3; ++q) pred[q].push_back(c[static_cast<std::size_t>(cols[q])]);
      }
      for (std::size_t q = 0; q < 3; ++q) {
        const std::vector<double> a = base::lowpass(pred[q], s.dt, 3.0);
        const std::vector<double>& b = truth[static_cast<std::size_t>(i)][q];
        double sq = 0.0, bmin = std::numeric_limits<double>::infinity(), bmax = -bmin;
        int m = 0;
        for (Eigen::Index k = 0; k < n; ++k) {
          if (std::abs(s.features(k, base::kXOverL)) > 2.0) continue;
          const auto kk = static_cast<std::size_t>(k);
          sq += (a[kk] - b[kk]) * (a[kk] - b[kk]);
          bmin = std::min(bmin, b[kk]);
          bmax = std::max(bmax, b[kk]);
          ++m;
        }
        if (m > 1 && bmax > bmin) {
          total += std::sqrt(sq / m) / (bmax - bmin);
          ++scored;
        }
      }
    }
    if (scored == 0)
      throw base::InputError("", "datasets", "no training run covers the window the remainder library is scored on (-2 <= X/L <= 2, "
                                             "over at least two steps with a varying load): run the campaign's scenarios through that "
                                             "window, or train with --remainder dmdc or none");
    const double score = total / scored;
    l.reach_scores(static_cast<Eigen::Index>(ci), 0) = candidates[ci];
    l.reach_scores(static_cast<Eigen::Index>(ci), 1) = score;
    if (score < best - 1e-12) {
      best = score;
      l.reach = candidates[ci];
    }
  }
}

rom::RemainderLibrary build_library(const std::vector<Run>& runs, const std::vector<std::size_t>& which, std::size_t car,
                                    const Eigen::MatrixXd& map, const LibraryOptions& o, std::vector<std::string>& warnings) {
  std::vector<LibrarySeries> kept;
  for (std::size_t ri : which)
    if (std::optional<LibrarySeries> s = library_series(runs[ri], car, map, o, warnings)) kept.push_back(std::move(*s));
  if (kept.empty()) return {};
  rom::RemainderLibrary l = assemble_library(kept, o);
  if (kept.size() >= 2 && o.reach < 0.0) choose_reach(kept, l);
  return l;
}

// Step 4 with remainder: dmdc: the remainder r = C - Q(f) of every run of `which` as snapshot
// pairs (r_k, r_k+1) with the control inputs u_k, and the DMDc of r_k+1 = A r_k + B u_k
// (Proctor, Brunton & Kutz 2016), unstable eigenvalues handled as o.eigenvalues says. `in` holds
// the map's inputs of every step, run after run.
void fit_dmdc_remainder(const std::vector<Run>& runs, const std::vector<std::size_t>& which, std::size_t car,
                        const std::vector<rom::QuasiSteadyInputs>& in, const TrainOptions& o, rom::CarModel& m,
                        std::vector<std::string>& warnings) {
  Eigen::Index pairs = 0;
  for (std::size_t r : which) pairs += runs[r].cars[car].features.rows() - 1;
  Eigen::MatrixXd X(6, pairs), Y(6, pairs), U(static_cast<Eigen::Index>(rom::kControlInputs), pairs);
  Eigen::Index col = 0, offset = 0;
  for (std::size_t r : which) {
    const CarRun& cr = runs[r].cars[car];
    const Eigen::Index n = cr.features.rows();
    Eigen::MatrixXd R(6, n);
    for (Eigen::Index k = 0; k < n; ++k) {
      for (Eigen::Index i = 0; i < 6; ++i) {
        const Eigen::RowVectorXd p = m.coefficient_map.row(i);
        R(i, k) = cr.coefficients(k, i) - rom::quasi_steady(p.data(), in[static_cast<std::size_t>(offset + k)]);
      }
    }
    for (Eigen::Index k = 0; k + 1 < n; ++k, ++col) {
      X.col(col) = R.col(k);
      Y.col(col) = R.col(k + 1);
      const Eigen::RowVectorXd row = cr.features.row(k);
      const auto u = rom::control_inputs(base::from_feature_row(std::span<const double>(row.data(), static_cast<std::size_t>(row.size()))));
      U.col(col) << u[0], u[1];
    }
    offset += n;
  }
  const DmdcResult d = dmdc(X, Y, U, Rank{8}, Rank{6}, o.eigenvalues);
  m.A = d.A;
  m.B = d.B;
  m.eigenvalues = d.eigenvalues;
  m.unstable_eigenvalues_projected = d.report.handled;
  if (d.report.handled > 0) {
    std::ostringstream w;
    w << "car '" << m.name << "': " << d.report.handled << " unstable DMDc eigenvalue(s) handled (largest |lambda| = ";
    double largest = 0.0;
    for (const auto& l : d.report.unstable) largest = std::max(largest, std::abs(l));
    w << largest << ")";
    warnings.push_back(w.str());
  }
}

CarFit fit_car(const std::vector<Run>& runs, const std::vector<std::size_t>& which, std::size_t car, const TrainOptions& o,
               double pressure_scale) {
  CarFit out;
  rom::CarModel& m = out.model;
  const io::SnapshotCarInfo& info = runs[which.front()].reader->cars()[car];
  m.name = info.name;
  m.frontal_area = info.body.frontal_area;
  m.wheelbase = info.body.wheelbase;
  m.length = info.body.length;
  m.width = info.body.width;
  m.height = info.body.height;
  m.outline_fnv1a64 = info.outline_fingerprint;
  m.surface_fnv1a64 = info.surface_fingerprint;

  // 2. POD of the flow field and of the surface pressure.
  SnapshotColumns fields(runs, which, car, SnapshotColumns::Kind::field, pressure_scale);
  SnapshotColumns surface(runs, which, car, SnapshotColumns::Kind::surface, 1.0);
  const PodBasis field_pod = pod_of(fields, o, true);
  const PodBasis surface_pod = pod_of(surface, o, false);
  const int rf = std::min(field_pod.rank(), o.max_mapped_modes), rs = std::min(surface_pod.rank(), o.max_mapped_modes);
  const Eigen::MatrixXd field_a = amplitudes_of(fields, field_pod).topRows(rf);
  const Eigen::MatrixXd surface_a = amplitudes_of(surface, surface_pod).topRows(rs);
  m.field_dofs = fields.rows();
  m.surface_dofs = surface.rows();
  m.field_singular_values = field_pod.singular_values;
  m.surface_singular_values = surface_pod.singular_values;
  m.field_energy = field_pod.singular_values.head(rf).squaredNorm() / std::max(field_pod.total_energy, 1e-300);
  m.surface_energy = surface_pod.singular_values.head(rs).squaredNorm() / std::max(surface_pod.total_energy, 1e-300);
  out.modes = {info.name, info.box.shape, field_pod.mean, field_pod.modes.leftCols(rf), surface_pod.mean,
               surface_pod.modes.leftCols(rs)};

  // 3. Quasi-steady maps: coefficients at every step, amplitudes at the snapshot steps.
  std::vector<rom::QuasiSteadyInputs> in;
  Eigen::Index n_steps = 0;
  for (std::size_t r : which) n_steps += runs[r].cars[car].features.rows();
  Eigen::MatrixXd C(n_steps, static_cast<Eigen::Index>(rom::kCoefficients));
  for (std::size_t r : which) {
    const CarRun& cr = runs[r].cars[car];
    for (Eigen::Index k = 0; k < cr.features.rows(); ++k) {
      const Eigen::RowVectorXd row = cr.features.row(k);
      C.row(static_cast<Eigen::Index>(in.size())) = cr.coefficients.row(k);
      in.push_back(rom::quasi_steady_inputs(std::span<const double>(row.data(), static_cast<std::size_t>(row.size()))));
      m.envelope.include(std::span<const double>(row.data(), static_cast<std::size_t>(row.size())));
    }
  }
  for (std::size_t r : which) {
    const Eigen::MatrixXd& s = runs[r].cars[car].startup_features;
    for (Eigen::Index k = 0; k < s.rows(); ++k) {
      const Eigen::RowVectorXd row = s.row(k);
      m.envelope.include(std::span<const double>(row.data(), static_cast<std::size_t>(row.size())));
    }
  }
  m.coefficient_map = fit_map(in, C, o.fit);
  std::vector<rom::QuasiSteadyInputs> snap_in;
  for (Eigen::Index j = 0; j < fields.columns(); ++j) {
    const auto [r, k] = fields.step_of(j);
    const Eigen::RowVectorXd row = runs[r].cars[car].features.row(static_cast<Eigen::Index>(k));
    snap_in.push_back(rom::quasi_steady_inputs(std::span<const double>(row.data(), static_cast<std::size_t>(row.size()))));
  }
  QuasiSteadyFitOptions amplitude_fit = o.fit;
  m.field_amplitude_map = fit_map(snap_in, field_a.transpose(), amplitude_fit);
  m.surface_amplitude_map = fit_map(snap_in, surface_a.transpose(), amplitude_fit);

  // 4. The remainder r = C - Q(f): a library of the runs' remainders, a DMDc, or nothing.
  if (o.remainder == RemainderModel::library) {
    m.library = build_library(runs, which, car, m.coefficient_map, o.library, out.warnings);
    m.A = Eigen::MatrixXd::Zero(6, 6);
    m.B = Eigen::MatrixXd::Zero(6, static_cast<Eigen::Index>(rom::kControlInputs));
    m.eigenvalues = Eigen::VectorXcd::Zero(6);
    return out;
  }
  if (o.remainder == RemainderModel::none) {
    m.A = Eigen::MatrixXd::Zero(6, 6);
    m.B = Eigen::MatrixXd::Zero(6, static_cast<Eigen::Index>(rom::kControlInputs));
    m.eigenvalues = Eigen::VectorXcd::Zero(6);
    return out;
  }
  fit_dmdc_remainder(runs, which, car, in, o, m, out.warnings);
  return out;
}

// --- 5. Evaluation on a held-out run ----------------------------------------------------------

struct Prediction {
  std::vector<double> t;
  std::array<std::vector<double>, 3> fom, rom;  // drag, side, yaw
};

RunError evaluate(const rom::Model& model, std::size_t car, const std::vector<Run>& runs, std::size_t run_index,
                  const rom_io::CarModes& modes, double pressure_scale, Prediction* prediction) {
  const Run& run = runs[run_index];
  const CarRun& cr = run.cars[car];
  rom::RomState state = model.make_state(car);
  RunError e;
  e.scenario = run.scenario;
  e.car = model.cars[car].name;
  const std::array<Eigen::Index, 3> column = {0, 1, 5};
  std::array<double, 3> sse{}, lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  std::vector<Eigen::VectorXd> field_amplitudes(static_cast<std::size_t>(cr.features.rows()));
  for (Eigen::Index k = 0; k < cr.features.rows(); ++k) {
    const Eigen::RowVectorXd row = cr.features.row(k);
    const base::CarFeatures f = base::from_feature_row(std::span<const double>(row.data(), static_cast<std::size_t>(row.size())));
    const base::AeroCoefficients c = model.step(car, f, state);
    field_amplitudes[static_cast<std::size_t>(k)] = state.field_amplitudes;
    const std::array<double, 3> predicted = {c.drag, c.side, c.yaw};
    for (std::size_t i = 0; i < 3; ++i) {
      const double truth = cr.coefficients(k, column[i]);
      const double err = predicted[i] - truth;
      sse[i] += err * err;
      e.max_abs[i] = std::max(e.max_abs[i], std::abs(err));
      lo[i] = std::min(lo[i], truth);
      hi[i] = std::max(hi[i], truth);
      if (prediction) {
        prediction->fom[i].push_back(truth);
        prediction->rom[i].push_back(predicted[i]);
      }
    }
    if (prediction) prediction->t.push_back(run.time[static_cast<std::size_t>(k)]);
  }
  const auto n = static_cast<double>(cr.features.rows());
  for (std::size_t i = 0; i < 3; ++i) {
    e.rms[i] = std::sqrt(sse[i] / n);
    e.normalised[i] = e.rms[i] / std::max(hi[i] - lo[i], 1e-12);
  }
  // Flow field: the quasi-steady amplitudes through the fold's own modes.
  SnapshotColumns fields(runs, {run_index}, car, SnapshotColumns::Kind::field, pressure_scale);
  Eigen::VectorXd x(fields.rows());
  double sum = 0.0;
  for (Eigen::Index j = 0; j < fields.columns(); ++j) {
    fields.read(j, x);
    const auto step = static_cast<std::size_t>(fields.step_of(j).second);
    const Eigen::VectorXd estimate = modes.field_mean + modes.field_modes * field_amplitudes[step];
    sum += (x - estimate).norm() / std::max(x.norm(), 1e-300);
  }
  e.field_error = fields.columns() > 0 ? sum / static_cast<double>(fields.columns()) : 0.0;
  return e;
}

// --- 6. Model, report ------------------------------------------------------------------------

const char* remainder_name(RemainderModel r) {
  switch (r) {
    case RemainderModel::library: return "library";
    case RemainderModel::dmdc: return "dmdc";
    case RemainderModel::none: return "none";
  }
  return "?";
}

std::string settings_yaml(const TrainOptions& o, const std::vector<Run>& runs) {
  std::ostringstream y;
  y << "training:\n";
  if (const auto* r = std::get_if<Rank>(&o.truncation)) y << "  truncation: {rank: " << r->value << "}\n";
  else y << "  truncation: {energy_fraction: " << std::get<EnergyFraction>(o.truncation).value << "}\n";
  y << "  memory_budget_gib: " << o.memory_budget_gib << "\n"
    << "  max_streaming_rank: " << o.max_streaming_rank << "\n"
    << "  svd: {method: " << (o.svd == SvdMethod::exact ? "exact" : o.svd == SvdMethod::randomized ? "randomized" : "auto")
    << ", oversampling: " << o.randomized.oversampling << ", power_iterations: " << o.randomized.power_iterations
    << ", seed: " << o.randomized.seed << "}\n"
    << "  cross_validation: " << (o.cross_validation ? "true" : "false") << "\n"
    << "  max_mapped_modes: " << o.max_mapped_modes << "\n"
    << "  field_vector: \"[u; v; p / (rho U_ref)], mask applied\"\n"
    << "  reference_speed: " << o.reference_speed << "\n"
    << "  quasi_steady: {huber_scale: " << o.fit.huber_scale << ", regularization: " << o.fit.regularization
    << ", max_iterations: " << o.fit.max_iterations << ", max_samples: " << o.fit.max_samples << "}\n"
    << "  remainder: " << remainder_name(o.remainder) << "\n";
  if (o.remainder == RemainderModel::library)
    y << "  library: {dx: " << o.library.dx << ", gap_scale: " << o.library.gap_scale << ", yaw_scale: " << o.library.yaw_scale
      << ", nugget: " << o.library.nugget << ", drift_scale: " << o.library.drift_scale << ", reach: "
      << (o.library.reach >= 0.0 ? std::to_string(o.library.reach) : std::string("leave-one-run-out")) << ", cutoff_hz: " << o.library.cutoff_hz
      << (o.library.drift_scale > 0.0 ? ", forced_runs: map only}\n" : ", forced_uncoupled_one-way_runs: map only}\n");
  if (o.remainder == RemainderModel::dmdc)
    y << "  dmdc: {state: coefficient remainder (6), inputs: [own_lateral_velocity/apparent_speed, partner_lateral_velocity/apparent_speed],"
      << " unstable: " << (o.eigenvalues.policy == UnstablePolicy::remove ? "remove" : "project_inside_unit_circle")
      << ", projected_modulus: " << o.eigenvalues.projected_modulus << "}\n";
  y << "  datasets:\n";
  for (const Run& r : runs) y << "    - " << r.path.string() << "\n";
  return y.str();
}

struct FoldModel {
  rom::Model model;
  std::vector<rom_io::CarModes> modes;
  std::vector<std::string> warnings;
};

FoldModel fit_fold(const std::vector<Run>& runs, const std::vector<std::size_t>& which, const TrainOptions& o, double pressure_scale,
                   const std::function<void()>& car_done) {
  FoldModel f;
  f.model.time_step = runs[which.front()].reader->run().time_step;
  f.model.reference_length = runs[which.front()].reader->run().reference_length;
  for (std::size_t c = 0; c < runs[which.front()].cars.size(); ++c) {
    CarFit fit = fit_car(runs, which, c, o, pressure_scale);
    f.model.cars.push_back(std::move(fit.model));
    f.modes.push_back(std::move(fit.modes));
    f.warnings.insert(f.warnings.end(), fit.warnings.begin(), fit.warnings.end());
    car_done();
  }
  return f;
}

std::string fixed(double v, int digits = 4) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

// The report's POD section: the energy decay of every car's field and surface modes.
void report_pod(std::ostream& md, const std::filesystem::path& dir, const FoldModel& final_model, const TrainOptions& o) {
  // Singular-value energy decay of the final model.
  io::Figure energy;
  energy.title = "POD energy decay (all datasets)";
  io::Panel& pf = energy.add_panel("mode number [-]", "1 - captured energy [-]", "flow field [u; v; p / (rho U_ref)]");
  io::Panel& ps = energy.add_panel("mode number [-]", "1 - captured energy [-]", "surface pressure");
  pf.log_y = ps.log_y = true;
  md << "## POD\n\n| car | field dofs | field modes kept | field energy | surface stations | surface modes | surface energy |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (const rom::CarModel& m : final_model.model.cars) {
    for (int which = 0; which < 2; ++which) {
      const Eigen::VectorXd& s = which == 0 ? m.field_singular_values : m.surface_singular_values;
      // The data's whole energy, from the kept modes' share of it: a randomized SVD computes only
      // the leading singular values, so their sum is not the total.
      const Eigen::Index kept = std::min<Eigen::Index>(which == 0 ? m.field_amplitude_map.rows() : m.surface_amplitude_map.rows(), s.size());
      const double share = which == 0 ? m.field_energy : m.surface_energy;
      const double total = std::max(s.squaredNorm(), share > 0.0 && kept > 0 ? s.head(kept).squaredNorm() / share : 0.0);
      std::vector<double> x, y;
      double sum = 0.0;
      for (Eigen::Index i = 0; i < s.size(); ++i) {
        sum += s(i) * s(i);
        x.push_back(static_cast<double>(i + 1));
        y.push_back(std::max(1.0 - sum / std::max(total, 1e-300), 1e-16));
      }
      (which == 0 ? pf : ps).add_line(m.name, x, y);
    }
    md << "| " << m.name << " | " << m.field_dofs << " | " << m.field_amplitude_map.rows() << " | " << fixed(m.field_energy, 6)
       << " | " << m.surface_dofs << " | " << m.surface_amplitude_map.rows() << " | " << fixed(m.surface_energy, 6) << " |\n";
  }
  io::write_png(energy, dir / "pod_energy.png");
  md << "\nSVD: " << (o.svd == SvdMethod::exact ? "exact (BDCSVD), every singular value"
                      : o.svd == SvdMethod::randomized ? "randomized (Halko, Martinsson & Tropp 2011)"
                                                       : "auto: randomized (Halko, Martinsson & Tropp 2011) where its sketch of " +
                                                             std::to_string(o.max_streaming_rank + o.randomized.oversampling) +
                                                             " columns is at most a quarter of min(dofs, snapshots), exact (BDCSVD) elsewhere")
     << "; a randomized SVD finds the first " << o.max_streaming_rank << " singular values (sketch of "
     << o.max_streaming_rank + o.randomized.oversampling << " columns, " << o.randomized.power_iterations
     << " power iterations), the energy fractions refer to the data's whole energy.\n";
}

// The report's remainder section: what models the coefficients beyond the map, and the warnings.
void report_remainder(std::ostream& md, const TrainResult& result, const FoldModel& final_model, const TrainOptions& o) {
  md << "\n![POD energy decay](pod_energy.png)\n\n## Remainder beyond the map\n\n";
  if (o.remainder == RemainderModel::none)
    md << "None (`--remainder none`): the quasi-steady map alone gives the coefficients; the cars' own motion enters "
          "through the apparent yaw angle it reads.\n";
  if (o.remainder == RemainderModel::library) {
    const std::string key = o.library.drift_scale > 0.0
                                ? "keyed on the start and the gap's drift since (scale " + fixed(o.library.drift_scale, 2) +
                                      " m); forced-motion runs teach the map only"
                                : std::string("keyed on the start; forced, uncoupled and one-way runs teach the map only");
    for (const rom::CarModel& m : final_model.model.cars)
      md << "- " << m.name << ": remainder library of " << m.library.runs.size() << " runs over X/L " << fixed(m.library.x0, 2)
         << " to " << fixed(m.library.x0 + static_cast<double>(m.library.points - 1) * m.library.dx, 2) << " (" << m.library.points
         << " points), low-passed at " << fixed(m.library.cutoff_hz, 1) << " Hz, " << key << "; reach R = " << fixed(m.library.reach, 2)
         << "\n";
  }
  if (o.remainder == RemainderModel::library) {
    md << "\nLeave-one-run-out choice of the reach (mean RMS error / range of C_D, C_S, C_Mz over -2 <= X/L <= 2 after a 3 Hz "
          "low-pass, each run predicted from the others; R = 0: the training scenarios only, the map alone elsewhere):\n\n| car |";
    const rom::CarModel& first = final_model.model.cars.front();
    for (Eigen::Index i = 0; i < first.library.reach_scores.rows(); ++i) md << " R = " << fixed(first.library.reach_scores(i, 0), 2) << " |";
    md << "\n|---|";
    for (Eigen::Index i = 0; i < first.library.reach_scores.rows(); ++i) md << "---|";
    md << "\n";
    for (const rom::CarModel& m : final_model.model.cars) {
      md << "| " << m.name << " |";
      for (Eigen::Index i = 0; i < m.library.reach_scores.rows(); ++i) md << " " << fixed(m.library.reach_scores(i, 1), 4) << " |";
      md << "\n";
    }
  }
  for (const rom::CarModel& m : final_model.model.cars) {
    if (o.remainder != RemainderModel::dmdc) break;
    double largest = 0.0;
    for (Eigen::Index i = 0; i < m.eigenvalues.size(); ++i) largest = std::max(largest, std::abs(m.eigenvalues(i)));
    md << "- " << m.name << ": largest |lambda| = " << fixed(largest, 5) << ", unstable eigenvalues handled: "
       << m.unstable_eigenvalues_projected << "\n";
  }
  for (const auto& w : result.warnings) md << "- warning: " << w << "\n";
}

// Where the cross-validated error is largest: per load, the worst runs with their scenario
// inputs, and per scenario input the mean error of the runs in the lower and the upper half of
// its range (what `overtake campaign suggest` refines, docs/scenarios.md).
void report_error_regions(std::ostream& md, const rom::Model& model) {
  const std::size_t n = model.sources.size();
  for (const rom::SourceDataset& s : model.sources)
    if (s.cross_validation_error.size() < 3 || s.inputs.size() != base::kScenarioInputs) return;
  const std::array<const char*, 3> loads = {"drag", "side force", "yaw moment"};
  auto error = [&](std::size_t run, std::size_t load) {
    double worst = 0.0;
    const std::vector<double>& e = model.sources[run].cross_validation_error;
    for (std::size_t c = 0; 3 * c + load < e.size(); ++c) worst = std::max(worst, e[3 * c + load]);
    return worst;
  };
  md << "### Where the error is largest\n\nThe runs of the largest cross-validated error per load (largest over the cars, RMS / "
        "the campaign's peak-to-peak of the load), with their scenario inputs (";
  for (std::size_t k = 0; k < base::kScenarioInputs; ++k)
    md << base::kScenarioInputNames[k] << " [" << base::kScenarioInputUnits[k] << "]" << (k + 1 < base::kScenarioInputs ? ", " : "");
  md << "):\n\n";
  for (std::size_t load = 0; load < 3; ++load) {
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return error(a, load) > error(b, load); });
    md << "- " << loads[load] << ":";
    for (std::size_t i = 0; i < std::min<std::size_t>(3, n); ++i) {
      const rom::SourceDataset& s = model.sources[order[i]];
      md << (i ? ";" : "") << " " << s.scenario << " " << fixed(100.0 * error(order[i], load), 1) << " % at (";
      for (std::size_t k = 0; k < base::kScenarioInputs; ++k)
        md << (std::isnan(s.inputs[k]) ? std::string("-") : fixed(s.inputs[k], 3)) << (k + 1 < base::kScenarioInputs ? ", " : ")");
    }
    md << "\n";
  }
  md << "\nMean error of the runs in the lower and the upper half of each input's range (drag / side force / yaw moment, %):\n\n"
     << "| input | lower half | upper half |\n|---|---|---|\n";
  for (std::size_t k = 0; k < base::kScenarioInputs; ++k) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const rom::SourceDataset& s : model.sources)
      if (std::isfinite(s.inputs[k])) lo = std::min(lo, s.inputs[k]), hi = std::max(hi, s.inputs[k]);
    if (!(hi > lo)) continue;
    const double mid = 0.5 * (lo + hi);
    std::array<double, 3> sum_lo{}, sum_hi{};
    int n_lo = 0, n_hi = 0;
    for (std::size_t r = 0; r < n; ++r) {
      const double x = model.sources[r].inputs[k];
      if (!std::isfinite(x)) continue;
      auto& sum = x < mid ? sum_lo : sum_hi;
      (x < mid ? n_lo : n_hi)++;
      for (std::size_t load = 0; load < 3; ++load) sum[load] += error(r, load);
    }
    auto cell = [&](const std::array<double, 3>& sum, int count) {
      if (count == 0) return std::string("no runs");
      return fixed(100.0 * sum[0] / count, 1) + " / " + fixed(100.0 * sum[1] / count, 1) + " / " + fixed(100.0 * sum[2] / count, 1) +
             " (" + std::to_string(count) + " runs)";
    };
    md << "| " << base::kScenarioInputNames[k] << " " << fixed(lo, 3) << " .. " << fixed(hi, 3) << " | " << cell(sum_lo, n_lo) << " | "
       << cell(sum_hi, n_hi) << " |\n";
  }
  md << "\n";
}

// The report's cross-validation section: the table and one figure per held-out run.
void report_cross_validation(std::ostream& md, const std::filesystem::path& dir, const TrainResult& result, const FoldModel& final_model,
                             const std::vector<Run>& runs, const std::vector<std::pair<std::size_t, std::vector<Prediction>>>& predictions) {
  if (result.cross_validation.empty()) {
    md << "\nCross-validation skipped (--no-cross-validation).\n";
    return;
  }
  md << "\n## Leave-one-scenario-out cross-validation\n\n"
     << "Each fold recomputes its POD, quasi-steady maps and DMDc on the other runs, then the ROM (Model::step) runs "
        "through the held-out run's features. RMS error of the coefficient, and as a fraction of its range in that run.\n\n"
     << "| held-out run | car | C_D rms | C_D rms/range | C_S rms | C_S rms/range | C_Mz rms | C_Mz rms/range | field rel. L2 |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for (const RunError& e : result.cross_validation)
    md << "| " << e.scenario << " | " << e.car << " | " << fixed(e.rms[0], 5) << " | " << fixed(e.normalised[0], 4) << " | "
       << fixed(e.rms[1], 5) << " | " << fixed(e.normalised[1], 4) << " | " << fixed(e.rms[2], 5) << " | "
       << fixed(e.normalised[2], 4) << " | " << fixed(e.field_error, 4) << " |\n";
  md << "\n";
  report_error_regions(md, final_model.model);
  const std::array<const char*, 3> names = {"drag C_D [-]", "side force C_S [-]", "yaw moment C_Mz [-]"};
  for (const auto& [r, per_car] : predictions) {
    io::Figure fig;
    fig.title = "Held out: " + runs[r].scenario;
    for (std::size_t i = 0; i < 3; ++i) {
      io::Panel& p = fig.add_panel("t [s]", names[i]);
      for (std::size_t c = 0; c < per_car.size(); ++c) {
        const std::string car = final_model.model.cars[c].name;
        p.add_line(car + " full order", per_car[c].t, per_car[c].fom[i]);
        p.add_line(car + " ROM", per_car[c].t, per_car[c].rom[i], true);
      }
    }
    const std::string png = "heldout_" + std::to_string(r) + ".png";
    io::write_png(fig, dir / png);
    md << "### " << runs[r].scenario << "\n\n![" << runs[r].scenario << "](" << png << ")\n\n";
  }
}

void report_correction(std::ostream& md, const TrainResult& result);

void write_report(const TrainResult& result, const FoldModel& final_model, const std::vector<Run>& runs,
                  const std::vector<std::pair<std::size_t, std::vector<Prediction>>>& predictions, const TrainOptions& o) {
  const std::filesystem::path dir = result.report_path.parent_path();
  std::filesystem::create_directories(dir);
  io::OutputFile report(result.report_path);
  std::ostream& md = report.stream();
  md << "# ROM training report\n\n"
     << "Model: `" << result.model_path.filename().string() << "` (modes: `" << result.modes_path.filename().string() << "`), "
     << runs.size() << " datasets, trained in " << fixed(result.seconds, 1) << " s.\n\n"
     << "Forces come from a fitted map (the quasi-steady Ceres map of the coefficients"
     << (o.remainder == RemainderModel::library ? ", plus the library of the training runs' remainders over X/L"
         : o.remainder == RemainderModel::dmdc  ? ", plus a DMDc remainder driven by the cars' lateral motion"
                                                : ", alone")
     << "), not from integrating reduced surface pressure; the errors below are that map's.\n\n";
  md << "## Settings\n\n```yaml\n" << result.model.settings << "```\n\n";

  report_pod(md, dir, final_model, o);
  report_remainder(md, result, final_model, o);
  report_cross_validation(md, dir, result, final_model, runs, predictions);
  report_correction(md, result);
  report.commit();
}


// Keep the decoded snapshots in memory when they fit (not when the SVD is asked to stream within
// a memory budget): every fold reads them again. True when every run's are kept.
bool cache_snapshots(std::vector<Run>& runs, const TrainOptions& o) {
  double snapshot_bytes = 0.0;
  for (const Run& r : runs)
    for (std::size_t c = 0; c < r.cars.size(); ++c)
      snapshot_bytes += 8.0 * static_cast<double>(r.cars[c].snapshot_steps.size()) *
                        static_cast<double>(3 * r.reader->cars()[c].box.cells() + r.reader->cars()[c].stations.rows());
  const bool keep = o.memory_budget_gib <= 0.0 && snapshot_bytes <= kSnapshotCacheBytes;
  if (keep)
    for (Run& r : runs)
      for (CarRun& c : r.cars) c.cached = true;
  return keep;
}

// Jobs 0 .. jobs-1 on `threads` threads, each taking the next job when it is done; the first
// failure stops the others after their current job and is rethrown here.
void run_jobs(std::size_t jobs, std::size_t threads, const std::function<void(std::size_t)>& job) {
  if (threads <= 1) {
    for (std::size_t i = 0; i < jobs; ++i) job(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> failures(threads);
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      try {
        for (std::size_t i = next++; i < jobs; i = next++) job(i);
      } catch (...) {
        failures[t] = std::current_exception();
        next = jobs;  // the others stop after their current job
      }
    });
  for (std::thread& th : pool) th.join();
  for (const std::exception_ptr& f : failures)
    if (f) std::rethrow_exception(f);
}

// --- 7. Fidelity correction ------------------------------------------------------------------

// With runs of the 2D plan view and of 3D: the 3D runs, moved out of `runs`. The model then stands
// for 3D: its map and remainder are learned from the 2D runs (the many cheap ones), its correction
// (rom::FidelityCorrection) from the 3D ones. With runs of one fidelity: none.
constexpr const char* kBaseFidelity = "plan-view-2d";
constexpr const char* kHighFidelity = "3d";

std::vector<Run> split_fidelities(std::vector<Run>& runs) {
  std::vector<std::string> fidelities;
  for (const Run& r : runs)
    if (std::find(fidelities.begin(), fidelities.end(), r.reader->run().fidelity) == fidelities.end()) fidelities.push_back(r.reader->run().fidelity);
  if (fidelities.size() == 1) return {};
  const auto has = [&](const char* f) { return std::find(fidelities.begin(), fidelities.end(), f) != fidelities.end(); };
  if (fidelities.size() != 2 || !has(kBaseFidelity) || !has(kHighFidelity)) {
    std::string list;
    for (const std::string& f : fidelities) list += (list.empty() ? "'" : ", '") + f + "'";
    throw base::NotAvailable("training on datasets of the fidelities " + list + " (a model is trained on runs of one fidelity, or on " +
                             kBaseFidelity + " runs with a correction from " + kHighFidelity + " runs)");
  }
  std::vector<Run> low, high;
  for (Run& r : runs) (r.reader->run().fidelity == kHighFidelity ? high : low).push_back(std::move(r));
  runs = std::move(low);
  return high;
}

// The base model's coefficients along one run's features, open loop as evaluate() runs them: [n, 6].
Eigen::MatrixXd base_answer(const rom::Model& model, std::size_t car, const CarRun& cr) {
  rom::RomState state = model.make_state(car);
  state.amplitudes = false;
  state.correction = false;
  Eigen::MatrixXd out(cr.features.rows(), static_cast<Eigen::Index>(rom::kCoefficients));
  for (Eigen::Index k = 0; k < cr.features.rows(); ++k) {
    const Eigen::RowVectorXd row = cr.features.row(k);
    const base::AeroCoefficients c = model.step(car, base::from_feature_row(std::span<const double>(row.data(), static_cast<std::size_t>(row.size()))), state);
    out.row(k) << c.drag, c.side, c.lift, c.roll, c.pitch, c.yaw;
  }
  return out;
}

// The corrected answer of `base` (one coefficient's column of base_answer) along a run.
Eigen::VectorXd corrected(const Eigen::VectorXd& base, const CarRun& cr, double scale, const Eigen::RowVectorXd& map) {
  Eigen::VectorXd out(base.size());
  for (Eigen::Index k = 0; k < base.size(); ++k) {
    const Eigen::RowVectorXd row = cr.features.row(k);
    out(k) = scale * base(k) + rom::quasi_steady(map.data(), rom::quasi_steady_inputs(std::span<const double>(row.data(), static_cast<std::size_t>(row.size()))));
  }
  return out;
}

// Car `car`'s correction from the high-fidelity runs `which` (their base answers precomputed).
rom::FidelityCorrection fit_correction(const std::vector<Run>& high, const std::vector<Eigen::MatrixXd>& answers /*[run * cars + car]*/,
                                       const std::vector<std::size_t>& which, std::size_t car, std::size_t n_cars, const CorrectionFitOptions& o) {
  std::vector<rom::QuasiSteadyInputs> in;
  Eigen::Index n = 0;
  for (std::size_t r : which) n += high[r].cars[car].features.rows();
  Eigen::MatrixXd base(n, 6), y(n, 6);
  rom::FidelityCorrection k;
  Eigen::Index at = 0;
  for (std::size_t r : which) {
    const CarRun& cr = high[r].cars[car];
    for (Eigen::Index i = 0; i < cr.features.rows(); ++i) {
      const Eigen::RowVectorXd row = cr.features.row(i);
      in.push_back(rom::quasi_steady_inputs(std::span<const double>(row.data(), static_cast<std::size_t>(row.size()))));
    }
    base.middleRows(at, cr.features.rows()) = answers[r * n_cars + car];
    y.middleRows(at, cr.features.rows()) = cr.coefficients;
    at += cr.features.rows();
    for (const Eigen::MatrixXd* f : {&cr.startup_features, &cr.features})
      for (Eigen::Index i = 0; i < f->rows(); ++i) k.envelope.include(std::span<const double>(f->row(i).eval().data(), static_cast<std::size_t>(f->cols())));
  }
  k.scale.resize(6);
  k.map.resize(6, static_cast<Eigen::Index>(rom::kQuasiSteadyParameters));
  for (Eigen::Index c = 0; c < 6; ++c) {
    const CorrectionFit fit = fit_fidelity_correction(in, base.col(c), y.col(c), o);
    k.scale(c) = fit.scale;
    for (std::size_t j = 0; j < rom::kQuasiSteadyParameters; ++j) k.map(c, static_cast<Eigen::Index>(j)) = fit.map[j];
  }
  return k;
}

// The six RMS errors of the base and the corrected answer on one run and car over its own
// peak-to-peak of each coefficient.
CorrectionError correction_error(const Run& run, std::size_t car, const std::string& car_name, const Eigen::MatrixXd& answer,
                                 const rom::FidelityCorrection& k) {
  CorrectionError e{run.scenario, car_name, {}, {}};
  const CarRun& cr = run.cars[car];
  for (Eigen::Index c = 0; c < 6; ++c) {
    const Eigen::VectorXd truth = cr.coefficients.col(c);
    const double range = std::max(truth.maxCoeff() - truth.minCoeff(), 1e-12);
    const auto rms = [&](const Eigen::VectorXd& v) { return std::sqrt((v - truth).squaredNorm() / static_cast<double>(truth.size())) / range; };
    e.base[static_cast<std::size_t>(c)] = rms(answer.col(c));
    e.corrected[static_cast<std::size_t>(c)] = rms(corrected(answer.col(c), cr, k.scale(c), k.map.row(c)));
  }
  return e;
}

// The correction of every car slot of `model` from the high-fidelity runs, its leave-one-scenario-
// out scores, and the model turned into one that stands for the high fidelity.
void add_correction(rom::Model& model, const std::vector<Run>& high, const TrainOptions& o, TrainResult& result) {
  const std::size_t n_cars = model.cars.size();
  std::vector<Eigen::MatrixXd> answers(high.size() * n_cars);
  for (std::size_t r = 0; r < high.size(); ++r)
    for (std::size_t c = 0; c < n_cars; ++c) answers[r * n_cars + c] = base_answer(model, c, high[r].cars[c]);
  std::vector<std::size_t> all(high.size());
  for (std::size_t r = 0; r < high.size(); ++r) all[r] = r;
  std::vector<std::string> groups;
  for (const Run& r : high)
    if (std::find(groups.begin(), groups.end(), r.group) == groups.end()) groups.push_back(r.group);
  std::vector<std::vector<double>> run_errors(high.size());
  if (o.cross_validation && groups.size() >= 2)
    for (const std::string& g : groups) {
      std::vector<std::size_t> which, held;
      for (std::size_t r = 0; r < high.size(); ++r) (high[r].group == g ? held : which).push_back(r);
      for (std::size_t c = 0; c < n_cars; ++c) {
        const rom::FidelityCorrection k = fit_correction(high, answers, which, c, n_cars, o.correction);
        for (std::size_t r : held) {
          result.correction_cross_validation.push_back(correction_error(high[r], c, model.cars[c].name, answers[r * n_cars + c], k));
          const auto& e = result.correction_cross_validation.back().corrected;
          run_errors[r].insert(run_errors[r].end(), e.begin(), e.end());
        }
      }
    }
  for (std::size_t c = 0; c < n_cars; ++c) {
    model.cars[c].correction = fit_correction(high, answers, all, c, n_cars, o.correction);
    for (std::size_t r = 0; r < high.size(); ++r)
      result.correction_fit.push_back(correction_error(high[r], c, model.cars[c].name, answers[r * n_cars + c], model.cars[c].correction));
  }
  model.base_fidelity = kBaseFidelity;
  model.fidelity = kHighFidelity;
  for (std::size_t r = 0; r < high.size(); ++r) {
    rom::SourceDataset s{std::filesystem::absolute(high[r].path).string(), high[r].scenario, base::fnv1a64_file(high[r].path),
                         std::filesystem::file_size(high[r].path), {}, {}};
    if (high[r].reader->cars().size() >= 2) {
      try {
        const base::ScenarioInputs x = io::dataset_scenario_inputs(*high[r].reader);
        s.inputs.assign(x.begin(), x.end());
      } catch (const base::BadFile&) {
      }
    }
    if (run_errors[r].size() == 6 * n_cars) s.cross_validation_error = run_errors[r];
    model.correction_sources.push_back(std::move(s));
  }
}

// The report's fidelity-correction section.
void report_correction(std::ostream& md, const TrainResult& result) {
  if (!result.model.corrected()) return;
  const std::array<const char*, 6> loads = {"C_D", "C_S", "C_L", "C_Mx", "C_My", "C_Mz"};
  md << "## Fidelity correction\n\nThe model stands for `" << result.model.fidelity << "`: its map and remainder come from the "
     << result.model.sources.size() << " `" << result.model.base_fidelity << "` runs, and a correction C = rho C_base + Q(f; d) per "
     << "coefficient (docs/rom.md, \"Multi-fidelity\") from the " << result.model.correction_sources.size() << " `" << result.model.fidelity
     << "` runs.\n\n| car | coefficient | rho | d: c0 | c_beta | a1 | mu1 | a2 | mu2 |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const rom::CarModel& m : result.model.cars)
    for (Eigen::Index c = 0; c < 6; ++c) {
      const auto d = m.correction.map.row(c);
      md << "| " << m.name << " | " << loads[static_cast<std::size_t>(c)] << " | " << fixed(m.correction.scale(c), 3) << " | " << fixed(d(0), 4) << " | "
         << fixed(d(1), 4) << " | " << fixed(d(4), 4) << " | " << fixed(d(7), 2) << " | " << fixed(d(11), 4) << " | " << fixed(d(14), 2) << " |\n";
    }
  auto table = [&](const std::vector<CorrectionError>& rows, const char* title) {
    md << "\n" << title << "\n\n| run | car |";
    for (const char* l : loads) md << " " << l << " base | " << l << " corrected |";
    md << "\n|---|---|";
    for (std::size_t i = 0; i < loads.size(); ++i) md << "---|---|";
    md << "\n";
    for (const CorrectionError& e : rows) {
      md << "| " << e.scenario << " | " << e.car << " |";
      for (std::size_t i = 0; i < loads.size(); ++i) md << " " << fixed(100.0 * e.base[i], 1) << " % | " << fixed(100.0 * e.corrected[i], 1) << " % |";
      md << "\n";
    }
  };
  if (!result.correction_cross_validation.empty())
    table(result.correction_cross_validation,
          "Leave one high-fidelity scenario out (the correction fitted on the others): RMS error over the run's own peak-to-peak, "
          "of the base model alone and of the corrected model.");
  table(result.correction_fit, "In-sample (the correction fitted on every high-fidelity run), the same scores.");
  md << "\n";
}

}  // namespace

// Every output is complete or absent: the report is written into a fresh folder that replaces the
// old one when the rest is done (so no figure of an earlier model stays beside the new report),
// the modes file goes before the model, and the model, which names its modes file's checksum,
// last. A failure on the way removes what this run had put in place.
void write_outputs(const TrainResult& result, const FoldModel& final_model, const std::vector<Run>& runs,
                   const std::vector<std::pair<std::size_t, std::vector<Prediction>>>& predictions, const TrainOptions& o) {
  namespace fs = std::filesystem;
  const fs::path report_dir = result.report_path.parent_path();
  const fs::path fresh = io::temporary_path_for(report_dir);
  std::error_code ec;
  fs::remove_all(fresh, ec);
  bool modes_written = false;
  try {
    if (o.write_report) {
      TrainResult in_fresh = result;
      in_fresh.report_path = fresh / result.report_path.filename();
      write_report(in_fresh, final_model, runs, predictions, o);
    }
    rom_io::write_modes(final_model.modes, result.modes_path, final_model.model.settings);
    modes_written = true;
    rom::Model model = final_model.model;
    model.modes_fnv1a64 = base::fnv1a64_file(result.modes_path);
    rom_io::write_model(model, result.model_path);
  } catch (...) {
    fs::remove_all(fresh, ec);
    if (modes_written) fs::remove(result.modes_path, ec);
    throw;
  }
  if (o.write_report) {
    fs::remove_all(report_dir, ec);
    fs::rename(fresh, report_dir, ec);
    if (ec) throw base::FileError(report_dir.string(), "cannot move the training report into place: " + ec.message());
  }
}

TrainResult train(const std::vector<std::filesystem::path>& datasets, const std::filesystem::path& model_path,
                  const TrainOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  if (datasets.empty()) throw base::InputError("", "datasets", "no dataset given");
  if (o.cross_validation && datasets.size() < 2)
    throw base::InputError(datasets.front().string(), "datasets", "cross-validation needs at least 2 datasets (or --no-cross-validation)");
  std::vector<std::string> read_warnings;
  std::vector<Run> runs = read_runs(datasets, o.skip_start_seconds, read_warnings);
  const std::vector<Run> high = split_fidelities(runs);
  const double pressure_scale = 1.0 / (runs.front().reader->run().density * o.reference_speed);
  const std::size_t n_cars = runs.front().cars.size();
  const bool all_cached = cache_snapshots(runs, o);

  TrainResult result;
  result.model_path = model_path;
  std::filesystem::path stem = model_path;
  stem.replace_extension();
  result.modes_path = rom_io::modes_path_for(model_path);
  result.report_path = std::filesystem::path(stem.string() + "_report") / "report.md";

  // Cross-validation folds: one per scenario, holding out the run with its replicas (Run::group).
  std::vector<std::string> groups;
  for (const Run& r : runs)
    if (std::find(groups.begin(), groups.end(), r.group) == groups.end()) groups.push_back(r.group);
  if (o.cross_validation && groups.size() < 2)
    throw base::InputError(datasets.front().string(), "datasets",
                           "cross-validation needs runs of at least 2 scenarios (these are all replicas of one; or --no-cross-validation)");
  const std::size_t folds = o.cross_validation ? groups.size() : 0;
  io::ProgressBar bar("train", static_cast<std::int64_t>((folds + 1) * n_cars), o.progress);
  std::int64_t done = 0;
  std::mutex bar_mutex;
  const std::function<void()> car_done = [&] {
    const std::lock_guard<std::mutex> lock(bar_mutex);
    bar.update(++done);
  };
  std::vector<std::size_t> all(runs.size());
  for (std::size_t r = 0; r < runs.size(); ++r) all[r] = r;

  // The folds and the final fit are independent jobs. On several threads the snapshot cache is
  // filled first, on this thread, so that no two threads read HDF5 (Debian's serial build is not
  // thread-safe) and no two fill the same run's cache; without the cache the jobs run one by one.
  // Each job writes its own slot and the slots are merged in fold order: the model, the report
  // and the cross-validation table do not depend on the thread count.
  const std::size_t threads = all_cached ? std::clamp<std::size_t>(static_cast<std::size_t>(std::max(o.threads, 1)), 1, folds + 1) : 1;
  if (threads > 1)
    for (std::size_t c = 0; c < n_cars; ++c) SnapshotColumns(runs, all, c, SnapshotColumns::Kind::field, pressure_scale).fill_cache();
  struct FoldResult {
    std::vector<RunError> errors;
    std::vector<std::size_t> error_runs;  ///< the run each error is of
    std::vector<std::pair<std::size_t, std::vector<Prediction>>> predictions;
  };
  std::vector<FoldResult> fold_results(folds);
  FoldModel final_model;
  auto job = [&](std::size_t index) {
    if (index == folds) {
      final_model = fit_fold(runs, all, o, pressure_scale, car_done);
      return;
    }
    std::vector<std::size_t> which, held_out;
    for (std::size_t r = 0; r < runs.size(); ++r) (runs[r].group == groups[index] ? held_out : which).push_back(r);
    const FoldModel fold = fit_fold(runs, which, o, pressure_scale, car_done);
    FoldResult& out = fold_results[index];
    for (std::size_t held : held_out) {
      std::vector<Prediction> per_car(n_cars);
      for (std::size_t c = 0; c < n_cars; ++c) {
        out.errors.push_back(evaluate(fold.model, c, runs, held, fold.modes[c], pressure_scale, &per_car[c]));
        out.error_runs.push_back(held);
      }
      out.predictions.emplace_back(held, std::move(per_car));
    }
  };
  run_jobs(folds + 1, threads, job);
  std::vector<std::pair<std::size_t, std::vector<Prediction>>> predictions;
  // Each run's cross-validated errors, per car (drag, side force, yaw moment), for the model file:
  // the RMS error over the campaign's peak-to-peak of that load (all runs), so that a run whose
  // load barely varies does not show a large error for a small one (its own range is in the
  // report's table).
  std::vector<std::array<double, 3>> campaign_range(n_cars);
  for (std::size_t c = 0; c < n_cars; ++c) {
    const std::array<Eigen::Index, 3> column = {0, 1, 5};
    for (std::size_t i = 0; i < 3; ++i) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (const Run& r : runs)
        if (r.cars[c].coefficients.rows() > 0)
          lo = std::min(lo, r.cars[c].coefficients.col(column[i]).minCoeff()), hi = std::max(hi, r.cars[c].coefficients.col(column[i]).maxCoeff());
      campaign_range[c][i] = std::max(hi - lo, 1e-12);
    }
  }
  std::vector<std::vector<double>> run_errors(runs.size());
  for (FoldResult& f : fold_results) {
    result.cross_validation.insert(result.cross_validation.end(), f.errors.begin(), f.errors.end());
    for (auto& p : f.predictions) predictions.push_back(std::move(p));
    for (std::size_t k = 0; k < f.errors.size(); ++k) {
      const std::size_t car = k % n_cars;  // each held-out run's errors come car by car
      for (std::size_t i = 0; i < 3; ++i) run_errors[f.error_runs[k]].push_back(f.errors[k].rms[i] / campaign_range[car][i]);
    }
  }
  bar.finish();
  final_model.model.settings = settings_yaml(o, runs);
  final_model.model.fidelity = runs.front().reader->run().fidelity;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Run& r = runs[i];
    const auto bytes = std::filesystem::file_size(r.path);
    rom::SourceDataset source{std::filesystem::absolute(r.path).string(), r.scenario, base::fnv1a64_file(r.path), bytes, {}, {}};
    // Its scenario inputs, for the model's coverage; a dataset whose configuration is not an
    // overtaking scenario of two cars (synthetic runs) has none, and the model then records none.
    if (r.reader->cars().size() >= 2) {
      try {
        const base::ScenarioInputs x = io::dataset_scenario_inputs(*r.reader);
        source.inputs.assign(x.begin(), x.end());
      } catch (const base::BadFile&) {
      }
    }
    if (run_errors[i].size() == 3 * n_cars) source.cross_validation_error = run_errors[i];
    final_model.model.sources.push_back(std::move(source));
  }
  if (!high.empty()) {
    add_correction(final_model.model, high, o, result);
    std::ostringstream y;
    y << "  correction: {from: " << kBaseFidelity << ", to: " << kHighFidelity << ", form: \"rho C_base + Q(f; d)\", huber_scale: "
      << o.correction.huber_scale << ", regularization: " << o.correction.regularization << ", fit_scale: " << (o.correction.fit_scale ? "true" : "false")
      << ", max_samples: " << o.correction.max_samples << "}\n  correction_datasets:\n";
    for (const Run& r : high) y << "    - " << r.path.string() << "\n";
    final_model.model.settings += y.str();
  }
  result.warnings = read_warnings;
  result.warnings.insert(result.warnings.end(), final_model.warnings.begin(), final_model.warnings.end());
  if (const std::string problem = rom::model_problem(final_model.model); !problem.empty())
    throw base::InputError(datasets.front().string(), "datasets", "these datasets give a model that cannot be used (" + problem +
                                                                      "): nothing was written");
  for (const rom_io::CarModes& m : final_model.modes)
    if (!m.field_modes.allFinite() || !m.surface_modes.allFinite() || !m.field_mean.allFinite() || !m.surface_mean.allFinite())
      throw base::InputError(datasets.front().string(), "datasets", "these datasets give POD modes of car '" + m.name +
                                                                        "' that are not finite: nothing was written");
  result.model = final_model.model;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_outputs(result, final_model, runs, predictions, o);
  return result;
}

}  // namespace overtake::training
