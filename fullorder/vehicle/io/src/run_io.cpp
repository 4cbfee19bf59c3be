#include "overtake/vehicle_io/run_io.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <numbers>
#include <optional>

#include "overtake/base/error.hpp"
#include "overtake/io/hdf5.hpp"
#include "overtake/io/plot.hpp"
#include "overtake/io/text_file.hpp"
#include "overtake/vehicle_io/spec_io.hpp"

namespace overtake::vehicle_io {
namespace {

const char* kWheel[4] = {"FL", "FR", "RL", "RR"};

std::vector<std::string> make_columns() {
  std::vector<std::string> c = {"t", "x", "y", "z", "vx", "vy", "vz", "u", "v", "w", "roll", "pitch", "yaw",
                                "roll_rate", "pitch_rate", "yaw_rate", "lateral_displacement",
                                "steering_wheel_angle", "drive_torque"};
  for (const char* q : {"Fz", "Fx", "Fy", "travel"})
    for (const char* w : kWheel) c.push_back(std::string(q) + "_" + w);
  for (const char* a : {"aero_Fx", "aero_Fy", "aero_Fz", "aero_Mx", "aero_My", "aero_Mz"}) c.push_back(a);
  return c;
}

std::vector<std::string> make_units() {
  std::vector<std::string> u = {"s", "m", "m", "m", "m/s", "m/s", "m/s", "m/s", "m/s", "m/s", "rad", "rad", "rad",
                                "rad/s", "rad/s", "rad/s", "m", "rad", "N m"};
  for (const char* q : {"N", "N", "N", "m"})
    for (int i = 0; i < 4; ++i) u.push_back(q);
  for (const char* a : {"N", "N", "N", "N m", "N m", "N m"}) u.push_back(a);
  return u;
}

void fill_row(const vehicle::VehicleOutputs& o, const base::AeroLoads& a, std::vector<double>& row) {
  row.clear();
  row.insert(row.end(), {o.time, o.position.x(), o.position.y(), o.position.z(), o.velocity.x(), o.velocity.y(),
                         o.velocity.z(), o.velocity_body.x(), o.velocity_body.y(), o.velocity_body.z(), o.roll, o.pitch,
                         o.yaw, o.roll_rate, o.pitch_rate, o.yaw_rate, o.lateral_displacement, o.steering_wheel_angle,
                         o.drive_torque});
  for (const auto& w : o.wheels) row.push_back(w.Fz);
  for (const auto& w : o.wheels) row.push_back(w.Fx);
  for (const auto& w : o.wheels) row.push_back(w.Fy);
  for (const auto& w : o.wheels) row.push_back(w.travel);
  for (int k = 0; k < 3; ++k) row.push_back(a.force(k));
  for (int k = 0; k < 3; ++k) row.push_back(a.moment(k));
}

}  // namespace

const std::vector<std::string>& time_series_columns() {
  static const std::vector<std::string> c = make_columns();
  return c;
}
const std::vector<std::string>& time_series_units() {
  static const std::vector<std::string> u = make_units();
  return u;
}

base::AeroLoads prescribed_loads(const std::vector<base::LoadOptions>& loads, double t) {
  base::AeroLoads out;
  for (const auto& l : loads) {
    double value = 0.0;
    const double tau = t - l.start;
    const bool within = l.duration <= 0.0 || tau < l.duration;
    switch (l.shape) {
      case base::LoadShape::constant:
      case base::LoadShape::step:
        value = (tau >= 0.0 && within) ? l.value : 0.0;
        break;
      case base::LoadShape::ramp:
        value = tau <= 0.0 ? 0.0 : (l.duration > 0.0 ? l.value * std::min(1.0, tau / l.duration) : l.value);
        break;
      case base::LoadShape::sine:
        value = tau >= 0.0 ? l.value * std::sin(2.0 * std::numbers::pi * l.frequency * tau) : 0.0;
        break;
    }
    const int k = static_cast<int>(l.component);
    if (k < 3)
      out.force(k) += value;
    else
      out.moment(k - 3) += value;
  }
  return out;
}

VehicleRunSummary run_vehicle_only(const base::Scenario& sc) {
  const auto& vo = sc.vehicle_only;
  const vehicle::VehicleSpec spec = load_vehicle_spec(vo.car.vehicle_file);
  const double dt = sc.time.step;
  vehicle::Vehicle car(spec, vehicle::vehicle_options(vo.car, vo.road, dt));
  const long steps = std::lround(sc.time.duration / dt);

  std::filesystem::create_directories(sc.output.directory);
  VehicleRunSummary sum;
  sum.hdf5 = sc.output.directory / "vehicle.h5";
  sum.csv = sc.output.directory / "vehicle.csv";
  sum.png = sc.output.directory / "vehicle.png";
  sum.equilibrium = car.equilibrium();

  auto file = io::h5::File::create(sum.hdf5, {"overtake.vehicle", 1, sc.effective_yaml});
  file.set_attribute("vehicle_file", vo.car.vehicle_file.string());
  file.set_attribute("tire_file", spec.tire_file.string());
  file.set_attribute("overall_steering_ratio", car.overall_steering_ratio());
  std::optional<io::h5::TimeSeries> series;
  series.emplace(file.create_time_series("time_series", time_series_columns(), time_series_units()));
  io::OutputFile csv_file(sum.csv);
  std::ostream& csv = csv_file.stream();
  for (std::size_t k = 0; k < time_series_columns().size(); ++k)
    csv << (k ? "," : "") << io::csv_header(time_series_columns()[k], time_series_units()[k]);
  csv << "\n";
  csv.precision(10);

  std::vector<double> row, t_plot, yaw, roll, lat;
  auto record = [&](const base::AeroLoads& loads) {
    const vehicle::VehicleOutputs o = car.outputs();
    fill_row(o, loads, row);
    series->append(row);
    for (std::size_t k = 0; k < row.size(); ++k) csv << (k ? "," : "") << row[k];
    csv << "\n";
    t_plot.push_back(o.time);
    yaw.push_back(o.yaw * 180.0 / std::numbers::pi);
    roll.push_back(o.roll * 180.0 / std::numbers::pi);
    lat.push_back(o.lateral_displacement);
    sum.max_abs_yaw = std::max(sum.max_abs_yaw, std::abs(o.yaw));
    sum.max_abs_roll = std::max(sum.max_abs_roll, std::abs(o.roll));
    sum.max_abs_lateral = std::max(sum.max_abs_lateral, std::abs(o.lateral_displacement));
    sum.final_yaw = o.yaw;
    sum.final_roll = o.roll;
    sum.final_pitch = o.pitch;
    sum.final_lateral = o.lateral_displacement;
  };

  const auto start = std::chrono::steady_clock::now();
  record(prescribed_loads(vo.loads, 0.0));
  for (long n = 0; n < steps; ++n) {
    const base::AeroLoads loads = prescribed_loads(vo.loads, car.time());
    car.set_aero_loads(loads);
    car.advance(dt);
    record(loads);
  }
  sum.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  sum.steps = steps;
  sum.stats = car.stats();

  series->flush();
  series.reset();
  {
  auto eq = file.create_group("equilibrium");
  eq.write("wheel_loads", std::span<const double>(sum.equilibrium.wheel_loads), "N");
  eq.write("travel", std::span<const double>(sum.equilibrium.travel), "m");
  eq.set_attribute("heave", sum.equilibrium.heave);
  eq.set_attribute("pitch", sum.equilibrium.pitch);
  eq.set_attribute("roll", sum.equilibrium.roll);
  eq.set_attribute("newton_iterations", static_cast<std::int64_t>(sum.equilibrium.iterations));
  auto st = file.create_group("integrator");
  st.set_attribute("method", sum.stats.method);
  st.set_attribute("step", sum.stats.step);
  st.set_attribute("exchanges", static_cast<std::int64_t>(sum.stats.exchanges));
  st.set_attribute("steps", static_cast<std::int64_t>(sum.stats.steps));
  st.set_attribute("rhs_evaluations", static_cast<std::int64_t>(sum.stats.rhs_evaluations));
  st.set_attribute("wall_seconds", sum.wall_seconds);
  }
  file.commit();
  csv_file.commit();

  if (sc.output.plots) {
    io::Figure fig;
    fig.title = sc.name + ": vehicle response";
    fig.add_panel("t [s]", "yaw [deg]").add_line("yaw angle", t_plot, yaw);
    fig.add_panel("t [s]", "roll [deg]").add_line("roll angle", t_plot, roll);
    fig.add_panel("t [s]", "y - y0 [m]").add_line("lateral displacement", t_plot, lat);
    io::write_png(fig, sum.png);
  } else {
    sum.png.clear();
  }
  return sum;
}

}  // namespace overtake::vehicle_io
