#include "overtake/coupled/compare.hpp"

#include "overtake/io/car_series_io.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "overtake/base/conventions.hpp"
#include "overtake/base/error.hpp"
#include "overtake/io/plot.hpp"
#include "overtake/base/signal.hpp"
#include "overtake/io/snapshots.hpp"

namespace overtake::coupled {

void write_run_plots(const std::string& name, const std::string& coupling, const std::string& grid, const std::vector<base::CarSeries>& own,
                     const std::filesystem::path& compare, const std::filesystem::path& out, const std::vector<std::string>& labels) {
  io::Figure forces;
  // The series start after the start-up load ramp (io::plot_series, the run's own plot series).
  const std::string from = ", from t = " + std::to_string(base::kLoadRampSeconds).substr(0, 3) + " s (after the start-up load ramp)";
  forces.title = name + ": aerodynamic loads (" + coupling + ", " + grid + " grid" + from + ")";
  io::Panel& pd = forces.add_panel("X/L [-]", "drag [N]");
  io::Panel& ps = forces.add_panel("X/L [-]", "side force Fy [N]");
  io::Panel& pm = forces.add_panel("X/L [-]", "yaw moment Mz [N m]");
  io::Figure motion;
  motion.title = name + ": motion" + from;
  io::Panel& py = motion.add_panel("t [s]", "yaw angle [deg]");
  io::Panel& pl = motion.add_panel("t [s]", "lateral displacement [m]");
  auto add = [&](const base::CarSeries& c, const std::string& label, bool dashed) {
    pd.add_line(label, c.xl, c.drag, dashed);
    ps.add_line(label, c.xl, c.side, dashed);
    pm.add_line(label, c.xl, c.yaw_moment, dashed);
    py.add_line(label, c.t, c.yaw, dashed);
    pl.add_line(label, c.t, c.lateral, dashed);
  };
  for (std::size_t i = 0; i < own.size(); ++i) add(own[i], i < labels.size() ? labels[i] : own[i].car, false);
  if (!compare.empty()) {
    // The other run's coupling, fidelity and grid: an overlay may be another grid or the plan view.
    const io::SnapshotRunInfo other = io::SnapshotReader(compare).run();
    const std::string what = other.coupling + ", " + (other.fidelity == "3d" ? "3D " : "2D plan view, ") + other.grid + " grid";
    for (const base::CarSeries& c : io::plot_series(compare)) add(c, c.car + " (" + what + ", " + compare.filename().string() + ")", true);
  }
  io::write_png(forces, out / "forces_vs_XL.png");
  io::write_png(motion, out / "motion.png");
}

std::vector<CarDifference> compare_runs(const std::filesystem::path& a, const std::filesystem::path& b, const CompareOptions& o) {
  const std::vector<base::CarSeries> sa = io::read_car_series(a), sb = io::read_car_series(b);
  const io::SnapshotReader ra(a), rb(b);
  const double dta = ra.run().time_step, dtb = rb.run().time_step;
  std::vector<CarDifference> out;
  for (const base::CarSeries& ca : sa) {
    const auto it = std::find_if(sb.begin(), sb.end(), [&](const base::CarSeries& c) { return c.car == ca.car; });
    if (it == sb.end()) throw base::InputError(b.string(), "/cars", "has no car '" + ca.car + "' to compare with " + a.string());
    if (ca.xl.size() < 3 || it->xl.size() < 3) throw base::InputError(b.string(), "/time", "too few steps to compare");
    CarDifference d;
    d.car = ca.car;
    const std::array<const std::vector<double>*, 6> va = {&ca.drag, &ca.side, &ca.lift, &ca.roll_moment, &ca.pitch_moment, &ca.yaw_moment};
    const std::array<const std::vector<double>*, 6> vb = {&it->drag, &it->side, &it->lift, &it->roll_moment, &it->pitch_moment, &it->yaw_moment};
    for (std::size_t c = 0; c < va.size(); ++c) {
      const std::vector<double> fa = base::lowpass(*va[c], dta, o.lowpass_hz), fb = base::lowpass(*vb[c], dtb, o.lowpass_hz);
      double lo = 1e300, hi = -1e300, sq = 0.0;
      std::size_t n = 0;
      for (std::size_t k = 0; k < fa.size(); ++k) {
        if (ca.xl[k] < o.window_min || ca.xl[k] > o.window_max) continue;
        if (ca.xl[k] < it->xl.front() || ca.xl[k] > it->xl.back()) continue;  // outside the other run
        const double other = base::interpolate(it->xl, fb, ca.xl[k]);
        lo = std::min(lo, fa[k]);
        hi = std::max(hi, fa[k]);
        sq += (other - fa[k]) * (other - fa[k]);
        ++n;
      }
      if (n < 3) throw base::InputError(a.string(), "X/L", "the two runs share fewer than three steps in the X/L window");
      d.p2p[c] = hi - lo;
      d.rms[c] = std::sqrt(sq / static_cast<double>(n)) / std::max(hi - lo, 1e-12);
    }
    out.push_back(d);
  }
  return out;
}

std::vector<std::string> grid_sensitive_loads(const std::vector<CarDifference>& differences, const std::vector<std::size_t>& loads, double fraction) {
  std::vector<std::string> out;
  for (const CarDifference& d : differences)
    for (std::size_t c : loads)
      if (d.rms.at(c) > fraction) out.push_back(d.car + ": " + kCompareLoads.at(c));
  return out;
}

}  // namespace overtake::coupled
