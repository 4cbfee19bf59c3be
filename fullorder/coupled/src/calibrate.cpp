#include "overtake/coupled/calibrate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <numbers>
#include <optional>

#include "overtake/base/error.hpp"
#include "overtake/io/calibration_io.hpp"
#include "overtake/io/hdf5.hpp"
#include "overtake/io/scenario_io.hpp"
#include "overtake/io/plot.hpp"
#include "overtake/io/snapshots.hpp"
#include "overtake/io/text_file.hpp"

namespace overtake::coupled {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

struct MeanStd {
  double mean = 0.0, std = 0.0;
};

MeanStd mean_std(const std::vector<double>& v) {
  MeanStd m;
  if (v.empty()) return m;
  for (double x : v) m.mean += x;
  m.mean /= static_cast<double>(v.size());
  for (double x : v) m.std += (x - m.mean) * (x - m.mean);
  m.std = std::sqrt(m.std / static_cast<double>(v.size()));
  return m;
}

// The sample's time means and standard deviations of its drag, side-force and yaw-moment series.
void set_means(CarAloneSample& s, const std::vector<double>& drag, const std::vector<double>& side, const std::vector<double>& yaw_moment) {
  const MeanStd mx = mean_std(drag), my = mean_std(side), mn = mean_std(yaw_moment);
  s.drag = mx.mean;
  s.drag_std = mx.std;
  s.side = my.mean;
  s.side_std = my.std;
  s.yaw_moment = mn.mean;
  s.yaw_moment_std = mn.std;
}

// Least-squares scale h of c' onto C, and the RMS misfit as a fraction of max |C|.
std::pair<double, double> fit_scale(const std::vector<double>& c2d, const std::vector<double>& c3d) {
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < c2d.size(); ++i) {
    num += c2d[i] * c3d[i];
    den += c2d[i] * c2d[i];
  }
  const double h = den > 0.0 ? num / den : 0.0;
  double sq = 0.0;
  for (std::size_t i = 0; i < c2d.size(); ++i) sq += (h * c2d[i] - c3d[i]) * (h * c2d[i] - c3d[i]);
  double scale = 0.0;
  for (double c : c3d) scale = std::max(scale, std::fabs(c));
  const double rms = c2d.empty() ? 0.0 : std::sqrt(sq / static_cast<double>(c2d.size()));
  return {h, scale > 0.0 ? rms / scale : rms};
}

}  // namespace

// A 3D single-body run of the car alone (kind single_body, dimension 3, fixed): its force file's
// rows are the loads on the body in grid axes about the body origin (the surface file's origin:
// on the ground below the centre of the four hubs for data/geometry/sedan.stl). Turned to body
// axes by the body's yaw, as coefficients on the run's q, A and reference length l
// (share_moment_length then puts C_Mz on the 2D runs' wheelbase, as docs/conventions.md has it):
//   C_D = -Fx_b / (q A),  C_S = Fy_b / (q A),  C_Mz = Mz / (q A l),
// at the apparent-wind yaw angle psi = 180 deg - (stream direction - body yaw): the stream
// blows toward 180 deg - psi in body axes, so a positive psi is air from the right.
CarAloneSample car_alone_sample_3d(const std::filesystem::path& dataset, double skip_seconds) {
  const io::h5::File f = io::h5::File::open(dataset, "overtake.cfd.forces", 1);
  const std::string status = f.attribute_string("status");
  if (status != "complete") throw base::InputError(dataset.string(), "status", "the run is '" + status + "', not complete");
  const base::Scenario sc = io::parse_scenario(f.read_string("configuration"), dataset.string() + ":/configuration", dataset.parent_path());
  const base::SingleBodyOptions& b = sc.single_body;
  if (sc.kind != base::ScenarioKind::single_body || sc.cfd.dimension != 3)
    throw base::InputError(dataset.string(), "/configuration", "a 3D car-alone run is a single_body scenario with cfd.dimension 3");
  if (b.motion != base::BodyMotion::fixed)
    throw base::InputError(dataset.string(), "/configuration: motion.type", "a car-alone sample needs a fixed body, not a moving one");
  const std::vector<std::string> columns = f.attribute_strings("columns", "forces");
  auto column = [&](const std::string& name) {
    const auto it = std::find(columns.begin(), columns.end(), name);
    if (it == columns.end()) throw base::InputError(dataset.string(), "/forces", "no column '" + name + "'");
    return static_cast<Eigen::Index>(it - columns.begin());
  };
  const Eigen::MatrixXd rows = f.read_matrix("forces");
  const Eigen::Index ct = column("t"), cfx = column("Fx"), cfy = column("Fy"), cmz = column("Mz");
  const double q = f.attribute_double("dynamic_pressure");
  if (!(q > 0.0)) throw base::InputError(dataset.string(), "dynamic_pressure", "not positive");
  const double qa = q * b.reference_area, l = b.reference_length;
  const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad);
  std::vector<double> cx, cy, cn;
  for (Eigen::Index k = 0; k < rows.rows(); ++k) {
    if (rows(k, ct) < skip_seconds) continue;
    const double fx = rows(k, cfx), fy = rows(k, cfy);
    cx.push_back(-(c * fx + s * fy) / qa);
    cy.push_back((-s * fx + c * fy) / qa);
    cn.push_back(rows(k, cmz) / (qa * l));
  }
  if (cx.size() < 10)
    throw base::InputError(dataset.string(), "forces", "fewer than 10 steps after the " + std::to_string(skip_seconds) + " s start-up");
  CarAloneSample out;
  out.dataset = dataset;
  out.grid = sc.cfd.grid;
  out.three_d = true;
  out.outline = b.geometry_file.filename().string();
  out.wheelbase = l;
  out.yaw_deg = std::remainder(180.0 - (b.stream_direction_rad - b.yaw_rad) * kDeg, 360.0);
  set_means(out, cx, cy, cn);
  return out;
}

CarAloneSample car_alone_sample(const std::filesystem::path& dataset, double skip_seconds) {
  if (dataset.extension() == ".h5" && io::h5::File::open_any(dataset).schema() == "overtake.cfd.forces")
    return car_alone_sample_3d(dataset, skip_seconds);
  const io::SnapshotReader r(dataset);
  if (r.cars().size() != 1)
    throw base::InputError(dataset.string(), "/cars", "a calibration run has one car alone, this dataset has " + std::to_string(r.cars().size()));
  if (r.run().status != "complete") throw base::InputError(dataset.string(), "status", "the run is '" + r.run().status + "', not complete");
  const io::SnapshotRunInfo& run = r.run();
  if (!run.drag_height || !run.side_height || !run.yaw_moment_height)
    throw base::InputError(dataset.string(), "/calibration", "the dataset has no 2D-to-3D heights (not a 2D full-order run?)");
  const base::BodyDimensions& body = r.cars()[0].body;
  const std::vector<double> t = r.time();
  const Eigen::MatrixXd loads = r.loads(0);
  const Eigen::MatrixXd features = r.features(0);
  std::vector<double> cx, cy, cn, yaw;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] < skip_seconds) continue;
    const auto row = static_cast<Eigen::Index>(k);
    const double q = features(row, base::kDynamicPressure);
    if (!(q > 0.0)) throw base::InputError(dataset.string(), "features/dynamic_pressure", "not positive at t = " + std::to_string(t[k]));
    cx.push_back(-loads(row, 0) / *run.drag_height / (q * body.frontal_area));
    cy.push_back(loads(row, 1) / *run.side_height / (q * body.frontal_area));
    // Mz' = (Mz - x_s Fy) / h_n: undo the run's own factors.
    cn.push_back((loads(row, 5) - run.yaw_moment_lever.value_or(0.0) * loads(row, 1)) / *run.yaw_moment_height /
                 (q * body.frontal_area * body.wheelbase));
    yaw.push_back(features(row, base::kApparentYaw) * kDeg);
  }
  if (cx.size() < 10)
    throw base::InputError(dataset.string(), "time", "fewer than 10 steps after the " + std::to_string(skip_seconds) + " s start-up");
  CarAloneSample s;
  s.dataset = dataset;
  s.grid = io::calibration_key_of_run(run.grid, run.configuration);  // "medium", or "medium+relaxation5"
  s.outline = body.outline_file.filename().string();
  s.wheelbase = body.wheelbase;
  s.yaw_deg = mean_std(yaw).mean;
  set_means(s, cx, cy, cn);
  return s;
}

void share_moment_length(std::vector<CarAloneSample>& samples) {
  const CarAloneSample* first = nullptr;
  for (const CarAloneSample& s : samples) {
    if (s.three_d) continue;
    if (!first) first = &s;
    if (std::fabs(s.wheelbase - first->wheelbase) > 1e-9 * first->wheelbase)
      throw base::InputError(s.dataset.string(), "/cars/body/wheelbase",
                             std::to_string(s.wheelbase) + " m differs from the " + std::to_string(first->wheelbase) + " m of " + first->dataset.string());
  }
  if (!first) return;
  const double l = first->wheelbase;
  for (CarAloneSample& s : samples) {
    if (!s.three_d || s.wheelbase == l) continue;
    s.yaw_moment *= s.wheelbase / l;
    s.yaw_moment_std *= s.wheelbase / l;
    s.wheelbase = l;
  }
}

namespace {

// One grid's factors from its runs `list` (sorted by yaw), against the 3D table, over
// |yaw| <= fit_range_deg: h_x and h_y by least squares on drag and side force, x_s on the yaw
// moment; the calibrated curve at every run. l: the wheelbase C_Mz is taken on [m].
base::GridCalibration fit_grid(const std::string& grid, const std::vector<CarAloneSample>& list, const base::Aero3DReference& reference,
                               double l, const CalibrateOptions& options) {
  std::vector<double> dx, dy, dn, rx, ry, rn;
  for (const CarAloneSample& s : list) {
    if (std::fabs(s.yaw_deg) > options.fit_range_deg + 1e-9) continue;
    const std::optional<base::YawCurvePoint> ref = reference.at(s.yaw_deg);
    if (!ref) continue;
    dx.push_back(s.drag);
    dy.push_back(s.side);
    dn.push_back(s.yaw_moment);
    rx.push_back(ref->drag);
    ry.push_back(ref->side);
    rn.push_back(ref->yaw_moment);
  }
  if (dx.size() < 3)
    throw base::InputError(reference.file.string(), "points",
                           "fewer than three runs of the '" + grid + "' grid inside the table and |yaw| <= " + std::to_string(options.fit_range_deg) + " deg");
  base::GridCalibration g;
  std::tie(g.drag_height, g.drag_rms) = fit_scale(dx, rx);
  std::tie(g.side_height, g.side_rms) = fit_scale(dy, ry);
  if (!(g.drag_height > 0.0) || !(g.side_height > 0.0))
    throw base::InputError(reference.file.string(), "points",
                           "the fit on the '" + grid + "' grid gives a non-positive height (drag " + std::to_string(g.drag_height) + ", side " +
                               std::to_string(g.side_height) + " m): the 2D and 3D curves have opposite signs");
  // Yaw moment: C_Mz = h_y c_Mz' + (x_s / l) C_S with C_S = h_y c_S'; least squares in x_s.
  g.yaw_moment_height = g.side_height;
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < dn.size(); ++i) {
    const double cs = g.side_height * dy[i];
    num += (rn[i] - g.side_height * dn[i]) * cs;
    den += cs * cs;
  }
  g.yaw_moment_lever = den > 0.0 ? l * num / den : 0.0;
  auto yaw_moment = [&](double cn2d, double cs2d) { return g.side_height * cn2d + g.yaw_moment_lever / l * g.side_height * cs2d; };
  {
    std::vector<double> fitted;
    for (std::size_t i = 0; i < dn.size(); ++i) fitted.push_back(yaw_moment(dn[i], dy[i]));
    g.yaw_moment_rms = fit_scale(fitted, rn).second;  // h of the fitted curve is 1 up to round-off
  }
  for (const CarAloneSample& s : list)
    g.curve.push_back({s.yaw_deg, g.drag_height * s.drag, g.side_height * s.side, yaw_moment(s.yaw_moment, s.side)});
  return g;
}

}  // namespace

base::CarAloneCurve3D car_alone_curve_3d(const std::string& grid, const std::vector<CarAloneSample>& runs) {
  base::CarAloneCurve3D cc;
  for (const CarAloneSample& s : runs) {
    if (!s.three_d) throw base::InputError(s.dataset.string(), "datasets", "a 2D run among the 3D runs of the '" + grid + "' curve");
    if (cc.moment_length == 0.0) cc.moment_length = s.wheelbase;
    if (std::fabs(s.wheelbase - cc.moment_length) > 1e-9 * cc.moment_length)
      throw base::InputError(s.dataset.string(), "body.reference_length", "the yaw moment's length differs from the other 3D runs of the '" + grid + "' grid");
    for (const base::YawCurvePoint& p : cc.curve)
      if (std::fabs(p.yaw_deg - s.yaw_deg) < 1e-3)
        throw base::InputError(s.dataset.string(), "stream.direction_deg", "two 3D runs on the '" + grid + "' grid at the same yaw angle");
    cc.curve.push_back({s.yaw_deg, s.drag, s.side, s.yaw_moment});
  }
  // Mirror images where the other sign was not run.
  const std::vector<base::YawCurvePoint> run = cc.curve;
  for (const base::YawCurvePoint& p : run) {
    if (std::fabs(p.yaw_deg) < 1e-3) continue;
    const bool has_mirror = std::any_of(run.begin(), run.end(), [&](const base::YawCurvePoint& o) { return std::fabs(o.yaw_deg + p.yaw_deg) < 1e-3; });
    if (!has_mirror) cc.curve.push_back({-p.yaw_deg, p.drag, -p.side, -p.yaw_moment, true});
  }
  std::sort(cc.curve.begin(), cc.curve.end(), [](const base::YawCurvePoint& a, const base::YawCurvePoint& b) { return a.yaw_deg < b.yaw_deg; });
  if (cc.curve.size() < 2)
    throw base::InputError(runs.empty() ? std::string("command line") : runs.front().dataset.string(), "datasets",
                           "a 3D curve needs runs at two yaw angles or more on the '" + grid + "' grid");
  return cc;
}

namespace {

// yaw_curves.png and .csv in `dir`: the 3D table, every grid's calibrated 2D curve and the 3D runs.
void write_calibration_plots(const base::Calibration2D& c, const base::Aero3DReference& reference, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  io::Figure fig;
  fig.title = "car alone over yaw: calibrated 2D (per grid)" + std::string(c.curves_3d.empty() ? "" : ", 3D runs") + " and the 3D table (" +
              reference.status + ")";
  // Body axes at the centre of the four hubs (docs/conventions.md): C_D, C_S, C_Mz on q, A and the wheelbase.
  std::string csv = "curve,grid,yaw_deg,drag,side,yaw_moment\n";
  io::Panel& pd = fig.add_panel("apparent-wind yaw angle [deg]", "drag C_D [-]");
  io::Panel& ps = fig.add_panel("apparent-wind yaw angle [deg]", "side force C_S [-]");
  io::Panel& pn = fig.add_panel("apparent-wind yaw angle [deg]", "yaw moment C_Mz [-] (hub centre)");
  // One line per panel for a curve.
  auto add_curve = [&](const std::string& kind, const std::string& grid, const std::vector<base::YawCurvePoint>& curve, bool table,
                       const std::string& note = "") {
    const std::string label = (grid.empty() ? kind : kind + " " + grid) + note;
    std::vector<double> y, d, s, n;
    for (const base::YawCurvePoint& p : curve) {
      char row[160];
      std::snprintf(row, sizeof row, "%.4f,%.6f,%.6f,%.6f\n", p.yaw_deg, p.drag, p.side, p.yaw_moment);
      csv += kind + "," + grid + "," + row;
      y.push_back(p.yaw_deg);
      d.push_back(p.drag);
      s.push_back(p.side);
      n.push_back(p.yaw_moment);
    }
    pd.add_line(label, y, d, table).markers = table;
    ps.add_line(label, y, s, table).markers = table;
    pn.add_line(label, y, n, table).markers = table;
  };
  add_curve("3D table", "", reference.points, true);
  for (const auto& [grid, g] : c.grids) add_curve("2D", grid, g.curve, false);
  for (const auto& [grid, cc] : c.curves_3d) {
    std::vector<base::YawCurvePoint> curve;
    for (const base::YawCurvePoint& p : cc.curve)
      if (!p.mirrored) curve.push_back(p);
    char note[64];
    std::snprintf(note, sizeof note, " (C_Mz on %.3g m)", cc.moment_length);
    const std::size_t first = pd.lines.size();
    add_curve("3D", grid, curve, false, note);
    for (io::Panel* p : {&pd, &ps, &pn}) p->lines[first].markers = p->lines[first].joined = true;
  }
  // One legend, where the side force's odd curves leave room; the others share it.
  ps.legend = io::LegendPlace::top_left;
  pd.legend = pn.legend = io::LegendPlace::none;
  io::write_png(fig, dir / "yaw_curves.png");
  io::write_text_file(dir / "yaw_curves.csv", csv);
}

}  // namespace

base::Calibration2D fit_calibration(const std::vector<CarAloneSample>& input, const base::Aero3DReference& reference,
                                    const CalibrateOptions& options) {
  std::vector<CarAloneSample> samples = input;
  share_moment_length(samples);
  base::Calibration2D c;
  c.reference = reference.file.filename().string();
  c.fit_range_deg = options.fit_range_deg;
  c.roll_centre_height = options.roll_centre_height;
  std::map<std::string, std::vector<CarAloneSample>> by_grid;
  std::map<std::string, double> wheelbase;
  std::map<std::string, std::vector<CarAloneSample>> three_d;  // not fitted: drawn beside the 2D curves
  for (const CarAloneSample& s : samples) {
    if (s.three_d) {
      three_d[s.grid].push_back(s);
      continue;
    }
    wheelbase[s.grid] = s.wheelbase;
    if (!c.outline.empty() && s.outline != c.outline)
      throw base::InputError(s.dataset.string(), "/cars/body/outline", "outline '" + s.outline + "' differs from '" + c.outline + "' of the other runs");
    c.outline = s.outline;
    by_grid[s.grid].push_back(s);
  }
  if (by_grid.empty() && (three_d.empty() || options.keep_grids.empty()))
    throw base::InputError(samples.empty() ? std::string("command line") : samples.front().dataset.string(), "datasets",
                           three_d.empty() ? "no car-alone runs" :
                           "no 2D car-alone runs to fit: 3D runs alone only add their curves to an existing file (--update)");
  auto by_yaw = [](const CarAloneSample& a, const CarAloneSample& b) { return a.yaw_deg < b.yaw_deg; };
  for (auto& [grid, list] : three_d) {
    std::sort(list.begin(), list.end(), by_yaw);
    c.curves_3d.emplace(grid, car_alone_curve_3d(grid, list));
  }
  for (auto& [grid, list] : by_grid) {
    std::sort(list.begin(), list.end(), by_yaw);
    for (std::size_t k = 1; k < list.size(); ++k)
      if (list[k].yaw_deg - list[k - 1].yaw_deg < 1e-3)
        throw base::InputError(list[k].dataset.string(), "features/apparent_yaw",
                               "two runs on the '" + grid + "' grid at the same yaw angle (" + list[k - 1].dataset.string() + ")");
    c.grids.emplace(grid, fit_grid(grid, list, reference, wheelbase.at(grid), options));
  }
  for (const auto& [grid, g] : options.keep_grids) c.grids.emplace(grid, g);  // emplace: a grid fitted now is not replaced
  for (const auto& [grid, g] : options.keep_curves_3d) c.curves_3d.emplace(grid, g);

  if (!options.plots.empty()) write_calibration_plots(c, reference, options.plots);
  return c;
}

io::Command add_calibrate_command(CLI::App& parent) {
  auto* cmd = parent.add_subcommand("calibrate", "Fit the 2D-to-3D factors of a car outline to a 3D coefficient table over yaw");
  auto inputs = std::make_shared<std::vector<std::string>>();
  auto reference = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto options = std::make_shared<CalibrateOptions>();
  auto plots = std::make_shared<std::string>();
  cmd->add_option("datasets", *inputs, "Campaign manifest or datasets of the car-alone runs (data/scenarios/calibration_yaw.yaml)")->required();
  cmd->add_option("--reference", *reference, "3D coefficient table (type aero_3d_reference), e.g. data/aero/sedan_3d_yaw.yaml")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", *out, "Calibration file to write (type calibration_2d3d)")->required();
  cmd->add_option("--skip", options->skip_seconds, "Start-up left out of the means [s]")->capture_default_str()->check(CLI::NonNegativeNumber);
  cmd->add_option("--fit-range", options->fit_range_deg, "|yaw| range of the fit [deg]")->capture_default_str()->check(CLI::Range(1.0, 90.0));
  cmd->add_option("--roll-centre-height", options->roll_centre_height, "Height of the side-force centre above the road [m]")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 5.0));
  cmd->add_option("--plots", *plots, "Folder for the yaw-curve plot (default: beside --out)");
  auto update = std::make_shared<bool>(false);
  cmd->add_flag("--update", *update,
                "Keep the grids of the existing --out file that these runs do not calibrate (e.g. add the relaxed medium grid "
                "without the other grids' runs)");
  return {cmd, [inputs, reference, out, options, plots, update]() -> int {
            const base::Aero3DReference ref = io::load_aero_3d_reference(*reference);
            if (ref.status != "measured")
              std::fprintf(stderr, "overtake calibrate: warning: %s is a '%s' table, not a measurement of this shape\n", reference->c_str(),
                           ref.status.c_str());
            std::vector<CarAloneSample> samples;
            for (const std::filesystem::path& d : io::expand_dataset_inputs(*inputs)) samples.push_back(car_alone_sample(d, options->skip_seconds));
            share_moment_length(samples);
            std::printf("car-alone samples (2D: per-metre coefficients; 3D: coefficients; mean +- std over time):\n");
            for (const CarAloneSample& s : samples)
              if (!s.three_d)
                std::printf("  2D %-8s yaw %7.2f deg  c_D' %.4f +- %.4f  c_S' %.4f +- %.4f  c_Mz' %.4f +- %.4f\n", s.grid.c_str(), s.yaw_deg,
                            s.drag, s.drag_std, s.side, s.side_std, s.yaw_moment, s.yaw_moment_std);
            for (const CarAloneSample& s : samples)
              if (s.three_d)
                std::printf("  3D %-8s yaw %7.2f deg  C_D  %.4f +- %.4f  C_S  %.4f +- %.4f  C_Mz  %.4f +- %.4f  (not fitted)\n", s.grid.c_str(),
                            s.yaw_deg, s.drag, s.drag_std, s.side, s.side_std, s.yaw_moment, s.yaw_moment_std);
            CalibrateOptions o = *options;
            std::optional<base::Calibration2D> kept;
            if (*update && std::filesystem::exists(*out)) {
              const base::Calibration2D before = io::load_calibration_2d(*out);
              kept = before;
              if (before.reference != std::filesystem::path(*reference).filename().string())
                std::fprintf(stderr, "overtake calibrate: warning: %s was fitted to %s, these runs to %s\n", out->c_str(), before.reference.c_str(),
                             reference->c_str());
              o.keep_grids = before.grids;
              o.keep_curves_3d = before.curves_3d;
            }
            o.plots = plots->empty() ? std::filesystem::path(*out).parent_path() : std::filesystem::path(*plots);
            if (o.plots.empty()) o.plots = ".";
            base::Calibration2D c = fit_calibration(samples, ref, o);
            const bool fitted_2d = std::any_of(samples.begin(), samples.end(), [](const CarAloneSample& s) { return !s.three_d; });
            if (kept && !fitted_2d) {
              // 3D runs alone: the file's 2D part stays as it was, its fit settings and roll centre included.
              c.outline = kept->outline;
              c.reference = kept->reference;
              c.fit_range_deg = kept->fit_range_deg;
              c.roll_centre_height = kept->roll_centre_height;
            }
            io::write_calibration_2d(c, *out);
            std::printf("%-8s %7s %12s %12s %12s  misfit (RMS, fraction of the table's max |C|)\n", "grid", "runs", "drag_h [m]", "side_h [m]", "yaw_h [m]");
            for (const auto& [grid, g] : c.grids)
              std::printf("%-8s %7zu %12.4f %12.4f %12.4f  %.3f %.3f %.3f\n", grid.c_str(), g.curve.size(), g.drag_height, g.side_height,
                          g.yaw_moment_height, g.drag_rms, g.side_rms, g.yaw_moment_rms);
            for (const auto& [grid, cc] : c.curves_3d) {
              std::size_t mirrored = 0;
              for (const base::YawCurvePoint& p : cc.curve) mirrored += p.mirrored ? 1 : 0;
              std::printf("3D curve %-8s %zu angles (%zu of them mirror images), %.4g to %.4g deg, C_Mz on %.4g m\n", grid.c_str(), cc.curve.size(),
                          mirrored, cc.curve.front().yaw_deg, cc.curve.back().yaw_deg, cc.moment_length);
            }
            std::printf("written: %s, plot %s, table %s\n", out->c_str(), (o.plots / "yaw_curves.png").c_str(),
                        (o.plots / "yaw_curves.csv").c_str());
            return 0;
          }};
}

}  // namespace overtake::coupled
