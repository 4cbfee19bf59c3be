#include "overtake/rom_io/model_file.hpp"

#include <cmath>
#include <fstream>
#include <system_error>

#include "overtake/base/error.hpp"
#include "overtake/base/scenario_inputs.hpp"
#include "overtake/base/input_file.hpp"
#include "overtake/io/hdf5.hpp"
#include "overtake/io/snapshots.hpp"

namespace overtake::rom_io {

namespace h5 = io::h5;

namespace {

std::string car_group_name(std::size_t index) { return "car" + std::to_string(index); }

std::vector<double> to_vector(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

Eigen::VectorXd to_eigen(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// Reads a matrix and checks its shape (-1: any).
Eigen::MatrixXd read_checked(const h5::Group& g, const std::string& name, Eigen::Index rows, Eigen::Index cols) {
  if (!g.exists(name)) throw base::BadFile(g.file(), "model file is missing '" + g.path() + "/" + name + "'");
  Eigen::MatrixXd m = g.read_matrix(name);
  if ((rows >= 0 && m.rows() != rows) || (cols >= 0 && m.cols() != cols))
    throw base::BadFile(g.file(), "'" + g.path() + "/" + name + "' is " + std::to_string(m.rows()) + " x " +
                                        std::to_string(m.cols()) + ", expected " +
                                        (rows >= 0 ? std::to_string(rows) : std::string("n")) + " x " +
                                        (cols >= 0 ? std::to_string(cols) : std::string("n")) + " (corrupt model file?)");
  if (!m.allFinite()) throw base::BadFile(g.file(), "'" + g.path() + "/" + name + "' holds non-finite values (corrupt model file?)");
  return m;
}

Eigen::VectorXd read_vector(const h5::Group& g, const std::string& name, Eigen::Index size) {
  if (!g.exists(name)) throw base::BadFile(g.file(), "model file is missing '" + g.path() + "/" + name + "'");
  Eigen::VectorXd v = to_eigen(g.read_doubles(name));
  if (size >= 0 && v.size() != size)
    throw base::BadFile(g.file(), "'" + g.path() + "/" + name + "' has " + std::to_string(v.size()) + " values, expected " +
                                        std::to_string(size) + " (corrupt model file?)");
  return v;
}

void write_vector(h5::Group& g, const std::string& name, const Eigen::VectorXd& v, const std::string& units = "") {
  const std::vector<double> data = to_vector(v);
  g.write(name, std::span<const double>(data), units);
}

void write_library(h5::Group& car, const rom::RemainderLibrary& l) {
  h5::Group g = car.create_group("library");
  g.set_attribute("x0", l.x0);
  g.set_attribute("dx", l.dx);
  g.set_attribute("points", static_cast<std::int64_t>(l.points));
  g.set_attribute("gap_scale", l.gap_scale);
  g.set_attribute("yaw_scale", l.yaw_scale);
  g.set_attribute("nugget", l.nugget);
  g.set_attribute("reach", l.reach);
  g.set_attribute("cutoff_hz", l.cutoff_hz);
  const std::string form = "rom/include/overtake/rom/remainder_library.hpp: inverse-distance blend over the runs' start (gap, apparent yaw)";
  g.set_attribute("form", form + (l.drift_scale > 0.0 ? " and the gap's drift since the start, at X/L" : " at X/L"));
  if (l.drift_scale > 0.0) {
    g.set_attribute("drift_scale", l.drift_scale);
    g.write("drift", l.drift, "m");
  }
  g.write_strings("runs", l.runs);
  write_vector(g, "gap0", l.gap0, "m");
  write_vector(g, "yaw0", l.yaw0, "rad");
  if (l.reach_scores.size() > 0) {
    g.write("reach_scores", l.reach_scores);
    g.set_attribute("columns", std::vector<std::string>{"reach", "leave_one_run_out_error"}, "reach_scores");
  }
  g.write("covered", l.covered);
  g.write("values", l.values);
  g.set_attribute("rows", std::string("6 per run: C_D, C_S, C_L, C_Mx, C_My, C_Mz remainders"), "values");
}

rom::RemainderLibrary read_library(const h5::Group& car) {
  const h5::Group g = car.group("library");
  rom::RemainderLibrary l;
  l.x0 = g.attribute_double("x0");
  l.dx = g.attribute_double("dx");
  l.points = static_cast<Eigen::Index>(g.attribute_int("points"));
  l.gap_scale = g.attribute_double("gap_scale");
  l.yaw_scale = g.attribute_double("yaw_scale");
  l.nugget = g.attribute_double("nugget");
  l.reach = g.attribute_double("reach");
  l.cutoff_hz = g.attribute_double("cutoff_hz");
  l.runs = g.read_strings("runs");
  auto positive = [&](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw base::BadFile(g.file(), "'" + g.path() + "' attribute '" + name + "' must be > 0 (corrupt model file?)");
  };
  positive(l.dx, "dx");
  positive(l.gap_scale, "gap_scale");
  positive(l.yaw_scale, "yaw_scale");
  positive(l.nugget, "nugget");
  if (!(l.reach >= 0.0) || !std::isfinite(l.reach))
    throw base::BadFile(g.file(), "'" + g.path() + "' attribute 'reach' must be >= 0 (corrupt model file?)");
  if (l.points < 2 || l.runs.empty())
    throw base::BadFile(g.file(), "'" + g.path() + "' needs at least 2 points and 1 run (corrupt model file?)");
  const auto n = static_cast<Eigen::Index>(l.runs.size());
  l.gap0 = read_vector(g, "gap0", n);
  l.yaw0 = read_vector(g, "yaw0", n);
  if (!l.gap0.allFinite() || !l.yaw0.allFinite())
    throw base::BadFile(g.file(), "'" + g.path() + "/gap0' or 'yaw0' holds non-finite values (corrupt model file?)");
  if (g.exists("reach_scores")) l.reach_scores = read_checked(g, "reach_scores", -1, 2);
  l.covered = read_checked(g, "covered", n, l.points);
  l.values = read_checked(g, "values", 6 * n, l.points);
  // The drift key; a library without it (an older model file) is keyed on the start alone.
  if (g.has_attribute("drift_scale")) {
    l.drift_scale = g.attribute_double("drift_scale");
    positive(l.drift_scale, "drift_scale");
    l.drift = read_checked(g, "drift", n, l.points);
    if (!l.drift.allFinite()) throw base::BadFile(g.file(), "'" + g.path() + "/drift' holds non-finite values (corrupt model file?)");
  }
  return l;
}

// The held-out verification (rom::HeldOutVerification) as /verification: one row per run.
void write_held_out(h5::Group g, const rom::HeldOutVerification& v, std::size_t n_cars) {
  const auto n = static_cast<Eigen::Index>(v.runs.size());
  const auto per_car = static_cast<Eigen::Index>(rom::HeldOutVerification::kScores);
  std::vector<std::string> names, datasets;
  std::vector<std::int64_t> ensemble, inside, passed;
  Eigen::MatrixXd scores(n, per_car * static_cast<Eigen::Index>(n_cars));
  for (Eigen::Index i = 0; i < n; ++i) {
    const rom::HeldOutVerification::Run& r = v.runs[static_cast<std::size_t>(i)];
    OVERTAKE_CHECK(r.cars.size() == n_cars, "a held-out run scores every car slot of the model");
    names.push_back(r.name);
    datasets.push_back(r.datasets);
    ensemble.push_back(r.ensemble_size);
    inside.push_back(r.inside_envelope ? 1 : 0);
    passed.push_back(r.passed ? 1 : 0);
    for (std::size_t c = 0; c < n_cars; ++c)
      for (Eigen::Index k = 0; k < per_car; ++k) scores(i, static_cast<Eigen::Index>(c) * per_car + k) = r.cars[c][static_cast<std::size_t>(k)];
  }
  g.set_attribute("campaign", v.campaign);
  g.set_attribute("recorded_utc", v.recorded_utc);
  g.set_attribute("build_version", v.build_version);
  g.set_attribute("lowpass_hz", v.lowpass_hz);
  g.set_attribute("window_min", v.window_min);
  g.set_attribute("window_max", v.window_max);
  g.set_attribute("thresholds", std::span<const double>(v.thresholds));
  g.set_attribute("thresholds_columns", std::vector<std::string>{"drag", "side_force", "yaw_moment"});
  g.write_strings("run", names);
  g.write_strings("datasets_fnv1a64", datasets);
  g.write("ensemble_size", std::span<const std::int64_t>(ensemble));
  g.write("inside_envelope", std::span<const std::int64_t>(inside));
  g.write("passed", std::span<const std::int64_t>(passed));
  g.write("scores", scores);
  g.set_attribute("columns", std::vector<std::string>(rom::kHeldOutScoreNames.begin(), rom::kHeldOutScoreNames.end()), "scores");
  g.set_attribute("units", std::string("per car slot in order, these columns; RMS errors over the full-order peak-to-peak, peak errors relative"),
                  "scores");
}

rom::HeldOutVerification read_held_out(const h5::Group& g, std::size_t n_cars) {
  rom::HeldOutVerification v;
  v.campaign = g.attribute_string("campaign");
  v.recorded_utc = g.attribute_string("recorded_utc");
  v.build_version = g.attribute_string("build_version");
  v.lowpass_hz = g.attribute_double("lowpass_hz");
  v.window_min = g.attribute_double("window_min");
  v.window_max = g.attribute_double("window_max");
  const std::vector<double> t = g.attribute_doubles("thresholds");
  if (t.size() != 3) throw base::BadFile(g.file(), "'" + g.path() + "' attribute 'thresholds' must hold 3 values (corrupt model file?)");
  std::copy(t.begin(), t.end(), v.thresholds.begin());
  const auto names = g.read_strings("run");
  const auto datasets = g.read_strings("datasets_fnv1a64");
  const auto ensemble = g.read_int64("ensemble_size");
  const auto inside = g.read_int64("inside_envelope");
  const auto passed = g.read_int64("passed");
  const auto per_car = static_cast<Eigen::Index>(rom::HeldOutVerification::kScores);
  // Not read_checked: a score may be NaN (a full-order peak of zero has no relative error).
  const Eigen::MatrixXd scores = g.read_matrix("scores");
  if (scores.rows() != static_cast<Eigen::Index>(names.size()) || scores.cols() != per_car * static_cast<Eigen::Index>(n_cars))
    throw base::BadFile(g.file(), "'" + g.path() + "/scores' is " + std::to_string(scores.rows()) + " x " + std::to_string(scores.cols()) +
                                        ", expected " + std::to_string(names.size()) + " x " + std::to_string(per_car * static_cast<Eigen::Index>(n_cars)) +
                                        " (corrupt model file?)");
  if (datasets.size() != names.size() || ensemble.size() != names.size() || inside.size() != names.size() || passed.size() != names.size())
    throw base::BadFile(g.file(), "'" + g.path() + "' arrays differ in length (corrupt model file?)");
  for (std::size_t i = 0; i < names.size(); ++i) {
    rom::HeldOutVerification::Run r{names[i], datasets[i], static_cast<int>(ensemble[i]), inside[i] != 0, passed[i] != 0, {}};
    for (std::size_t c = 0; c < n_cars; ++c) {
      std::array<double, rom::HeldOutVerification::kScores> row{};
      for (Eigen::Index k = 0; k < per_car; ++k) row[static_cast<std::size_t>(k)] = scores(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c) * per_car + k);
      r.cars.push_back(row);
    }
    v.runs.push_back(std::move(r));
  }
  return v;
}

// A list of training runs (/sources, /correction_sources): path, scenario, checksum and size of
// each, and, where every run has them, its scenario inputs and cross-validated errors.
void write_sources(h5::Group sources, const std::vector<rom::SourceDataset>& runs, std::size_t cv_columns, const std::string& cv_meaning,
                   const std::string& cv_units) {
  std::vector<std::string> paths, scenarios, checksums;
  std::vector<std::int64_t> bytes;
  for (const rom::SourceDataset& s : runs) {
    paths.push_back(s.path);
    scenarios.push_back(s.scenario);
    checksums.push_back(base::to_hex(s.fnv1a64));
    bytes.push_back(static_cast<std::int64_t>(s.bytes));
  }
  sources.set_attribute("checksum", std::string("FNV-1a 64 of the file bytes, hexadecimal"));
  if (runs.empty()) return;
  sources.write_strings("path", paths);
  sources.write_strings("scenario", scenarios);
  sources.write_strings("fnv1a64", checksums);
  sources.write("bytes", std::span<const std::int64_t>(bytes));
  const auto n = static_cast<Eigen::Index>(runs.size());
  auto all_sized = [&](auto member, std::size_t size) {
    for (const rom::SourceDataset& s : runs)
      if ((s.*member).size() != size || size == 0) return false;
    return true;
  };
  if (all_sized(&rom::SourceDataset::inputs, base::kScenarioInputs)) {
    Eigen::MatrixXd x(n, static_cast<Eigen::Index>(base::kScenarioInputs));
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index k = 0; k < x.cols(); ++k) x(i, k) = runs[static_cast<std::size_t>(i)].inputs[static_cast<std::size_t>(k)];
    sources.write("inputs", x);
    sources.set_attribute("inputs_columns", std::vector<std::string>(base::kScenarioInputNames.begin(), base::kScenarioInputNames.end()));
    sources.set_attribute("inputs_units", std::vector<std::string>(base::kScenarioInputUnits.begin(), base::kScenarioInputUnits.end()));
  }
  if (all_sized(&rom::SourceDataset::cross_validation_error, cv_columns)) {
    Eigen::MatrixXd e(n, static_cast<Eigen::Index>(cv_columns));
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index k = 0; k < e.cols(); ++k) e(i, k) = runs[static_cast<std::size_t>(i)].cross_validation_error[static_cast<std::size_t>(k)];
    sources.write("cross_validation_error", e);
    sources.set_attribute("cross_validation_error_columns", cv_meaning);
    sources.set_attribute("cross_validation_error_units", cv_units);
  }
}

std::vector<rom::SourceDataset> read_sources(const h5::Group& sources, std::size_t cv_columns) {
  std::vector<rom::SourceDataset> runs;
  if (!sources.exists("path")) return runs;
  const auto paths = sources.read_strings("path");
  const auto scenarios = sources.read_strings("scenario");
  const auto sums = sources.read_strings("fnv1a64");
  const auto bytes = sources.read_int64("bytes");
  if (scenarios.size() != paths.size() || sums.size() != paths.size() || bytes.size() != paths.size())
    throw base::BadFile(sources.file(), "'" + sources.path() + "' arrays differ in length (corrupt model file?)");
  for (std::size_t i = 0; i < paths.size(); ++i)
    runs.push_back({paths[i], scenarios[i], std::stoull(sums[i], nullptr, 16), static_cast<std::uint64_t>(bytes[i]), {}, {}});
  auto rows = [&](const char* name, std::size_t columns, auto member) {
    if (!sources.exists(name)) return;
    const Eigen::MatrixXd m = sources.read_matrix(name);
    if (m.rows() != static_cast<Eigen::Index>(paths.size()) || m.cols() != static_cast<Eigen::Index>(columns))
      throw base::BadFile(sources.file(), "'" + sources.path() + "/" + name + "' is " + std::to_string(m.rows()) + " x " +
                                              std::to_string(m.cols()) + ", expected " + std::to_string(paths.size()) + " x " +
                                              std::to_string(columns) + " (corrupt model file?)");
    for (std::size_t i = 0; i < paths.size(); ++i)
      for (std::size_t k = 0; k < columns; ++k) (runs[i].*member).push_back(m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)));
  };
  rows("inputs", base::kScenarioInputs, &rom::SourceDataset::inputs);
  rows("cross_validation_error", cv_columns, &rom::SourceDataset::cross_validation_error);
  return runs;
}

void write_envelope(h5::Group& g, const std::string& min_name, const std::string& max_name, const rom::Envelope& e) {
  const std::vector<std::string> feature_names(base::kFeatureColumns.begin(), base::kFeatureColumns.end());
  const std::vector<double> lo(e.min.begin(), e.min.end()), hi(e.max.begin(), e.max.end());
  g.write(min_name, std::span<const double>(lo));
  g.write(max_name, std::span<const double>(hi));
  g.set_attribute("columns", feature_names, min_name);
  g.set_attribute("columns", feature_names, max_name);
}

rom::Envelope read_envelope(const h5::Group& g, const std::string& min_name, const std::string& max_name) {
  const Eigen::VectorXd lo = read_vector(g, min_name, static_cast<Eigen::Index>(base::kFeatureCount));
  const Eigen::VectorXd hi = read_vector(g, max_name, static_cast<Eigen::Index>(base::kFeatureCount));
  rom::Envelope e;
  for (std::size_t i = 0; i < base::kFeatureCount; ++i) {
    e.min[i] = lo(static_cast<Eigen::Index>(i));
    e.max[i] = hi(static_cast<Eigen::Index>(i));
  }
  return e;
}

// The fidelity correction of one car slot (rom::FidelityCorrection): /cars/car<i>/correction with
// its scales and map, and the envelope of the runs it was fitted on in /cars/car<i>/envelopes/<fidelity>.
void write_correction(h5::Group& car, const rom::Model& model, const rom::FidelityCorrection& k) {
  h5::Group g = car.create_group("correction");
  g.set_attribute("from_fidelity", model.base_fidelity);
  g.set_attribute("to_fidelity", model.fidelity);
  g.set_attribute("form", std::string("C_to = scale * C_from + Q(f; map) per coefficient, Q of rom/include/overtake/rom/quasi_steady.hpp"));
  write_vector(g, "scale", k.scale);
  g.set_attribute("rows", std::vector<std::string>(io::kCoefficientColumns.begin(), io::kCoefficientColumns.end()), "scale");
  g.write("map", k.map);
  g.set_attribute("parameters", std::vector<std::string>(rom::kQuasiSteadyParameterNames.begin(), rom::kQuasiSteadyParameterNames.end()), "map");
  h5::Group e = car.create_group("envelopes").create_group(model.fidelity);
  write_envelope(e, "min", "max", k.envelope);
}

rom::FidelityCorrection read_correction(const h5::Group& car, const rom::Model& model) {
  const h5::Group g = car.group("correction");
  if (g.attribute_string("from_fidelity") != model.base_fidelity || g.attribute_string("to_fidelity") != model.fidelity)
    throw base::BadFile(g.file(), "'" + g.path() + "' corrects '" + g.attribute_string("from_fidelity") + "' to '" + g.attribute_string("to_fidelity") +
                                      "', the model says '" + model.base_fidelity + "' to '" + model.fidelity + "' (corrupt model file?)");
  rom::FidelityCorrection k;
  k.scale = read_vector(g, "scale", static_cast<Eigen::Index>(rom::kCoefficients));
  k.map = read_checked(g, "map", static_cast<Eigen::Index>(rom::kCoefficients), static_cast<Eigen::Index>(rom::kQuasiSteadyParameters));
  const std::string envelope = "envelopes/" + model.fidelity;
  if (!car.exists("envelopes") || !car.group("envelopes").exists(model.fidelity))
    throw base::BadFile(car.file(), "'" + car.path() + "' has a correction but no '" + envelope + "' (corrupt model file?)");
  k.envelope = read_envelope(car.group("envelopes").group(model.fidelity), "min", "max");
  return k;
}

}  // namespace

void write_model(const rom::Model& model, const std::filesystem::path& path) {
  const std::string problem = rom::model_problem(model);
  OVERTAKE_CHECK(problem.empty(), "a model that is not usable is never written: " + problem);
  h5::File file = h5::File::create(path, {kModelSchema, kModelSchemaVersion, model.settings});
  file.set_attribute("time_step", model.time_step);
  file.set_attribute("reference_length", model.reference_length);
  file.set_attribute("n_cars", static_cast<std::int64_t>(model.cars.size()));
  file.set_attribute("quasi_steady_form", std::string("rom/include/overtake/rom/quasi_steady.hpp, 2 Gaussian bumps"));
  file.set_attribute("fidelity", model.fidelity);
  if (model.corrected()) file.set_attribute("base_fidelity", model.base_fidelity);
  file.set_attribute("trained_utc", model.trained_utc.empty() ? h5::utc_now() : model.trained_utc);
  file.set_attribute("trained_build_version", model.trained_build_version.empty() ? std::string(h5::build_version()) : model.trained_build_version);
  if (model.modes_fnv1a64 != 0) file.set_attribute("modes_fnv1a64", base::to_hex(model.modes_fnv1a64));

  write_sources(file.create_group("sources"), model.sources, 3 * model.cars.size(), "per car in order: drag, side force, yaw moment",
                "RMS error / the campaign's full-order peak-to-peak of the load");
  if (model.corrected())
    write_sources(file.create_group("correction_sources"), model.correction_sources, 6 * model.cars.size(),
                  "per car in order: drag, side force, lift, roll moment, pitch moment, yaw moment",
                  "RMS error of the corrected model / the run's own full-order peak-to-peak of the load");

  if (!model.held_out.empty()) write_held_out(file.create_group("verification"), model.held_out, model.cars.size());

  {
  h5::Group cars = file.create_group("cars");
  const std::vector<std::string> parameter_names(rom::kQuasiSteadyParameterNames.begin(), rom::kQuasiSteadyParameterNames.end());
  for (std::size_t c = 0; c < model.cars.size(); ++c) {
    const rom::CarModel& m = model.cars[c];
    h5::Group g = cars.create_group(car_group_name(c));
    g.set_attribute("name", m.name);
    g.set_attribute("index", static_cast<std::int64_t>(c));
    g.set_attribute("frontal_area", m.frontal_area);
    g.set_attribute("wheelbase", m.wheelbase);
    if (m.length > 0.0) {  // the body it was trained for (version 3)
      g.set_attribute("length", m.length);
      g.set_attribute("width", m.width);
      g.set_attribute("height", m.height);
    }
    if (!m.outline_fnv1a64.empty()) g.set_attribute("outline_fnv1a64", m.outline_fnv1a64);
    if (!m.surface_fnv1a64.empty()) g.set_attribute("surface_fnv1a64", m.surface_fnv1a64);
    g.set_attribute("field_dofs", m.field_dofs);
    g.set_attribute("surface_dofs", m.surface_dofs);
    g.set_attribute("field_rank", static_cast<std::int64_t>(m.field_amplitude_map.rows()));
    g.set_attribute("surface_rank", static_cast<std::int64_t>(m.surface_amplitude_map.rows()));
    g.set_attribute("field_energy", m.field_energy);
    g.set_attribute("surface_energy", m.surface_energy);
    g.set_attribute("unstable_eigenvalues_projected", static_cast<std::int64_t>(m.unstable_eigenvalues_projected));
    g.write("coefficient_map", m.coefficient_map);
    g.set_attribute("parameters", parameter_names, "coefficient_map");
    g.set_attribute("rows", std::vector<std::string>(io::kCoefficientColumns.begin(), io::kCoefficientColumns.end()),
                    "coefficient_map");
    g.write("field_amplitude_map", m.field_amplitude_map);
    g.write("surface_amplitude_map", m.surface_amplitude_map);
    g.write("A", m.A);
    g.write("B", m.B);
    g.set_attribute("columns", std::vector<std::string>{"own_lateral_velocity/apparent_speed", "partner_lateral_velocity/apparent_speed"}, "B");
    Eigen::MatrixXd eig(m.eigenvalues.size(), 2);
    for (Eigen::Index i = 0; i < m.eigenvalues.size(); ++i) eig.row(i) << m.eigenvalues(i).real(), m.eigenvalues(i).imag();
    g.write("eigenvalues", eig);
    g.set_attribute("columns", std::vector<std::string>{"real", "imaginary"}, "eigenvalues");
    write_vector(g, "field_singular_values", m.field_singular_values);
    write_vector(g, "surface_singular_values", m.surface_singular_values);
    write_envelope(g, "envelope_min", "envelope_max", m.envelope);
    if (!m.library.empty()) write_library(g, m.library);
    if (!m.correction.empty()) write_correction(g, model, m.correction);
  }
  }
  file.commit();
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxModelBytes) {
    std::filesystem::remove(path, ec);
    throw base::FileError(path.string(), "model file would be " + std::to_string(size) + " bytes, more than the " +
                                             std::to_string(kMaxModelBytes) + " allowed: lower the rank");
  }
}

rom::Model read_model(const std::filesystem::path& path) {
  h5::File file = h5::File::open(path, kModelSchema, kModelSchemaVersion);
  const int version = file.schema_version();
  if (version < 1)
    throw base::BadFile(path.string(), "schema_version " + std::to_string(version) + " is not a valid '" +
                                             std::string(kModelSchema) + "' version (this build reads 1.." +
                                             std::to_string(kModelSchemaVersion) + ")");
  rom::Model model;
  if (version >= 3) model.fidelity = file.attribute_string("fidelity");
  if (version >= 3 && file.has_attribute("base_fidelity")) model.base_fidelity = file.attribute_string("base_fidelity");
  // A model written before these attributes was trained when its file was written.
  model.trained_utc = file.attribute_string(file.has_attribute("trained_utc") ? "trained_utc" : "created_utc");
  model.trained_build_version = file.attribute_string(file.has_attribute("trained_build_version") ? "trained_build_version" : "build_version");
  if (version >= 3 && file.has_attribute("modes_fnv1a64")) {
    const std::string modes_sum = file.attribute_string("modes_fnv1a64");
    model.modes_fnv1a64 = std::strtoull(modes_sum.c_str(), nullptr, 16);
    const std::filesystem::path modes = modes_path_for(path);
    if (const std::string problem = base::input_file_problem(modes, "modes file"); !problem.empty())
      throw base::BadFile(path.string(), "its modes file " + modes.string() + ": " + problem + " (a model is the pair of files)");
    const std::uint64_t found = base::fnv1a64_file(modes);
    if (found != model.modes_fnv1a64)
      throw base::BadFile(modes.string(), "checksum mismatch: FNV-1a 64 " + base::to_hex(found) + ", the model " + path.filename().string() +
                                              " records " + modes_sum + " (a corrupt file, or the modes of another model)");
  }
  model.time_step = file.attribute_double("time_step");
  model.reference_length = file.attribute_double("reference_length");
  model.settings = file.exists("configuration") ? file.read_string("configuration") : "";
  if (!(model.time_step > 0.0)) throw base::BadFile(path.string(), "attribute 'time_step' must be > 0 (corrupt model file?)");
  const std::int64_t n_cars = file.attribute_int("n_cars");
  model.sources = read_sources(file.group("sources"), 3 * static_cast<std::size_t>(std::max<std::int64_t>(n_cars, 0)));
  if (model.corrected()) {
    if (!file.exists("correction_sources"))
      throw base::BadFile(path.string(), "corrected from '" + model.base_fidelity + "' but has no '/correction_sources' (corrupt model file?)");
    model.correction_sources = read_sources(file.group("correction_sources"), 6 * static_cast<std::size_t>(std::max<std::int64_t>(n_cars, 0)));
  }
  if (file.exists("verification") && n_cars > 0) model.held_out = read_held_out(file.group("verification"), static_cast<std::size_t>(n_cars));
  h5::Group cars = file.group("cars");
  if (n_cars < 1 || static_cast<std::size_t>(n_cars) != cars.children().size())
    throw base::BadFile(path.string(), "attribute 'n_cars' = " + std::to_string(n_cars) + " but '/cars' holds " +
                                             std::to_string(cars.children().size()) + " groups (corrupt model file?)");
  const auto P = static_cast<Eigen::Index>(rom::kQuasiSteadyParameters);
  for (std::int64_t c = 0; c < n_cars; ++c) {
    const h5::Group g = cars.group(car_group_name(static_cast<std::size_t>(c)));
    rom::CarModel m;
    m.name = g.attribute_string("name");
    m.frontal_area = g.attribute_double("frontal_area");
    m.wheelbase = g.attribute_double("wheelbase");
    if (g.has_attribute("length")) {
      m.length = g.attribute_double("length");
      m.width = g.attribute_double("width");
      m.height = g.attribute_double("height");
    }
    if (g.has_attribute("outline_fnv1a64")) m.outline_fnv1a64 = g.attribute_string("outline_fnv1a64");
    if (g.has_attribute("surface_fnv1a64")) m.surface_fnv1a64 = g.attribute_string("surface_fnv1a64");
    m.field_dofs = g.attribute_int("field_dofs");
    m.surface_dofs = g.attribute_int("surface_dofs");
    m.field_energy = g.attribute_double("field_energy");
    m.surface_energy = g.attribute_double("surface_energy");
    m.unstable_eigenvalues_projected = static_cast<int>(g.attribute_int("unstable_eigenvalues_projected"));
    const auto field_rank = static_cast<Eigen::Index>(g.attribute_int("field_rank"));
    const auto surface_rank = static_cast<Eigen::Index>(g.attribute_int("surface_rank"));
    m.coefficient_map = read_checked(g, "coefficient_map", static_cast<Eigen::Index>(rom::kCoefficients), P);
    m.field_amplitude_map = read_checked(g, "field_amplitude_map", field_rank, P);
    m.surface_amplitude_map = read_checked(g, "surface_amplitude_map", surface_rank, P);
    m.A = read_checked(g, "A", static_cast<Eigen::Index>(rom::kCoefficients), static_cast<Eigen::Index>(rom::kCoefficients));
    m.B = read_checked(g, "B", static_cast<Eigen::Index>(rom::kCoefficients), static_cast<Eigen::Index>(rom::kControlInputs));
    // The eigenvalues of the reduced operator: as many as the DMDc rank, at most A's size (A's
    // other eigenvalues are zero).
    const Eigen::MatrixXd eig = read_checked(g, "eigenvalues", -1, 2);
    if (eig.rows() > m.A.rows())
      throw base::BadFile(path.string(), "'" + g.path() + "/eigenvalues' has " + std::to_string(eig.rows()) + " rows, more than A's " +
                                               std::to_string(m.A.rows()) + " (corrupt model file?)");
    m.eigenvalues.resize(eig.rows());
    for (Eigen::Index i = 0; i < eig.rows(); ++i) {
      m.eigenvalues(i) = {eig(i, 0), eig(i, 1)};
      if (std::abs(m.eigenvalues(i)) > 1.0 + 1e-9)
        throw base::BadFile(path.string(), "'" + g.path() + "/eigenvalues' holds |lambda| = " +
                                                 std::to_string(std::abs(m.eigenvalues(i))) +
                                                 " > 1: an unstable operator (corrupt model file?)");
    }
    m.field_singular_values = read_vector(g, "field_singular_values", -1);
    m.surface_singular_values = read_vector(g, "surface_singular_values", -1);
    m.envelope = read_envelope(g, "envelope_min", "envelope_max");
    if (version >= 2 && g.exists("library")) m.library = read_library(g);
    if (version >= 3 && g.exists("correction")) m.correction = read_correction(g, model);
    model.cars.push_back(std::move(m));
  }
  if (const std::string problem = rom::model_problem(model); !problem.empty())
    throw base::BadFile(path.string(), "not a usable model: " + problem + " (corrupt model file?)");
  model.file = path.string();
  return model;
}

void write_modes(const std::vector<CarModes>& modes, const std::filesystem::path& path, const std::string& settings) {
  h5::File file = h5::File::create(path, {kModesSchema, kModesSchemaVersion, settings});
  file.set_attribute("n_cars", static_cast<std::int64_t>(modes.size()));
  file.set_attribute("field_layout", std::string("u, v, p stacked; each box cell row-major [ny, nx]"));
  {
  h5::Group cars = file.create_group("cars");
  for (std::size_t c = 0; c < modes.size(); ++c) {
    const CarModes& m = modes[c];
    h5::Group g = cars.create_group(car_group_name(c));
    g.set_attribute("name", m.name);
    const std::vector<double> shape(m.box_shape.begin(), m.box_shape.end());
    g.set_attribute("box_shape", std::span<const double>(shape));
    write_vector(g, "field_mean", m.field_mean);
    g.write("field_modes", Eigen::MatrixXd(m.field_modes));
    write_vector(g, "surface_mean", m.surface_mean, "Pa");
    g.write("surface_modes", Eigen::MatrixXd(m.surface_modes));
  }
  }
  file.commit();
}

std::vector<CarModes> read_modes(const std::filesystem::path& path) {
  h5::File file = h5::File::open(path, kModesSchema, kModesSchemaVersion);
  const std::int64_t n = file.attribute_int("n_cars");
  const h5::Group cars = file.group("cars");
  std::vector<CarModes> out;
  for (std::int64_t c = 0; c < n; ++c) {
    const h5::Group g = cars.group(car_group_name(static_cast<std::size_t>(c)));
    CarModes m;
    m.name = g.attribute_string("name");
    for (double s : g.attribute_doubles("box_shape")) m.box_shape.push_back(static_cast<std::int64_t>(s));
    m.field_mean = read_vector(g, "field_mean", -1);
    m.field_modes = read_checked(g, "field_modes", m.field_mean.size(), -1);
    m.surface_mean = read_vector(g, "surface_mean", -1);
    m.surface_modes = read_checked(g, "surface_modes", m.surface_mean.size(), -1);
    out.push_back(std::move(m));
  }
  return out;
}

std::filesystem::path modes_path_for(const std::filesystem::path& model_path) {
  std::filesystem::path stem = model_path;
  stem.replace_extension();
  return stem.string() + ".modes.h5";
}


}  // namespace overtake::rom_io
