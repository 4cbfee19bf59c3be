#include "overtake/coupled/single_body.hpp"
#include "overtake/coupled/scenario_flow.hpp"

#include <csignal>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <optional>

#include "overtake/io/checkpoint_folder.hpp"
#include "overtake/base/error.hpp"
#include "overtake/io/interrupt.hpp"
#include "overtake/io/hdf5.hpp"
#include "overtake/io/plot.hpp"
#include "overtake/coupled/checkpoint_file.hpp"
#include "overtake/cfd/flow_solver.hpp"
#include "overtake/coupled/grid_presets.hpp"
#include "overtake/cfd/surface.hpp"

namespace overtake::coupled {

namespace {


// Every frame's fields; 3D frames add w, the last.
const char* const kFieldNames[] = {"u", "v", "p", "solid", "k", "epsilon", "nu_t", "w"};
const char* const kFieldUnits[] = {"m/s", "m/s", "Pa", "1", "m^2/s^2", "m^2/s^3", "m^2/s", "m/s"};
std::size_t field_count(const cfd::Grid& g) { return g.nz() > 1 ? 8 : 7; }

struct Series {
  std::vector<double> t, cd, cl, cz;  // cz: 3D only
};

// Surface-pressure stations (output.surface_pressure_every_steps), fixed by the geometry: 2D,
// kStations points along the outline; 3D, along the section of the surface with the plane y = 0
// of its own axes (a car's symmetry line). Both counter-clockwise in the section's coordinates
// ((x, y) or (x, z)) from the foremost point, with the outward normal from the neighbours.
// Each is sampled `offset` outside the surface along its normal (the diffuse interface's band is
// about a cell wide), at the body's current pose, and stored as C_p = (p - p_ref) / q with p_ref
// = 0, the outflow's pressure, and q the relative stream's.
constexpr std::size_t kStations = 128;

struct Stations {
  std::string section;  // what the two coordinates are
  std::vector<Eigen::Vector2d> points, normals;
};

Stations make_stations(const cfd::Outline& o, std::string section) {
  Stations st{std::move(section), o.stations(kStations), {}};
  const std::size_t n = st.points.size();
  for (std::size_t m = 0; m < n; ++m) {
    const Eigen::Vector2d t = (st.points[(m + 1) % n] - st.points[(m + n - 1) % n]).normalized();
    st.normals.emplace_back(t.y(), -t.x());  // outward for a counter-clockwise loop
  }
  return st;
}

// The 3D stations' section coordinates (x, z) are the body's (x, 0, z).
void sample_cp(const cfd::FlowSolver& s, const Stations& st, bool three_d, double offset, double q, std::vector<double>& out) {
  const cfd::BodyState& pose = s.body_state(0);
  if (three_d) {
    const Eigen::Matrix3d turn = cfd::body_rotation(pose);
    const Eigen::Vector3d origin(pose.position.x(), pose.position.y(), pose.heave);
    for (std::size_t m = 0; m < st.points.size(); ++m) {
      const Eigen::Vector2d b = st.points[m] + offset * st.normals[m];
      out.push_back(s.pressure_at(Eigen::Vector3d(origin + turn * Eigen::Vector3d(b.x(), 0.0, b.y()))) / q);
    }
  } else {
    const double c = std::cos(pose.yaw), sn = std::sin(pose.yaw);
    for (std::size_t m = 0; m < st.points.size(); ++m) {
      const Eigen::Vector2d b = st.points[m] + offset * st.normals[m];
      out.push_back(s.pressure_at(Eigen::Vector2d(pose.position + Eigen::Vector2d(c * b.x() - sn * b.y(), sn * b.x() + c * b.y()))) / q);
    }
  }
}

// Lift zero up-crossing times (linear interpolation) over the second half.
std::vector<double> up_crossings(const Series& s) {
  std::vector<double> out;
  const std::size_t start = s.t.size() / 2;
  double mean = 0.0;
  for (std::size_t k = start; k < s.t.size(); ++k) mean += s.cl[k];
  mean /= static_cast<double>(std::max<std::size_t>(1, s.t.size() - start));
  for (std::size_t k = start + 1; k < s.t.size(); ++k) {
    const double a = s.cl[k - 1] - mean, b = s.cl[k] - mean;
    if (a < 0.0 && b >= 0.0) out.push_back(s.t[k - 1] + (s.t[k] - s.t[k - 1]) * (-a) / (b - a));
  }
  return out;
}

void summarize(const Series& s, double L, double U, SingleBodySummary& out) {
  const std::size_t start = s.t.size() / 2;
  const std::size_t n = s.t.size() - start;
  if (n < 2) return;
  double cd = 0.0, cl = 0.0;
  for (std::size_t k = start; k < s.t.size(); ++k) {
    cd += s.cd[k];
    cl += s.cl[k];
  }
  cd /= static_cast<double>(n);
  cl /= static_cast<double>(n);
  double var = 0.0;
  for (std::size_t k = start; k < s.t.size(); ++k) var += (s.cl[k] - cl) * (s.cl[k] - cl);
  out.mean_drag = cd;
  out.mean_lift = cl;
  out.rms_lift = std::sqrt(var / static_cast<double>(n));
  const std::vector<double> up = up_crossings(s);
  const double dt = s.t[1] - s.t[0];
  // High-pass of the drag: subtract a centred moving average. With shedding, over half a
  // shedding period (the 2f drag oscillation and below pass into the average, so what is left is
  // above twice the shedding frequency); without, over the time the body takes to travel one
  // reference length (slow transients out, the cell-crossing frequency U/h kept).
  double window = 0.0;
  if (up.size() >= 3 && out.rms_lift > 1e-3) {
    const double f = static_cast<double>(up.size() - 1) / (up.back() - up.front());
    out.strouhal = f * L / U;
    window = 0.5 / f;
  } else if (U > 0.0) {
    window = L / U;
  }
  if (window <= 0.0) return;
  const auto half = static_cast<std::size_t>(std::max(1.0, std::round(0.5 * window / dt)));
  double hp = 0.0;
  std::size_t count = 0;
  for (std::size_t k = start + half; k + half < s.t.size(); ++k) {
    double avg = 0.0;
    for (std::size_t m = k - half; m <= k + half; ++m) avg += s.cd[m];
    avg /= static_cast<double>(2 * half + 1);
    hp += (s.cd[k] - avg) * (s.cd[k] - avg);
    ++count;
  }
  if (count > 0 && cd != 0.0) {
    out.drag_highpass_rms = std::sqrt(hp / static_cast<double>(count)) / std::fabs(cd);
    out.highpass_window = static_cast<double>(2 * half + 1) * dt;
  }
}

void write_xdmf(const std::filesystem::path& path, const std::string& h5_name, const cfd::Grid& g,
                const std::vector<std::pair<std::string, double>>& frames) {
  const auto tmp = std::filesystem::path(path.string() + ".tmp");
  {
    std::ofstream x(tmp);
    x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n<Grid Name=\"flow\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto& [name, t] : frames) {
      x << "<Grid Name=\"" << name << "\" GridType=\"Uniform\">\n<Time Value=\"" << t << "\"/>\n";
      x << "<Topology TopologyType=\"3DRectMesh\" Dimensions=\"" << g.nz() + 1 << " " << g.ny() + 1 << " " << g.nx() + 1 << "\"/>\n";
      x << "<Geometry GeometryType=\"VXVYVZ\">\n";
      x << "<DataItem Dimensions=\"" << g.nx() + 1 << "\" Format=\"HDF\">" << h5_name << ":/grid/x</DataItem>\n";
      x << "<DataItem Dimensions=\"" << g.ny() + 1 << "\" Format=\"HDF\">" << h5_name << ":/grid/y</DataItem>\n";
      x << "<DataItem Dimensions=\"" << g.nz() + 1 << "\" Format=\"HDF\">" << h5_name << ":/grid/z</DataItem>\n</Geometry>\n";
      for (std::size_t a = 0; a < field_count(g); ++a) {
        const char* f = kFieldNames[a];
        x << "<Attribute Name=\"" << f << "\" Center=\"Cell\"><DataItem Dimensions=\"" << g.nz() << " " << g.ny() << " " << g.nx()
          << "\" Format=\"HDF\">" << h5_name << ":/fields/" << name << "/" << f << "</DataItem></Attribute>\n";
      }
      x << "</Grid>\n";
    }
    x << "</Grid>\n</Domain>\n</Xdmf>\n";
  }
  std::filesystem::rename(tmp, path);
}

// The pose of an oscillating body at time t: sway, heave, roll, pitch and yaw about yaw_deg, all
// as sin(2 pi f t), with their velocities and accelerations.
cfd::BodyState oscillation_pose(const base::SingleBodyOptions& b, double t) {
  const double w = 2.0 * std::numbers::pi * b.oscillation_frequency, sn = std::sin(w * t), cs = std::cos(w * t);
  cfd::BodyState p;
  p.position = Eigen::Vector2d(0.0, b.oscillation_amplitude * sn);
  p.velocity = Eigen::Vector2d(0.0, b.oscillation_amplitude * w * cs);
  p.acceleration = Eigen::Vector2d(0.0, -b.oscillation_amplitude * w * w * sn);
  p.yaw = b.yaw_rad;
  const Eigen::Vector3d turn(b.roll_amplitude_rad, b.pitch_amplitude_rad, b.yaw_amplitude_rad);
  if (turn != Eigen::Vector3d::Zero() || b.heave_amplitude != 0.0) {
    p.heave = b.heave_amplitude * sn;
    p.heave_rate = b.heave_amplitude * w * cs;
    p.heave_acceleration = -b.heave_amplitude * w * w * sn;
    p.roll = turn.x() * sn;
    p.pitch = turn.y() * sn;
    p.yaw = b.yaw_rad + turn.z() * sn;
    cfd::set_euler_rates(p, w * cs * turn, -w * w * sn * turn);
  }
  return p;
}

constexpr const char* kCheckpointSchema = "overtake.single_body_checkpoint";
constexpr const char* kFrameSchema = "overtake.cfd.field_frame";

// What a single-body run carries past step `step`: the solver's history (the body state is in
// it) and the force rows so far.
struct SingleBodyCheckpoint {
  long step = 0;
  cfd::FlowCheckpoint flow;
  std::vector<double> rows;   // row-major, one row of the forces table per step
  std::vector<double> cp_rows;  // row-major, t and C_p at the stations per surface-pressure sample
  double wall_seconds = 0.0;  // of the run up to here
};

// A row-major table (`width` values per row) as a [rows, width] dataset, and back, checking its shape.
void write_rows(io::h5::File& f, const std::string& name, const std::vector<double>& rows, std::size_t width) {
  const auto w = static_cast<Eigen::Index>(width);
  f.write(name, Eigen::MatrixXd(Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
                    rows.data(), static_cast<Eigen::Index>(rows.size()) / w, w)));
}

std::vector<double> read_rows(const io::h5::File& f, const std::filesystem::path& path, const std::string& name, long rows, std::size_t width) {
  const Eigen::MatrixXd m = f.read_matrix(name);
  if (static_cast<long>(m.rows()) != rows || static_cast<std::size_t>(m.cols()) != width)
    throw base::FileError(path.string(), name + ": expected " + std::to_string(rows) + " rows of " + std::to_string(width) +
                                             " columns, found " + std::to_string(m.rows()) + " x " + std::to_string(m.cols()));
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rm = m;
  return std::vector<double>(rm.data(), rm.data() + rm.size());
}

void write_single_body_checkpoint(const std::filesystem::path& path, const SingleBodyCheckpoint& c, const std::string& configuration,
                                  const std::string& grid_description, const std::vector<std::string>& columns) {
  io::h5::File f = io::h5::File::create(path, {kCheckpointSchema, 1, configuration});
  f.set_attribute("configuration_fingerprint", io::configuration_fingerprint(configuration));
  f.set_attribute("grid_description", grid_description);
  f.set_attribute("step", static_cast<std::int64_t>(c.step));
  f.set_attribute("wall_seconds", c.wall_seconds);
  write_rows(f, "forces", c.rows, columns.size());
  f.set_attribute("columns", columns, "forces");
  if (!c.cp_rows.empty()) write_rows(f, "surface_pressure", c.cp_rows, kStations + 1);
  write_flow_checkpoint(f, "flow", c.flow);
  f.commit();
}

SingleBodyCheckpoint read_single_body_checkpoint(const std::filesystem::path& path, const std::string& configuration,
                                                 const std::string& grid_description, std::size_t n_columns, long cp_every) {
  const io::h5::File f = io::h5::File::open(path, kCheckpointSchema, 1);
  io::check_same_configuration(path, f.read_string("configuration"), configuration);
  const std::string grid = f.attribute_string("grid_description");
  if (grid != grid_description)
    throw base::FileError(path.string(), "was written on another grid: '" + grid + "' there, '" + grid_description +
                                             "' here (same configuration: was the grid generator changed?)");
  SingleBodyCheckpoint c;
  c.step = static_cast<long>(f.attribute_int("step"));
  c.wall_seconds = f.attribute_double("wall_seconds");
  c.rows = read_rows(f, path, "forces", c.step, n_columns);
  if (cp_every > 0 && c.step >= cp_every) c.cp_rows = read_rows(f, path, "surface_pressure", c.step / cp_every, kStations + 1);
  c.flow = read_flow_checkpoint(f.group("flow"));
  return c;
}

// One field frame: cell-centred u, v, p, solid fraction, k, epsilon, nu_t at the solver's time.
void write_field_frame(const std::filesystem::path& path, const cfd::FlowSolver& s, const std::string& configuration) {
  std::vector<double> uc, vc, pc, solid, kc, ec, nc, wc;
  s.cell_fields(uc, vc, pc, solid);
  s.turbulence_fields(kc, ec, nc);
  s.cell_w(wc);
  io::h5::File f = io::h5::File::create(path, {kFrameSchema, 1, configuration});
  f.set_attribute("time", s.time());
  const std::vector<double>* data[] = {&uc, &vc, &pc, &solid, &kc, &ec, &nc, &wc};
  for (std::size_t i = 0; i < field_count(s.grid()); ++i) f.write(kFieldNames[i], std::span<const double>(*data[i]), kFieldUnits[i]);
  f.commit();
}

// fields.h5 from the frames in the checkpoint folder (schema overtake.cfd.fields: the grid's face
// coordinates and one group per frame, named by its step); returns (frame name, time).
std::vector<std::pair<std::string, double>> gather_field_frames(const std::filesystem::path& path, const io::CheckpointFolder& folder,
                                                                const cfd::Grid& grid, const std::string& configuration) {
  io::h5::File fields = io::h5::File::create(path, {"overtake.cfd.fields", 1, configuration});
  {
    io::h5::Group g = fields.create_group("grid");
    g.write("x", std::span<const double>(grid.x.faces()), "m");
    g.write("y", std::span<const double>(grid.y.faces()), "m");
    const std::vector<double> z = grid.nz() > 1 ? grid.z.faces() : std::vector<double>{-0.5, 0.5};
    g.write("z", std::span<const double>(z), "m");
  }
  std::vector<std::pair<std::string, double>> frames;
  {
    io::h5::Group all = fields.create_group("fields");
    for (const auto& [step, frame_path] : folder.frames()) {
      const io::h5::File frame = io::h5::File::open(frame_path, kFrameSchema, 1);
      char name[32];
      std::snprintf(name, sizeof name, "%08ld", step);
      io::h5::Group fg = all.create_group(name);
      const double t = frame.attribute_double("time");
      fg.set_attribute("time", t);
      for (std::size_t i = 0; i < field_count(grid); ++i)
        fg.write(kFieldNames[i], std::span<const double>(frame.read_doubles(kFieldNames[i])), kFieldUnits[i]);
      frames.emplace_back(name, t);
    }
  }
  fields.commit();
  return frames;
}

}  // namespace

SingleBodySummary run_single_body(const base::Scenario& sc, const SingleBodyControl& control) {
  OVERTAKE_CHECK(sc.kind == base::ScenarioKind::single_body, "run_single_body needs a single_body scenario");
  const base::SingleBodyOptions& b = sc.single_body;
  // 2D: an outline in a plan-view grid. 3D: a closed surface (STL) in a 3D grid, with a ground
  // at rest at z = 0 when cfd.ground is wall; loads in N and N m instead of per metre of depth.
  const bool three_d = sc.cfd.dimension == 3;
  const bool ground = three_d && sc.cfd.ground != base::Ground::none;
  if (!three_d && sc.cfd.ground != base::Ground::none)
    throw base::InputError(sc.source_file.string(), "cfd.ground", "a ground needs a 3D run (cfd.dimension: 3)");
  const bool oscillates = b.motion == base::BodyMotion::oscillation;
  if (!three_d && oscillates)
    for (const auto& [key, value] : {std::pair{"motion.heave_amplitude", b.heave_amplitude}, std::pair{"motion.roll_amplitude_deg", b.roll_amplitude_rad},
                                     std::pair{"motion.pitch_amplitude_deg", b.pitch_amplitude_rad}})
      if (value != 0.0) throw base::InputError(sc.source_file.string(), key, "heave, roll and pitch need a 3D run (cfd.dimension: 3)");
  SingleBodySummary summary;
  std::optional<cfd::Outline> outline;
  std::optional<cfd::Surface> surface;
  std::optional<cfd::Grid> grid;
  if (three_d) {
    if (b.geometry_file.extension() != ".stl")
      throw base::InputError(sc.source_file.string(), "single_body.geometry", "a 3D run takes a closed surface (an .stl file), not " + b.geometry_file.string());
    surface = cfd::Surface::load_stl(b.geometry_file);
    double reach = 0.0, z_lo = surface->lower().z(), z_hi = surface->upper().z();
    for (double x : {surface->lower().x(), surface->upper().x()})
      for (double y : {surface->lower().y(), surface->upper().y()}) reach = std::max(reach, std::hypot(x, y));
    if (oscillates && (b.heave_amplitude != 0.0 || b.roll_amplitude_rad != 0.0 || b.pitch_amplitude_rad != 0.0)) {
      // Where the vertices go over one period (64 phases) of the heave, roll and pitch.
      z_lo = 1e300;
      z_hi = -1e300;
      for (int k = 0; k < 64; ++k) {
        const cfd::BodyState pose = oscillation_pose(b, static_cast<double>(k) / (64.0 * b.oscillation_frequency));
        const Eigen::Matrix3d turn = cfd::body_rotation(pose);
        for (const auto& t : surface->triangle_list())
          for (const Eigen::Vector3d& p : t) {
            const Eigen::Vector3d q = turn * p;
            z_lo = std::min(z_lo, q.z() + pose.heave);
            z_hi = std::max(z_hi, q.z() + pose.heave);
            reach = std::max(reach, std::hypot(q.x(), q.y()));
          }
      }
    }
    if (ground && z_lo < 0.0)
      throw base::InputError(b.geometry_file.string(), "", "the surface reaches below the ground (z = " + std::to_string(z_lo) + " m" +
                                                               (z_lo < surface->lower().z() ? " in its motion)" : ")"));
    const Eigen::Vector3d extent = surface->upper() - surface->lower();
    grid = single_body_grid_3d(b, sc.cfd.grid, sc.time.duration, reach, z_lo, z_hi, ground, extent.minCoeff());
  } else {
    outline = cfd::Outline::load(b.geometry_file);
    grid = single_body_grid(b, sc.cfd.grid, sc.time.duration);
  }
  summary.cells = grid->cells();

  cfd::FlowOptions fo = scenario_flow_options(sc, control.threads);
  fo.freestream = b.stream_speed * Eigen::Vector2d(std::cos(b.stream_direction_rad), std::sin(b.stream_direction_rad));
  if (ground) {
    fo.z_boundaries = {cfd::BoundaryKind::wall, cfd::BoundaryKind::slip};  // wall: at rest, wall_velocity 0
    if (sc.cfd.ground == base::Ground::moving) {
      const Eigen::Vector2d axis(std::cos(b.yaw_rad), std::sin(b.yaw_rad));
      fo.wall_velocity = fo.freestream.dot(axis) * axis;
    }
  }
  std::unique_ptr<cfd::FlowSolver> solver;
  try {
    solver = std::make_unique<cfd::FlowSolver>(std::move(*grid), fo);
  } catch (const std::invalid_argument& e) {
    throw base::InputError(sc.source_file.string(), three_d ? "cfd" : "time.step", e.what());
  }
  cfd::FlowSolver& s = *solver;
  {
    // Convective limit: the flow reaches about 1.5 times the relative speed beside a bluff body.
    const double u_rel = (fo.freestream - (b.motion == base::BodyMotion::constant_velocity ? Eigen::Vector2d(b.velocity[0], b.velocity[1]) : Eigen::Vector2d::Zero())).norm();
    const double h = std::min({s.grid().x.min_size(), s.grid().y.min_size(), three_d ? s.grid().z.min_size() : 1e300});
    const double courant = 1.5 * u_rel * sc.time.step / h;
    if (courant > 0.8 * fo.max_courant)
      throw base::InputError(sc.source_file.string(), "time.step",
                             "time step " + std::to_string(sc.time.step) + " s gives a Courant number of about " + std::to_string(courant) +
                                 " on cells of " + std::to_string(h) + " m (limit " + std::to_string(0.8 * fo.max_courant) +
                                 "): use time.step <= " + std::to_string(0.8 * fo.max_courant * h / (1.5 * u_rel)));
  }
  cfd::BodyState state;
  state.yaw = b.yaw_rad;
  if (b.motion == base::BodyMotion::constant_velocity) state.velocity = Eigen::Vector2d(b.velocity[0], b.velocity[1]);
  const long cp_every = sc.output.surface_pressure_every_steps;
  std::optional<Stations> stations;
  double cp_offset = 0.0;
  if (cp_every > 0) {
    stations = three_d ? make_stations(surface->section_y(0.0, b.geometry_file.string()), "symmetry plane y = 0 of the body axes: (x, z) [m]")
                       : make_stations(*outline, "plan outline, body axes: (x, y) [m]");
    cp_offset = 1.5 * std::max({s.grid().x.min_size(), s.grid().y.min_size(), three_d ? s.grid().z.min_size() : 0.0});
  }
  if (three_d) s.add_body(*surface, state);
  else s.add_body(std::move(*outline), state);
  const Eigen::Vector2d relative = fo.freestream - state.velocity;
  const double U = relative.norm();
  if (U <= 0.0) throw base::InputError(sc.source_file.string(), "stream.speed", "the stream and the body do not move relative to each other");
  // Start-up: the stream plus a small transverse disturbance (5 % of U, a Gaussian of radius L
  // centred 2 L behind the body in the relative flow), so that a symmetric body sheds within a few
  // tens of L/U instead of waiting for round-off; statistics use the second half of the run.
  {
    const double L = b.reference_length;
    const Eigen::Vector2d d = relative / U, n(-d.y(), d.x()), centre = state.position + 2.0 * L * d;
    const Eigen::Vector2d stream = fo.freestream;
    if (three_d) {
      // Centred at the body's mid-height.
      const double zc = 0.5 * (surface->lower().z() + surface->upper().z());
      s.initialize_3d([&](const Eigen::Vector3d& x) {
        const double g = std::exp(-((x.head<2>() - centre).squaredNorm() + (x.z() - zc) * (x.z() - zc)) / (L * L));
        const Eigen::Vector2d v = stream + 0.05 * U * g * n;
        return Eigen::Vector3d(v.x(), v.y(), 0.0);
      });
    } else {
      s.initialize([&](const Eigen::Vector2d& x) {
        const double g = std::exp(-(x - centre).squaredNorm() / (L * L));
        return Eigen::Vector2d(stream + 0.05 * U * g * n);
      });
    }
  }
  const Eigen::Vector2d drag_dir = relative / U, lift_dir(-drag_dir.y(), drag_dir.x());
  const double q = 0.5 * sc.air.density * U * U;
  const double qa = q * b.reference_area;

  const std::filesystem::path out = sc.output.directory;
  std::filesystem::create_directories(out);
  summary.forces_file = out / "forces.h5";
  const bool write_fields = sc.output.field_every_steps > 0;
  // Grid axes about the body origin; 2D per metre of depth. 3D adds the vertical force, the
  // moments about x and y and the vertical force coefficient (on the same q A).
  std::vector<std::string> columns{"t", "Fx", "Fy", "Mz", "Cd", "Cl", "Cm", "x", "y"};
  std::vector<std::string> units{"s", "N/m", "N/m", "N", "1", "1", "1", "m", "m"};
  if (three_d) {
    units = {"s", "N", "N", "N m", "1", "1", "1", "m", "m"};
    columns.insert(columns.end(), {"Fz", "Mx", "My", "Cz"});
    units.insert(units.end(), {"N", "N m", "N m", "1"});
  }
  const std::size_t n_columns = columns.size();

  // Checkpoints and field frames (see the top of single_body.hpp).
  const io::CheckpointFolder folder(io::checkpoint_folder_path(out, sc.name), sc.output.keep_checkpoints);
  std::vector<double> rows;  // the force rows so far, n_columns per step
  std::vector<double> cp_rows;  // the surface-pressure samples so far: t, then C_p per station
  long first_step = 0;
  double wall_before = 0.0;  // of the run's earlier parts, when resumed
  if (control.resume) {
    if (const auto latest = folder.latest()) {
      const SingleBodyCheckpoint ck = read_single_body_checkpoint(*latest, sc.effective_yaml, s.grid().describe(), n_columns, cp_every);
      s.restore(ck.flow);
      state = s.body_state(0);
      first_step = ck.step;
      rows = ck.rows;
      cp_rows = ck.cp_rows;
      wall_before = ck.wall_seconds;
      folder.discard_after(first_step);
      summary.resumed_from = first_step;
    }
  }
  if (first_step == 0) {
    if (!folder.checkpoints().empty() || !folder.frames().empty())
      std::fprintf(stderr, "overtake fom: a new run: removing the checkpoints of an earlier one in %s (--resume continues it)\n",
                   folder.directory().c_str());
    folder.remove();
  }
  if (write_fields) std::filesystem::create_directories(folder.directory());
  Series series;
  for (std::size_t r = 0; r < rows.size(); r += n_columns) {
    series.t.push_back(rows[r]);
    series.cd.push_back(rows[r + 4]);
    series.cl.push_back(rows[r + 5]);
    if (three_d) series.cz.push_back(rows[r + 12]);
  }

  const io::InterruptGuard interrupt;
  const long n_steps = std::lround(sc.time.duration / sc.time.step);
  io::ProgressBar bar("fom " + sc.name, n_steps, control.progress);
  bar.set_resumed_from(first_step);
  const auto t0 = std::chrono::steady_clock::now();
  long last_checkpoint = first_step;
  auto save_checkpoint = [&](long step) {
    SingleBodyCheckpoint ck;
    ck.step = step;
    ck.flow = s.checkpoint();
    ck.rows = rows;
    ck.cp_rows = cp_rows;
    ck.wall_seconds = wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::filesystem::create_directories(folder.directory());
    write_single_body_checkpoint(folder.checkpoint_path(step), ck, sc.effective_yaml, s.grid().describe(), columns);
    folder.prune();
    last_checkpoint = step;
  };
  double courant = 0.0;
  for (long k = first_step; k < n_steps; ++k) {
    if (interrupt.requested() || (control.stop_after_steps > 0 && k >= control.stop_after_steps)) {
      if (k > last_checkpoint) save_checkpoint(k);
      summary.interrupted = true;
      summary.message = "interrupted at t = " + std::to_string(s.time()) + " s (step " + std::to_string(k) +
                        "); checkpoint written, `overtake fom --resume` continues the run";
      break;
    }
    if (b.motion == base::BodyMotion::constant_velocity) {
      state.position += state.velocity * sc.time.step;
    } else if (oscillates) {
      state = oscillation_pose(b, s.time() + sc.time.step);
    }
    s.set_body_state(0, state);
    try {
      courant = s.step().max_courant;
    } catch (const cfd::DivergenceError& e) {
      summary.diverged = true;
      summary.message = std::string(e.what()) + (last_checkpoint > 0 ? "; the last good checkpoint (step " + std::to_string(last_checkpoint) +
                                                                         ") is kept in " + folder.directory().string()
                                                                   : std::string());
      break;
    }
    const cfd::BodyLoads& l = s.loads(0);
    const double cd = l.force.dot(drag_dir) / qa, cl = l.force.dot(lift_dir) / qa;
    const double cm = l.moment / (qa * b.reference_length);
    const double row[13] = {s.time(), l.force.x(), l.force.y(), l.moment, cd, cl, cm, state.position.x(), state.position.y(),
                            l.force_z, l.moment_xy.x(), l.moment_xy.y(), l.force_z / qa};
    rows.insert(rows.end(), row, row + n_columns);
    if (stations && (k + 1) % cp_every == 0) {
      cp_rows.push_back(s.time());
      sample_cp(s, *stations, three_d, cp_offset, q, cp_rows);
    }
    series.t.push_back(s.time());
    series.cd.push_back(cd);
    series.cl.push_back(cl);
    if (three_d) series.cz.push_back(l.force_z / qa);
    if (write_fields && (k + 1) % sc.output.field_every_steps == 0) write_field_frame(folder.frame_path(k + 1), s, sc.effective_yaml);
    bar.update(k + 1, {{"t", s.time(), "s"}, {"Co", courant, ""}, {"Cd", cd, ""}, {"Cl", cl, ""}});
    if ((k + 1) % sc.output.checkpoint_every_steps == 0 && k + 1 < n_steps) save_checkpoint(k + 1);
  }
  summary.wall_seconds = wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  summary.steps = s.steps();
  bar.finish();
  summarize(series, b.reference_length, U, summary);

  io::h5::File forces = io::h5::File::create(summary.forces_file, {"overtake.cfd.forces", 1, sc.effective_yaml});
  forces.set_attribute("grid", s.grid().describe());
  forces.set_attribute("reference_length", b.reference_length);
  forces.set_attribute("reference_area", b.reference_area);
  forces.set_attribute("dynamic_pressure", q);
  forces.set_attribute("relative_speed", U);
  {
    io::h5::TimeSeries ts = forces.create_time_series("forces", columns, units);
    for (std::size_t r = 0; r < rows.size(); r += n_columns) ts.append(std::span<const double>(rows.data() + r, n_columns));
    ts.flush();
  }
  std::vector<double> mean_cp;  // over the samples of the run's second half, the statistics' window
  if (stations) {
    const std::size_t w = kStations + 1, samples = cp_rows.size() / w;
    io::h5::Group g = forces.create_group("surface_pressure");
    g.set_attribute("section", stations->section);
    g.set_attribute("reference_pressure", 0.0);
    g.set_attribute("reference_pressure_is", "the outflow boundary's pressure");
    g.set_attribute("dynamic_pressure", q);
    g.set_attribute("offset", cp_offset);
    Eigen::MatrixXd st(static_cast<Eigen::Index>(kStations), 2), nrm(static_cast<Eigen::Index>(kStations), 2);
    for (std::size_t m = 0; m < kStations; ++m) {
      st.row(static_cast<Eigen::Index>(m)) = stations->points[m].transpose();
      nrm.row(static_cast<Eigen::Index>(m)) = stations->normals[m].transpose();
    }
    g.write("stations", st, "m");
    g.write("normals", nrm);
    std::vector<double> t;
    Eigen::MatrixXd cp(static_cast<Eigen::Index>(samples), static_cast<Eigen::Index>(kStations));
    for (std::size_t r = 0; r < samples; ++r) {
      t.push_back(cp_rows[r * w]);
      for (std::size_t m = 0; m < kStations; ++m) cp(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(m)) = cp_rows[r * w + 1 + m];
    }
    g.write("time", std::span<const double>(t), "s");
    g.write("cp", cp);
    const double t_half = 0.5 * (series.t.empty() ? 0.0 : series.t.back());
    mean_cp.assign(kStations, 0.0);
    std::size_t used = 0;
    for (std::size_t r = 0; r < samples; ++r) {
      if (t[r] < t_half) continue;
      ++used;
      for (std::size_t m = 0; m < kStations; ++m) mean_cp[m] += cp(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(m));
    }
    for (double& c : mean_cp) c /= static_cast<double>(std::max<std::size_t>(used, 1));
    if (used == 0) mean_cp.clear();
    else g.write("mean_cp", std::span<const double>(mean_cp));
    g.set_attribute("mean_from_time", t_half);
  }
  forces.set_attribute("status", summary.diverged ? "diverged" : summary.interrupted ? "interrupted" : "complete");
  forces.set_attribute("mean_drag_coefficient", summary.mean_drag);
  forces.set_attribute("rms_lift_coefficient", summary.rms_lift);
  forces.set_attribute("strouhal", summary.strouhal);
  forces.set_attribute("drag_highpass_rms", summary.drag_highpass_rms);
  forces.set_attribute("drag_highpass_window_s", summary.highpass_window);
  forces.set_attribute("wall_seconds", summary.wall_seconds);
  forces.set_attribute("pressure_factorization_seconds", s.factorization_seconds());
  forces.set_attribute("pressure_solve_seconds", s.pressure_solve_seconds());
  if (summary.resumed_from > 0) forces.set_attribute("resumed_from_step", static_cast<std::int64_t>(summary.resumed_from));
  forces.commit();
  if (write_fields) {
    const std::vector<std::pair<std::string, double>> frames = gather_field_frames(out / "fields.h5", folder, s.grid(), sc.effective_yaml);
    write_xdmf(out / "fields.xmf", "fields.h5", s.grid(), frames);
  }
  // A complete run needs its checkpoints no more; an interrupted or diverged one keeps them.
  if (!summary.diverged && !summary.interrupted) folder.remove();
  if (sc.output.plots && !series.t.empty()) {
    // The impulsive start's spike would set the scale and flatten what follows: each panel's
    // axis spans the values after the first tenth of the run (the spike is drawn, clipped), and a
    // dashed line marks the mean over the second half, the statistics' window.
    io::Figure fig;
    fig.title = sc.name + " (" + s.grid().describe() + ")";
    const std::size_t settled = series.t.size() / 10, half = series.t.size() / 2;
    auto add = [&](const std::string& y_label, const std::string& label, const std::vector<double>& y) {
      io::Panel& p = fig.add_panel("t [s]", y_label);
      p.add_line(label, series.t, y);
      double lo = 1e300, hi = -1e300, mean = 0.0;
      for (std::size_t k = settled; k < y.size(); ++k) {
        lo = std::min(lo, y[k]);
        hi = std::max(hi, y[k]);
      }
      for (std::size_t k = half; k < y.size(); ++k) mean += y[k] / static_cast<double>(y.size() - half);
      const double pad = std::max(0.1 * (hi - lo), 1e-3 * std::max(std::fabs(lo), std::fabs(hi)) + 1e-12);
      p.y_range = std::pair{lo - pad, hi + pad};
      char text[64];
      std::snprintf(text, sizeof text, "mean of the second half %.4g", mean);
      p.add_line(text, {series.t[half], series.t.back()}, {mean, mean}, true);
    };
    add("C_d [-]", "drag (along the relative stream)", series.cd);
    add("C_l [-]", three_d ? "side force (across the relative stream, horizontal)" : "lift (across the relative stream)", series.cl);
    if (three_d) add("C_z [-]", "vertical force", series.cz);
    io::write_png(fig, out / "forces.png");
  }
  if (sc.output.plots && !mean_cp.empty()) {
    // Mean C_p against x along the two sides of the section, split at its rearmost station
    // (counter-clockwise from the foremost one: first the +y side or the top, then the other).
    std::size_t rear = 0;
    for (std::size_t m = 1; m < kStations; ++m)
      if (stations->points[m].x() < stations->points[rear].x()) rear = m;
    std::vector<double> xa, ca, xb, cb;
    for (std::size_t m = 0; m <= rear; ++m) {
      xa.push_back(stations->points[m].x());
      ca.push_back(mean_cp[m]);
    }
    for (std::size_t m = rear; m <= kStations; ++m) {
      xb.push_back(stations->points[m % kStations].x());
      cb.push_back(mean_cp[m % kStations]);
    }
    io::Figure fig;
    fig.title = sc.name + ": mean surface pressure, " + stations->section;
    io::Panel& p = fig.add_panel("x [m] (body axes)", "C_p = p / q (p = 0 at the outflow)");
    p.add_line(three_d ? "upper surface" : "left side (+y)", xa, ca);
    p.add_line(three_d ? "lower surface" : "right side (-y)", xb, cb, true);
    io::write_png(fig, out / "surface_pressure.png");
  }
  return summary;
}

}  // namespace overtake::coupled
