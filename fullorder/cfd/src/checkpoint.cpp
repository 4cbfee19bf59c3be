// Checkpoint and restore of the solver's time history (restart of long runs, docs/cfd.md).
//
// What a step reads from earlier steps, by phase:
//   1. move bodies          body state, placed state and forced faces (a body that did not move
//                           keeps its faces), the wall-cell tables (k-epsilon, fixed bodies)
//   2. momentum predictor   u^n, u^{n-1} (BDF2), E^{n-1} (extrapolated explicit terms), p^n
//                           (incremental projection), nu_eff of the last turbulence step
//   6. turbulence           k^n, eps^n, nu_t^n
// plus time, step count, the current dt and whether the next step restarts BDF2. Everything else
// in the state is work space written before it is read within a step. Fields are stored with
// their ghost layers, so nothing depends on which ghosts a phase refills.
// Across ranks (each a slab of x) a checkpoint is the one-process checkpoint: every array in the
// layout one process writes, assembled from the ranks' columns (each field's domain-side ghosts
// from the first and last rank), the forced faces in one process's order; restore takes the
// slab's part of it. So a checkpoint written on any number of ranks restores on any other.
#include <algorithm>
#include <string>

#include "flow_state.hpp"
#include "overtake/base/error.hpp"

namespace overtake::cfd {

namespace {

// position (2), yaw, velocity (2), yaw rate, acceleration (2), yaw acceleration; 3D bodies add
// heave, roll, pitch, heave rate, heave acceleration, angular velocity (x, y), angular acceleration (x, y)
constexpr std::size_t kBodyStateSize = 9, kBodyState3dSize = 18;
constexpr std::size_t kFaceSize = 7;       // index, alpha, body velocity, volume, r (2), acceleration

void put(std::vector<double>& out, const BodyState& b, bool three_d) {
  out.insert(out.end(), {b.position.x(), b.position.y(), b.yaw, b.velocity.x(), b.velocity.y(), b.yaw_rate, b.acceleration.x(),
                         b.acceleration.y(), b.yaw_acceleration});
  if (three_d)
    out.insert(out.end(), {b.heave, b.roll, b.pitch, b.heave_rate, b.heave_acceleration, b.angular_velocity_xy.x(), b.angular_velocity_xy.y(),
                           b.angular_acceleration_xy.x(), b.angular_acceleration_xy.y()});
}

BodyState get_body(const double* v, bool three_d) {
  BodyState b;
  b.position = Eigen::Vector2d(v[0], v[1]);
  b.yaw = v[2];
  b.velocity = Eigen::Vector2d(v[3], v[4]);
  b.yaw_rate = v[5];
  b.acceleration = Eigen::Vector2d(v[6], v[7]);
  b.yaw_acceleration = v[8];
  if (three_d) {
    b.heave = v[9];
    b.roll = v[10];
    b.pitch = v[11];
    b.heave_rate = v[12];
    b.heave_acceleration = v[13];
    b.angular_velocity_xy = Eigen::Vector2d(v[14], v[15]);
    b.angular_acceleration_xy = Eigen::Vector2d(v[16], v[17]);
  }
  return b;
}

// 3D bodies' faces also carry r_z (one value more).
std::vector<double> faces_to_array(const std::vector<ForcedFace>& faces, bool three_d) {
  std::vector<double> out;
  out.reserve(faces.size() * (kFaceSize + 1));
  for (const ForcedFace& f : faces) {
    out.insert(out.end(), {static_cast<double>(f.index), f.alpha, f.body_velocity, f.volume, f.r.x(), f.r.y(), f.acceleration});
    if (three_d) out.push_back(f.rz);
  }
  return out;
}

std::vector<ForcedFace> faces_from_array(const std::vector<double>& a, bool three_d) {
  const std::size_t size = three_d ? kFaceSize + 1 : kFaceSize;
  std::vector<ForcedFace> out(a.size() / size);
  for (std::size_t k = 0; k < out.size(); ++k) {
    const double* v = &a[k * size];
    out[k] = {static_cast<std::size_t>(v[0]), v[1], v[2], v[3], Eigen::Vector2d(v[4], v[5]), v[6], three_d ? v[7] : 0.0};
  }
  return out;
}

std::vector<double> flatten(const std::vector<Eigen::Vector2d>& v) {
  std::vector<double> out;
  out.reserve(2 * v.size());
  for (const Eigen::Vector2d& x : v) out.insert(out.end(), {x.x(), x.y()});
  return out;
}

std::vector<Eigen::Vector2d> unflatten(const std::vector<double>& a) {
  std::vector<Eigen::Vector2d> out(a.size() / 2);
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = Eigen::Vector2d(a[2 * k], a[2 * k + 1]);
  return out;
}

// The fields carried from step to step (see the table at the top), by name.
std::vector<std::pair<const char*, PaddedField*>> history_fields(FlowSolver::State& s) {
  std::vector<std::pair<const char*, PaddedField*>> f = {{"u", &s.u},         {"v", &s.v},         {"u_old", &s.u_old},
                                                         {"v_old", &s.v_old}, {"eu", &s.eu},       {"ev", &s.ev},
                                                         {"eu_old", &s.eu_old}, {"ev_old", &s.ev_old}, {"us", &s.us},
                                                         {"vs", &s.vs},       {"p", &s.p},         {"nu_eff", &s.nu_eff}};
  if (s.three_d)
    f.insert(f.end(), {{"w", &s.w}, {"w_old", &s.w_old}, {"ew", &s.ew}, {"ew_old", &s.ew_old}, {"ws", &s.ws}});
  if (s.options.turbulence == Turbulence::rng_k_epsilon)
    f.insert(f.end(), {{"k", &s.turbulence.k}, {"epsilon", &s.turbulence.epsilon}, {"nu_t", &s.turbulence.nu_t()}});
  return f;
}

// The columns of the one-process layout that the rank of slab [cb, ce) writes: its own, and the
// domain's ghosts at the first and last rank. `faces`: the x-face lattice (nx + 1 columns).
std::pair<int, int> written_columns(int cb, int ce, int nx, bool faces) {
  constexpr int G = PaddedField::kGhost;
  return {cb == 0 ? -G : cb, ce == nx ? nx + (faces ? 1 : 0) + G : ce};
}

bool on_faces(const FlowSolver::State& s, const PaddedField& f) { return f.ni == s.nxl + 1; }

// The rows of a field (every j and k, ghosts included): the same on every rank.
std::size_t rows_of(const PaddedField& f) {
  constexpr int G = PaddedField::kGhost;
  return static_cast<std::size_t>((f.nj + 2 * G) * (f.nk + (f.nk > 1 ? 2 * G : 0)));
}

// A field of the slab as the one-process array (collective across ranks).
std::vector<double> whole_field(const FlowSolver::State& s, const PaddedField& f) {
  if (s.comm == nullptr) return f.a;
  constexpr int G = PaddedField::kGhost;
  const bool faces = on_faces(s, f);
  const std::size_t rows = rows_of(f), width = static_cast<std::size_t>(s.nx + (faces ? 1 : 0) + 2 * G);
  const auto [lo, hi] = written_columns(s.cb, s.ce, s.nx, faces);
  std::vector<double> mine;
  mine.reserve(rows * static_cast<std::size_t>(hi - lo));
  for (std::size_t r = 0; r < rows; ++r)
    for (int i = lo; i < hi; ++i) mine.push_back(f.a[r * f.row + static_cast<std::size_t>(i - (f.i_first - G))]);
  const std::vector<double> all = s.comm->gather(mine);
  std::vector<double> whole(rows * width);
  std::size_t at = 0;
  for (int q = 0; q < s.ranks; ++q) {
    const Slab slab = split_cells(s.nx, s.ranks, q, PaddedField::kGhost + 2);
    const auto [qlo, qhi] = written_columns(slab.begin, slab.end, s.nx, faces);
    for (std::size_t r = 0; r < rows; ++r)
      for (int i = qlo; i < qhi; ++i) whole[r * width + static_cast<std::size_t>(i + G)] = all[at++];
  }
  return whole;
}

// The slab's part (and its ghosts) of a one-process array.
void take_slab(const FlowSolver::State& s, const std::vector<double>& whole, PaddedField& f) {
  if (s.comm == nullptr) {
    f.a = whole;
    return;
  }
  constexpr int G = PaddedField::kGhost;
  const std::size_t rows = rows_of(f), width = static_cast<std::size_t>(s.nx + (on_faces(s, f) ? 1 : 0) + 2 * G);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < f.row; ++c) f.a[r * f.row + c] = whole[r * width + c + static_cast<std::size_t>(f.i_first)];
}

std::size_t whole_size(const FlowSolver::State& s, const PaddedField& f) {
  return rows_of(f) * static_cast<std::size_t>(s.nx + (on_faces(s, f) ? 1 : 0) + 2 * PaddedField::kGhost);
}

// Per-cell tables (`per` values a cell) of the slab as the one-process array, and back.
std::vector<double> whole_cells(const FlowSolver::State& s, const std::vector<double>& mine, int per) {
  if (s.comm == nullptr) return mine;
  const std::vector<double> all = s.comm->gather(mine);
  std::vector<double> whole(all.size());
  std::size_t at = 0;
  for (int q = 0; q < s.ranks; ++q) {
    const Slab slab = split_cells(s.nx, s.ranks, q, PaddedField::kGhost + 2);
    for (int k = 0; k < s.nz; ++k)
      for (int j = 0; j < s.ny; ++j)
        for (int i = slab.begin; i < slab.end; ++i)
          for (int c = 0; c < per; ++c) whole[(static_cast<std::size_t>((k * s.ny + j) * s.nx + i)) * per + c] = all[at++];
  }
  return whole;
}

std::vector<double> slab_cells(const FlowSolver::State& s, const std::vector<double>& whole, int per) {
  if (s.comm == nullptr) return whole;
  std::vector<double> mine;
  mine.reserve(static_cast<std::size_t>(s.nxl * s.ny * s.nz * per));
  for (int k = 0; k < s.nz; ++k)
    for (int j = 0; j < s.ny; ++j)
      for (int i = s.cb; i < s.ce; ++i)
        for (int c = 0; c < per; ++c) mine.push_back(whole[(static_cast<std::size_t>((k * s.ny + j) * s.nx + i)) * per + c]);
  return mine;
}

// A forced face's index in the one-process layout of its lattice, and back to the slab's.
std::size_t whole_index(const FlowSolver::State& s, const PaddedField& f, std::size_t index) {
  constexpr int G = PaddedField::kGhost;
  const auto [i, j, k] = f.position(index);
  const std::size_t width = static_cast<std::size_t>(s.nx + (on_faces(s, f) ? 1 : 0) + 2 * G);
  const int gk = f.nk > 1 ? G : 0;
  return (static_cast<std::size_t>(k + gk) * static_cast<std::size_t>(f.nj + 2 * G) + static_cast<std::size_t>(j + G)) * width +
         static_cast<std::size_t>(i + G);
}

// Every rank's forced faces of one lattice as one process lists them (by index: k, j, i).
std::vector<double> whole_faces(const FlowSolver::State& s, const PaddedField& f, const std::vector<ForcedFace>& faces) {
  if (s.comm == nullptr) return faces_to_array(faces, s.three_d);
  std::vector<ForcedFace> mine = faces;
  for (ForcedFace& face : mine) face.index = whole_index(s, f, face.index);
  const std::vector<double> all = s.comm->gather(faces_to_array(mine, s.three_d));
  const std::size_t size = s.three_d ? kFaceSize + 1 : kFaceSize, count = all.size() / size;
  std::vector<std::size_t> order(count);
  for (std::size_t q = 0; q < count; ++q) order[q] = q;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return all[a * size] < all[b * size]; });
  std::vector<double> sorted;
  sorted.reserve(all.size());
  for (std::size_t q : order) sorted.insert(sorted.end(), all.begin() + static_cast<std::ptrdiff_t>(q * size), all.begin() + static_cast<std::ptrdiff_t>((q + 1) * size));
  return sorted;
}

// The slab's forced faces (those it owns: x-faces [fb, fe), cells [cb, ce)) of a one-process list.
std::vector<ForcedFace> slab_faces(const FlowSolver::State& s, const PaddedField& f, const std::vector<double>& whole) {
  std::vector<ForcedFace> all = faces_from_array(whole, s.three_d);
  if (s.comm == nullptr) return all;
  constexpr int G = PaddedField::kGhost;
  const bool faces = on_faces(s, f);
  const std::size_t width = static_cast<std::size_t>(s.nx + (faces ? 1 : 0) + 2 * G), per_plane = width * static_cast<std::size_t>(f.nj + 2 * G);
  const int gk = f.nk > 1 ? G : 0;
  std::vector<ForcedFace> mine;
  for (ForcedFace face : all) {
    const auto i = static_cast<int>(face.index % width) - G;
    const auto j = static_cast<int>((face.index % per_plane) / width) - G;
    const auto k = static_cast<int>(face.index / per_plane) - gk;
    if (i < (faces ? s.fb : s.cb) || i >= (faces ? s.fe : s.ce)) continue;
    face.index = f.index(i, j, k);
    mine.push_back(face);
  }
  return mine;
}

}  // namespace

const std::vector<double>* FlowCheckpoint::find(const std::string& name) const {
  for (const auto& [n, values] : arrays)
    if (n == name) return &values;
  return nullptr;
}

FlowCheckpoint FlowSolver::checkpoint() const {
  State& s = *s_;
  FlowCheckpoint c;
  c.time = s.time;
  c.steps = s.steps;
  c.dt = s.options.dt;
  c.restart_history = s.restart_history;
  c.arrays.emplace_back("grid/x_faces", s.grid.x.faces());
  c.arrays.emplace_back("grid/y_faces", s.grid.y.faces());
  if (s.three_d) c.arrays.emplace_back("grid/z_faces", s.grid.z.faces());
  for (const auto& [name, field] : history_fields(s)) c.arrays.emplace_back(name, whole_field(s, *field));
  if (!s.wall_distance.empty()) {
    c.arrays.emplace_back("wall/distance", whole_cells(s, s.wall_distance, 1));
    c.arrays.emplace_back("wall/velocity", whole_cells(s, flatten(s.wall_velocity), 2));
    c.arrays.emplace_back("wall/normal", whole_cells(s, flatten(s.wall_normal), 2));
    if (s.three_d) {
      c.arrays.emplace_back("wall/normal_z", whole_cells(s, s.wall_normal_z, 1));
      c.arrays.emplace_back("wall/velocity_z", whole_cells(s, s.wall_velocity_z, 1));
    }
  }
  for (std::size_t k = 0; k < s.bodies.size(); ++k) {
    const Body& b = s.bodies[k];
    const std::string prefix = "body" + std::to_string(k) + "/";
    std::vector<double> state, placed{b.placed ? 1.0 : 0.0};
    put(state, b.state, s.three_d);
    put(placed, b.placed_state, s.three_d);
    c.arrays.emplace_back(prefix + "state", state);
    c.arrays.emplace_back(prefix + "placed", placed);
    std::vector<double> loads{b.loads.force.x(), b.loads.force.y(), b.loads.moment};
    if (s.three_d) loads.insert(loads.end(), {b.loads.force_z, b.loads.moment_xy.x(), b.loads.moment_xy.y()});
    c.arrays.emplace_back(prefix + "loads", loads);
    c.arrays.emplace_back(prefix + "u_faces", whole_faces(s, s.u, b.u_faces));
    c.arrays.emplace_back(prefix + "v_faces", whole_faces(s, s.v, b.v_faces));
    if (s.three_d) c.arrays.emplace_back(prefix + "w_faces", whole_faces(s, s.w, b.w_faces));
  }
  return c;
}

void FlowSolver::restore(const FlowCheckpoint& c) {
  State& s = *s_;
  auto need = [&](const std::string& name, std::size_t size, bool exact_size) -> const std::vector<double>& {
    const std::vector<double>* a = c.find(name);
    if (!a) throw std::invalid_argument("flow checkpoint: no array '" + name + "'");
    if (exact_size && a->size() != size)
      throw std::invalid_argument("flow checkpoint: '" + name + "' has " + std::to_string(a->size()) + " values, expected " +
                                  std::to_string(size) + " (another grid or turbulence model?)");
    if (!exact_size && a->size() % size != 0)
      throw std::invalid_argument("flow checkpoint: '" + name + "' has " + std::to_string(a->size()) + " values, not a multiple of " +
                                  std::to_string(size));
    return *a;
  };
  // Check everything before changing anything.
  if (need("grid/x_faces", s.grid.x.faces().size(), true) != s.grid.x.faces() ||
      need("grid/y_faces", s.grid.y.faces().size(), true) != s.grid.y.faces())
    throw std::invalid_argument("flow checkpoint: taken on another grid (the face coordinates differ)");
  if (s.three_d && need("grid/z_faces", s.grid.z.faces().size(), true) != s.grid.z.faces())
    throw std::invalid_argument("flow checkpoint: taken on another grid (the z face coordinates differ)");
  const auto fields = history_fields(s);
  for (const auto& [name, field] : fields) need(name, whole_size(s, *field), true);
  const std::size_t cells = static_cast<std::size_t>(s.nx * s.ny * s.nz);
  const bool walls = c.find("wall/distance") != nullptr;
  if (walls) {
    need("wall/distance", cells, true);
    need("wall/velocity", 2 * cells, true);
    need("wall/normal", 2 * cells, true);
    if (s.three_d) {
      need("wall/normal_z", cells, true);
      need("wall/velocity_z", cells, true);
    }
  }
  if (c.find("body" + std::to_string(s.bodies.size()) + "/state"))
    throw std::invalid_argument("flow checkpoint: has more bodies than the " + std::to_string(s.bodies.size()) + " of this solver");
  for (std::size_t k = 0; k < s.bodies.size(); ++k) {
    const std::string prefix = "body" + std::to_string(k) + "/";
    const std::size_t state_size = s.three_d ? kBodyState3dSize : kBodyStateSize;
    need(prefix + "state", state_size, true);
    need(prefix + "placed", 1 + state_size, true);
    need(prefix + "loads", s.three_d ? 6 : 3, true);
    const std::size_t face_size = s.three_d ? kFaceSize + 1 : kFaceSize;
    need(prefix + "u_faces", face_size, false);
    need(prefix + "v_faces", face_size, false);
    if (s.three_d) need(prefix + "w_faces", face_size, false);
  }
  OVERTAKE_CHECK(c.dt > 0.0, "flow checkpoint: the time step must be positive");

  for (const auto& [name, field] : fields) take_slab(s, *c.find(name), *field);
  if (walls) {
    s.wall_distance = slab_cells(s, *c.find("wall/distance"), 1);
    s.wall_velocity = unflatten(slab_cells(s, *c.find("wall/velocity"), 2));
    s.wall_normal = unflatten(slab_cells(s, *c.find("wall/normal"), 2));
    if (s.three_d) {
      s.wall_normal_z = slab_cells(s, *c.find("wall/normal_z"), 1);
      s.wall_velocity_z = slab_cells(s, *c.find("wall/velocity_z"), 1);
    }
  } else {
    s.wall_distance.clear();
    s.wall_velocity.clear();
    s.wall_normal.clear();
    s.wall_normal_z.clear();
    s.wall_velocity_z.clear();
  }
  for (std::size_t k = 0; k < s.bodies.size(); ++k) {
    Body& b = s.bodies[k];
    const std::string prefix = "body" + std::to_string(k) + "/";
    b.state = get_body(c.find(prefix + "state")->data(), s.three_d);
    const std::vector<double>& placed = *c.find(prefix + "placed");
    b.placed = placed[0] != 0.0;
    b.placed_state = get_body(placed.data() + 1, s.three_d);
    const std::vector<double>& loads = *c.find(prefix + "loads");
    b.loads.force = Eigen::Vector2d(loads[0], loads[1]);
    b.loads.moment = loads[2];
    if (s.three_d) {
      b.loads.force_z = loads[3];
      b.loads.moment_xy = Eigen::Vector2d(loads[4], loads[5]);
      b.w_faces = slab_faces(s, s.w, *c.find(prefix + "w_faces"));
    }
    b.u_faces = slab_faces(s, s.u, *c.find(prefix + "u_faces"));
    b.v_faces = slab_faces(s, s.v, *c.find(prefix + "v_faces"));
    // Markers are not stored: placing them again at the same pose gives the same taps.
    if (s.options.interface_kernel == InterfaceKernel::markers && b.placed) s.place_markers(b, b.placed_state);
  }
  s.time = c.time;
  s.steps = c.steps;
  s.options.dt = c.dt;
  s.restart_history = c.restart_history;
}

}  // namespace overtake::cfd
