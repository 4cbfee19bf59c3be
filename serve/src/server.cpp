#include "overtake/serve/server.hpp"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <thread>
#include <nlohmann/json.hpp>

#include "overtake/base/error.hpp"
#include "overtake/base/relative_state.hpp"
#include "overtake/io/scenario_io.hpp"
#include "overtake/rom/coverage.hpp"
#include "overtake/rom/model.hpp"
#include "overtake/rom_io/model_file.hpp"
#include "overtake/runtime/output.hpp"
#include "overtake/runtime/study.hpp"
#include "overtake/runtime/sweep.hpp"
#include "page.hpp"
// Last: httplib.h brings in <resolv.h>, whose `_res` macro breaks Eigen's headers included after it.
#include <httplib.h>

namespace overtake::serve {

namespace {

using json = nlohmann::json;

constexpr double kDeg = 180.0 / 3.14159265358979323846;

double thread_cpu_seconds() {
  timespec ts{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// A number JSON can carry: NaN and infinities as null.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json extremum(const runtime::Extremum& e, double scale = 1.0) {
  return {{"value", number(e.value * scale)}, {"time", number(e.time)}, {"where", e.car}};
}

json summary_json(const runtime::StudySummary& s) {
  json d = {{"steps", s.steps},
            {"simulated_time_s", s.simulated_time},
            {"peak_yaw_deg", extremum(s.peak_yaw, kDeg)},
            {"peak_yaw_rate_deg_s", extremum(s.peak_yaw_rate, kDeg)},
            {"peak_lateral_displacement_m", extremum(s.peak_lateral_displacement)},
            {"min_clearance_m", extremum(s.min_clearance)},
            {"min_edge_clearance_m", extremum(s.min_edge_clearance)},
            {"contact_time_s", number(s.contact_time)},
            {"contact_cars", s.contact_cars},
            {"ended_at_contact", s.ended_at_contact},
            {"left_road_time_s", number(s.left_road_time)},
            {"left_road", s.left_road},
            {"envelope_steps_outside", s.envelope.steps_any_outside}};
  if (s.coverage.available)
    d["coverage"] = {{"covered", s.coverage.covered},
                     {"nearest_run", s.coverage_nearest},
                     {"distance_in_spacings", s.coverage.spacing > 0.0 ? s.coverage.distance / s.coverage.spacing : s.coverage.distance},
                     {"beyond_range", s.coverage.beyond_range}};
  else
    d["coverage"] = nullptr;
  return d;
}

/// The warnings `overtake run` prints for a study, one line each.
json warnings_json(const runtime::StudySummary& s) { return runtime::study_warnings(s); }

/// The answer to a bad request: its status and {"error": message}.
void fail(httplib::Response& res, int status, const std::string& message) {
  res.status = status;
  res.set_content(json{{"error", message}}.dump(), "application/json");
}

}  // namespace

struct Server::Impl {
  ServerOptions options;
  rom::Model model;
  io::YamlDocument base;
  httplib::Server http;
  int port = 0;

  double cpu_per_step = 0.0;  ///< of the base scenario's study [s]: a sweep's cost is estimated from it
  std::vector<rom_io::CarModes> modes;  ///< the model's POD modes (empty: no modes file), for the rebuilt flow field

  explicit Impl(ServerOptions o)
      : options(std::move(o)), model(runtime::load_model(options.rom, "--rom")), base(io::YamlDocument::load(options.base_scenario)) {
    // The base scenario must itself be a study the model answers; its cost per step is measured.
    const base::Scenario sc = io::parse_scenario(base);
    if (sc.kind != base::ScenarioKind::overtaking)
      throw base::InputError(options.base_scenario.string(), "kind", "the page's base scenario must be an overtaking scenario");
    runtime::RomStudy check(sc, model);
    const double c0 = thread_cpu_seconds();
    check.run();
    cpu_per_step = (thread_cpu_seconds() - c0) / static_cast<double>(std::max(1L, check.steps_done()));
    const std::filesystem::path modes_file = rom_io::modes_path_for(options.rom);
    if (std::filesystem::exists(modes_file)) modes = rom_io::read_modes(modes_file);
    routes();
  }

  void routes() {
    http.set_payload_max_length(options.max_body_bytes);
    http.Get("/", [](const httplib::Request&, httplib::Response& res) { res.set_content(page_html(), "text/html; charset=utf-8"); });
    http.Get("/api/health", [](const httplib::Request&, httplib::Response& res) { res.set_content(R"({"status":"ok"})", "application/json"); });
    http.Get("/api/model", [this](const httplib::Request&, httplib::Response& res) { res.set_content(model_json().dump(), "application/json"); });
    http.Post("/api/run", [this](const httplib::Request& req, httplib::Response& res) { run(req, res); });
    http.Post("/api/stream", [this](const httplib::Request& req, httplib::Response& res) { stream(req, res); });
    http.Post("/api/sweep", [this](const httplib::Request& req, httplib::Response& res) { sweep(req, res); });
    http.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
      try {
        std::rethrow_exception(ep);
      } catch (const std::exception& e) {
        fail(res, 500, std::string("internal error: ") + e.what());
      } catch (...) {
        fail(res, 500, "internal error");
      }
    });
  }

  json model_json() const {
    json cars = json::array();
    for (const rom::CarModel& c : model.cars)
      cars.push_back({{"name", c.name}, {"frontal_area", c.frontal_area}, {"wheelbase", c.wheelbase}, {"length", c.length}, {"width", c.width},
                      {"height", c.height}});
    json envelope = json::object();
    for (std::size_t k = 0; k < base::kFeatureCount; ++k) {
      json per_car = json::array();
      for (const rom::CarModel& c : model.cars) per_car.push_back({number(c.envelope.min[k]), number(c.envelope.max[k])});
      envelope[base::kFeatureColumns[k]] = per_car;
    }
    // The campaign's range of each scenario input (what the page marks on its controls): over the
    // training runs that recorded their inputs (rom/coverage.hpp); null where none did.
    json campaign = json::object();
    const rom::CampaignSpace space = rom::campaign_space(model);
    for (std::size_t k = 0; k < base::kScenarioInputs; ++k) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (const base::ScenarioInputs& r : space.runs)
        if (std::isfinite(r[k])) lo = std::min(lo, r[k]), hi = std::max(hi, r[k]);
      campaign[base::kScenarioInputNames[k]] = std::isfinite(lo) ? json{{"min", lo}, {"max", hi}, {"unit", base::kScenarioInputUnits[k]}} : json(nullptr);
    }
    return {{"file", model.file}, {"fidelity", model.fidelity}, {"time_step", model.time_step}, {"reference_length", model.reference_length},
            {"cars", cars}, {"training_runs", model.sources.size()}, {"held_out_runs", model.held_out.runs.size()},
            {"base_scenario", options.base_scenario.string()}, {"envelope", envelope}, {"campaign_ranges", campaign}};
  }

  // The JSON object of a request whose fields are "set" (an object of key paths and values) and
  // `extra`; nullopt after answering the request with what is wrong.
  std::optional<json> body_of(const httplib::Request& req, httplib::Response& res, std::initializer_list<const char*> extra) {
    json body;
    try {
      body = req.body.empty() ? json::object() : json::parse(req.body);
    } catch (const json::parse_error& e) {
      fail(res, 400, std::string("malformed JSON: ") + e.what());
      return std::nullopt;
    }
    std::string fields = "\"set\"";
    for (const char* e : extra) fields += std::string(", \"") + e + "\"";
    if (!body.is_object()) {
      fail(res, 400, "expected a JSON object with the fields " + fields);
      return std::nullopt;
    }
    for (const auto& [key, value] : body.items())
      if (key != "set" && std::find_if(extra.begin(), extra.end(), [&](const char* e) { return key == e; }) == extra.end()) {
        fail(res, 400, "unknown field '" + key + "' (expected " + fields + ")");
        return std::nullopt;
      }
    if (body.contains("set") && !body["set"].is_object()) {
      fail(res, 400, "\"set\" must be an object of key paths and values");
      return std::nullopt;
    }
    return body;
  }

  // The scenario of a request {"set": {"key.path": value, ...}, ...} over the base scenario, checked
  // as the CLI checks it and bounded in memory; nullopt after answering the request with its error.
  // `extra`: the other fields the endpoint takes.
  std::optional<base::Scenario> scenario_of(const httplib::Request& req, httplib::Response& res, json& body,
                                            std::initializer_list<const char*> extra = {}) {
    std::optional<json> parsed = body_of(req, res, extra);
    if (!parsed) return std::nullopt;
    body = std::move(*parsed);
    std::vector<io::Override> overrides;
    if (body.contains("set")) {
      for (const auto& [key, value] : body["set"].items())
        overrides.push_back({key, YAML::Load(value.dump()), "request"});  // JSON is YAML
    }
    try {
      base::Scenario sc = io::parse_scenario(base, overrides);
      if (sc.kind != base::ScenarioKind::overtaking) {
        fail(res, 400, "kind: the page runs overtaking scenarios");
        return std::nullopt;
      }
      // The series are kept in memory for the answer: bounded before anything is allocated.
      const double steps = std::ceil(sc.time.duration / sc.time.step);
      const double bytes = steps * static_cast<double>(1 + sc.overtaking.cars.size() * runtime::RomStudy::kPerCarColumns) * sizeof(double);
      if (bytes > options.max_series_bytes) {
        char text[256];
        std::snprintf(text, sizeof text, "time.duration: %.4g s of %.4g s steps would keep %.0f MB of series; at most %.4g s per request",
                      sc.time.duration, sc.time.step, bytes / 1e6, sc.time.duration * options.max_series_bytes / bytes);
        fail(res, 422, text);
        return std::nullopt;
      }
      return sc;
    } catch (const base::InputError& e) {
      fail(res, 400, e.what());
    } catch (const base::NotAvailable& e) {
      fail(res, 400, e.what());
    }
    return std::nullopt;
  }

  std::string cpu_limit_message(const runtime::RomStudy& study) const {
    char text[256];
    std::snprintf(text, sizeof text, "the study needs more than %.1f s of CPU (%ld of %ld steps done): shorten time.duration",
                  options.max_cpu_seconds, study.steps_done(), study.total_steps());
    return text;
  }

  // POST /api/run: the whole study in one answer.
  void run(const httplib::Request& req, httplib::Response& res) {
    json body;
    const std::optional<base::Scenario> sc = scenario_of(req, res, body);
    if (!sc) return;
    try {
      runtime::RomStudy study(*sc, model, runtime::StudyOptions{});
      const double cpu0 = thread_cpu_seconds();
      while (!study.finished()) {
        study.step();
        if (study.steps_done() % 200 == 0 && thread_cpu_seconds() - cpu0 > options.max_cpu_seconds) return fail(res, 422, cpu_limit_message(study));
      }
      res.set_content(study_json(study, thread_cpu_seconds() - cpu0).dump(), "application/json");
    } catch (const base::InputError& e) {
      return fail(res, 400, e.what());
    }
  }

  // POST /api/stream: the study as it runs, as JSON lines ({"type": "start" | "rows" | "summary" |
  // "error", ...}), paced to the wall clock times "speed" (default 1; "pace": "asap" for none).
  void stream(const httplib::Request& req, httplib::Response& res) {
    json body;
    const std::optional<base::Scenario> sc = scenario_of(req, res, body, {"pace", "speed", "fields"});
    if (!sc) return;
    const bool asap = body.value("pace", std::string("realtime")) == "asap";
    if (body.contains("pace") && !(body["pace"] == "asap" || body["pace"] == "realtime"))
      return fail(res, 400, "pace: expected \"realtime\" or \"asap\"");
    const double speed = body.value("speed", 1.0);
    if (!(speed > 0.0 && speed <= 1000.0)) return fail(res, 400, "speed: expected a number in (0, 1000]");
    const bool fields = body.value("fields", false) && !modes.empty();
    std::shared_ptr<runtime::RomStudy> study;
    try {
      runtime::StudyOptions so;
      so.field_amplitudes = fields;
      study = std::make_shared<runtime::RomStudy>(*sc, model, so);
    } catch (const base::InputError& e) {
      return fail(res, 400, e.what());
    }
    struct Progress {
      double cpu = 0.0;
      std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
      bool started = false;
    };
    auto p = std::make_shared<Progress>();
    res.set_chunked_content_provider("application/x-ndjson", [this, study, p, asap, speed, fields](std::size_t, httplib::DataSink& sink) {
      auto send = [&sink](const json& line) {
        const std::string text = line.dump() + "\n";
        return sink.write(text.data(), text.size());
      };
      if (!p->started) {
        p->started = true;
        json cars = json::array();
        for (std::size_t c = 0; c < study->car_count(); ++c) cars.push_back(study->scenario().overtaking.cars[c].name);
        return send({{"type", "start"}, {"scenario", study->scenario().name}, {"cars", cars}, {"steps", study->total_steps()},
                     {"time_step", study->time_step()}});
      }
      if (study->finished()) {
        const runtime::StudySummary s = study->summary();
        send({{"type", "summary"}, {"summary", summary_json(s)}, {"warnings", warnings_json(s)}, {"cpu_seconds", p->cpu}});
        sink.done();
        return true;
      }
      // 50 exchange steps (50 ms at 1 ms) per line, every 10th row.
      const double c0 = thread_cpu_seconds();
      const long from = study->steps_done();
      for (int k = 0; k < 50 && !study->finished(); ++k) study->step();
      p->cpu += thread_cpu_seconds() - c0;
      if (p->cpu > options.max_cpu_seconds) {
        send({{"type", "error"}, {"error", cpu_limit_message(*study)}});
        sink.done();
        return true;
      }
      json line = rows_json(*study, from, study->steps_done(), 10);
      line["type"] = "rows";
      if (fields) line["fields"] = fields_json(*study);
      if (!send(line)) return false;
      if (!asap) std::this_thread::sleep_until(p->start + std::chrono::duration<double>(study->time() / speed));
      return true;
    });
  }

  // POST /api/sweep: {"set": {...}, "x": {"key": K, "values": [...]}, "y": {...}, "metric": M}: the
  // risk map of `overtake sweep` over the grid of the two keys, its cost estimated before it runs.
  void sweep(const httplib::Request& req, httplib::Response& res) {
    const std::optional<json> parsed = body_of(req, res, {"x", "y", "metric"});
    if (!parsed) return;
    const json& body = *parsed;
    static const std::vector<std::string> metrics = {"min_clearance", "peak_yaw_rate", "peak_yaw", "peak_lateral_displacement", "min_edge_clearance"};
    const std::string metric = body.value("metric", std::string("min_clearance"));
    if (std::find(metrics.begin(), metrics.end(), metric) == metrics.end())
      return fail(res, 400, "metric: expected one of min_clearance, peak_yaw_rate, peak_yaw, peak_lateral_displacement, min_edge_clearance");
    YAML::Node node;
    node["kind"] = "sweep";
    node["name"] = "page_sweep";
    node["base"] = std::filesystem::absolute(options.base_scenario).string();
    std::string keys[2];
    for (int a = 0; a < 2; ++a) {
      const char* axis = a == 0 ? "x" : "y";
      if (!body.contains(axis) || !body[axis].is_object() || !body[axis].contains("key") || !body[axis]["key"].is_string() ||
          !body[axis].contains("values") || !body[axis]["values"].is_array() || body[axis]["values"].empty())
        return fail(res, 400, std::string(axis) + ": expected {\"key\": \"key.path\", \"values\": [v1, v2, ...]}");
      keys[a] = body[axis]["key"];
      node["grid"][keys[a]] = YAML::Load(body[axis]["values"].dump());
    }
    if (keys[0] == keys[1]) return fail(res, 400, "y.key: the two axes must be different keys");
    if (body.contains("set"))
      for (const auto& [key, value] : body["set"].items()) node["set"][key] = YAML::Load(value.dump());
    YAML::Node map;
    map["x"] = keys[0];
    map["y"] = keys[1];
    map["metric"] = metric;
    node["maps"].push_back(map);
    try {
      const io::Study study = io::parse_study(io::YamlDocument::from_node(node, "request", std::filesystem::current_path()));
      double steps = 0.0;
      for (const io::StudyRun& r : study.runs) {
        if (!r.scenario) return fail(res, 400, r.error);
        steps += std::ceil(r.scenario->time.duration / r.scenario->time.step);
      }
      const double estimate = steps * cpu_per_step;
      if (estimate > options.max_cpu_seconds) {
        char text[256];
        std::snprintf(text, sizeof text, "the sweep needs about %.1f s of CPU (%zu runs, %.0f steps), more than the %.1f s a request may take: "
                      "fewer values or a shorter time.duration", estimate, study.runs.size(), steps, options.max_cpu_seconds);
        return fail(res, 422, text);
      }
      const auto t0 = std::chrono::steady_clock::now();
      const std::vector<runtime::SweepRow> rows = runtime::run_sweep(study, model, 2);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      for (const runtime::SweepRow& r : rows)
        if (!r.error.empty()) return fail(res, 400, "run " + r.name + ": " + r.error);
      const io::ColourMap m = runtime::risk_maps(study, rows).front().second;
      json values = json::array(), marks = json::array();
      for (std::size_t k = 0; k < m.value.size(); ++k) {
        values.push_back(number(m.value[k]));
        marks.push_back(m.mark.empty() ? 0 : m.mark[k]);
      }
      res.set_content(json{{"x", {{"key", keys[0]}, {"label", m.x_label}, {"values", m.x}}},
                           {"y", {{"key", keys[1]}, {"label", m.y_label}, {"values", m.y}}},
                           {"metric", metric}, {"label", m.value_label}, {"values", values}, {"marks", marks},
                           {"marks_meaning", {{"1", "outside the model's training envelope"}, {"2", "contact"}, {"4", "left the road"}}},
                           {"runs", rows.size()}, {"cpu_seconds_estimate", estimate}, {"wall_seconds", wall}}
                          .dump(),
                      "application/json");
    } catch (const base::InputError& e) {
      return fail(res, 400, e.what());
    }
  }

  // The flow field around each car at the study's last step, rebuilt from the model's POD modes
  // and the step's amplitudes (mean + modes a): the speed of the air relative to the car on the
  // car-fixed box of its training snapshots (u, v, p stacked, row-major [ny][nx]), the box placed
  // as the full order places it (half a length ahead, one behind, 1.5 widths either side).
  json fields_json(const runtime::RomStudy& study) const {
    json out = json::array();
    for (std::size_t c = 0; c < study.car_count() && c < modes.size(); ++c) {
      const rom_io::CarModes& m = modes[c];
      const rom::RomState& st = study.rom_state(c);
      if (m.box_shape.size() < 2 || m.field_modes.cols() != st.field_amplitudes.size()) continue;
      const auto nx = static_cast<std::size_t>(m.box_shape[0]), ny = static_cast<std::size_t>(m.box_shape[1]);
      if (static_cast<std::size_t>(m.field_mean.size()) != 3 * nx * ny) continue;
      const Eigen::VectorXd f = m.field_mean + m.field_modes * st.field_amplitudes;
      const base::BodyDimensions& b = study.scenario().overtaking.cars[c].body;
      const double front = b.front_to_reference, rear = b.length - front;
      // The full order's box spacing is max(2 h, 0.1 m) for its grid's cell size h: the one that
      // gives this shape (the modes file keeps the shape only).
      double spacing = (front + rear + 1.5 * b.length) / static_cast<double>(nx);
      for (double h : {0.4, 0.2, 0.1})
        if (static_cast<std::size_t>(std::ceil((front + rear + 1.5 * b.length) / h)) == nx &&
            static_cast<std::size_t>(std::ceil(3.0 * b.width / h)) == ny)
          spacing = h;
      json speed = json::array();
      for (std::size_t k = 0; k < nx * ny; ++k) speed.push_back(std::round(100.0 * std::hypot(f(static_cast<Eigen::Index>(k)), f(static_cast<Eigen::Index>(nx * ny + k)))) / 100.0);
      out.push_back({{"nx", nx}, {"ny", ny}, {"spacing", spacing}, {"origin", {-rear - b.length, -1.5 * b.width}}, {"speed", speed}});
    }
    return out;
  }

  // The rows [from, to) of a study, every `every`-th: t, car 2's X/L relative to car 1, and per car
  // its position, yaw and six loads.
  json rows_json(const runtime::RomStudy& study, long from, long to, long every) const {
    static constexpr std::pair<runtime::PerCarValue, const char*> kShown[] = {
        {runtime::kX, "x"},   {runtime::kY, "y"},   {runtime::kLateral, "lateral_displacement"},
        {runtime::kFx, "Fx"}, {runtime::kFy, "Fy"}, {runtime::kFz, "Fz"},
        {runtime::kMx, "Mx"}, {runtime::kMy, "My"}, {runtime::kMz, "Mz"}};
    const std::size_t cars = study.car_count();
    json t = json::array(), xl = json::array();
    std::vector<json> per_car(cars, json::object());
    for (std::size_t c = 0; c < cars; ++c) {
      for (const auto& [col, name] : kShown) per_car[c][name] = json::array();
      per_car[c]["yaw_deg"] = json::array();
    }
    for (long k = from; k < to; k += every) {
      const double* row = study.series_row(k);
      t.push_back(row[0]);
      xl.push_back(cars > 1 ? row[study.car_column(0) + runtime::kPerCarValues + base::kXOverL] : 0.0);
      for (std::size_t c = 0; c < cars; ++c) {
        const double* v = row + study.car_column(c);
        for (const auto& [col, name] : kShown) per_car[c][name].push_back(v[col]);
        per_car[c]["yaw_deg"].push_back(v[runtime::kYaw] * kDeg);
      }
    }
    json car_list = json::array();
    for (std::size_t c = 0; c < cars; ++c) car_list.push_back({{"name", study.scenario().overtaking.cars[c].name}, {"series", per_car[c]}});
    return {{"t", t}, {"x_over_L", xl}, {"cars", car_list}};
  }

  json study_json(const runtime::RomStudy& study, double cpu_seconds) const {
    const long n = study.steps_done();
    const long every = std::max<long>(1, (n + static_cast<long>(options.max_rows) - 1) / static_cast<long>(options.max_rows));
    json d = rows_json(study, 0, n, every);
    const runtime::StudySummary s = study.summary();
    d.update({{"scenario", study.scenario().name}, {"steps", n}, {"time_step", study.time_step()}, {"every", every},
              {"summary", summary_json(s)}, {"warnings", warnings_json(s)}, {"cpu_seconds", cpu_seconds},
              {"units", {{"t", "s"}, {"x", "m"}, {"y", "m"}, {"lateral_displacement", "m"}, {"yaw_deg", "deg"}, {"Fx", "N"}, {"Fy", "N"},
                         {"Fz", "N"}, {"Mx", "N m"}, {"My", "N m"}, {"Mz", "N m"}}},
              {"axes", "ground frame x along the road, y left (ISO 8855); loads: air on car, body axes at the reference point"}});
    return d;
  }
};

Server::Server(ServerOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
Server::~Server() = default;

int Server::bind() {
  Impl& s = *impl_;
  if (s.options.port == 0) {
    s.port = s.http.bind_to_any_port(s.options.host.c_str());
  } else {
    s.port = s.http.bind_to_port(s.options.host.c_str(), s.options.port) ? s.options.port : -1;
  }
  if (s.port < 0)
    throw base::FileError(s.options.host + ":" + std::to_string(s.options.port), "cannot listen there (the port in use, or the address not this machine's)");
  return s.port;
}

void Server::listen() { impl_->http.listen_after_bind(); }
void Server::stop() { impl_->http.stop(); }
int Server::port() const { return impl_->port; }

}  // namespace overtake::serve
