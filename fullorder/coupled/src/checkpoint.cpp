#include "checkpoint.hpp"

#include <cmath>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "overtake/base/error.hpp"
#include "overtake/base/hdf5.hpp"

namespace overtake::coupled {

namespace h5 = base::h5;

namespace {

const std::vector<std::string> kPlotNames = {"t", "x_over_L", "drag", "side_force", "yaw_moment", "yaw", "lateral"};

// FNV-1a, 64 bit: a short fingerprint of the configuration for messages and inspection.
std::string fingerprint(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

// The first line where two texts differ, as "line N is 'a' there and 'b' here".
std::string first_difference(const std::string& there, const std::string& here) {
  std::istringstream a(there), b(here);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool more_a = static_cast<bool>(std::getline(a, la)), more_b = static_cast<bool>(std::getline(b, lb));
    if (!more_a && !more_b) return "they differ in white space only";
    if (!more_a) la = "(end of configuration)";
    if (!more_b) lb = "(end of configuration)";
    if (!more_a || !more_b || la != lb) return "line " + std::to_string(line) + " is '" + la + "' there and '" + lb + "' here";
  }
}

// Datasets named "a/b/c" go into nested groups.
void write_nested(h5::Group& g, const std::string& name, const std::vector<double>& values) {
  const std::size_t slash = name.find('/');
  if (slash == std::string::npos) return g.write(name, std::span<const double>(values));
  const std::string part = name.substr(0, slash);
  h5::Group sub = g.exists(part) ? g.group(part) : g.create_group(part);
  write_nested(sub, name.substr(slash + 1), values);
}

std::vector<double> read_nested(const h5::Group& g, const std::string& name) {
  const std::size_t slash = name.find('/');
  if (slash == std::string::npos) return g.read_doubles(name);
  return read_nested(g.group(name.substr(0, slash)), name.substr(slash + 1));
}

long step_of(const std::filesystem::path& p, const std::string& prefix) {
  const std::string name = p.filename().string();
  if (name.rfind(prefix, 0) != 0 || name.size() <= prefix.size() + 3 || name.substr(name.size() - 3) != ".h5") return -1;
  const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - 3);
  if (digits.empty() || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) return -1;
  return std::stol(digits);
}

std::vector<std::pair<long, std::filesystem::path>> files_with(const std::filesystem::path& dir, const std::string& prefix) {
  std::vector<std::pair<long, std::filesystem::path>> out;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return out;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const long step = step_of(entry.path(), prefix);
    if (step >= 0) out.emplace_back(step, entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string numbered(const std::string& prefix, long step) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%09ld", step);
  return prefix + digits + ".h5";
}

}  // namespace

// --- Checkpoint files -----------------------------------------------------------------------------

void write_checkpoint(const std::filesystem::path& path, const CoupledCheckpoint& c) {
  h5::File f = h5::File::create(path, {kCheckpointSchema, kCheckpointSchemaVersion, c.configuration});
  f.set_attribute("configuration_fingerprint", fingerprint(c.configuration));
  f.set_attribute("grid_description", c.grid_description);
  f.set_attribute("step", static_cast<std::int64_t>(c.step));
  f.set_attribute("substeps", static_cast<std::int64_t>(c.substeps));
  f.set_attribute("courant", c.courant);
  f.set_attribute("total_substeps", static_cast<std::int64_t>(c.total_substeps));
  f.set_attribute("min_clearance", c.min_clearance);
  if (!std::isnan(c.contact_time)) {
    f.set_attribute("contact_time", c.contact_time);
    f.set_attribute("contact_cars", c.contact_cars);
  }
  f.set_attribute("snapshots", static_cast<std::int64_t>(c.snapshots));
  {
    h5::Group flow = f.create_group("flow");
    flow.set_attribute("time", c.flow.time);
    flow.set_attribute("steps", static_cast<std::int64_t>(c.flow.steps));
    flow.set_attribute("dt", c.flow.dt);
    flow.set_attribute("restart_history", static_cast<std::int64_t>(c.flow.restart_history ? 1 : 0));
    std::vector<std::string> names;
    for (const auto& [name, values] : c.flow.arrays) {
      write_nested(flow, name, values);
      names.push_back(name);
    }
    flow.set_attribute("arrays", names);
  }
  {
    h5::Group cars = f.create_group("cars");
    for (std::size_t i = 0; i < c.cars.size(); ++i) {
      const CarCheckpoint& car = c.cars[i];
      h5::Group g = cars.create_group(std::to_string(i));
      g.write("vehicle", std::span<const double>(car.vehicle));
      g.write("loads", std::span<const double>(car.loads));
      g.write("previous_rates", std::span<const double>(car.previous_rates));
      OVERTAKE_CHECK(car.plots.size() == kPlotNames.size(), "a car checkpoint holds 7 plot series");
      h5::Group plots = g.create_group("plots");
      for (std::size_t k = 0; k < kPlotNames.size(); ++k) plots.write(kPlotNames[k], std::span<const double>(car.plots[k]));
    }
  }
  f.commit();
}

CoupledCheckpoint read_checkpoint(const std::filesystem::path& path, const std::string& configuration,
                                  const std::string& grid_description) {
  const h5::File f = h5::File::open(path, kCheckpointSchema, kCheckpointSchemaVersion);
  CoupledCheckpoint c;
  c.configuration = f.read_string("configuration");
  if (c.configuration != configuration)
    throw base::FileError(path.string(), "was written for another scenario configuration (fingerprint " + fingerprint(c.configuration) +
                                             ", this run's " + fingerprint(configuration) + "): " +
                                             first_difference(c.configuration, configuration) +
                                             ". Resume with the scenario and overrides it was written for, or run without --resume");
  c.grid_description = f.attribute_string("grid_description");
  if (c.grid_description != grid_description)
    throw base::FileError(path.string(), "was written on another grid: '" + c.grid_description + "' there, '" + grid_description +
                                             "' here (same configuration: was the grid generator changed?)");
  c.step = static_cast<long>(f.attribute_int("step"));
  c.substeps = static_cast<int>(f.attribute_int("substeps"));
  c.courant = f.attribute_double("courant");
  c.total_substeps = static_cast<long>(f.attribute_int("total_substeps"));
  c.min_clearance = f.attribute_double("min_clearance");
  if (f.has_attribute("contact_time")) {  // absent: no contact before this checkpoint
    c.contact_time = f.attribute_double("contact_time");
    c.contact_cars = f.attribute_string("contact_cars");
  }
  c.snapshots = f.attribute_int("snapshots");
  const h5::Group flow = f.group("flow");
  c.flow.time = flow.attribute_double("time");
  c.flow.steps = static_cast<long>(flow.attribute_int("steps"));
  c.flow.dt = flow.attribute_double("dt");
  c.flow.restart_history = flow.attribute_int("restart_history") != 0;
  for (const std::string& name : flow.attribute_strings("arrays")) c.flow.arrays.emplace_back(name, read_nested(flow, name));
  const h5::Group cars = f.group("cars");
  for (std::size_t i = 0; cars.exists(std::to_string(i)); ++i) {
    const h5::Group g = cars.group(std::to_string(i));
    CarCheckpoint car;
    car.vehicle = g.read_doubles("vehicle");
    const std::vector<double> loads = g.read_doubles("loads"), rates = g.read_doubles("previous_rates");
    if (loads.size() != 6 || rates.size() != 3) throw base::FileError(path.string(), "car " + std::to_string(i) + ": bad loads or rates");
    std::copy(loads.begin(), loads.end(), car.loads.begin());
    std::copy(rates.begin(), rates.end(), car.previous_rates.begin());
    const h5::Group plots = g.group("plots");
    for (const std::string& name : kPlotNames) car.plots.push_back(plots.read_doubles(name));
    c.cars.push_back(std::move(car));
  }
  return c;
}

// --- The folder -----------------------------------------------------------------------------------

CheckpointFolder::CheckpointFolder(std::filesystem::path directory, int keep) : directory_(std::move(directory)), keep_(std::max(1, keep)) {}

std::filesystem::path CheckpointFolder::checkpoint_path(long step) const { return directory_ / numbered("checkpoint-", step); }
std::filesystem::path CheckpointFolder::segment_path(long first_step) const { return directory_ / numbered("segment-", first_step); }
std::vector<std::pair<long, std::filesystem::path>> CheckpointFolder::checkpoints() const { return files_with(directory_, "checkpoint-"); }
std::vector<std::pair<long, std::filesystem::path>> CheckpointFolder::segments() const { return files_with(directory_, "segment-"); }

std::optional<std::filesystem::path> CheckpointFolder::latest() const {
  const auto all = checkpoints();
  if (all.empty()) return std::nullopt;
  return all.back().second;
}

void CheckpointFolder::prune() const {
  const auto all = checkpoints();
  for (std::size_t k = 0; k + static_cast<std::size_t>(keep_) < all.size(); ++k) std::filesystem::remove(all[k].second);
}

void CheckpointFolder::discard_after(long step) const {
  for (const auto& [first, path] : segments())
    if (first > step) std::filesystem::remove(path);
  for (const auto& [at, path] : checkpoints())
    if (at > step) std::filesystem::remove(path);
  // Temporaries of a killed run (h5::File names them <final>.tmp-<pid>).
  std::error_code ec;
  if (!std::filesystem::is_directory(directory_, ec)) return;
  const std::string own = ".tmp-" + std::to_string(::getpid());
  std::vector<std::filesystem::path> stale;
  for (const auto& entry : std::filesystem::directory_iterator(directory_)) {
    const std::string name = entry.path().filename().string();
    if (name.find(".h5.tmp-") != std::string::npos && name.find(own) == std::string::npos) stale.push_back(entry.path());
  }
  for (const auto& p : stale) std::filesystem::remove(p, ec);
}

void CheckpointFolder::remove() const {
  std::error_code ec;
  std::filesystem::remove_all(directory_, ec);
}

// --- The segmented dataset ------------------------------------------------------------------------

SegmentedDataset::SegmentedDataset(const CheckpointFolder& folder, base::SnapshotRunInfo run, std::vector<base::SnapshotCarInfo> cars,
                                   long steps_done)
    : folder_(folder), run_(std::move(run)), cars_(std::move(cars)), steps_(steps_done) {}

void SegmentedDataset::append_step(double time, std::span<const base::CarStepRow> rows) {
  if (!open_) open_.emplace(folder_.segment_path(steps_ + 1), run_, cars_);
  open_->append_step(time, rows);
  ++steps_;
}

void SegmentedDataset::append_snapshot(std::int64_t step, double time, std::span<const base::CarSnapshot> snaps) {
  OVERTAKE_CHECK(open_.has_value(), "a snapshot follows the rows of its step");
  open_->append_snapshot(step, time, snaps);
}

void SegmentedDataset::close_segment() {
  if (!open_) return;
  open_->commit("segment");
  open_.reset();
}

void SegmentedDataset::finish(const std::filesystem::path& dataset, const std::string& status, std::optional<double> wall_seconds) {
  close_segment();
  std::vector<std::filesystem::path> parts;
  for (const auto& [first, path] : folder_.segments()) parts.push_back(path);
  base::concatenate_snapshot_files(dataset, run_, cars_, parts, status, wall_seconds);
}

void SegmentedDataset::check_segments(long steps, std::int64_t snapshots) const {
  long rows = 0;
  std::int64_t snaps = 0;
  for (const auto& [first, path] : folder_.segments()) {
    if (first != rows + 1)
      throw base::FileError(path.string(), "starts at step " + std::to_string(first) + " but the segments before it end at step " +
                                               std::to_string(rows) + ": the checkpoint folder is incomplete");
    const base::SnapshotReader r(path);
    rows += static_cast<long>(r.steps());
    snaps += r.snapshots(0);
  }
  if (rows != steps || snaps != snapshots)
    throw base::FileError(folder_.directory().string(), "its dataset segments hold " + std::to_string(rows) + " steps and " +
                                                            std::to_string(snaps) + " snapshots, the checkpoint expects " +
                                                            std::to_string(steps) + " and " + std::to_string(snapshots));
}

}  // namespace overtake::coupled
