// `import overtake`: scenarios, ROM studies, sweeps, the vehicle model alone, full-order datasets,
// models and verification scores from Python, on the libraries the CLI runs on. Errors are
// Python exceptions carrying the CLI's messages; series are numpy arrays viewing the C++ data.
#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "overtake/base/error.hpp"
#include "overtake/base/input_file.hpp"
#include "overtake/base/relative_state.hpp"
#include "overtake/base/scenario_inputs.hpp"
#include "overtake/base/signal.hpp"
#include "overtake/io/scenario_io.hpp"
#include "overtake/io/snapshots.hpp"
#include "overtake/python/convert.hpp"
#include "overtake/rom/model.hpp"
#include "overtake/rom_io/model_file.hpp"
#include "overtake/runtime/output.hpp"
#include "overtake/runtime/study.hpp"
#include "overtake/runtime/sweep.hpp"
#include "overtake/vehicle_io/run_io.hpp"
#include "overtake/verify/verify.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;
using namespace overtake;
using python::to_python;

namespace {

using ScenarioPtr = std::shared_ptr<const base::Scenario>;
using ModelPtr = std::shared_ptr<const rom::Model>;

// A scenario argument: a Scenario, a file path, or a dict of the scenario file's contents.
ScenarioPtr as_scenario(py::handle s, py::handle overrides, const fs::path& directory = ".") {
  const std::vector<io::Override> ov = python::to_overrides(overrides);
  if (py::isinstance<base::Scenario>(s)) {
    if (ov.empty()) return s.cast<ScenarioPtr>();
    const auto& sc = s.cast<const base::Scenario&>();
    return std::make_shared<base::Scenario>(io::parse_scenario(sc.effective_yaml, sc.name, sc.source_file.parent_path(), ov));
  }
  if (py::isinstance<py::dict>(s)) {
    YAML::Emitter e;
    e << python::to_yaml(s, "scenario");
    return std::make_shared<base::Scenario>(io::parse_scenario(e.c_str(), "scenario (dict)", directory, ov));
  }
  if (py::isinstance<py::str>(s) || py::hasattr(s, "__fspath__"))
    return std::make_shared<base::Scenario>(io::load_scenario(py::str(s).cast<std::string>(), ov));
  throw base::InputError("scenario", "", "expected an overtake.Scenario, a scenario file path or a dict");
}

ModelPtr as_model(py::handle m) {
  if (py::isinstance<rom::Model>(m)) return m.cast<ModelPtr>();
  if (py::isinstance<py::str>(m) || py::hasattr(m, "__fspath__"))
    return std::make_shared<rom::Model>(runtime::load_model(py::str(m).cast<std::string>(), "rom"));
  throw base::InputError("rom", "", "expected an overtake.Model or a model file path");
}

py::dict extremum(const runtime::Extremum& e, double scale = 1.0) {
  py::dict d;
  d["value"] = e.value * scale;
  d["time"] = e.time;
  d["where"] = e.car;
  return d;
}

py::object nan_none(double v) { return std::isnan(v) ? py::object(py::none()) : py::object(py::float_(v)); }

py::dict summary_dict(const runtime::StudySummary& s, const rom::Model& model) {
  constexpr double deg = 180.0 / 3.14159265358979323846;
  py::dict d;
  d["steps"] = s.steps;
  d["simulated_time_s"] = s.simulated_time;
  d["peak_yaw_deg"] = extremum(s.peak_yaw, deg);
  d["peak_yaw_rate_deg_s"] = extremum(s.peak_yaw_rate, deg);
  d["peak_lateral_displacement_m"] = extremum(s.peak_lateral_displacement);
  d["min_clearance_m"] = extremum(s.min_clearance);
  d["min_edge_clearance_m"] = extremum(s.min_edge_clearance);
  d["contact_time_s"] = nan_none(s.contact_time);
  d["contact_cars"] = s.contact_cars;
  d["ended_at_contact"] = s.ended_at_contact;
  d["left_road_time_s"] = nan_none(s.left_road_time);
  d["left_road"] = s.left_road;
  d["other_vehicles"] = s.other_vehicles;
  d["envelope_steps_outside"] = s.envelope.steps_any_outside;
  d["envelope_notes"] = s.envelope.describe();
  if (s.coverage.available) {
    py::dict c;
    c["covered"] = s.coverage.covered;
    c["nearest_run"] = s.coverage_nearest;
    c["distance_in_spacings"] = s.coverage.spacing > 0.0 ? s.coverage.distance / s.coverage.spacing : s.coverage.distance;
    c["beyond_range"] = s.coverage.beyond_range;
    c["nearest_cross_validated_error"] = py::make_tuple(nan_none(s.coverage.nearest_error[0]), nan_none(s.coverage.nearest_error[1]),
                                                        nan_none(s.coverage.nearest_error[2]));
    d["coverage"] = c;
  } else {
    d["coverage"] = py::none();
  }
  d["model_fidelity"] = model.fidelity;
  return d;
}

// What the CLI prints as warnings, as Python warnings.
void warn(const runtime::StudySummary& s) {
  const py::object warnings = py::module_::import("warnings");
  for (const std::string& w : runtime::study_warnings(s)) warnings.attr("warn")(w, py::module_::import("builtins").attr("UserWarning"), 2);
}

// A finished ROM study: its series as numpy views (no copy) and its summary.
struct StudyResult {
  std::shared_ptr<runtime::RomStudy> study;
  ModelPtr model;
  ScenarioPtr scenario;
  double wall_seconds = 0.0;       ///< the study loop [s]
  double construct_seconds = 0.0;  ///< the study's construction: vehicles, static equilibrium [s]
};

std::string csv_name(const std::string& column, const std::string& unit) {
  return unit.empty() || unit == "-" ? column : column + " [" + unit + "]";
}

py::dict series_of(const StudyResult& r) {
  py::dict d;
  const auto& cols = r.study->columns();
  const long n = r.study->steps_done();
  if (n == 0) return d;
  const double* base = r.study->series_row(0);
  for (std::size_t k = 0; k < cols.size(); ++k)
    d[py::str(cols[k])] = python::view(r.study, base + k, n, static_cast<py::ssize_t>(cols.size() * sizeof(double)));
  return d;
}

py::dict car_dict(const base::CarSeries& s) {
  py::dict d;
  d["car"] = s.car;
  for (const base::CarSeriesColumn& c : base::kCarSeriesColumns) d[py::str(c.name)] = python::adopt(std::vector<double>(s.*c.values));
  py::dict units;
  for (const base::CarSeriesColumn& c : base::kCarSeriesColumns) units[py::str(c.name)] = c.unit;
  d["units"] = units;
  return d;
}

py::dict scores(const verify::ForceScore& f) {
  py::dict d;
  d["rms"] = f.rms;
  d["peak_value"] = f.peak_value;
  d["peak_position"] = f.peak_position;
  d["phase_lag_s"] = f.phase_lag;
  return d;
}

// A vector or a matrix column as a new 1-D array.
py::array_t<double> column(const Eigen::Ref<const Eigen::VectorXd>& v) { return python::adopt(std::vector<double>(v.data(), v.data() + v.size())); }

// A matrix as a new 2-D array (row-major).
py::array_t<double> matrix(const Eigen::MatrixXd& m) {
  py::array_t<double> a({m.rows(), m.cols()});
  auto r = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) r(i, j) = m(i, j);
  return a;
}

py::dict model_car(const rom::CarModel& c) {
  py::dict d;
  d["name"] = c.name;
  d["frontal_area_m2"] = c.frontal_area;
  d["wheelbase_m"] = c.wheelbase;
  d["length_m"] = c.length;
  d["width_m"] = c.width;
  d["height_m"] = c.height;
  d["outline_fnv1a64"] = c.outline_fnv1a64;
  d["surface_fnv1a64"] = c.surface_fnv1a64;
  py::dict env;
  for (std::size_t k = 0; k < base::kFeatureCount; ++k)
    env[py::str(std::string(base::kFeatureColumns[k]))] = py::make_tuple(c.envelope.min[k], c.envelope.max[k], base::kFeatureUnits[k]);
  d["envelope"] = env;
  d["field_singular_values"] = column(c.field_singular_values);
  d["surface_singular_values"] = column(c.surface_singular_values);
  d["field_energy"] = c.field_energy;
  d["surface_energy"] = c.surface_energy;
  d["field_rank"] = c.field_amplitude_map.rows();
  d["surface_rank"] = c.surface_amplitude_map.rows();
  d["coefficient_map"] = matrix(c.coefficient_map);
  std::vector<std::complex<double>> eig(c.eigenvalues.data(), c.eigenvalues.data() + c.eigenvalues.size());
  d["eigenvalues"] = py::array(py::cast(eig));
  d["remainder_library_runs"] = c.library.runs.size();
  return d;
}

py::object held_out(const rom::Model& m) {
  if (m.held_out.empty()) return py::none();
  const rom::HeldOutVerification& v = m.held_out;
  py::dict d;
  d["campaign"] = v.campaign;
  d["recorded_utc"] = v.recorded_utc;
  d["build_version"] = v.build_version;
  d["window"] = py::make_tuple(v.window_min, v.window_max);
  d["lowpass_hz"] = v.lowpass_hz;
  d["thresholds"] = py::make_tuple(v.thresholds[0], v.thresholds[1], v.thresholds[2]);
  py::list runs;
  for (const auto& r : v.runs) {
    py::dict rd;
    rd["name"] = r.name;
    rd["passed"] = r.passed;
    rd["inside_envelope"] = r.inside_envelope;
    rd["ensemble_size"] = r.ensemble_size;
    py::list cars;
    for (const auto& x : r.cars) {
      py::dict c;
      for (std::size_t k = 0; k < x.size(); ++k) c[py::str(rom::kHeldOutScoreNames[k])] = x[k];
      cars.append(c);
    }
    rd["cars"] = cars;
    runs.append(rd);
  }
  d["runs"] = runs;
  return d;
}

// A CSV the product wrote (header "name [unit]" cells, numbers below) as a dict of arrays.
py::dict read_csv_columns(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw base::FileError(file.string(), "cannot read");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream hs(line);
  for (std::string cell; std::getline(hs, cell, ',');) names.push_back(cell);
  std::vector<std::vector<double>> cols(names.size());
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ls(line);
    std::size_t k = 0;
    for (std::string cell; std::getline(ls, cell, ',') && k < cols.size(); ++k) cols[k].push_back(std::strtod(cell.c_str(), nullptr));
  }
  py::dict d;
  for (std::size_t k = 0; k < names.size(); ++k) d[py::str(names[k])] = python::adopt(std::move(cols[k]));
  return d;
}

// A float32 snapshot field as a numpy array of the box's shape ([nz,] ny, nx).
py::array_t<float> field(std::vector<float>&& v, const io::SnapshotBox& box) {
  auto* owned = new std::vector<float>(std::move(v));
  py::capsule base(owned, [](void* p) { delete static_cast<std::vector<float>*>(p); });
  std::vector<py::ssize_t> shape;
  for (auto it = box.shape.rbegin(); it != box.shape.rend(); ++it) shape.push_back(static_cast<py::ssize_t>(*it));
  return py::array_t<float>(shape, owned->data(), base);
}

}  // namespace

PYBIND11_MODULE(overtake, m) {
  m.doc() = "Overtaking cars in crosswind: scenarios, ROM studies, sweeps, the vehicle model, datasets, models and verification.";
  // Registered base classes first: pybind11 tries the translators newest first.
  static py::exception<base::FileError> file_error(m, "FileError", PyExc_OSError);
  static py::exception<base::BadFile> bad_file(m, "BadFileError", file_error.ptr());
  static py::exception<base::InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<base::NotAvailable> not_available(m, "NotAvailableError", PyExc_NotImplementedError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const base::BadFile& e) {
      bad_file(e.what());
    } catch (const base::FileError& e) {
      file_error(e.what());
    } catch (const base::InputError& e) {
      input_error(e.what());
    } catch (const base::NotAvailable& e) {
      not_available(e.what());
    }
  });

  py::class_<base::Scenario, std::shared_ptr<base::Scenario>>(m, "Scenario", "A checked scenario: load_scenario() or scenario()")
      .def_property_readonly("name", [](const base::Scenario& s) { return s.name; })
      .def_property_readonly("kind", [](const base::Scenario& s) { return base::to_string(s.kind); })
      .def_property_readonly("time_step", [](const base::Scenario& s) { return s.time.step; }, "exchange step [s]")
      .def_property_readonly("duration", [](const base::Scenario& s) { return s.time.duration; }, "[s]")
      .def_property_readonly("source_file", [](const base::Scenario& s) { return s.source_file; })
      .def_property_readonly("effective", [](const base::Scenario& s) { return to_python(YAML::Load(s.effective_yaml)); },
                             "the effective configuration (every default filled in) as a dict")
      .def("__repr__", [](const base::Scenario& s) { return "<overtake.Scenario '" + s.name + "' (" + base::to_string(s.kind) + ")>"; });

  m.def("load_scenario", [](const fs::path& path, py::object overrides) { return std::const_pointer_cast<base::Scenario>(as_scenario(py::str(path.string()), overrides)); },
        py::arg("path"), py::arg("overrides") = py::none(),
        "A scenario file, checked as `overtake check` checks it; overrides as --set: {\"wind.speed\": 12}");
  m.def("scenario", [](py::dict d, const fs::path& directory, py::object overrides) { return std::const_pointer_cast<base::Scenario>(as_scenario(d, overrides, directory)); },
        py::arg("contents"), py::arg("directory") = fs::path("."), py::arg("overrides") = py::none(),
        "A scenario from a dict of a scenario file's contents; relative paths in it from `directory`");
  m.def("check", [](py::object s, py::object overrides) { return to_python(YAML::Load(as_scenario(s, overrides)->effective_yaml)); },
        py::arg("scenario"), py::arg("overrides") = py::none(), "The effective configuration of a scenario (file, dict or Scenario) as a dict");

  py::class_<rom::Model, std::shared_ptr<rom::Model>>(m, "Model", "A reduced-order model file, checked: load_model()")
      .def_property_readonly("fidelity", [](const rom::Model& x) { return x.fidelity; })
      .def_property_readonly("base_fidelity", [](const rom::Model& x) { return x.base_fidelity; },
                             "The fidelity of the runs its map and remainder come from, where a correction lifts them to `fidelity`; '' without one")
      .def_property_readonly("time_step", [](const rom::Model& x) { return x.time_step; }, "the exchange step studies must use [s]")
      .def_property_readonly("reference_length", [](const rom::Model& x) { return x.reference_length; }, "L of X/L [m]")
      .def_property_readonly("file", [](const rom::Model& x) { return x.file; }, "the model file it was read from")
      .def_property_readonly("trained_utc", [](const rom::Model& x) { return x.trained_utc; })
      .def_property_readonly("trained_build_version", [](const rom::Model& x) { return x.trained_build_version; })
      .def_property_readonly("settings", [](const rom::Model& x) { return to_python(YAML::Load(x.settings)); })
      .def_property_readonly("cars", [](const rom::Model& x) {
        py::list l;
        for (const rom::CarModel& c : x.cars) l.append(model_car(c));
        return l;
      }, "per car slot: the body it was trained for, its envelope (min, max, unit per input), POD singular values, maps")
      .def_property_readonly("sources", [](const rom::Model& x) {
        py::list l;
        for (const rom::SourceDataset& s : x.sources) {
          py::dict d;
          d["scenario"] = s.scenario;
          d["path"] = s.path;
          d["fnv1a64"] = base::to_hex(s.fnv1a64);
          d["bytes"] = s.bytes;
          if (!s.inputs.empty()) {
            py::dict in;
            for (std::size_t k = 0; k < s.inputs.size() && k < base::kScenarioInputs; ++k) in[py::str(std::string(base::kScenarioInputNames[k]))] = nan_none(s.inputs[k]);
            d["inputs"] = in;
          }
          if (!s.cross_validation_error.empty()) d["cross_validation_error"] = s.cross_validation_error;
          l.append(d);
        }
        return l;
      }, "the training runs")
      .def_property_readonly("held_out", [](const rom::Model& x) { return held_out(x); }, "the recorded held-out verification, or None")
      .def("__repr__", [](const rom::Model& x) {
        return "<overtake.Model " + x.fidelity + ", " + std::to_string(x.cars.size()) + " car slots, " + std::to_string(x.sources.size()) + " training runs>";
      });
  m.def("read_modes", [](const fs::path& model_path) {
        py::list l;
        for (const rom_io::CarModes& c : rom_io::read_modes(rom_io::modes_path_for(model_path))) {
          py::dict d;
          d["name"] = c.name;
          d["box_shape"] = c.box_shape;
          d["field_mean"] = column(c.field_mean);
          d["field_modes"] = matrix(c.field_modes);
          d["surface_mean"] = column(c.surface_mean);
          d["surface_modes"] = matrix(c.surface_modes);
          l.append(d);
        }
        return l;
      }, py::arg("model"),
      "The POD modes of a model (from its modes file beside it), per car slot: the flow field's mean and modes [dofs, rank] "
      "(u, v and p / (rho U_ref) of the car-fixed box, docs/rom.md) and the surface pressure's");
  m.def("load_model", [](const fs::path& path) { return std::const_pointer_cast<rom::Model>(as_model(py::str(path.string()))); }, py::arg("path"),
        "A model file (and its modes file beside it), every array checked");

  py::class_<StudyResult>(m, "Study", "A finished ROM study: run()")
      .def_property_readonly("series", [](const StudyResult& r) { return series_of(r); },
                             "every recorded column by name (as the study's CSV, units in .units), numpy views of the study's table")
      .def_property_readonly("units", [](const StudyResult& r) {
        py::dict d;
        for (std::size_t k = 0; k < r.study->columns().size(); ++k) d[py::str(r.study->columns()[k])] = r.study->units()[k];
        return d;
      })
      .def_property_readonly("table", [](const StudyResult& r) {
        const auto cols = static_cast<py::ssize_t>(r.study->columns().size());
        auto* keep = new std::shared_ptr<runtime::RomStudy>(r.study);
        py::capsule base(keep, [](void* p) { delete static_cast<std::shared_ptr<runtime::RomStudy>*>(p); });
        return py::array_t<double>({static_cast<py::ssize_t>(r.study->steps_done()), cols},
                                   {cols * static_cast<py::ssize_t>(sizeof(double)), static_cast<py::ssize_t>(sizeof(double))},
                                   r.study->steps_done() > 0 ? r.study->series_row(0) : nullptr, base);
      }, "the whole table [steps, columns] (no copy); column names in .columns")
      .def_property_readonly("columns", [](const StudyResult& r) { return r.study->columns(); })
      .def("car", [](const StudyResult& r, py::object which) {
        std::size_t i = 0;
        if (py::isinstance<py::int_>(which)) {
          i = which.cast<std::size_t>();
        } else {
          const std::string name = which.cast<std::string>();
          for (i = 0; i < r.study->car_count() && r.study->car_series(i).car != name; ++i) {}
        }
        if (i >= r.study->car_count()) throw base::InputError("car", py::str(which).cast<std::string>(), "no such car in the study");
        return car_dict(r.study->car_series(i));
      }, py::arg("car"), "one car's series (time, X/L, the six loads, yaw, lateral displacement) by index or name, with units")
      .def_property_readonly("cars", [](const StudyResult& r) {
        std::vector<std::string> names;
        for (std::size_t i = 0; i < r.study->car_count(); ++i) names.push_back(r.study->car_series(i).car);
        return names;
      })
      .def_property_readonly("summary", [](const StudyResult& r) { return summary_dict(r.study->summary(), *r.model); })
      .def_property_readonly("summary_text", [](const StudyResult& r) { return runtime::summary_text(r.study->summary()); })
      .def_property_readonly("wall_seconds", [](const StudyResult& r) { return r.wall_seconds; }, "the study loop's wall time [s]")
      .def_property_readonly("construct_seconds", [](const StudyResult& r) { return r.construct_seconds; },
                             "the study's construction (vehicle models, static equilibrium) [s]")
      .def("__repr__", [](const StudyResult& r) {
        return "<overtake.Study '" + r.scenario->name + "': " + std::to_string(r.study->steps_done()) + " steps>";
      });

  m.def("run", [](py::object scenario, py::object rom, py::object overrides, bool allow_other_vehicle, bool end_at_contact, py::object out) {
        StudyResult r;
        r.scenario = as_scenario(scenario, overrides);
        r.model = as_model(rom);
        if (r.scenario->kind != base::ScenarioKind::overtaking)
          throw base::InputError(r.scenario->source_file.string(), "kind", "run() needs an overtaking scenario (vehicle() runs vehicle_only ones)");
        runtime::StudyOptions o;
        o.allow_other_vehicle = allow_other_vehicle;
        o.end_at_contact = end_at_contact;
        const auto c0 = std::chrono::steady_clock::now();
        r.study = std::make_shared<runtime::RomStudy>(*r.scenario, *r.model, o);
        r.construct_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
        {
          py::gil_scoped_release release;
          const auto t0 = std::chrono::steady_clock::now();
          r.study->run();
          r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }
        if (!out.is_none()) runtime::write_run_outputs(*r.study, r.model->file, py::str(out).cast<std::string>(), r.scenario->output.plots);
        warn(r.study->summary());
        return r;
      },
      py::arg("scenario"), py::arg("rom") = std::string(runtime::kDefaultModelPath), py::arg("overrides") = py::none(),
      py::arg("allow_other_vehicle") = false, py::arg("end_at_contact") = true, py::arg("out") = py::none(),
      "A what-if study on the ROM (as `overtake run`); out: also write its HDF5, CSV and plots there");

  m.def("sweep", [](const fs::path& file, py::object rom, int threads, py::object overrides) {
        const io::Study st = io::load_study(file, python::to_overrides(overrides));
        if (st.kind != io::StudyKind::sweep) throw base::InputError(file.string(), "kind", "sweep() needs a sweep file (kind: sweep)");
        const ModelPtr model = as_model(rom);
        std::vector<runtime::SweepRow> rows;
        {
          py::gil_scoped_release release;
          rows = runtime::run_sweep(st, *model, threads);
        }
        py::list out;
        for (const runtime::SweepRow& row : rows) {
          py::dict d;
          d["name"] = row.name;
          for (std::size_t k = 0; k < st.grid_keys.size() && k < row.varied.size(); ++k) d[py::str(st.grid_keys[k])] = to_python(YAML::Load(row.varied[k]));
          d["min_clearance_m"] = row.min_clearance;
          d["peak_yaw_rate_deg_s"] = row.peak_yaw_rate;
          d["peak_yaw_deg"] = row.peak_yaw;
          d["peak_lateral_displacement_m"] = row.peak_lateral_displacement;
          d["min_edge_clearance_m"] = row.min_edge_clearance;
          d["envelope_steps_outside"] = row.envelope_steps_outside;
          d["contact_time_s"] = nan_none(row.contact_time);
          d["left_road_time_s"] = nan_none(row.left_road_time);
          d["error"] = row.error.empty() ? py::object(py::none()) : py::object(py::str(row.error));
          out.append(d);
        }
        return out;
      },
      py::arg("sweep"), py::arg("rom") = std::string(runtime::kDefaultModelPath), py::arg("threads") = 0, py::arg("overrides") = py::none(),
      "The runs of a sweep file on the ROM, in parallel (threads 0: every core), one record per run in run order");

  m.def("vehicle", [](py::object scenario, py::object overrides, py::object out) {
        std::vector<io::Override> ov = python::to_overrides(overrides);
        fs::path dir;
        bool temporary = out.is_none();
        if (temporary) {
          dir = fs::temp_directory_path() / ("overtake_python_vehicle_" + std::to_string(::getpid()) + "_" + std::to_string(reinterpret_cast<std::uintptr_t>(&ov)));
        } else {
          dir = py::str(out).cast<std::string>();
        }
        base::Scenario sc = *as_scenario(scenario, py::none());
        if (!ov.empty()) sc = io::parse_scenario(sc.effective_yaml, sc.name, sc.source_file.parent_path(), ov);
        if (sc.kind != base::ScenarioKind::vehicle_only)
          throw base::InputError(sc.source_file.string(), "kind", "vehicle() needs a vehicle_only scenario (run() runs overtaking ones)");
        sc.output.directory = dir;
        vehicle_io::VehicleRunSummary s;
        {
          py::gil_scoped_release release;
          s = vehicle_io::run_vehicle_only(sc);
        }
        py::dict d;
        d["series"] = read_csv_columns(s.csv);
        py::dict sum;
        constexpr double deg = 180.0 / 3.14159265358979323846;
        sum["steps"] = s.steps;
        sum["final_yaw_deg"] = s.final_yaw * deg;
        sum["final_roll_deg"] = s.final_roll * deg;
        sum["final_pitch_deg"] = s.final_pitch * deg;
        sum["final_lateral_m"] = s.final_lateral;
        sum["max_abs_yaw_deg"] = s.max_abs_yaw * deg;
        sum["max_abs_roll_deg"] = s.max_abs_roll * deg;
        sum["max_abs_lateral_m"] = s.max_abs_lateral;
        sum["wall_seconds"] = s.wall_seconds;
        d["summary"] = sum;
        if (temporary) {
          std::error_code ec;
          fs::remove_all(dir, ec);
        } else {
          d["files"] = std::vector<fs::path>{s.hdf5, s.csv, s.png};
        }
        return d;
      },
      py::arg("scenario"), py::arg("overrides") = py::none(), py::arg("out") = py::none(),
      "The vehicle model alone under the scenario's prescribed loads (kind vehicle_only, as `overtake vehicle`): its series and summary");

  py::class_<io::SnapshotReader, std::shared_ptr<io::SnapshotReader>>(m, "Dataset", "A full-order snapshot dataset: read_dataset()")
      .def_property_readonly("path", &io::SnapshotReader::path)
      .def_property_readonly("run", [](const io::SnapshotReader& r) {
        const io::SnapshotRunInfo& i = r.run();
        py::dict d;
        d["scenario"] = i.scenario;
        d["coupling"] = i.coupling;
        d["dimension"] = i.dimension;
        d["fidelity"] = i.fidelity;
        d["solver"] = i.solver;
        d["grid"] = i.grid;
        d["grid_description"] = i.grid_description;
        d["time_step_s"] = i.time_step;
        d["snapshot_every_steps"] = i.snapshot_every_steps;
        d["reference_length_m"] = i.reference_length;
        d["density_kg_m3"] = i.density;
        d["status"] = i.status;
        d["wall_seconds"] = i.wall_seconds ? py::object(py::float_(*i.wall_seconds)) : py::object(py::none());
        d["configuration"] = to_python(YAML::Load(i.configuration));
        return d;
      }, "the run's attributes and its effective configuration")
      .def_property_readonly("cars", [](const io::SnapshotReader& r) {
        std::vector<std::string> n;
        for (const auto& c : r.cars()) n.push_back(c.name);
        return n;
      })
      .def_property_readonly("steps", &io::SnapshotReader::steps)
      .def_property_readonly("time", [](const io::SnapshotReader& r) { return python::adopt(r.time()); }, "[s]")
      .def("series", [](const io::SnapshotReader& r, const std::string& car) {
        const std::size_t c = r.car_index(car);
        py::dict d;
        const Eigen::MatrixXd loads = r.loads(c), co = r.coefficients(c), st = r.state(c);
        static constexpr std::array<const char*, 6> kLoadUnits = {"N", "N", "N", "N m", "N m", "N m"};
        for (std::size_t k = 0; k < io::kLoadColumns.size(); ++k)
          d[py::str(csv_name(io::kLoadColumns[k], kLoadUnits[k]))] = column(loads.col(static_cast<Eigen::Index>(k)));
        for (std::size_t k = 0; k < io::kCoefficientColumns.size(); ++k)
          d[py::str(io::kCoefficientColumns[k])] = column(co.col(static_cast<Eigen::Index>(k)));
        const auto& names = r.cars()[c].state_columns;
        for (std::size_t k = 0; k < names.size() && static_cast<Eigen::Index>(k) < st.cols(); ++k)
          d[py::str(names[k])] = column(st.col(static_cast<Eigen::Index>(k)));
        return d;
      }, py::arg("car"), "one car's per-step series: loads (body axes at the reference point), coefficients, vehicle state (SI, angles in rad)")
      .def("loads", [](const io::SnapshotReader& r, const std::string& car) { return matrix(r.loads(r.car_index(car))); }, py::arg("car"),
           "[steps, 6]: Fx, Fy, Fz [N], Mx, My, Mz [N m], body axes at the reference point")
      .def("features", [](const io::SnapshotReader& r, const std::string& car) { return matrix(r.features(r.car_index(car))); }, py::arg("car"),
           "[steps, features]: the relative state the ROM reads (overtake.feature_columns)")
      .def("state", [](const io::SnapshotReader& r, const std::string& car) { return matrix(r.state(r.car_index(car))); }, py::arg("car"),
           "[steps, columns]: the vehicle state (the dataset's state columns, SI, angles in rad)")
      .def("snapshot_times", [](const io::SnapshotReader& r, const std::string& car) { return python::adopt(r.snapshot_times(r.car_index(car))); }, py::arg("car"))
      .def("snapshot", [](const io::SnapshotReader& r, const std::string& car, std::int64_t k) {
        const std::size_t c = r.car_index(car);
        if (k < 0 || k >= r.snapshots(c))
          throw base::InputError(r.path().string(), "snapshot", std::to_string(k) + " is not one of the car's " + std::to_string(r.snapshots(c)) + " snapshots");
        io::CarSnapshot s;
        r.read_snapshot(c, k, s);
        const io::SnapshotBox& box = r.cars()[c].box;
        py::dict d;
        std::vector<float> mask(s.mask.begin(), s.mask.end());
        d["mask"] = field(std::move(mask), box);
        d["u"] = field(std::move(s.u), box);
        d["v"] = field(std::move(s.v), box);
        if (!s.w.empty()) d["w"] = field(std::move(s.w), box);
        d["p"] = field(std::move(s.p), box);
        if (!s.nu_t.empty()) d["nu_t"] = field(std::move(s.nu_t), box);
        auto* sp = new std::vector<float>(std::move(s.surface_pressure));
        d["surface_pressure"] = py::array_t<float>({static_cast<py::ssize_t>(sp->size())}, sp->data(),
                                                   py::capsule(sp, [](void* p) { delete static_cast<std::vector<float>*>(p); }));
        d["origin_m"] = box.origin;
        d["spacing_m"] = box.spacing;
        return d;
      }, py::arg("car"), py::arg("index"),
      "snapshot `index` of a car: the car-fixed box's fields (mask, u, v [m/s, body axes, relative to the car], p [Pa]) as [ny, nx] arrays, and the surface pressure")
      .def("stations", [](const io::SnapshotReader& r, const std::string& car) { return matrix(r.cars()[r.car_index(car)].stations); }, py::arg("car"),
           "the surface-pressure stations [n, 2], body frame [m]");
  m.def("read_dataset", [](const fs::path& path) { return std::make_shared<io::SnapshotReader>(path); }, py::arg("path"),
        "A full-order dataset, every array checked");

  m.def("verify", [](py::object scenario, py::object rom, const fs::path& fom, py::object overrides, double window_min, double window_max, double lowpass_hz) {
        const ScenarioPtr sc = as_scenario(scenario, overrides);
        const ModelPtr model = as_model(rom);
        const io::SnapshotReader reader(fom);
        verify::check_same_scenario(reader, *sc);
        verify::VerifyOptions o;
        o.window_min = window_min;
        o.window_max = window_max;
        o.lowpass_hz = lowpass_hz;
        runtime::StudyOptions so;
        so.end_at_contact = false;
        runtime::RomStudy study(*sc, *model, so);
        verify::VerifyResult r;
        {
          py::gil_scoped_release release;
          study.run();
          r = verify::score(verify::fom_history(reader, *sc), verify::rom_history(study), verify::quasi_steady_history(reader, *sc), sc->time.step,
                            sc->overtaking.cars.front().body.length, o);
        }
        py::dict d;
        d["scenario"] = sc->name;
        d["passed"] = r.passed();
        d["failures"] = r.failures;
        d["baseline_available"] = r.baseline_available;
        py::list cars;
        for (const verify::CarScore& c : r.cars) {
          py::dict cd;
          cd["car"] = c.name;
          cd["drag"] = scores(c.drag);
          cd["side_force"] = scores(c.side);
          cd["yaw_moment"] = scores(c.yaw_moment);
          cd["quasi_steady_drag"] = scores(c.qs_drag);
          cd["quasi_steady_side_force"] = scores(c.qs_side);
          cd["quasi_steady_yaw_moment"] = scores(c.qs_yaw_moment);
          cd["peak_yaw_error"] = c.peak_yaw_error;
          cd["peak_lateral_error"] = c.peak_lateral_error;
          cars.append(cd);
        }
        d["cars"] = cars;
        return d;
      },
      py::arg("scenario"), py::arg("rom"), py::arg("fom"), py::arg("overrides") = py::none(), py::arg("window_min") = -2.0, py::arg("window_max") = 2.0,
      py::arg("lowpass_hz") = 3.0,
      "The ROM scored against a full-order dataset of the same scenario (as `overtake verify --fom`): RMS errors over the full-order "
      "peak-to-peak after the low-pass, beside the quasi-steady baseline's");

  m.def("read_verify_report", [](const fs::path& path) {
        std::ifstream in(path);
        if (!in) throw base::FileError(path.string(), "cannot read the verify report");
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        return py::module_::import("json").attr("loads")(text);
      }, py::arg("path"), "A verify_report.json that `overtake verify` wrote, as a dict");

  m.def("lowpass", [](std::vector<double> x, double dt, double cutoff_hz) { return python::adopt(base::lowpass(x, dt, cutoff_hz)); },
        py::arg("x"), py::arg("dt"), py::arg("cutoff_hz") = 3.0,
        "verify's filter: a 2nd-order Butterworth low-pass run forward and backward (zero phase); dt [s], cutoff [Hz]");
  m.attr("feature_columns") = std::vector<std::string>(base::kFeatureColumns.begin(), base::kFeatureColumns.end());
  m.attr("default_model") = std::string(runtime::kDefaultModelPath);
}
