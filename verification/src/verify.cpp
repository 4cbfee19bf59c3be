#include "overtake/verify/verify.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "overtake/base/calibration.hpp"
#include "overtake/io/calibration_io.hpp"
#include "overtake/base/error.hpp"
#include "overtake/io/scenario_io.hpp"
#include "overtake/base/signal.hpp"
#include "overtake/io/car_series_io.hpp"

namespace overtake::verify {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// Drag, side force and yaw moment of `other` scored against the full-order car `fom` (score_force).
void score_loads(const base::CarSeries& fom, const base::CarSeries& other, double closing_speed, double dt, double L, const VerifyOptions& o,
                 ForceScore& drag, ForceScore& side, ForceScore& yaw_moment) {
  drag = score_force(fom.xl, fom.drag, other.xl, other.drag, dt, closing_speed, L, o);
  side = score_force(fom.xl, fom.side, other.xl, other.side, dt, closing_speed, L, o);
  yaw_moment = score_force(fom.xl, fom.yaw_moment, other.xl, other.yaw_moment, dt, closing_speed, L, o);
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

}  // namespace

History fom_history(const io::SnapshotReader& r, const base::Scenario& sc) {
  const std::size_t n_cars = r.cars().size();
  if (n_cars != sc.overtaking.cars.size())
    throw base::InputError(r.path().string(), "/cars", "the dataset has " + std::to_string(n_cars) + " cars, the scenario " +
                                                          std::to_string(sc.overtaking.cars.size()));
  std::vector<double> y0;
  for (const base::CarOptions& c : sc.overtaking.cars) y0.push_back(c.y);
  History h;
  h.cars = io::read_car_series(r.path(), y0);
  if (n_cars > 1) {
    const Eigen::MatrixXd f0 = r.features(0);
    for (Eigen::Index k = 0; k < f0.rows(); ++k) h.gap.push_back(f0(k, base::kLateralGap));
    h.closing_speed = std::fabs(sc.overtaking.cars[1].speed - sc.overtaking.cars[0].speed);
  }
  h.wall_seconds = r.run().wall_seconds.value_or(0.0);
  return h;
}

History rom_history(const runtime::RomStudy& s) {
  OVERTAKE_CHECK(s.has_series(), "rom_history needs a study that recorded its series");
  History h;
  const base::Scenario& sc = s.scenario();
  for (std::size_t i = 0; i < sc.overtaking.cars.size(); ++i) h.cars.push_back(s.car_series(i));
  const std::size_t c_gap = s.car_column(0) + runtime::kPerCarValues + base::kLateralGap;
  if (sc.overtaking.cars.size() > 1) {
    for (long k = 0; k < s.steps_done(); ++k) h.gap.push_back(s.series_row(k)[c_gap]);
    h.closing_speed = std::fabs(sc.overtaking.cars[1].speed - sc.overtaking.cars[0].speed);
  }
  return h;
}

std::string scenario_difference(const io::SnapshotReader& r, const base::Scenario& sc) {
  if (r.run().grid != sc.cfd.grid) return "grid '" + r.run().grid + "' against '" + sc.cfd.grid + "'";
  if (r.run().configuration.empty()) throw base::InputError(r.path().string(), "/configuration", "the dataset records no scenario to compare");
  const std::string a = io::comparable_configuration(r.run().configuration), b = io::comparable_configuration(sc.effective_yaml);
  if (a == b) return "";
  std::size_t pos = 0;
  while (pos < a.size() && pos < b.size() && a[pos] == b[pos]) ++pos;
  const std::size_t line_a = a.rfind('\n', pos == 0 ? 0 : pos - 1), line_b = b.rfind('\n', pos == 0 ? 0 : pos - 1);
  auto line_at = [](const std::string& s, std::size_t start) {
    start = start == std::string::npos ? 0 : start + 1;
    return s.substr(start, s.find('\n', start) - start);
  };
  std::string d = "'";  // built by append: GCC 12 warns (-Wrestrict, falsely) on "'" + std::string&&
  d.append(line_at(a, line_a)).append("' against '").append(line_at(b, line_b)).append("'");
  return d;
}

void score_replica(const History& fom, const History& replica, double dt, double L, const VerifyOptions& o, VerifyResult& r) {
  OVERTAKE_CHECK(replica.cars.size() == fom.cars.size() && r.cars.size() == fom.cars.size(), "a replica of the same cars, after score()");
  for (std::size_t i = 0; i < fom.cars.size(); ++i) {
    CarScore& c = r.cars[i];
    score_loads(fom.cars[i], replica.cars[i], fom.closing_speed, dt, L, o, c.replica_drag, c.replica_side, c.replica_yaw_moment);
  }
  r.replica_available = true;
}

void keep_first_steps(History& h, std::size_t steps) {
  auto cut = [steps](std::vector<double>& v) {
    if (v.size() > steps) v.resize(steps);
  };
  for (base::CarSeries& c : h.cars)
    for (const base::CarSeriesColumn& column : base::kCarSeriesColumns) cut(c.*column.values);
  cut(h.gap);
}

std::string match_lengths(History& fom, History& rom, std::optional<History>& baseline, bool end_at_contact, std::size_t fom_runs,
                          const std::string& fom_file) {
  const std::size_t n_fom = fom.cars.front().t.size(), n_rom = rom.cars.front().t.size();
  if (n_fom == n_rom) return "";
  if (!end_at_contact || fom_runs != 1)
    throw base::InputError(fom_file, "/time", "the full-order run has " + std::to_string(n_fom) + " steps, the ROM run " + std::to_string(n_rom) +
                                                  (end_at_contact ? " (an ensemble is not cut at contact)" : ""));
  const std::size_t n = std::min(n_fom, n_rom);
  const base::CarSeries& last = (n_fom < n_rom ? fom : rom).cars.front();
  char buf[160];
  std::snprintf(buf, sizeof buf, " ended when the cars touched (time.end_at_contact) at t = %.3f s, X/L = %.2f: scored over the %zu steps both ran",
                last.t.back(), last.xl.back(), n);
  keep_first_steps(fom, n);
  keep_first_steps(rom, n);
  if (baseline) keep_first_steps(*baseline, n);
  return std::string(n_fom < n_rom ? "the full-order run" : "the ROM study") + buf + " (the window is cut there)";
}

History ensemble_mean(const std::vector<History>& members) {
  if (members.empty()) throw base::InputError("verify", "--fom", "an ensemble needs at least one full-order run");
  const History& first = members.front();
  for (std::size_t j = 1; j < members.size(); ++j) {
    const History& m = members[j];
    bool same = m.cars.size() == first.cars.size() && m.gap.size() == first.gap.size();
    for (std::size_t i = 0; same && i < m.cars.size(); ++i) same = m.cars[i].car == first.cars[i].car && m.cars[i].t.size() == first.cars[i].t.size();
    if (!same)
      throw base::InputError("verify", "--fom", "ensemble member " + std::to_string(j + 1) + " has other cars or another number of steps than the first");
  }
  const double w = 1.0 / static_cast<double>(members.size());
  auto mean_of = [&](auto get) {
    std::vector<double> v(get(first).size(), 0.0);
    for (const History& m : members) {
      const std::vector<double>& x = get(m);
      for (std::size_t k = 0; k < v.size(); ++k) v[k] += w * x[k];
    }
    return v;
  };
  History h;
  h.closing_speed = first.closing_speed;
  for (const History& m : members) h.wall_seconds += w * m.wall_seconds;
  h.gap = mean_of([](const History& m) -> const std::vector<double>& { return m.gap; });
  for (std::size_t i = 0; i < first.cars.size(); ++i) {
    base::CarSeries c;
    c.car = first.cars[i].car;
    c.t = first.cars[i].t;
    for (const base::CarSeriesColumn& column : base::kCarSeriesColumns)
      if (column.values != &base::CarSeries::t)
        c.*column.values = mean_of([&](const History& m) -> const std::vector<double>& { return m.cars[i].*column.values; });
    h.cars.push_back(std::move(c));
  }
  return h;
}

void score_ensemble(const std::vector<History>& members, const History& rom, double dt, double L, const VerifyOptions& o, VerifyResult& r) {
  OVERTAKE_CHECK(!members.empty() && r.cars.size() == members.front().cars.size(), "an ensemble of the scored cars, after score()");
  r.ensemble_size = static_cast<int>(members.size());
  const History& first = members.front();
  for (std::size_t i = 0; i < first.cars.size(); ++i) {
    CarScore& c = r.cars[i];
    score_loads(first.cars[i], rom.cars.at(i), first.closing_speed, dt, L, o, c.single_drag, c.single_side, c.single_yaw_moment);
  }
  if (members.size() < 2) return;
  // Each member against the mean of the others, accumulated per car and channel.
  std::vector<std::array<ForceScore, 3>> sum(first.cars.size());
  for (std::size_t j = 0; j < members.size(); ++j) {
    std::vector<History> others;
    for (std::size_t m = 0; m < members.size(); ++m)
      if (m != j) others.push_back(members[m]);
    const History rest = ensemble_mean(others);
    for (std::size_t i = 0; i < first.cars.size(); ++i) {
      std::array<ForceScore, 3> s;
      score_loads(rest.cars[i], members[j].cars[i], first.closing_speed, dt, L, o, s[0], s[1], s[2]);
      for (std::size_t ch = 0; ch < 3; ++ch) {
        sum[i][ch].rms += s[ch].rms * s[ch].rms;
        sum[i][ch].peak_value += s[ch].peak_value;
        sum[i][ch].peak_position += std::fabs(s[ch].peak_position);
        sum[i][ch].phase_lag += std::fabs(s[ch].phase_lag);
      }
    }
  }
  const double n = static_cast<double>(members.size());
  for (std::size_t i = 0; i < first.cars.size(); ++i) {
    CarScore& c = r.cars[i];
    ForceScore* out[3] = {&c.member_drag, &c.member_side, &c.member_yaw_moment};
    for (std::size_t ch = 0; ch < 3; ++ch) {
      out[ch]->rms = std::sqrt(sum[i][ch].rms / n);
      out[ch]->peak_value = sum[i][ch].peak_value / n;
      out[ch]->peak_position = sum[i][ch].peak_position / n;
      out[ch]->phase_lag = sum[i][ch].phase_lag / n;
    }
  }
}

void check_same_scenario(const io::SnapshotReader& r, const base::Scenario& sc) {
  if (r.run().grid != sc.cfd.grid)
    throw base::InputError(r.path().string(), "grid", "the full-order result is on the '" + r.run().grid + "' grid, the scenario asks for '" +
                                                          sc.cfd.grid + "'");
  const std::string d = scenario_difference(r, sc);
  if (d.empty()) return;
  throw base::InputError(r.path().string(), "/configuration",
                         "the full-order result is of another scenario: it has " + d + " in " + sc.source_file.string() +
                             " (output, name and description are not compared)");
}

std::optional<History> quasi_steady_history(const io::SnapshotReader& r, const base::Scenario& sc) {
  History h = fom_history(r, sc);
  for (std::size_t i = 0; i < h.cars.size(); ++i) {
    const base::BodyDimensions& body = sc.overtaking.cars[i].body;
    if (body.calibration_file.empty()) return std::nullopt;
    const base::Calibration2D cal = io::load_calibration_2d(body.calibration_file);
    // A plan-view run: the calibrated 2D curve of its grid (and relaxation), the moment on the
    // wheelbase. A 3D run: the car alone in 3D on the 3D preset of the same name (curves_3d), never
    // a 2D grid's curve; none there, no baseline.
    base::Aero3DReference curve;
    double moment_length = body.wheelbase;
    if (r.run().fidelity == "plan-view-2d") {
      const auto it = cal.grids.find(base::calibration_key(r.run().grid, sc.cfd.plan_view_relaxation_rate));
      if (it == cal.grids.end()) return std::nullopt;
      curve.points = it->second.curve;
    } else if (r.run().fidelity == "3d") {
      const auto it = cal.curves_3d.find(r.run().grid);
      if (it == cal.curves_3d.end()) return std::nullopt;
      curve.points = it->second.curve;
      moment_length = it->second.moment_length;
    } else {
      return std::nullopt;
    }
    if (curve.points.size() < 2) return std::nullopt;
    const Eigen::MatrixXd f = r.features(i);
    base::CarSeries& c = h.cars[i];
    for (std::size_t k = 0; k < c.t.size(); ++k) {
      const auto row = static_cast<Eigen::Index>(k);
      const double beta = std::clamp(f(row, base::kApparentYaw) * kDeg, curve.points.front().yaw_deg, curve.points.back().yaw_deg);
      const base::YawCurvePoint p = *curve.at(beta);
      const double qa = f(row, base::kDynamicPressure) * body.frontal_area;
      c.drag[k] = qa * p.drag;
      c.side[k] = qa * p.side;
      c.yaw_moment[k] = qa * moment_length * p.yaw_moment;
    }
  }
  return h;
}

ForceScore score_force(const std::vector<double>& xl_fom, const std::vector<double>& fom, const std::vector<double>& xl_other,
                       const std::vector<double>& other, double dt, double closing_speed, double L, const VerifyOptions& o) {
  ForceScore s;
  const std::size_t n = std::min(fom.size(), other.size());
  const std::vector<double> a = base::lowpass(std::vector<double>(fom.begin(), fom.begin() + static_cast<std::ptrdiff_t>(n)), dt, o.lowpass_hz);
  const std::vector<double> b = base::lowpass(std::vector<double>(other.begin(), other.begin() + static_cast<std::ptrdiff_t>(n)), dt, o.lowpass_hz);
  std::vector<std::size_t> idx;
  for (std::size_t k = 0; k < n; ++k)
    if (xl_fom[k] >= o.window_min && xl_fom[k] <= o.window_max) idx.push_back(k);
  if (idx.size() < 3) throw base::InputError("verify", "X/L", "the run does not cover the X/L window of the scores");
  double lo = a[idx[0]], hi = a[idx[0]], mean = 0.0, sq = 0.0;
  for (std::size_t k : idx) {
    lo = std::min(lo, a[k]);
    hi = std::max(hi, a[k]);
    mean += a[k];
    sq += (b[k] - a[k]) * (b[k] - a[k]);
  }
  mean /= static_cast<double>(idx.size());
  const double p2p = std::max(hi - lo, 1e-12);
  s.rms = std::sqrt(sq / static_cast<double>(idx.size())) / p2p;
  // The extremes as positions in the window (idx[pf], idx[po]).
  std::size_t pf = 0;
  for (std::size_t m = 1; m < idx.size(); ++m)
    if (std::fabs(a[idx[m]] - mean) > std::fabs(a[idx[pf]] - mean)) pf = m;
  const double sign = a[idx[pf]] >= mean ? 1.0 : -1.0;
  std::size_t po = 0;
  for (std::size_t m = 1; m < idx.size(); ++m)
    if (sign * b[idx[m]] > sign * b[idx[po]]) po = m;
  s.peak_value = (b[idx[po]] - a[idx[pf]]) / p2p;
  // A peak's position: the middle of the stretch of the window around the extreme where the load
  // stays within 1 % of the peak-to-peak of it. A sharp peak: its top; a plateau (car 2's drag
  // levelling off after it has passed): its middle, where an arg-max would wander along it. A
  // stretch that reaches the window's edge is not a peak of the window.
  struct Peak {
    double xl;
    bool at_edge;
  };
  auto centre = [&](const std::vector<double>& y, std::size_t pos, const std::vector<double>& xl) {
    const double top = y[idx[pos]], band = 0.01 * p2p;
    std::size_t first = pos, last = pos;
    while (first > 0 && std::fabs(y[idx[first - 1]] - top) <= band) --first;
    while (last + 1 < idx.size() && std::fabs(y[idx[last + 1]] - top) <= band) ++last;
    return Peak{0.5 * (xl[idx[first]] + xl[idx[last]]), first == 0 || last + 1 == idx.size()};
  };
  const Peak fom_peak = centre(a, pf, xl_fom);
  s.fom_peak_xl = fom_peak.xl;
  s.fom_peak_at_edge = fom_peak.at_edge;
  s.other_peak_xl = centre(b, po, xl_other).xl;
  s.peak_position = s.other_peak_xl - s.fom_peak_xl;
  s.phase_lag = closing_speed > 0.0 ? s.peak_position * L / closing_speed : 0.0;
  return s;
}

VerifyResult score(const History& fom, const History& rom, const std::optional<History>& baseline, double dt, double L,
                   const VerifyOptions& o) {
  VerifyResult r;
  r.baseline_available = baseline.has_value();
  const Thresholds& th = o.thresholds;
  char buf[256];
  for (std::size_t i = 0; i < fom.cars.size(); ++i) {
    const base::CarSeries &f = fom.cars[i], &m = rom.cars.at(i);
    CarScore c;
    c.name = f.car;
    score_loads(f, m, fom.closing_speed, dt, L, o, c.drag, c.side, c.yaw_moment);
    // The other three loads, where both histories carry them.
    bool other_loads = true;
    for (std::vector<double> base::CarSeries::*load : {&base::CarSeries::lift, &base::CarSeries::roll_moment, &base::CarSeries::pitch_moment})
      other_loads = other_loads && (f.*load).size() == f.xl.size() && (m.*load).size() == m.xl.size();
    if (other_loads) {
      c.lift = score_force(f.xl, f.lift, m.xl, m.lift, dt, fom.closing_speed, L, o);
      c.roll_moment = score_force(f.xl, f.roll_moment, m.xl, m.roll_moment, dt, fom.closing_speed, L, o);
      c.pitch_moment = score_force(f.xl, f.pitch_moment, m.xl, m.pitch_moment, dt, fom.closing_speed, L, o);
    }
    if (baseline) {
      const base::CarSeries& q = baseline->cars.at(i);
      score_loads(f, q, fom.closing_speed, dt, L, o, c.qs_drag, c.qs_side, c.qs_yaw_moment);
    }
    c.fom_peak_yaw_deg = max_abs(f.yaw) * kDeg;
    c.rom_peak_yaw_deg = max_abs(m.yaw) * kDeg;
    c.fom_peak_lateral = max_abs(f.lateral);
    c.rom_peak_lateral = max_abs(m.lateral);
    c.peak_yaw_error = c.fom_peak_yaw_deg > 0.0 ? (c.rom_peak_yaw_deg - c.fom_peak_yaw_deg) / c.fom_peak_yaw_deg : 0.0;
    c.peak_lateral_error = c.fom_peak_lateral > 0.0 ? (c.rom_peak_lateral - c.fom_peak_lateral) / c.fom_peak_lateral : 0.0;
    auto check = [&](const char* what, double value, double limit) {
      if (std::fabs(value) <= limit) return;
      std::snprintf(buf, sizeof buf, "%s %s: %.4g beyond %.4g", c.name.c_str(), what, value, limit);
      r.failures.emplace_back(buf);
    };
    check("drag RMS error", c.drag.rms, th.drag);
    check("side force RMS error", c.side.rms, th.side_force);
    check("yaw moment RMS error", c.yaw_moment.rms, th.yaw_moment);
    if (o.all_six_loads && other_loads) {
      check("lift RMS error", c.lift.rms, th.lift);
      check("roll moment RMS error", c.roll_moment.rms, th.roll_moment);
      check("pitch moment RMS error", c.pitch_moment.rms, th.pitch_moment);
    }
    // A full-order extreme at the window's edge is not a peak: its position is not held to the threshold.
    auto check_peak = [&](const char* what, const ForceScore& s) {
      if (!s.fom_peak_at_edge) check(what, s.peak_position, th.peak_position);
    };
    check_peak("drag peak position [X/L]", c.drag);
    check_peak("side force peak position [X/L]", c.side);
    check_peak("yaw moment peak position [X/L]", c.yaw_moment);
    check("peak yaw angle error", c.peak_yaw_error, th.peak_yaw);
    check("peak lateral displacement error", c.peak_lateral_error, th.peak_lateral);
    r.cars.push_back(c);
  }
  if (!fom.gap.empty() && !rom.gap.empty()) {
    r.min_gap_fom = *std::min_element(fom.gap.begin(), fom.gap.end());
    r.min_gap_rom = *std::min_element(rom.gap.begin(), rom.gap.end());
  }
  r.fom_wall_seconds = fom.wall_seconds;
  r.rom_wall_seconds = rom.wall_seconds;
  r.wall_ratio = rom.wall_seconds > 0.0 ? fom.wall_seconds / rom.wall_seconds : 0.0;
  return r;
}

CouplingEffect coupling_effect(const std::vector<double>& xl, const std::vector<double>& fom_coupled, const std::vector<double>& fom_uncoupled,
                               const std::vector<double>& rom_coupled, const std::vector<double>& rom_uncoupled, double dt,
                               const VerifyOptions& o) {
  const std::size_t n = std::min({xl.size(), fom_coupled.size(), fom_uncoupled.size(), rom_coupled.size(), rom_uncoupled.size()});
  std::vector<double> df(n), dr(n);
  for (std::size_t k = 0; k < n; ++k) {
    df[k] = fom_coupled[k] - fom_uncoupled[k];
    dr[k] = rom_coupled[k] - rom_uncoupled[k];
  }
  df = base::lowpass(df, dt, o.lowpass_hz);
  dr = base::lowpass(dr, dt, o.lowpass_hz);
  CouplingEffect e;
  double ff = 0.0, rr = 0.0, fr = 0.0;
  std::size_t m = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (xl[k] < o.window_min || xl[k] > o.window_max) continue;
    ff += df[k] * df[k];
    rr += dr[k] * dr[k];
    fr += df[k] * dr[k];
    ++m;
  }
  if (m == 0) throw base::InputError("verify", "X/L", "the runs do not cover the X/L window of the scores");
  e.fom_rms = std::sqrt(ff / static_cast<double>(m));
  e.rom_rms = std::sqrt(rr / static_cast<double>(m));
  e.size_ratio = e.fom_rms > 0.0 ? e.rom_rms / e.fom_rms : 0.0;
  e.correlation = ff > 0.0 && rr > 0.0 ? fr / std::sqrt(ff * rr) : 0.0;
  return e;
}

}  // namespace overtake::verify

namespace overtake::verify {

std::vector<FieldError> field_errors(const io::SnapshotReader& dataset, const base::Scenario& scenario, const rom::Model& model,
                                     const std::vector<rom_io::CarModes>& modes, const std::vector<double>& x_over_L) {
  const std::size_t cars = std::min(dataset.cars().size(), modes.size());
  if (cars == 0 || dataset.snapshots(0) == 0)
    throw base::InputError(dataset.path().string(), "snapshots", "the dataset has no snapshots to compare the rebuilt flow field with");
  // The snapshot nearest to each X/L, by car 1's features (car 2 relative to car 1).
  const Eigen::MatrixXd features = dataset.features(0);
  const std::vector<std::int64_t> steps = dataset.snapshot_steps(0);
  std::vector<std::pair<std::int64_t, std::size_t>> targets;  // (step, snapshot index)
  std::vector<double> target_xl;
  for (double xl : x_over_L) {
    std::size_t best = 0;
    for (std::size_t k = 0; k < steps.size(); ++k)
      if (std::fabs(features(steps[k] - 1, base::kXOverL) - xl) < std::fabs(features(steps[best] - 1, base::kXOverL) - xl)) best = k;
    targets.emplace_back(steps[best], best);
    target_xl.push_back(features(steps[best] - 1, base::kXOverL));
  }
  for (std::size_t c = 0; c < cars; ++c) {
    const io::SnapshotBox& box = dataset.cars()[c].box;
    if (modes[c].box_shape.size() < 2 || modes[c].box_shape[0] != box.shape[0] || modes[c].box_shape[1] != box.shape[1])
      throw base::InputError(dataset.path().string(), "snapshots/box", "car '" + dataset.cars()[c].name + "': the box is not the model's modes' box");
  }
  runtime::StudyOptions so;
  so.field_amplitudes = true;
  so.end_at_contact = false;
  runtime::RomStudy study(scenario, model, so);
  std::vector<FieldError> out;
  io::CarSnapshot snap;
  while (!study.finished()) {
    study.step();
    for (std::size_t t = 0; t < targets.size(); ++t) {
      if (targets[t].first != study.steps_done()) continue;
      for (std::size_t c = 0; c < cars; ++c) {
        const rom_io::CarModes& m = modes[c];
        const Eigen::VectorXd& a = study.rom_state(c).field_amplitudes;
        const Eigen::VectorXd rebuilt = m.field_mean + m.field_modes * a;
        dataset.read_snapshot(c, static_cast<std::int64_t>(targets[t].second), snap);
        const std::size_t n = snap.u.size();
        double err = 0.0, err_mean = 0.0, norm = 0.0;
        for (std::size_t k = 0; k < n; ++k) {
          const auto ku = static_cast<Eigen::Index>(k), kv = static_cast<Eigen::Index>(n + k);
          if (snap.mask[k] == 0 || (rebuilt(ku) == 0.0 && rebuilt(kv) == 0.0)) continue;  // inside a body
          const double u = snap.u[k], v = snap.v[k];
          err += (rebuilt(ku) - u) * (rebuilt(ku) - u) + (rebuilt(kv) - v) * (rebuilt(kv) - v);
          err_mean += (m.field_mean(ku) - u) * (m.field_mean(ku) - u) + (m.field_mean(kv) - v) * (m.field_mean(kv) - v);
          norm += u * u + v * v;
        }
        FieldError e;
        e.car = dataset.cars()[c].name;
        e.x_over_L = target_xl[t];
        e.step = static_cast<long>(targets[t].first);
        e.rom = norm > 0.0 ? std::sqrt(err / norm) : std::numeric_limits<double>::quiet_NaN();
        e.mean_only = norm > 0.0 ? std::sqrt(err_mean / norm) : std::numeric_limits<double>::quiet_NaN();
        out.push_back(e);
      }
    }
  }
  return out;
}

}  // namespace overtake::verify
