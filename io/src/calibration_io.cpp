#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "overtake/io/calibration_io.hpp"
#include "overtake/base/error.hpp"
#include "overtake/io/text_file.hpp"
#include "overtake/io/yaml_reader.hpp"

namespace overtake::io {

namespace {

const std::vector<std::string> kPresets = {"coarse", "medium", "default", "fine"};

base::YawCurvePoint read_point(Section& s) {
  base::YawCurvePoint p;
  s.required("yaw_deg", p.yaw_deg, Range::closed(-90.0, 90.0));
  s.required("drag", p.drag, Range::closed(-5.0, 5.0));
  s.required("side", p.side, Range::closed(-5.0, 5.0));
  s.required("yaw_moment", p.yaw_moment, Range::closed(-5.0, 5.0));
  s.optional("mirrored", p.mirrored);
  s.finish();
  return p;
}

std::vector<base::YawCurvePoint> read_points(Section& parent, const std::string& key, bool required) {
  std::vector<base::YawCurvePoint> out;
  for (Section& s : parent.list(key, required)) out.push_back(read_point(s));
  for (std::size_t k = 1; k < out.size(); ++k)
    if (!(out[k].yaw_deg > out[k - 1].yaw_deg))
      parent.fail(key, "the points must be sorted by strictly increasing yaw_deg (" + std::to_string(out[k].yaw_deg) + " after " +
                           std::to_string(out[k - 1].yaw_deg) + ")");
  return out;
}

void expect_type(Section& root, const std::string& type) {
  std::string t;
  root.required("type", t);
  if (t != type) root.fail("type", "expected '" + type + "', got '" + t + "'");
}

std::string format_point(const base::YawCurvePoint& p) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "{yaw_deg: %.4f, drag: %.6f, side: %.6f, yaw_moment: %.6f%s}", p.yaw_deg, p.drag, p.side, p.yaw_moment,
                p.mirrored ? ", mirrored: true" : "");
  return buf;
}

}  // namespace

base::Calibration2D load_calibration_2d(const std::filesystem::path& file) {
  YamlDocument doc = YamlDocument::load(file);
  Section root = doc.root();
  base::Calibration2D c;
  c.file = file;
  expect_type(root, "calibration_2d3d");
  root.optional("outline", c.outline);
  root.optional("reference", c.reference);
  root.optional("fit_range_deg", c.fit_range_deg, Range{0.0, 90.0, false, true});
  root.required("roll_centre_height", c.roll_centre_height, Range{0.0, 5.0, false, true});
  Section grids = root.child("grids");
  // Keys: a grid preset, or a preset with the plan-view relaxation (calibration_key): "medium+relaxation5".
  std::vector<std::string> keys;
  const YAML::Node grid_nodes = doc.node()["grids"];
  if (grid_nodes.IsMap())
    for (const auto& kv : grid_nodes) keys.push_back(kv.first.as<std::string>());
  for (const std::string& key : keys) {
    const std::string preset = key.substr(0, key.find('+'));
    bool known = std::find(std::begin(kPresets), std::end(kPresets), preset) != std::end(kPresets);
    if (known && preset.size() < key.size()) {
      const std::string rest = key.substr(preset.size());
      char* end = nullptr;
      const double rate = rest.rfind(base::kRelaxationTag, 0) == 0 ? std::strtod(rest.c_str() + base::kRelaxationTag.size(), &end) : 0.0;
      known = rate > 0.0 && end && *end == '\0' && base::calibration_key(preset, rate) == key;
    }
    if (!known)
      grids.fail(key, "expected a grid preset (coarse, medium, default, fine), optionally with its plan-view relaxation rate "
                      "('medium+relaxation5')");
  }
  for (const std::string& key : keys) {
    std::optional<Section> g = grids.child_optional(key);
    if (!g) continue;
    base::GridCalibration gc;
    const Range height{0.0, 10.0, false, true};
    g->required("drag_height", gc.drag_height, height);
    g->required("side_height", gc.side_height, height);
    g->required("yaw_moment_height", gc.yaw_moment_height, height);
    g->optional("yaw_moment_lever", gc.yaw_moment_lever, Range::closed(-10.0, 10.0));
    g->optional("drag_rms", gc.drag_rms, Range::non_negative());
    g->optional("side_rms", gc.side_rms, Range::non_negative());
    g->optional("yaw_moment_rms", gc.yaw_moment_rms, Range::non_negative());
    gc.curve = read_points(*g, "curve", false);
    g->finish();
    c.grids.emplace(key, std::move(gc));
  }
  grids.finish();
  if (c.grids.empty()) grids.fail("", "no grid preset (expected one or more of coarse, medium, default, fine)");
  if (std::optional<Section> curves = root.child_optional("curves_3d")) {
    const YAML::Node nodes = doc.node()["curves_3d"];
    std::vector<std::string> presets;
    if (nodes.IsMap())
      for (const auto& kv : nodes) presets.push_back(kv.first.as<std::string>());
    for (const std::string& preset : presets) {
      if (std::find(kPresets.begin(), kPresets.end(), preset) == kPresets.end())
        curves->fail(preset, "expected a 3D grid preset (coarse, medium, default, fine)");
      Section g = curves->child(preset);
      base::CarAloneCurve3D cc;
      g.required("moment_length", cc.moment_length, Range{0.0, 20.0, false, true});
      cc.curve = read_points(g, "curve", true);
      if (cc.curve.size() < 2) g.fail("curve", "at least two yaw angles are needed");
      g.finish();
      c.curves_3d.emplace(preset, std::move(cc));
    }
    curves->finish();
  }
  root.finish();
  return c;
}

void write_calibration_2d(const base::Calibration2D& c, const std::filesystem::path& file) {
  std::string text;
  text += "# 2D-to-3D factors of a plan-view outline, written by `overtake calibrate` (docs/cfd.md).\n";
  text += "# Fx = drag_height Fx', Fy = side_height Fy', Mz = yaw_moment_height Mz' + yaw_moment_lever Fy (2D loads per metre of\n";
  text += "# height, body axes at the reference point); Mx = -(roll_centre_height - reference height) Fy.\n";
  text += "# *_rms: RMS misfit over |yaw| <= fit_range_deg as a fraction of the reference's max |C|.\n";
  text += "# curve: the calibrated car-alone coefficients over the apparent-wind yaw angle on that grid.\n";
  text += "type: calibration_2d3d\n";
  if (!c.outline.empty()) text += "outline: \"" + c.outline + "\"\n";
  if (!c.reference.empty()) text += "reference: \"" + c.reference + "\"\n";
  char buf[256];
  std::snprintf(buf, sizeof buf, "fit_range_deg: %.6g\nroll_centre_height: %.6g\ngrids:\n", c.fit_range_deg, c.roll_centre_height);
  text += buf;
  for (const auto& [preset, g] : c.grids) {
    std::snprintf(buf, sizeof buf,
                  "  %s:\n    drag_height: %.6f\n    side_height: %.6f\n    yaw_moment_height: %.6f\n    yaw_moment_lever: %.6f\n"
                  "    drag_rms: %.4f\n    side_rms: %.4f\n    yaw_moment_rms: %.4f\n",
                  preset.c_str(), g.drag_height, g.side_height, g.yaw_moment_height, g.yaw_moment_lever, g.drag_rms, g.side_rms, g.yaw_moment_rms);
    text += buf;
    if (!g.curve.empty()) {
      text += "    curve:\n";
      for (const base::YawCurvePoint& p : g.curve) text += "      - " + format_point(p) + "\n";
    }
  }
  if (!c.curves_3d.empty()) {
    text += "# curves_3d: the car alone in 3D over yaw per 3D grid preset, time-mean body-axis coefficients of\n"
            "# single-body runs (not fitted; C_Mz on moment_length): the quasi-steady baseline of 3D runs.\n"
            "curves_3d:\n";
    for (const auto& [preset, cc] : c.curves_3d) {
      std::snprintf(buf, sizeof buf, "  %s:\n    moment_length: %.6g\n    curve:\n", preset.c_str(), cc.moment_length);
      text += buf;
      for (const base::YawCurvePoint& p : cc.curve) text += "      - " + format_point(p) + "\n";
    }
  }
  write_text_file(file, text);
}


std::string calibration_key_of_run(const std::string& preset, const std::string& configuration_yaml) {
  double rate = 0.0;
  if (!configuration_yaml.empty()) {
    const YAML::Node n = YAML::Load(configuration_yaml);
    if (n["cfd"] && n["cfd"]["plan_view_relaxation_rate"]) rate = n["cfd"]["plan_view_relaxation_rate"].as<double>();
  }
  return base::calibration_key(preset, rate);
}

base::TwoDToThreeD factors_for(const base::BodyDimensions& body, const std::string& preset, bool required) {
  base::TwoDToThreeD f;
  if (body.calibration_file.empty()) {
    f.source = "uncalibrated";
    return f;
  }
  const base::Calibration2D c = load_calibration_2d(body.calibration_file);
  auto it = c.grids.find(preset);
  if (it == c.grids.end() && !required) {
    f.source = "uncalibrated (no '" + preset + "' grid in " + body.calibration_file.string() + ")";
    return f;
  }
  if (it == c.grids.end()) {
    std::string have;
    for (const auto& [name, g] : c.grids) have += (have.empty() ? "" : ", ") + name;
    throw base::InputError(body.calibration_file.string(), "grids." + preset,
                     "no 2D-to-3D factors for the '" + preset + "' grid (this file has: " + have +
                         "); run the calibration campaign on that grid and `overtake calibrate` (docs/cfd.md)");
  }
  f.drag_height = it->second.drag_height;
  f.side_height = it->second.side_height;
  f.yaw_moment_height = it->second.yaw_moment_height;
  f.yaw_moment_lever = it->second.yaw_moment_lever;
  f.roll_centre_height = c.roll_centre_height;
  f.calibrated = true;
  f.source = body.calibration_file.string() + " (grid " + preset + ")";
  return f;
}


base::Aero3DReference load_aero_3d_reference(const std::filesystem::path& file) {
  YamlDocument doc = YamlDocument::load(file);
  Section root = doc.root();
  base::Aero3DReference r;
  r.file = file;
  expect_type(root, "aero_3d_reference");
  root.required_enum<std::string>("status", r.status, {{"measured", "measured"}, {"typical", "typical"}});
  root.required("source", r.source);
  r.points = read_points(root, "points", true);
  if (r.points.size() < 2) root.fail("points", "at least two yaw angles are needed");
  root.finish();
  return r;
}

}  // namespace overtake::io
