#include "overtake/verify/command.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <tuple>

#include "overtake/base/input_file.hpp"
#include "overtake/base/error.hpp"
#include "overtake/io/output_claim.hpp"
#include "overtake/io/plot.hpp"
#include "overtake/io/scenario_io.hpp"
#include "overtake/base/signal.hpp"
#include "overtake/io/hdf5.hpp"
#include "overtake/io/text_file.hpp"
#include "overtake/rom_io/model_file.hpp"
#include "overtake/runtime/output.hpp"
#include "overtake/verify/verify.hpp"

namespace overtake::verify {

namespace {

namespace fs = std::filesystem;

struct Outcome {
  VerifyResult result;
  fs::path report;
  std::vector<fs::path> datasets;  ///< the full-order runs scored against
};

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// The values outside the plotted X/L range replaced by NaN (the plot skips them), so that the
// axes scale to the window and not to the start-up.
std::vector<double> in_view(const std::vector<double>& xl, std::vector<double> y, const VerifyOptions& o) {
  for (std::size_t k = 0; k < y.size() && k < xl.size(); ++k)
    if (xl[k] < o.window_min - 1.0 || xl[k] > o.window_max + 0.5) y[k] = std::numeric_limits<double>::quiet_NaN();
  return y;
}

// `labels`: each car as the legends name it, with its role ("car2 (overtaking)").
// `fom_name`, `rom_name`: the legends' names of the two (with their fidelities when they differ).
void plots(const History& fom, const History& rom, const std::optional<History>& qs, const fs::path& dir, const std::string& name,
           double dt, const VerifyOptions& o, const std::optional<History>& replica, const std::vector<History>& members,
           const std::vector<std::string>& labels, const std::string& fom_name, const std::string& rom_name) {
  for (std::size_t i = 0; i < fom.cars.size(); ++i) {
    const base::CarSeries &f = fom.cars[i], &m = rom.cars[i];
    io::Figure fig;
    fig.title = name + ", " + labels[i] + ": full order vs ROM (" + fmt("%.0f", o.lowpass_hz) + " Hz low-pass)";
    struct Channel {
      const char* label;
      const std::vector<double> base::CarSeries::*member;
    };
    for (const Channel ch : {Channel{"drag D = -Fx [N]", &base::CarSeries::drag}, Channel{"side force Fy [N]", &base::CarSeries::side},
                             Channel{"yaw moment Mz [N m]", &base::CarSeries::yaw_moment}}) {
      io::Panel& p = fig.add_panel("X/L [-]", ch.label);
      p.x_range = std::make_pair(o.window_min - 1.0, o.window_max + 0.5);
      p.add_line(members.size() > 1 ? fom_name + " (mean of " + std::to_string(members.size()) + " runs)" : fom_name, f.xl,
                 in_view(f.xl, base::lowpass(f.*ch.member, dt, o.lowpass_hz), o));
      p.add_line(rom_name, m.xl, in_view(m.xl, base::lowpass(m.*ch.member, dt, o.lowpass_hz), o));
      if (qs) p.add_line("quasi-steady", qs->cars[i].xl, in_view(qs->cars[i].xl, base::lowpass(qs->cars[i].*ch.member, dt, o.lowpass_hz), o), true);
      if (replica)
        p.add_line("full-order replica", replica->cars[i].xl,
                   in_view(replica->cars[i].xl, base::lowpass(replica->cars[i].*ch.member, dt, o.lowpass_hz), o), true);
      // The ensemble's members, thin and dashed in the colour of their mean (line 0), one legend entry.
      for (std::size_t j = 0; members.size() > 1 && j < members.size(); ++j) {
        const base::CarSeries& mj = members[j].cars[i];
        p.add_line(j == 0 ? "single full-order runs" : "", mj.xl, in_view(mj.xl, base::lowpass(mj.*ch.member, dt, o.lowpass_hz), o), true).colour_of = 0;
      }
    }
    io::write_png(fig, dir / ("forces_" + f.car + ".png"));
  }
  io::Figure motion;
  motion.title = name + ": motion, full order (solid) vs ROM (dashed)";
  io::Panel& py = motion.add_panel("t [s]", "yaw angle [deg]");
  io::Panel& pl = motion.add_panel("t [s]", "lateral displacement [m]");
  for (std::size_t i = 0; i < fom.cars.size(); ++i) {
    auto deg = [](std::vector<double> v) {
      for (double& x : v) x *= 180.0 / std::numbers::pi;
      return v;
    };
    py.add_line(labels[i] + " full order", fom.cars[i].t, deg(fom.cars[i].yaw));
    py.add_line(labels[i] + " ROM", rom.cars[i].t, deg(rom.cars[i].yaw), true);
    pl.add_line(labels[i] + " full order", fom.cars[i].t, fom.cars[i].lateral);
    pl.add_line(labels[i] + " ROM", rom.cars[i].t, rom.cars[i].lateral, true);
  }
  io::write_png(motion, dir / "motion.png");
  // Force spectra over the score window (one-sided amplitude, direct DFT up to 25 Hz).
  io::Figure spec;
  spec.title = name + ": side-force spectra over " + fmt("%.0f", o.window_min) + " <= X/L <= " + fmt("%.0f", o.window_max);
  for (std::size_t i = 0; i < fom.cars.size(); ++i) {
    io::Panel& p = spec.add_panel("frequency [Hz]", labels[i] + " |Fy| amplitude [N]");
    p.log_y = true;
    for (int which = 0; which < 2; ++which) {
      const base::CarSeries& c = which == 0 ? fom.cars[i] : rom.cars[i];
      std::vector<double> seg;
      for (std::size_t k = 0; k < c.side.size(); ++k)
        if (fom.cars[i].xl[std::min(k, fom.cars[i].xl.size() - 1)] >= o.window_min && fom.cars[i].xl[std::min(k, fom.cars[i].xl.size() - 1)] <= o.window_max)
          seg.push_back(c.side[k]);
      if (seg.size() < 8) continue;
      double mean = 0.0;
      for (double v : seg) mean += v;
      mean /= static_cast<double>(seg.size());
      const double T = static_cast<double>(seg.size()) * dt;
      std::vector<double> fr, amp;
      for (int b = 1; b / T <= 25.0; ++b) {
        double re = 0.0, im = 0.0;
        for (std::size_t k = 0; k < seg.size(); ++k) {
          const double ph = 2.0 * std::numbers::pi * b * static_cast<double>(k) / static_cast<double>(seg.size());
          re += (seg[k] - mean) * std::cos(ph);
          im -= (seg[k] - mean) * std::sin(ph);
        }
        fr.push_back(b / T);
        amp.push_back(std::max(1e-6, 2.0 * std::hypot(re, im) / static_cast<double>(seg.size())));
      }
      p.add_line(which == 0 ? "full order" : "ROM", fr, amp, which == 1);
    }
  }
  io::write_png(spec, dir / "spectra.png");
}

std::string force_row(const char* what, const ForceScore& s, const ForceScore& q, bool qs) {
  std::string row = std::string("| ") + what + " | " + fmt("%.1f %%", 100.0 * s.rms) + " | " + fmt("%+.1f %%", 100.0 * s.peak_value) + " | " +
                    fmt("%+.3f", s.peak_position) + " (at " + fmt("%.2f", s.fom_peak_xl) + ")" +
                    (s.fom_peak_at_edge ? " at the window's edge: no peak, not scored" : "") + " | " + fmt("%+.3f s", s.phase_lag) + " | ";
  row += qs ? fmt("%.1f %%", 100.0 * q.rms) + " | " + fmt("%+.3f", q.peak_position) + " | " + (s.rms > 0 ? fmt("%.1f", q.rms / s.rms) : "-") : "- | - | -";
  return row + " |\n";
}

std::string json_force(const ForceScore& s) {
  return "{\"rms\": " + fmt("%.6g", s.rms) + ", \"peak_value\": " + fmt("%.6g", s.peak_value) + ", \"peak_position\": " + fmt("%.6g", s.peak_position) +
         ", \"phase_lag_s\": " + fmt("%.6g", s.phase_lag) + ", \"fom_peak_x_over_L\": " + fmt("%.6g", s.fom_peak_xl) +
         ", \"fom_peak_at_window_edge\": " + (s.fom_peak_at_edge ? "true" : "false") + "}";
}

void write_reports(const VerifyResult& r, const fs::path& dir, const VerifyOptions& o) {
  std::string md = "# overtake verify: " + r.scenario + "\n\n";
  md += std::string("**") + (r.passed() ? "PASS" : "FAIL") + "**";
  md += r.inside_envelope ? " - inside the model's training envelope.\n\n" : " - **outside the model's training envelope**.\n\n";
  for (const std::string& n : r.envelope_notes) md += "- envelope: " + n + "\n";
  for (const std::string& n : r.notes) md += "- note: " + n + "\n";
  if (r.ensemble_size > 1)
    md += "The full order is the mean of an ensemble of " + std::to_string(r.ensemble_size) +
          " runs of the scenario (its replicas, section \"The full-order ensemble\"): every score below is against that mean.\n\n";
  md += "Forces after a " + fmt("%.0f", o.lowpass_hz) + " Hz zero-phase low-pass, over " + fmt("%.0f", o.window_min) + " <= X/L <= " +
        fmt("%.0f", o.window_max) + "; errors relative to the full-order peak-to-peak there (thresholds: drag " +
        fmt("%.0f %%", 100 * o.thresholds.drag) + ", side force " + fmt("%.0f %%", 100 * o.thresholds.side_force) + ", yaw moment " +
        fmt("%.0f %%", 100 * o.thresholds.yaw_moment) + ", peak position " + fmt("%.2f", o.thresholds.peak_position) + " X/L).\n\n";
  for (const CarScore& c : r.cars) {
    md += "## " + c.name + "\n\n![forces](forces_" + c.name + ".png)\n\n";
    md += "| load | ROM RMS error | ROM peak error | ROM peak position error [X/L] | phase lag | quasi-steady RMS error | QS peak position error | QS / ROM |\n";
    md += "|---|---|---|---|---|---|---|---|\n";
    md += force_row("drag", c.drag, c.qs_drag, r.baseline_available);
    md += force_row("side force", c.side, c.qs_side, r.baseline_available);
    md += force_row("yaw moment", c.yaw_moment, c.qs_yaw_moment, r.baseline_available);
    md += "\nThe other loads (RMS error" + std::string(o.all_six_loads ? ", threshold " + fmt("%.0f %%", 100 * o.thresholds.lift) + " each: all six loads come from the 3D flow" :
                                                            ": reported, not held, since the plan view's come from its calibration") +
          "): lift " + fmt("%.1f %%", 100 * c.lift.rms) + ", roll moment " + fmt("%.1f %%", 100 * c.roll_moment.rms) + ", pitch moment " +
          fmt("%.1f %%", 100 * c.pitch_moment.rms) + ".\n";
    for (const CarScore& u : r.uncorrected)
      if (u.name == c.name)
        md += "\nThe same model without its fidelity correction (its base fidelity's answer), RMS error: drag " + fmt("%.1f %%", 100 * u.drag.rms) +
              ", side force " + fmt("%.1f %%", 100 * u.side.rms) + ", lift " + fmt("%.1f %%", 100 * u.lift.rms) + ", roll moment " +
              fmt("%.1f %%", 100 * u.roll_moment.rms) + ", pitch moment " + fmt("%.1f %%", 100 * u.pitch_moment.rms) + ", yaw moment " +
              fmt("%.1f %%", 100 * u.yaw_moment.rms) + "; peak yaw " + fmt("%+.1f %%", 100 * u.peak_yaw_error) + ", peak lateral " +
              fmt("%+.1f %%", 100 * u.peak_lateral_error) + ".\n";
    md += "\nPeak |yaw angle|: full order " + fmt("%.3f", c.fom_peak_yaw_deg) + " deg, ROM " + fmt("%.3f", c.rom_peak_yaw_deg) + " deg (" +
          fmt("%+.1f %%", 100 * c.peak_yaw_error) + "). Peak |lateral displacement|: full order " + fmt("%.4f", c.fom_peak_lateral) + " m, ROM " +
          fmt("%.4f", c.rom_peak_lateral) + " m (" + fmt("%+.1f %%", 100 * c.peak_lateral_error) + ").\n\n";
  }
  md += "Minimum lateral gap: full order " + fmt("%.4f", r.min_gap_fom) + " m, ROM " + fmt("%.4f", r.min_gap_rom) + " m (error " +
        fmt("%+.4f", r.min_gap_rom - r.min_gap_fom) + " m).\n\n";
  md += "Wall time: full order " + fmt("%.1f", r.fom_wall_seconds) + " s, ROM " + fmt("%.3f", r.rom_wall_seconds) + " s (ratio " +
        fmt("%.0f", r.wall_ratio) + ").\n\n![motion](motion.png)\n\n![spectra](spectra.png)\n\n";
  if (!r.coupling.empty()) {
    md += "## Coupling effect (two-way minus uncoupled)\n\n![coupling](coupling_effect.png)\n\n| car | load | full-order RMS | ROM RMS | ROM / full order | correlation |\n|---|---|---|---|---|---|\n";
    const char* labels[3] = {"drag", "side force", "yaw moment"};
    for (std::size_t i = 0; i < r.coupling.size(); ++i)
      for (std::size_t c = 0; c < 3; ++c)
        md += "| " + r.cars[i].name + " | " + labels[c] + " | " + fmt("%.4g", r.coupling[i][c].fom_rms) + " | " + fmt("%.4g", r.coupling[i][c].rom_rms) +
              " | " + fmt("%.3f", r.coupling[i][c].size_ratio) + " | " + fmt("%.3f", r.coupling[i][c].correlation) + " |\n";
    md += "\nRequired: the same sign (correlation > 0) and the size within " + fmt("%.0f %%", 100 * o.thresholds.coupling_effect) + ".\n\n";
  }
  if (r.replica_available) {
    md += "## The full-order model against itself\n\nA replica of the full-order run (" + r.replica_file + "), whose scenario differs by " +
          r.replica_difference + ", scored against it as the ROM is: how closely the full-order model reproduces itself under a "
          "perturbation that should not matter. ROM errors near these are as small as this flow allows.\n\n"
          "| car | load | replica RMS difference | ROM RMS error | replica peak position [X/L] |\n|---|---|---|---|---|\n";
    for (const CarScore& c : r.cars) {
      const std::array<std::pair<const char*, std::pair<const ForceScore*, const ForceScore*>>, 3> rows = {
          {{"drag", {&c.replica_drag, &c.drag}}, {"side force", {&c.replica_side, &c.side}}, {"yaw moment", {&c.replica_yaw_moment, &c.yaw_moment}}}};
      for (const auto& [what, p] : rows)
        md += "| " + c.name + " | " + what + " | " + fmt("%.1f %%", 100 * p.first->rms) + " | " + fmt("%.1f %%", 100 * p.second->rms) + " | " +
              fmt("%+.3f", p.first->peak_position) + " |\n";
    }
    md += "\n";
  }
  if (r.ensemble_size > 1) {
    const double n = r.ensemble_size, floor_factor = std::sqrt(n - 1.0) / n;  // s / sqrt(N) from s sqrt(N / (N - 1))
    md += "## The full-order ensemble\n\n" + std::to_string(r.ensemble_size) +
          " full-order runs of the scenario, replicas differing only in a lateral offset of a millimetre or two (`replica: k`), "
          "averaged step by step. Beside the ROM's error against their mean: the ROM against the first run alone (the "
          "score of a single run), and each run against the mean of the others (root mean square over the runs): how far a "
          "single full-order run scatters about the ensemble's answer. If the runs scatter independently about the "
          "scenario's true mean with one spread s, a run against the mean of the other N - 1 differs by s sqrt(N / (N - 1)), "
          "and the N-run mean itself is off the true mean by s / sqrt(N): an exact ROM would score about that here "
          "(last column), the floor of this ensemble's verdict.\n\n"
          "| car | load | ROM vs mean | ROM vs run 1 alone | one run vs the mean of the others | its peak position scatter [X/L] | "
          "an exact ROM vs the mean (estimate) |\n|---|---|---|---|---|---|---|\n";
    for (const CarScore& c : r.cars) {
      const std::array<std::tuple<const char*, const ForceScore*, const ForceScore*, const ForceScore*>, 3> rows = {
          {{"drag", &c.drag, &c.single_drag, &c.member_drag},
           {"side force", &c.side, &c.single_side, &c.member_side},
           {"yaw moment", &c.yaw_moment, &c.single_yaw_moment, &c.member_yaw_moment}}};
      for (const auto& [what, mean, single, member] : rows)
        md += "| " + c.name + " | " + what + " | " + fmt("%.1f %%", 100 * mean->rms) + " | " + fmt("%.1f %%", 100 * single->rms) + " | " +
              fmt("%.1f %%", 100 * member->rms) + " | " + fmt("%.3f", member->peak_position) + " | " +
              fmt("%.1f %%", 100 * member->rms * floor_factor) + " |\n";
    }
    md += "\n";
  }
  if (!r.baseline_available)
    md += r.fidelity == "3d" ? "No quasi-steady baseline: a car's calibration file has no 3D car-alone curve on this grid (`curves_3d`, written by "
                               "`overtake calibrate` from 3D runs of the car alone over yaw).\n\n"
                             : "No quasi-steady baseline: a car has no calibrated single-car curve on this grid.\n\n";
  if (!r.field.empty()) {
    md += "## The rebuilt flow field\n\nThe ROM's POD amplitudes through the model's modes against the full order's snapshot nearest to each X/L: RMS of "
          "the velocity error over the box's fluid cells relative to the RMS of the full order's velocity there (the modes' mean field alone "
          "beside it). Reported, not a pass criterion.\n\n| car | X/L | error | mean field alone |\n|---|---|---|---|\n";
    for (const FieldError& e : r.field)
      md += "| " + e.car + " | " + fmt("%.2f", e.x_over_L) + " | " + fmt("%.1f %%", 100 * e.rom) + " | " + fmt("%.1f %%", 100 * e.mean_only) + " |\n";
    md += "\n";
  }
  if (!r.passed()) {
    md += "## Beyond the thresholds\n\n";
    for (const std::string& f : r.failures) md += "- " + f + "\n";
  }
  io::write_text_file(dir / "verify_report.md", md);

  std::string js = "{\n  \"scenario\": \"" + r.scenario + "\",\n  \"fidelity\": \"" + r.fidelity + "\",\n  \"passed\": " + (r.passed() ? "true" : "false") +
                   ",\n  \"inside_envelope\": " + (r.inside_envelope ? "true" : "false") + ",\n  \"full_order_runs\": " +
                   std::to_string(r.ensemble_size) + ",\n  \"wall_time_ratio\": " + fmt("%.6g", r.wall_ratio) +
                   ",\n  \"min_gap_fom\": " + fmt("%.6g", r.min_gap_fom) + ",\n  \"min_gap_rom\": " + fmt("%.6g", r.min_gap_rom) + ",\n  \"cars\": [\n";
  for (std::size_t i = 0; i < r.cars.size(); ++i) {
    const CarScore& c = r.cars[i];
    js += "    {\"name\": \"" + c.name + "\", \"drag\": " + json_force(c.drag) + ", \"side\": " + json_force(c.side) + ", \"yaw_moment\": " +
          json_force(c.yaw_moment);
    if (r.baseline_available)
      js += ", \"quasi_steady\": {\"drag\": " + json_force(c.qs_drag) + ", \"side\": " + json_force(c.qs_side) + ", \"yaw_moment\": " +
            json_force(c.qs_yaw_moment) + "}";
    if (r.replica_available)
      js += ", \"full_order_replica\": {\"drag\": " + json_force(c.replica_drag) + ", \"side\": " + json_force(c.replica_side) +
            ", \"yaw_moment\": " + json_force(c.replica_yaw_moment) + "}";
    if (r.ensemble_size > 1)
      js += ", \"single_run\": {\"drag\": " + json_force(c.single_drag) + ", \"side\": " + json_force(c.single_side) + ", \"yaw_moment\": " +
            json_force(c.single_yaw_moment) + "}, \"member_vs_others\": {\"drag\": " + json_force(c.member_drag) + ", \"side\": " +
            json_force(c.member_side) + ", \"yaw_moment\": " + json_force(c.member_yaw_moment) + "}";
    js += ", \"lift\": " + json_force(c.lift) + ", \"roll_moment\": " + json_force(c.roll_moment) + ", \"pitch_moment\": " + json_force(c.pitch_moment);
    for (const CarScore& u : r.uncorrected)
      if (u.name == c.name)
        js += ", \"without_correction\": {\"drag\": " + json_force(u.drag) + ", \"side\": " + json_force(u.side) + ", \"lift\": " + json_force(u.lift) +
              ", \"roll_moment\": " + json_force(u.roll_moment) + ", \"pitch_moment\": " + json_force(u.pitch_moment) + ", \"yaw_moment\": " +
              json_force(u.yaw_moment) + ", \"peak_yaw_error\": " + fmt("%.6g", u.peak_yaw_error) + ", \"peak_lateral_error\": " +
              fmt("%.6g", u.peak_lateral_error) + "}";
    js += ", \"peak_yaw_error\": " + fmt("%.6g", c.peak_yaw_error) + ", \"peak_lateral_error\": " + fmt("%.6g", c.peak_lateral_error) + "}" +
          (i + 1 < r.cars.size() ? ",\n" : "\n");
  }
  js += "  ],\n  \"field\": [";
  for (std::size_t i = 0; i < r.field.size(); ++i)
    js += std::string(i ? ", " : "") + "{\"car\": \"" + r.field[i].car + "\", \"x_over_L\": " + fmt("%.6g", r.field[i].x_over_L) +
          ", \"error\": " + fmt("%.6g", r.field[i].rom) + ", \"mean_field_error\": " + fmt("%.6g", r.field[i].mean_only) + "}";
  js += "],\n  \"notes\": [";
  for (std::size_t i = 0; i < r.notes.size(); ++i) js += (i ? ", \"" : "\"") + r.notes[i] + "\"";
  js += "],\n  \"failures\": [";
  for (std::size_t i = 0; i < r.failures.size(); ++i) js += (i ? ", \"" : "\"") + r.failures[i] + "\"";
  js += "]\n}\n";
  io::write_text_file(dir / "verify_report.json", js);
}

// The full-order runs of `sc` (one, or the members of an ensemble), refused when not complete or
// of another scenario; their mean (the run itself when there is one: ensemble_mean of one member
// is that member) and the mean of their quasi-steady baselines (nullopt when one has none).
struct FullOrder {
  std::vector<History> members;
  History mean;
  std::optional<History> mean_baseline;
  std::string grid;
  std::string fidelity;
  long steps = 0;
  double time_step = 0.0;
};
FullOrder read_full_order(const std::vector<fs::path>& files, const base::Scenario& sc, const VerifyOptions& o) {
  FullOrder f;
  std::vector<History> baselines;
  bool baseline = true;
  for (const fs::path& file : files) {
    const io::SnapshotReader r(file);
    if (r.run().status != "complete") throw base::InputError(file.string(), "status", "the full-order run is '" + r.run().status + "'");
    if (!o.across_fidelities && r.run().fidelity != o.fidelity)
      throw base::InputError(file.string(), "fidelity", "the full-order run is of the '" + r.run().fidelity + "' fidelity, the verification of '" +
                                                            o.fidelity + "' (the model's, or --fidelity): give a run of that fidelity, or "
                                                            "--across-fidelities to compare the two");
    if (f.fidelity.empty()) f.fidelity = r.run().fidelity;
    check_same_scenario(r, sc);
    f.members.push_back(fom_history(r, sc));
    std::optional<History> q = quasi_steady_history(r, sc);
    baseline = baseline && q.has_value();
    if (q) baselines.push_back(std::move(*q));
    if (f.grid.empty()) {
      f.grid = r.run().grid;
      f.steps = r.steps();
      f.time_step = r.run().time_step;
    }
  }
  f.mean = ensemble_mean(f.members);
  if (baseline) f.mean_baseline = ensemble_mean(baselines);
  return f;
}

// The ROM study of a verification: it ends at contact only where the scenario says so, as the
// full-order run it is compared with does; inputs within `tolerance` of a trained range count as
// inside the envelope.
runtime::StudyOptions study_options(double tolerance) {
  runtime::StudyOptions o;
  o.envelope_tolerance = tolerance;
  o.end_at_contact = false;
  return o;
}

Outcome verify_one(const base::Scenario& sc, const rom::Model& model, const std::vector<fs::path>& fom_files, const fs::path& out,
                   const VerifyOptions& options, io::ProgressStyle progress, const FullOrderRun& run_full_order,
                   const std::optional<base::Scenario>& uncoupled = std::nullopt,
                   const std::vector<fs::path>& uncoupled_files = {}, const fs::path& replica_file = {}) {
  fs::create_directories(out);
  std::vector<fs::path> fom_paths = fom_files;
  if (fom_paths.empty()) {
    // Rerun the full-order model (the scenario's grid: the ROM's training grid unless overridden).
    base::Scenario fsc = sc;
    fsc.output.directory = out / "fom";
    fom_paths = {run_full_order(fsc, progress)};
  }
  FullOrder fo = read_full_order(fom_paths, sc, options);
  VerifyOptions o = options;
  o.all_six_loads = fo.fidelity == "3d";  // all six loads from the flow
  History& fh = fo.mean;  // cut in place when the runs ended at contact (match_lengths)
  std::optional<History>& qs = fo.mean_baseline;

  const auto t0 = std::chrono::steady_clock::now();
  // Envelope: inputs within 2 % of a trained range count as inside (training leaves out each
  // run's first 0.2 s, so the start of every scenario lies just outside the trained X/L range).
  runtime::RomStudy study(sc, model, study_options(0.02));
  study.run();
  History rh = rom_history(study);
  rh.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const runtime::StudySummary summary = study.summary();
  std::string cut_note = match_lengths(fh, rh, qs, sc.time.end_at_contact, fo.members.size(), fom_paths.front().string());
  // The ROM's own contact, when it came after the cut (when it made the cut, the note has it).
  if (!cut_note.empty() && summary.contact_time > rh.cars.front().t.back() + 0.5 * sc.time.step)
    cut_note += "; the ROM's cars touch at t = " + fmt("%.3f s", summary.contact_time);
  Outcome oc;
  oc.datasets = fom_paths;
  oc.result = score(fh, rh, qs, sc.time.step, sc.overtaking.cars.front().body.length, o);
  oc.result.scenario = sc.name;
  oc.result.fidelity = fo.fidelity;
  // A model corrected from its base fidelity: the same model without its correction beside it.
  if (model.corrected()) {
    runtime::StudyOptions uo = study_options(0.02);
    uo.fidelity_correction = false;
    runtime::RomStudy base_study(sc, model, uo);
    base_study.run();
    History bh = rom_history(base_study);
    if (bh.cars.front().t.size() == rh.cars.front().t.size()) oc.result.uncorrected = score(fh, bh, std::nullopt, sc.time.step, sc.overtaking.cars.front().body.length, o).cars;
    else oc.result.notes.push_back("the model without its correction ended at another step than with it: not scored beside it");
  }
  if (fo.members.size() > 1) score_ensemble(fo.members, rh, sc.time.step, sc.overtaking.cars.front().body.length, o, oc.result);
  if (!cut_note.empty()) oc.result.notes.push_back(cut_note);
  oc.result.inside_envelope = !summary.envelope.left();
  oc.result.envelope_notes = summary.envelope.describe();
  // The rebuilt flow field against the full order's snapshots, where the model has its modes.
  if (!model.file.empty() && fs::exists(rom_io::modes_path_for(model.file))) {
    const io::SnapshotReader first(fom_paths.front());
    if (first.snapshots(0) > 0) {
      const std::vector<rom_io::CarModes> modes = rom_io::read_modes(rom_io::modes_path_for(model.file));
      if (!modes.empty() && modes.front().box_shape == first.cars().front().box.shape)
        oc.result.field = field_errors(first, sc, model, modes, {-2.0, 0.0, 1.0});
    }
  }
  std::optional<History> qh;
  if (!replica_file.empty()) {
    // The full-order model against itself: a rerun with a perturbation that should not matter.
    const io::SnapshotReader rep(replica_file);
    if (rep.run().status != "complete") throw base::InputError(replica_file.string(), "status", "the replica run is '" + rep.run().status + "'");
    if (rep.run().grid != fo.grid)
      throw base::InputError(replica_file.string(), "grid", "the replica is on the '" + rep.run().grid + "' grid, the full-order run on '" + fo.grid + "'");
    if (rep.cars().size() != fh.cars.size() || rep.steps() != fo.steps || rep.run().time_step != fo.time_step)
      throw base::InputError(replica_file.string(), "/cars", "the replica must have the full-order run's cars, time step and number of steps");
    qh = fom_history(rep, sc);
    score_replica(fh, *qh, sc.time.step, sc.overtaking.cars.front().body.length, o, oc.result);
    oc.result.replica_file = replica_file.string();
    oc.result.replica_difference = scenario_difference(rep, sc);
    if (oc.result.replica_difference.empty()) {
      // The same scenario but perhaps another replica index (check_same_scenario ignores it).
      const YAML::Node k = YAML::Load(rep.run().configuration)["replica"];
      const int index = k && k.IsScalar() ? k.as<int>() : 0;
      oc.result.replica_difference = index == sc.overtaking.replica
                                         ? std::string("nothing (an identical rerun)")
                                         : "its replica index (" + std::to_string(index) + ": the other cars " +
                                               fmt("%+.0f", 1e3 * (base::replica_gap_offset(index) - base::replica_gap_offset(sc.overtaking.replica))) +
                                               " mm farther out)";
    }
  }
  if (uncoupled) {
    // The reference study's central result: the difference between coupled and uncoupled forces.
    const FullOrder ufo = read_full_order(uncoupled_files, *uncoupled, options);
    const History& uf = ufo.mean;
    runtime::RomStudy ustudy(*uncoupled, model, study_options(0.0));
    ustudy.run();
    const History ur = rom_history(ustudy);
    io::Figure fig;
    fig.title = sc.name + ": coupling effect, two-way minus uncoupled (" + fmt("%.0f", o.lowpass_hz) + " Hz low-pass)";
    for (std::size_t i = 0; i < fh.cars.size(); ++i) {
      std::array<CouplingEffect, 3> e;
      const std::array<std::vector<double> base::CarSeries::*, 3> members = {&base::CarSeries::drag, &base::CarSeries::side, &base::CarSeries::yaw_moment};
      const std::array<const char*, 3> labels = {"drag", "side force", "yaw moment"};
      for (std::size_t c = 0; c < 3; ++c) {
        const auto m = members[c];
        e[c] = coupling_effect(fh.cars[i].xl, fh.cars[i].*m, uf.cars[i].*m, rh.cars[i].*m, ur.cars[i].*m, sc.time.step, o);
        if (!e[c].within(o.thresholds.coupling_effect))
          oc.result.failures.push_back(fh.cars[i].car + " coupling effect on the " + labels[c] + ": ROM/full-order size " + fmt("%.3f", e[c].size_ratio) +
                                       ", correlation " + fmt("%.3f", e[c].correlation));
        std::vector<double> df(fh.cars[i].t.size()), dr(df.size());
        for (std::size_t k = 0; k < df.size() && k < uf.cars[i].t.size() && k < ur.cars[i].t.size(); ++k) {
          df[k] = (fh.cars[i].*m)[k] - (uf.cars[i].*m)[k];
          dr[k] = (rh.cars[i].*m)[k] - (ur.cars[i].*m)[k];
        }
        static constexpr std::array<const char*, 3> kUnits = {"N", "N", "N m"};
        io::Panel& p = fig.add_panel("X/L [-]", fh.cars[i].car + ": coupling effect on the " + std::string(labels[c]) + " [" + kUnits[c] + "]");
        p.x_range = std::make_pair(o.window_min - 1.0, o.window_max + 0.5);
        p.add_line("full order", fh.cars[i].xl, in_view(fh.cars[i].xl, base::lowpass(df, sc.time.step, o.lowpass_hz), o));
        p.add_line("ROM", rh.cars[i].xl, in_view(rh.cars[i].xl, base::lowpass(dr, sc.time.step, o.lowpass_hz), o), true);
      }
      oc.result.coupling.push_back(e);
    }
    io::write_png(fig, out / "coupling_effect.png");
  }
  std::vector<std::string> car_labels;
  for (std::size_t i = 0; i < sc.overtaking.cars.size(); ++i) car_labels.push_back(base::car_label(sc.overtaking, i));
  // Across fidelities (a 2D-only model against a 3D run) the legends say which is which.
  const bool across = model.fidelity != oc.result.fidelity;
  auto fidelity_words = [](const std::string& f) { return f == "3d" ? std::string("3D") : f == "plan-view-2d" ? std::string("2D plan view") : f; };
  plots(fh, rh, qs, out, sc.name, sc.time.step, o, qh, fo.members, car_labels,
        across ? "full order (" + fidelity_words(oc.result.fidelity) + ")" : std::string("full order"),
        across ? "ROM (" + fidelity_words(model.fidelity) + " model)" : std::string("ROM"));
  write_reports(oc.result, out, o);
  oc.report = out / "verify_report.md";
  return oc;
}

// One held-out run's scores for the model's record; refused when a dataset it was scored against is
// one the model was trained on (by its bytes' checksum): such a run is not held out.
rom::HeldOutVerification::Run held_out_run(const std::string& name, const Outcome& oc, const rom::Model& model) {
  rom::HeldOutVerification::Run r;
  r.name = name;
  for (const fs::path& f : oc.datasets) {
    const std::uint64_t sum = base::fnv1a64_file(f);
    for (const rom::SourceDataset& s : model.sources)
      if (s.fnv1a64 == sum)
        throw base::InputError(f.string(), "--record",
                               "this full-order run is the model's training run '" + s.scenario + "': a held-out score needs runs the model was not trained on");
    r.datasets += (r.datasets.empty() ? "" : ",") + base::to_hex(sum);
  }
  if (oc.result.cars.size() != model.cars.size())
    throw base::InputError(name, "--record", "the scenario has " + std::to_string(oc.result.cars.size()) + " cars, the model " +
                                                 std::to_string(model.cars.size()) + " car slots: its scores cannot be recorded per slot");
  r.ensemble_size = oc.result.ensemble_size;
  r.inside_envelope = oc.result.inside_envelope;
  r.passed = oc.result.passed();
  // No baseline: NaN (shown as "-"), never a 0 that reads as a perfect one.
  const double none = std::numeric_limits<double>::quiet_NaN();
  const bool qs = oc.result.baseline_available;
  for (const CarScore& c : oc.result.cars)
    r.cars.push_back({c.drag.rms, c.side.rms, c.yaw_moment.rms, qs ? c.qs_drag.rms : none, qs ? c.qs_side.rms : none,
                      qs ? c.qs_yaw_moment.rms : none, c.peak_yaw_error, c.peak_lateral_error});
  return r;
}

// Rewrites the model file with `record` as its held-out verification (through a temporary file:
// the old model stays whole until the new one is complete).
void record_held_out(const fs::path& model_file, rom::HeldOutVerification record) {
  rom::Model model = rom_io::read_model(model_file);
  record.recorded_utc = io::h5::utc_now();
  record.build_version = io::h5::build_version();
  const bool replaced = !model.held_out.empty();
  model.held_out = std::move(record);
  rom_io::write_model(model, model_file);
  std::printf("recorded %zu held-out run%s in %s%s (`overtake model info` shows them)\n", model.held_out.runs.size(),
              model.held_out.runs.size() == 1 ? "" : "s", model_file.c_str(),
              replaced ? ", replacing the verification recorded before" : "");
}

void print(const Outcome& oc) {
  const VerifyResult& r = oc.result;
  std::printf("%s: %s%s\n", r.scenario.c_str(), r.passed() ? "PASS" : "FAIL", r.inside_envelope ? "" : " (outside the training envelope)");
  for (const CarScore& c : r.cars) {
    // No baseline (no single-car curve of the run's fidelity on its grid): said, never a 0.0 %.
    char qs[96] = "no quasi-steady baseline";
    if (r.baseline_available)
      std::snprintf(qs, sizeof qs, "quasi-steady %5.1f / %5.1f / %5.1f %%", 100 * c.qs_drag.rms, 100 * c.qs_side.rms, 100 * c.qs_yaw_moment.rms);
    std::printf("  %-6s RMS error drag %5.1f %%  side %5.1f %%  yaw moment %5.1f %%  | %s  | peak yaw %+5.1f %%  lateral %+5.1f %%\n", c.name.c_str(),
                100 * c.drag.rms, 100 * c.side.rms, 100 * c.yaw_moment.rms, qs, 100 * c.peak_yaw_error, 100 * c.peak_lateral_error);
  }
  for (const CarScore& c : r.cars)
    std::printf("  %-6s lift %5.1f %%  roll moment %5.1f %%  pitch moment %5.1f %%%s\n", c.name.c_str(), 100 * c.lift.rms, 100 * c.roll_moment.rms,
                100 * c.pitch_moment.rms, r.fidelity == "3d" ? "" : "  (the plan view's, from its calibration: not held)");
  for (const CarScore& c : r.uncorrected)
    std::printf("  %-6s without the fidelity correction: drag %5.1f %%  side %5.1f %%  yaw moment %5.1f %%  lift %5.1f %%  roll %5.1f %%  pitch %5.1f %%  | peak yaw %+5.1f %%  lateral %+5.1f %%\n",
                c.name.c_str(), 100 * c.drag.rms, 100 * c.side.rms, 100 * c.yaw_moment.rms, 100 * c.lift.rms, 100 * c.roll_moment.rms,
                100 * c.pitch_moment.rms, 100 * c.peak_yaw_error, 100 * c.peak_lateral_error);
  if (r.replica_available)
    for (const CarScore& c : r.cars)
      std::printf("  %-6s full-order replica (%s): drag %5.1f %%  side %5.1f %%  yaw moment %5.1f %%\n", c.name.c_str(), r.replica_difference.c_str(),
                  100 * c.replica_drag.rms, 100 * c.replica_side.rms, 100 * c.replica_yaw_moment.rms);
  if (r.ensemble_size > 1)
    for (const CarScore& c : r.cars)
      std::printf("  %-6s against run 1 alone: drag %5.1f %%  side %5.1f %%  yaw moment %5.1f %%  | one run vs the mean of the other %d: %5.1f / %5.1f / %5.1f %%\n",
                  c.name.c_str(), 100 * c.single_drag.rms, 100 * c.single_side.rms, 100 * c.single_yaw_moment.rms, r.ensemble_size - 1,
                  100 * c.member_drag.rms, 100 * c.member_side.rms, 100 * c.member_yaw_moment.rms);
  for (const CarScore& c : r.cars) {
    std::string line;
    for (const FieldError& e : r.field)
      if (e.car == c.name) line += fmt(" %5.1f %%", 100 * e.rom) + " at X/L " + fmt("%+.1f", e.x_over_L) + ",";
    if (!line.empty()) std::printf("  %-6s rebuilt flow field: velocity RMS error%s\n", c.name.c_str(), line.substr(0, line.size() - 1).c_str());
  }
  for (const std::string& f : r.failures) std::printf("  beyond threshold: %s\n", f.c_str());
  std::printf("  report: %s\n", oc.report.c_str());
}

}  // namespace

io::Command add_verify_command(CLI::App& parent, FullOrderRun run_full_order) {
  auto* cmd = parent.add_subcommand("verify", "Cross-check the ROM against the full-order model on a scenario");
  auto file = std::make_shared<std::string>();
  auto rom = std::make_shared<std::string>();
  auto fom = std::make_shared<std::vector<std::string>>();
  auto fom_dir = std::make_shared<std::string>();
  auto campaign = std::make_shared<std::string>();
  auto uncoupled = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  auto common = std::make_shared<io::CommonOverrides>();
  auto options = std::make_shared<VerifyOptions>();
  auto progress = std::make_shared<io::ProgressStyle>(io::ProgressStyle::bar);
  cmd->add_option("scenario", *file, "Scenario file (kind overtaking)")->check(CLI::ExistingFile);
  cmd->add_option("--rom", *rom, "Reduced-order model file")->required();
  cmd->add_option("--fom", *fom,
                  "Existing full-order result (dataset) of the same scenario (else it is rerun); given more than once, the runs of an "
                  "ensemble (the scenario's replicas, `replica: k`): scored against their mean")
      ->check(CLI::ExistingFile);
  cmd->add_option("--uncoupled-fom", *uncoupled,
                  "Full-order result of the same scenario run uncoupled: also score the ROM's coupling effect (two-way minus uncoupled); "
                  "more than once: an ensemble, as --fom")
      ->check(CLI::ExistingFile);
  auto replica = std::make_shared<std::string>();
  cmd->add_option("--fom-replica", *replica,
                  "A second full-order result of the scenario with a perturbation that should not matter (e.g. rerun with "
                  "--set cars[1].gap=1.001): scored against the full-order run like the ROM, the floor of what any ROM can match")
      ->check(CLI::ExistingFile);
  cmd->add_option("--campaign", *campaign, "A campaign file of held-out scenarios to verify, with one summary table")->check(CLI::ExistingFile);
  cmd->add_option("--fom-dir", *fom_dir, "With --campaign: the folder `overtake campaign` wrote the full-order runs into (else they are rerun)");
  cmd->add_option("--report", *out, "Report folder (default out/verify/<scenario or campaign name>)");
  auto overwrite = std::make_shared<bool>(false);
  cmd->add_flag("--overwrite", *overwrite, io::kOverwriteHelp);
  auto record_scores = std::make_shared<bool>(false);
  cmd->add_flag("--record", *record_scores,
                "With --campaign: record the held-out scores in the model file (rewritten whole, its modes file unchanged; a "
                "verification recorded before is replaced), for `overtake model info` to show. Refused when a run is one the model "
                "was trained on.");
  cmd->add_option("--lowpass", options->lowpass_hz, "Low-pass cut-off of the force scores [Hz]")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--window-min", options->window_min, "Lower end of the X/L window of the scores")->capture_default_str();
  cmd->add_option("--window-max", options->window_max, "Upper end of the X/L window of the scores")->capture_default_str();
  cmd->add_option("--max-drag", options->thresholds.drag, "Drag RMS error threshold (fraction of the peak-to-peak)")->capture_default_str();
  cmd->add_option("--max-side", options->thresholds.side_force, "Side-force RMS error threshold")->capture_default_str();
  cmd->add_option("--max-yaw-moment", options->thresholds.yaw_moment, "Yaw-moment RMS error threshold")->capture_default_str();
  cmd->add_option("--max-peak-shift", options->thresholds.peak_position, "Force peak position threshold [X/L]")->capture_default_str();
  cmd->add_option("--max-peak-yaw", options->thresholds.peak_yaw, "Peak yaw angle relative error threshold")->capture_default_str();
  cmd->add_option("--max-peak-lateral", options->thresholds.peak_lateral, "Peak lateral displacement relative error threshold")->capture_default_str();
  cmd->add_option("--max-coupling-effect", options->thresholds.coupling_effect, "With --uncoupled-fom: |ROM / full-order coupling effect - 1| threshold")
      ->capture_default_str();
  cmd->add_option("--fidelity", options->fidelity,
                  "Fidelity of the full order to verify against: plan-view-2d or 3d (default: the model's). A scenario of the other "
                  "fidelity is rerun at this one (3D on the coarse grid unless --set cfd.grid=... says otherwise); a dataset of the "
                  "other fidelity is refused");
  cmd->add_flag("--across-fidelities", options->across_fidelities,
                "Compare the model with full-order runs of another fidelity than its own (e.g. a 2D-only model against 3D runs)");
  io::add_common_overrides(*cmd, *common);
  io::add_progress_option(*cmd, *progress);
  cmd->footer("Exit status: 0 when every score is within its threshold, 5 when one is not, 2 on bad input (e.g. a full-order result of another scenario).");
  return {cmd, [file, rom, fom, fom_dir, campaign, uncoupled, replica, out, common, options, progress, run_full_order, overwrite, record_scores]() -> int {
            if (file->empty() == campaign->empty()) throw base::InputError("command line", "scenario", "give either a scenario file or --campaign FILE");
            if (*record_scores && campaign->empty()) throw base::InputError("command line", "--record", "records a held-out --campaign, not one scenario");
            if (!campaign->empty() && !replica->empty()) throw base::InputError("command line", "--fom-replica", "verifies one scenario, not a --campaign");
            const rom::Model model = runtime::load_model(*rom);
            VerifyOptions vo = *options;
            if (vo.fidelity.empty()) vo.fidelity = model.fidelity;
            if (vo.fidelity != "plan-view-2d" && vo.fidelity != "3d")
              throw base::InputError("command line", "--fidelity", "'" + vo.fidelity + "': expected plan-view-2d or 3d");
            // A scenario of another fidelity than the verification's is rerun at it (the user's --set last, so theirs win).
            const auto overrides_at = [&](int dimension) {
              std::vector<io::Override> ov;
              const int wanted = vo.fidelity == "3d" ? 3 : 2;
              if (!vo.across_fidelities && dimension != wanted) {
                ov.push_back({"cfd.dimension", YAML::Node(wanted), "--fidelity " + vo.fidelity});
                ov.push_back({"cfd.grid", YAML::Node(wanted == 3 ? "coarse" : "default"), "--fidelity " + vo.fidelity});
                std::printf("verifying at the %s fidelity: the scenarios' full order at cfd.dimension %d on the %s grid\n", vo.fidelity.c_str(), wanted,
                            wanted == 3 ? "coarse" : "default");
              }
              for (const io::Override& o : io::to_overrides(*common)) ov.push_back(o);
              return ov;
            };
            if (!campaign->empty()) {
              io::Study st = io::load_study(*campaign, io::to_overrides(*common));
              for (const io::StudyRun& r : st.runs)
                if (r.scenario) {
                  if (r.scenario->cfd.dimension != (vo.fidelity == "3d" ? 3 : 2) && !vo.across_fidelities)
                    st = io::load_study(*campaign, overrides_at(r.scenario->cfd.dimension));
                  break;
                }
              const fs::path dir = out->empty() ? fs::path("out/verify") / st.name : fs::path(*out);
              const io::OutputClaim claim(dir, st.name, {"*"}, *overwrite);  // the folder is the report's
              std::string table =
                  "| scenario | full-order runs | envelope | car | drag | side force | yaw moment | QS side | QS yaw moment | one run: side | one run: yaw moment | peak yaw | peak lateral | verdict |\n"
                  "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
              int failed = 0;
              rom::HeldOutVerification record;
              for (const io::StudyRun& run : st.runs) {
                if (!run.scenario) throw base::InputError(campaign->c_str(), "runs." + run.name, run.error);
                if (run.replica != 0) continue;  // verified with its group, below
                // The group's full-order runs: the run and its replicas (an ensemble, scored by its mean).
                std::vector<fs::path> files;
                for (const io::StudyRun& member : st.runs) {
                  if (member.group != run.group || fom_dir->empty()) continue;
                  if (!member.scenario) throw base::InputError(campaign->c_str(), "runs." + member.name, member.error);
                  const fs::path f = fs::path(*fom_dir) / member.name / (member.scenario->name + ".h5");
                  if (!fs::exists(f))
                    throw base::InputError(*fom_dir, member.name, "no full-order dataset " + f.string() + " (run `overtake campaign` on the file first)");
                  files.push_back(f);
                }
                const Outcome oc = verify_one(*run.scenario, model, files, dir / run.name, vo, *progress, run_full_order);
                print(oc);
                if (!oc.result.passed()) ++failed;
                if (*record_scores) record.runs.push_back(held_out_run(run.name, oc, model));
                for (const CarScore& c : oc.result.cars)
                  table += "| " + run.name + " | " + std::to_string(oc.result.ensemble_size) + " | " + (oc.result.inside_envelope ? "inside" : "**outside**") + " | " + c.name + " | " + fmt("%.1f %%", 100 * c.drag.rms) +
                           " | " + fmt("%.1f %%", 100 * c.side.rms) + " | " + fmt("%.1f %%", 100 * c.yaw_moment.rms) + " | " +
                           (oc.result.baseline_available ? fmt("%.1f %%", 100 * c.qs_side.rms) + " | " + fmt("%.1f %%", 100 * c.qs_yaw_moment.rms)
                                                         : std::string("- | -")) +
                           " | " +
                           (oc.result.ensemble_size > 1 ? fmt("%.1f %%", 100 * c.member_side.rms) + " | " + fmt("%.1f %%", 100 * c.member_yaw_moment.rms)
                                                        : std::string("- | -")) +
                           " | " + fmt("%+.1f %%", 100 * c.peak_yaw_error) + " | " +
                           fmt("%+.1f %%", 100 * c.peak_lateral_error) + " | " + (oc.result.passed() ? "pass" : "FAIL") + " |\n";
              }
              io::write_text_file(dir / "summary.md", "# overtake verify --campaign " + st.name + "\n\n" + table +
                                                            "\nRMS errors over the full-order peak-to-peak (the mean of the scenario's runs when it has "
                                                            "replicas); QS: the quasi-steady baseline; one run: a single full-order run against the "
                                                            "mean of the others, the scatter of single runs.\n");
              std::printf("summary: %s\n", (dir / "summary.md").c_str());
              if (*record_scores) {
                record.campaign = st.name;
                record.lowpass_hz = options->lowpass_hz;
                record.window_min = options->window_min;
                record.window_max = options->window_max;
                record.thresholds = {options->thresholds.drag, options->thresholds.side_force, options->thresholds.yaw_moment};
                record_held_out(*rom, std::move(record));
              }
              return failed == 0 ? 0 : base::to_int(base::ExitCode::check_failed);
            }
            base::Scenario sc = io::load_scenario(*file, io::to_overrides(*common));
            const std::vector<io::Override> at_fidelity = overrides_at(sc.cfd.dimension);
            if (sc.kind == base::ScenarioKind::overtaking && sc.cfd.dimension != (vo.fidelity == "3d" ? 3 : 2) && !vo.across_fidelities)
              sc = io::load_scenario(*file, at_fidelity);
            if (sc.kind != base::ScenarioKind::overtaking) throw base::InputError(*file, "kind", "overtake verify needs an overtaking scenario");
            const fs::path dir = out->empty() ? fs::path("out/verify") / sc.name : fs::path(*out);
            const io::OutputClaim claim(dir, sc.name, {"*"}, *overwrite);
            std::optional<base::Scenario> unc;
            if (!uncoupled->empty()) {
              std::vector<io::Override> ov = at_fidelity;
              ov.push_back({"coupling", YAML::Node("uncoupled"), "--uncoupled-fom"});
              unc = io::load_scenario(*file, ov);
            }
            const auto paths = [](const std::vector<std::string>& v) { return std::vector<fs::path>(v.begin(), v.end()); };
            const Outcome oc = verify_one(sc, model, paths(*fom), dir, vo, *progress, run_full_order, unc, paths(*uncoupled), *replica);
            print(oc);
            return oc.result.passed() ? 0 : base::to_int(base::ExitCode::check_failed);
          }};
}

}  // namespace overtake::verify
