#include "overtake/coupled/coupled_run.hpp"

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <optional>

#include "checkpoint.hpp"
#include "overtake/base/calibration.hpp"
#include "overtake/base/conventions.hpp"
#include "overtake/base/error.hpp"
#include "overtake/base/interrupt.hpp"
#include "overtake/base/plot.hpp"
#include "overtake/base/relative_state.hpp"
#include "overtake/base/snapshots.hpp"
#include "overtake/base/wind.hpp"
#include "overtake/coupled/compare.hpp"
#include "overtake/cfd/flow_solver.hpp"
#include "overtake/cfd/grid_presets.hpp"
#include "overtake/cfd/outline.hpp"
#include "overtake/cfd/scenario_flow.hpp"
#include "overtake/vehicle/io/run_io.hpp"
#include "overtake/vehicle/io/spec_io.hpp"
#include "overtake/vehicle/vehicle.hpp"

namespace overtake::coupled {

namespace {


constexpr int kStations = 128;
constexpr int kMaxSubsteps = 16;
// The vehicles get the loads through base::load_ramp (the impulsive start-up; conventions.hpp).
constexpr double kStartupRamp = base::kLoadRampSeconds;  // [s]

// Stations equally spaced in arc length along the outline, counter-clockwise from the foremost point.
Eigen::MatrixXd stations_of(const cfd::Outline& o) {
  const std::vector<Eigen::Vector2d> st = o.stations(kStations);
  Eigen::MatrixXd out(kStations, 2);
  for (int n = 0; n < kStations; ++n) out.row(n) = st[static_cast<std::size_t>(n)].transpose();
  return out;
}

struct Car {
  const base::CarOptions* options = nullptr;
  std::unique_ptr<vehicle::Vehicle> model;  // absent when uncoupled or forced
  cfd::Outline outline;
  Eigen::MatrixXd stations;
  base::CarPlanarState planar;   // ground frame, as the flow sees the car
  base::CarPlanarState moved;    // ground frame, where the car is (equal but in one-way mode)
  base::AeroLoads loads;         // of the last flow step, body axes at the reference point
  double prev_vx = 0.0, prev_vy = 0.0, prev_r = 0.0;
  std::vector<double> state_row;
  // Plot series.
  std::vector<double> t, xl, drag, side, yaw_moment, yaw, lateral;
};

// Prescribed planar motion (one-way, uncoupled, forced): base::prescribed_motion, shared with the runtime.
base::CarPlanarState prescribed(const base::CarOptions& c, base::CouplingMode mode, double t) {
  base::CarPlanarState s;
  s.body = c.body;
  base::prescribed_motion(c, mode, t, s);
  return s;
}

base::CarPlanarState from_vehicle(const vehicle::VehicleOutputs& o, const base::BodyDimensions& body) {
  base::CarPlanarState s;
  s.body = body;
  s.x = o.position.x();
  s.y = o.position.y();
  s.yaw = o.yaw;
  s.vx = o.velocity.x();
  s.vy = o.velocity.y();
  s.yaw_rate = o.yaw_rate;
  return s;
}

// What the exchange carries from step to step for one car (checkpoint.hpp).
CarCheckpoint checkpoint_of(const Car& c) {
  CarCheckpoint cc;
  if (c.model) cc.vehicle = c.model->checkpoint();
  cc.loads = {c.loads.force.x(), c.loads.force.y(), c.loads.force.z(), c.loads.moment.x(), c.loads.moment.y(), c.loads.moment.z()};
  cc.previous_rates = {c.prev_vx, c.prev_vy, c.prev_r};
  cc.plots = {c.t, c.xl, c.drag, c.side, c.yaw_moment, c.yaw, c.lateral};
  return cc;
}

// The flow solver and the cars back at the checkpoint `ck` read from `file`.
void restore_run(const CoupledCheckpoint& ck, const std::filesystem::path& file, cfd::FlowSolver& flow, std::vector<Car>& cars) {
  try {
    flow.restore(ck.flow);
  } catch (const std::invalid_argument& e) {
    throw base::FileError(file.string(), e.what());
  }
  if (ck.cars.size() != cars.size())
    throw base::FileError(file.string(), "holds " + std::to_string(ck.cars.size()) + " cars, the scenario " + std::to_string(cars.size()));
  for (std::size_t i = 0; i < cars.size(); ++i) {
    Car& c = cars[i];
    const CarCheckpoint& cc = ck.cars[i];
    if (c.model) {
      try {
        c.model->restore(cc.vehicle);
      } catch (const std::invalid_argument& e) {
        throw base::FileError(file.string(), "car '" + c.options->name + "': " + e.what());
      }
    }
    c.loads.force = Eigen::Vector3d(cc.loads[0], cc.loads[1], cc.loads[2]);
    c.loads.moment = Eigen::Vector3d(cc.loads[3], cc.loads[4], cc.loads[5]);
    c.prev_vx = cc.previous_rates[0];
    c.prev_vy = cc.previous_rates[1];
    c.prev_r = cc.previous_rates[2];
    std::vector<double>* series[] = {&c.t, &c.xl, &c.drag, &c.side, &c.yaw_moment, &c.yaw, &c.lateral};
    if (cc.plots.size() != std::size(series)) throw base::FileError(file.string(), "car '" + c.options->name + "': plot series missing");
    for (std::size_t k = 0; k < cc.plots.size(); ++k) *series[k] = cc.plots[k];
  }
}

}  // namespace

CoupledSummary run_coupled(const base::Scenario& sc, const CoupledControl& control) {
  OVERTAKE_CHECK(sc.kind == base::ScenarioKind::overtaking, "run_coupled needs an overtaking scenario");
  const base::OvertakingOptions& ot = sc.overtaking;
  if (sc.cfd.dimension != 2) throw base::InputError(sc.source_file.string(), "cfd.dimension", "the 3D solver is not built yet (issue #4): use 2");
  if (ot.wind.temporal != base::WindTemporal::constant || ot.wind.zone || ot.wind.turbulence)
    throw base::InputError(sc.source_file.string(), "wind.profile",
                           "the full-order solver takes a constant, uniform crosswind so far (gusts, zones and turbulent wind: issue #5)");
  const double dt = sc.time.step;
  const long n_steps = std::lround(sc.time.duration / dt);
  const double L = ot.cars.front().body.length;
  const double frame_speed = cfd::overtaking_frame_speed(ot);
  const base::CrosswindField wind(ot.wind);

  // Flow solver in the grid frame: air at rest in the ground frame plus the crosswind.
  cfd::FlowOptions fo = cfd::scenario_flow_options(sc, control.threads);
  fo.freestream = wind.velocity(0.0, 0.0, 0.0) - Eigen::Vector2d(frame_speed, 0.0);
  cfd::FlowSolver flow(cfd::overtaking_grid(ot, sc.cfd.grid, sc.time.duration, frame_speed), fo);
  {
    double vmax = 0.0;
    for (const auto& c : ot.cars) vmax = std::max(vmax, std::hypot(c.speed - frame_speed, 0.0));
    const double h = cfd::overtaking_cell_size(sc.cfd.grid);
    // Courant number as the solver measures it, (|u|/dx + |v|/dy) dt, with 30 % of speed-up beside the cars.
    const double speeds = 1.3 * (std::fabs(fo.freestream.x()) + std::fabs(fo.freestream.y()) + vmax);
    const double courant = speeds * dt / h;
    if (courant > 0.9 * fo.max_courant)
      throw base::InputError(sc.source_file.string(), "time.step",
                             "a Courant number of about " + std::to_string(courant) + " on the '" + sc.cfd.grid +
                                 "' grid: use time.step <= " + std::to_string(0.9 * fo.max_courant * h / speeds));
  }

  std::vector<Car> cars(ot.cars.size());
  std::vector<base::TwoDToThreeD> factors;
  for (const auto& c : ot.cars) {
    // Prescribed motion (uncoupled, forced): the factors only scale what is recorded.
    const bool prescribed_motion = ot.coupling == base::CouplingMode::uncoupled || ot.coupling == base::CouplingMode::forced;
    factors.push_back(base::factors_for(c.body, base::calibration_key(sc.cfd.grid, sc.cfd.plan_view_relaxation_rate), !prescribed_motion));
    if (!factors.back().calibrated)
      std::fprintf(stderr, "overtake fom: warning: car '%s': %s (body.calibration_2d in %s): its loads are the raw 2D loads per metre of "
                   "height\n", c.name.c_str(), factors.back().source.c_str(), c.vehicle_file.c_str());
  }
  const bool simulate_vehicles = ot.coupling == base::CouplingMode::two_way || ot.coupling == base::CouplingMode::one_way;
  for (std::size_t i = 0; i < cars.size(); ++i) {
    Car& car = cars[i];
    car.options = &ot.cars[i];
    if (car.options->body.outline_file.empty())
      throw base::InputError(car.options->vehicle_file.string(), "body.outline", "the CFD needs the car's plan-view outline file");
    car.outline = cfd::Outline::load(car.options->body.outline_file);
    car.stations = stations_of(car.outline);
    if (simulate_vehicles) {
      const vehicle::VehicleSpec spec = vehicle::load_vehicle_spec(car.options->vehicle_file);
      car.model = std::make_unique<vehicle::Vehicle>(spec, vehicle::vehicle_options(*car.options, ot.road, dt));
      car.planar = from_vehicle(car.model->outputs(), car.options->body);
    } else {
      car.planar = prescribed(*car.options, ot.coupling, 0.0);
    }
    car.moved = car.planar;
    car.prev_vx = car.planar.vx;
    car.prev_vy = car.planar.vy;
    car.prev_r = car.planar.yaw_rate;
    cfd::BodyState b;
    b.position = Eigen::Vector2d(car.planar.x, car.planar.y);
    b.yaw = car.planar.yaw;
    b.velocity = Eigen::Vector2d(car.planar.vx - frame_speed, car.planar.vy);
    b.yaw_rate = car.planar.yaw_rate;
    flow.add_body(car.outline, b);
  }
  flow.initialize_uniform(fo.freestream);

  // The dataset.
  base::SnapshotRunInfo info;
  info.scenario = sc.name;
  info.coupling = base::to_string(ot.coupling);
  info.dimension = 2;
  info.grid = sc.cfd.grid;
  info.grid_description = flow.grid().describe();
  info.time_step = dt;
  info.snapshot_every_steps = sc.output.snapshot_every_steps;
  info.reference_length = L;
  info.density = sc.air.density;
  info.kinematic_viscosity = sc.air.kinematic_viscosity;
  info.configuration = sc.effective_yaml;
  // The dataset has one /calibration group: the cars share their factors in every campaign so far.
  for (const base::TwoDToThreeD& f : factors)
    if (f.drag_height != factors.front().drag_height || f.side_height != factors.front().side_height ||
        f.yaw_moment_height != factors.front().yaw_moment_height || f.yaw_moment_lever != factors.front().yaw_moment_lever ||
        f.roll_centre_height != factors.front().roll_centre_height)
      throw base::InputError(sc.source_file.string(), "cars", "the cars' 2D-to-3D factors differ; the dataset stores one set (use one calibration file)");
  info.drag_height = factors.front().drag_height;
  info.side_height = factors.front().side_height;
  info.yaw_moment_height = factors.front().yaw_moment_height;
  info.yaw_moment_lever = factors.front().yaw_moment_lever;
  info.roll_centre_height = factors.front().roll_centre_height;
  info.calibrated = factors.front().calibrated;
  info.calibration_source = factors.front().source;
  const double h = cfd::overtaking_cell_size(sc.cfd.grid);
  const double box_h = std::max(2.0 * h, 0.1);
  std::vector<base::SnapshotCarInfo> car_info;
  for (const Car& c : cars) {
    base::SnapshotCarInfo ci;
    ci.name = c.options->name;
    ci.body = c.options->body;
    // Car-fixed box: half a length ahead, one length behind, 1.5 widths either side.
    const double front = c.options->body.front_to_reference, rear = c.options->body.length - front;
    ci.box.origin = {-rear - c.options->body.length, -1.5 * c.options->body.width};
    ci.box.spacing = {box_h, box_h};
    ci.box.shape = {static_cast<std::int64_t>(std::ceil((front + rear + 1.5 * c.options->body.length) / box_h)),
                    static_cast<std::int64_t>(std::ceil(3.0 * c.options->body.width / box_h))};
    ci.stations = c.stations;
    car_info.push_back(ci);
  }
  const std::filesystem::path out = sc.output.directory;
  std::filesystem::create_directories(out);
  CoupledSummary summary;
  summary.dataset = out / (sc.name + ".h5");
  summary.cells = flow.grid().cells();
  // Checkpoints, and the dataset written as segments between them (checkpoint.hpp).
  const CheckpointFolder folder(base::checkpoint_folder_path(out, sc.name), sc.output.keep_checkpoints);
  std::optional<CoupledCheckpoint> resumed;
  if (control.resume) {
    if (const auto latest = folder.latest()) resumed = read_checkpoint(*latest, sc.effective_yaml, flow.grid().describe());
  }
  const long first_step = resumed ? resumed->step : 0;
  if (resumed) {
    folder.discard_after(first_step);
  } else {
    if (!folder.checkpoints().empty())
      std::fprintf(stderr, "overtake fom: a new run: removing the checkpoints of an earlier one in %s (--resume continues it)\n",
                   folder.directory().c_str());
    folder.remove();
  }
  SegmentedDataset writer(folder, info, car_info, first_step);
  if (resumed) writer.check_segments(first_step, resumed->snapshots);

  std::vector<base::CarStepRow> rows(cars.size());
  std::vector<base::CarSnapshot> snaps(cars.size());
  std::vector<base::CarPlanarState> planar(cars.size()), moved(cars.size());
  summary.min_clearance = std::numeric_limits<double>::infinity();

  const base::InterruptGuard interrupt;
  base::ProgressBar bar("fom " + sc.name, n_steps, control.progress);
  bar.set_resumed_from(first_step);  // the ETA from this process's rate, not from steps done before it
  const auto t0 = std::chrono::steady_clock::now();
  double courant = 0.0;
  int substeps = std::max(4, sc.time.min_flow_substeps);  // the impulsive start
  long total_substeps = 0;
  // Everything the loop carries from one step to the next, at the end of exchange step `step`.
  long last_checkpoint = first_step;
  auto save_checkpoint = [&](long step) {
    writer.close_segment();  // the rows up to `step` first: a checkpoint never refers to rows that are not there
    CoupledCheckpoint ck;
    ck.step = step;
    ck.configuration = sc.effective_yaml;
    ck.grid_description = flow.grid().describe();
    ck.substeps = substeps;
    ck.courant = courant;
    ck.total_substeps = total_substeps;
    ck.min_clearance = summary.min_clearance;
    ck.contact_time = summary.contact_time;
    ck.contact_cars = summary.contact_cars;
    ck.snapshots = step / sc.output.snapshot_every_steps;
    ck.flow = flow.checkpoint();
    for (const Car& c : cars) ck.cars.push_back(checkpoint_of(c));
    write_checkpoint(folder.checkpoint_path(step), ck);
    folder.prune();
    last_checkpoint = step;
  };
  if (resumed) {
    restore_run(*resumed, folder.checkpoint_path(first_step), flow, cars);
    substeps = resumed->substeps;
    courant = resumed->courant;
    total_substeps = resumed->total_substeps;
    summary.min_clearance = resumed->min_clearance;
    summary.contact_time = resumed->contact_time;
    summary.contact_cars = resumed->contact_cars;
    summary.steps = first_step;
    summary.resumed_from = first_step;
    resumed.reset();  // the flow arrays are copied into the solver
  }
  for (long n = first_step; n < n_steps; ++n) {
    if (interrupt.requested() || (control.stop_after_steps > 0 && n >= control.stop_after_steps)) {
      // Between two steps the state is consistent: a checkpoint here costs one periodic checkpoint.
      if (n > last_checkpoint) save_checkpoint(n);
      summary.interrupted = true;
      summary.message = "interrupted at t = " + std::to_string(flow.time()) + " s (step " + std::to_string(n) +
                        "); checkpoint written, `overtake fom --resume` continues the run";
      break;
    }
    const double t1 = (static_cast<double>(n) + 1.0) * dt;
    // 1-2. Vehicles under the loads of step n, then the bodies at their t^{n+1} poses.
    for (std::size_t i = 0; i < cars.size(); ++i) {
      Car& c = cars[i];
      if (c.model) {
        const double t0n = static_cast<double>(n) * dt;
        const double ramp = base::load_ramp(t0n);
        base::AeroLoads applied = c.loads;
        applied.force *= ramp;
        applied.moment *= ramp;
        c.model->set_aero_loads(applied);
        c.model->advance(dt);
      }
      // moved: where the car is (recorded); planar: where the flow sees it (differs in one-way mode,
      // whose bodies stay on their straight paths), as in the runtime's moved_ / seen_.
      c.moved = c.model ? from_vehicle(c.model->outputs(), c.options->body) : prescribed(*c.options, ot.coupling, t1);
      c.planar = ot.coupling == base::CouplingMode::one_way ? prescribed(*c.options, ot.coupling, t1) : c.moved;
      moved[i] = c.moved;
      cfd::BodyState b;
      b.position = Eigen::Vector2d(c.planar.x - frame_speed * t1, c.planar.y);
      b.yaw = c.planar.yaw;
      b.velocity = Eigen::Vector2d(c.planar.vx - frame_speed, c.planar.vy);
      b.yaw_rate = c.planar.yaw_rate;
      b.acceleration = Eigen::Vector2d((c.planar.vx - c.prev_vx) / dt, (c.planar.vy - c.prev_vy) / dt);
      b.yaw_acceleration = (c.planar.yaw_rate - c.prev_r) / dt;
      c.prev_vx = c.planar.vx;
      c.prev_vy = c.planar.vy;
      c.prev_r = c.planar.yaw_rate;
      flow.set_body_state(i, b);
      planar[i] = c.planar;
    }
    // 3. The flow, sub-cycled within the exchange step when its Courant number asks for it: the
    // number of sub-steps rises when the last flow step's Courant number exceeded 0.8 and falls
    // when one fewer would keep it below 0.7 (the bodies appear impulsively at t = 0, and the local speed beside
    // a car can reach twice the freestream). Deterministic: it depends on the solution only.
    try {
      if (n + 1 == control.diverge_in_step) throw cfd::DivergenceError("divergence forced in step " + std::to_string(n + 1) + " (testing)");
      flow.set_time_step(dt / substeps);
      for (int sub = 0; sub < substeps; ++sub) courant = flow.step().max_courant;
      if (courant > 0.8 && substeps < kMaxSubsteps) {
        substeps = std::min(kMaxSubsteps, static_cast<int>(std::ceil(substeps * courant / 0.6)));
      } else if (substeps > std::max(1, sc.time.min_flow_substeps) && courant * substeps / (substeps - 1) < 0.7) {
        --substeps;  // one sub-step fewer keeps the Courant number below 0.7
      }
      total_substeps += substeps;
    } catch (const cfd::DivergenceError& e) {
      summary.diverged = true;
      summary.message = e.what();
      break;
    }
    // Loads, features, rows.
    for (std::size_t i = 0; i < cars.size(); ++i) {
      Car& c = cars[i];
      const cfd::BodyLoads& l = flow.loads(i);
      const double cy = std::cos(c.planar.yaw), sy = std::sin(c.planar.yaw);
      const Eigen::Vector2d f_body(cy * l.force.x() + sy * l.force.y(), -sy * l.force.x() + cy * l.force.y());
      // 2D -> 3D (base/calibration.hpp): body axes, at the reference point (centre of the four
      // hubs); Fx > 0 forward (drag is -Fx), Fy > 0 to the left, Mz > 0 nose to the left.
      const base::TwoDToThreeD& h3 = factors[i];
      c.loads.force = Eigen::Vector3d(h3.drag_height * f_body.x(), h3.side_height * f_body.y(), 0.0);
      c.loads.moment = Eigen::Vector3d(-c.loads.force.y() * (h3.roll_centre_height - c.options->body.reference_height), 0.0,
                                       h3.yaw_moment_height * l.moment + h3.yaw_moment_lever * c.loads.force.y());
      const Eigen::Vector2d w = wind.velocity(c.planar.x, c.planar.y, t1);
      const base::CarFeatures f = base::car_features(planar, i, w, sc.air.density, L);
      base::CarStepRow& row = rows[i];
      for (int k = 0; k < 3; ++k) {
        row.loads[static_cast<std::size_t>(k)] = c.loads.force[k];
        row.loads[static_cast<std::size_t>(k + 3)] = c.loads.moment[k];
      }
      const base::AeroCoefficients co =
          base::to_coefficients(c.loads, std::max(f.dynamic_pressure, 1e-9), c.options->body.frontal_area, c.options->body.wheelbase);
      row.coefficients = {co.drag, co.side, co.lift, co.roll, co.pitch, co.yaw};
      row.features = base::to_feature_row(f);
      double roll = 0.0, pitch = 0.0, roll_rate = 0.0, pitch_rate = 0.0, z = c.options->body.reference_height;
      if (c.model) {
        const vehicle::VehicleOutputs o = c.model->outputs();
        roll = o.roll;
        pitch = o.pitch;
        roll_rate = o.roll_rate;
        pitch_rate = o.pitch_rate;
        z = o.position.z();
      }
      row.state = {c.moved.x, c.moved.y, c.moved.yaw, c.moved.vx, c.moved.vy, c.moved.yaw_rate, roll, pitch, roll_rate, pitch_rate, z};
      row.wind = {w.x(), w.y()};
      const double xl = base::x_over_L(planar.front(), planar.size() > 1 ? planar[1] : planar.front(), L);
      if (t1 < kStartupRamp) continue;  // plots start after the start-up
      c.t.push_back(t1);
      c.xl.push_back(xl);
      c.drag.push_back(-c.loads.force.x());
      c.side.push_back(c.loads.force.y());
      c.yaw_moment.push_back(c.loads.moment.z());
      c.yaw.push_back(c.moved.yaw * 180.0 / std::numbers::pi);
      c.lateral.push_back(c.moved.y - c.options->y);
    }
    if (moved.size() >= 2) summary.min_clearance = std::min(summary.min_clearance, base::lateral_gap(moved[0], moved[1]));
    // Contact: the first step at which two cars' footprints overlap, said once on stderr; with
    // time.end_at_contact the run ends with this step.
    bool contact_now = false;
    for (std::size_t i = 0; i < moved.size() && std::isnan(summary.contact_time); ++i)
      for (std::size_t j = i + 1; j < moved.size(); ++j)
        if (base::footprints_overlap(moved[i], moved[j])) {
          summary.contact_time = t1;
          summary.contact_cars = cars[i].options->name + " and " + cars[j].options->name;
          contact_now = true;
          std::fprintf(stderr, "\n%s: cars %s touch at t = %.3f s (X/L = %.2f); %s\n", sc.name.c_str(), summary.contact_cars.c_str(), t1,
                       base::x_over_L(moved[i], moved[j], L),
                       sc.time.end_at_contact ? "the run ends here (time.end_at_contact)"
                                              : "the solver has no contact model: from here on the bodies overlap and the flow is not aerodynamics");
          break;
        }
    writer.append_step(t1, rows);
    // Snapshots on the car-fixed boxes.
    if ((n + 1) % sc.output.snapshot_every_steps == 0) {
      for (std::size_t i = 0; i < cars.size(); ++i) {
        const Car& c = cars[i];
        const base::SnapshotBox& box = car_info[i].box;
        base::CarSnapshot& s = snaps[i];
        const auto nx = static_cast<std::size_t>(box.shape[0]), ny = static_cast<std::size_t>(box.shape[1]);
        s.mask.resize(nx * ny);
        s.u.resize(nx * ny);
        s.v.resize(nx * ny);
        s.p.resize(nx * ny);
        s.surface_pressure.resize(kStations);
        const double cy = std::cos(c.planar.yaw), sy = std::sin(c.planar.yaw);
        const Eigen::Vector2d origin(c.planar.x - frame_speed * t1, c.planar.y);
        const Eigen::Vector2d car_velocity(c.planar.vx - frame_speed, c.planar.vy);
        for (std::size_t j = 0; j < ny; ++j)
          for (std::size_t k = 0; k < nx; ++k) {
            const Eigen::Vector2d local(box.origin[0] + (static_cast<double>(k) + 0.5) * box.spacing[0],
                                        box.origin[1] + (static_cast<double>(j) + 0.5) * box.spacing[1]);
            const Eigen::Vector2d x = origin + Eigen::Vector2d(cy * local.x() - sy * local.y(), sy * local.x() + cy * local.y());
            const std::size_t idx = j * nx + k;
            const bool solid = flow.inside_body(x);
            const Eigen::Vector2d rel = flow.velocity_at(x) - car_velocity;
            s.mask[idx] = solid ? 0 : 1;
            s.u[idx] = solid ? 0.0f : static_cast<float>(cy * rel.x() + sy * rel.y());
            s.v[idx] = solid ? 0.0f : static_cast<float>(-sy * rel.x() + cy * rel.y());
            s.p[idx] = solid ? 0.0f : static_cast<float>(flow.pressure_at(x));
          }
        for (int m = 0; m < kStations; ++m) {
          // Sample 1.5 cells outside the outline along the local normal.
          const Eigen::Vector2d p0(c.stations(m, 0), c.stations(m, 1));
          const Eigen::Vector2d p1(c.stations((m + 1) % kStations, 0), c.stations((m + 1) % kStations, 1));
          const Eigen::Vector2d tangent = (p1 - p0).normalized();
          const Eigen::Vector2d normal(tangent.y(), -tangent.x());  // outward for a counter-clockwise outline
          const Eigen::Vector2d local = p0 + 1.5 * h * normal;
          const Eigen::Vector2d x = origin + Eigen::Vector2d(cy * local.x() - sy * local.y(), sy * local.x() + cy * local.y());
          s.surface_pressure[static_cast<std::size_t>(m)] = static_cast<float>(flow.pressure_at(x));
        }
      }
      writer.append_snapshot(n + 1, t1, snaps);
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double xl_now = planar.size() > 1 ? base::x_over_L(planar[0], planar[1], L) : 0.0;
    bar.update(n + 1, {{"t", t1, "s"}, {"X/L", xl_now, ""}, {"Co", courant, ""}, {"sub", static_cast<double>(substeps), ""},
                       {"RTF", elapsed > 0 ? t1 / elapsed : 0.0, ""}});
    summary.steps = n + 1;
    if (contact_now && sc.time.end_at_contact) {
      summary.ended_at_contact = true;
      break;
    }
    if ((n + 1) % sc.output.checkpoint_every_steps == 0 && n + 1 < n_steps) save_checkpoint(n + 1);
  }
  bar.finish();
  summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  summary.mean_substeps = summary.steps > 0 ? static_cast<double>(total_substeps) / static_cast<double>(summary.steps) : 0.0;
  summary.realtime_factor = summary.wall_seconds > 0 ? static_cast<double>(summary.steps) * dt / summary.wall_seconds : 0.0;
  // The dataset: the segments concatenated. A complete run needs its checkpoints no more; a
  // diverged or interrupted one keeps them (the last good checkpoint and the segments up to it).
  writer.finish(summary.dataset, summary.diverged ? "diverged" : summary.interrupted ? "interrupted" : "complete", summary.wall_seconds);
  if (!summary.diverged && !summary.interrupted) folder.remove();

  if (sc.output.plots && !cars.front().t.empty()) {
    std::vector<CarSeries> own;
    for (const Car& c : cars) own.push_back({c.options->name, c.t, c.xl, c.drag, c.side, c.yaw_moment, c.yaw, c.lateral});
    write_run_plots(sc.name, base::to_string(ot.coupling), sc.cfd.grid, own, control.compare, out);
  }
  return summary;
}

}  // namespace overtake::coupled
