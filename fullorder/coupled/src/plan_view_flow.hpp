// The 2D full-order aerodynamics as the exchange drives it (exchange::AeroModel): one plan-view
// URANS (cfd::FlowSolver) around every car, in a grid frame moving along ground x at the mean
// speed of the cars, so that both stay inside the fine zone; the inflow is then the headwind of
// that frame plus the crosswind. Not a public header.
//
// place:   each body at its seen pose, shifted into the grid frame (x - U_f t), with the frame's
//          velocity taken off and its accelerations from the change of its rates over the step.
// advance: the flow sub-cycled within the exchange step when its Courant number asks for it: the
//          number of sub-steps rises when the last flow step's Courant number exceeded 0.8 and
//          falls when one fewer would keep it below 0.7 (the bodies appear impulsively at t = 0,
//          and the local speed beside a car can reach twice the freestream). Deterministic: it
//          depends on the solution only.
// loads:   the per-metre plan-view force, rotated into body axes, made 3D by the car's 2D-to-3D
//          factors (base/calibration.hpp, docs/cfd.md): Fx = h_x Fx', Fy = h_y Fy',
//          Mz = h_n Mz' + x_s Fy, Mx = -(z_cp - z_ref) Fy, Fz = My = 0.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "overtake/base/calibration.hpp"
#include "overtake/base/scenario.hpp"
#include "overtake/io/snapshots.hpp"
#include "overtake/cfd/flow_solver.hpp"
#include "overtake/cfd/outline.hpp"
#include "overtake/exchange/aero_model.hpp"

namespace overtake::coupled {

/// Pressure stations per car outline in the snapshots.
inline constexpr int kStations = 128;

class PlanViewFlow final : public exchange::AeroModel {
 public:
  /// The flow around the cars of `scenario` at their t = 0 poses `initial`, with their 2D-to-3D
  /// `factors`. Throws base::InputError when the time step is too long for the grid.
  PlanViewFlow(const base::Scenario& scenario, int threads, std::span<const exchange::AeroInput> initial,
               std::vector<base::TwoDToThreeD> factors);

  void place(double t1, std::span<const exchange::AeroInput> cars) override;
  void advance(double t1) override;
  const exchange::AeroOutput& loads(std::size_t car) const override { return out_[car]; }

  /// Testing: advance() throws exchange::AeroDiverged in this exchange step (1-based; 0: never).
  void diverge_in_step(long step) { diverge_in_step_ = step; }

  const cfd::FlowSolver& flow() const { return flow_; }
  const cfd::FlowOptions& options() const { return options_; }
  /// Grid-frame speed along ground x [m/s].
  double frame_speed() const { return frame_speed_; }
  double cell_size() const { return h_; }
  double courant() const { return courant_; }
  /// The continuity residual of the last flow step: max |div u| after the projection [1/s].
  double divergence() const { return divergence_; }
  int substeps() const { return substeps_; }
  long total_substeps() const { return total_substeps_; }
  /// The outline's stations, body frame [m]: [kStations, 2], counter-clockwise from the foremost point.
  const Eigen::MatrixXd& stations(std::size_t car) const { return cars_[car].stations; }

  /// The flow around car `car` at t1 on its car-fixed box (velocities relative to the car, body
  /// axes) and the pressure 1.5 cells outside its outline at its stations.
  void sample(std::size_t car, double t1, const io::SnapshotBox& box, io::CarSnapshot& out) const;

  /// What a checkpoint keeps beside the flow solver's own: the rates each body was last given.
  std::array<double, 3> previous_rates(std::size_t car) const;
  /// Back to a checkpoint: the flow, every body's previous rates and the sub-stepping.
  void restore(const cfd::FlowCheckpoint& flow, std::span<const std::array<double, 3>> previous_rates, int substeps, double courant,
               long total_substeps);
  cfd::FlowCheckpoint checkpoint() const { return flow_.checkpoint(); }

 private:
  struct Body {
    cfd::Outline outline;
    Eigen::MatrixXd stations;
    base::TwoDToThreeD factors;
    base::BodyDimensions body;
    double yaw = 0.0;                // seen yaw at t1 [rad]
    double x = 0.0, y = 0.0;         // seen reference point at t1, ground frame [m]
    double vx = 0.0, vy = 0.0;       // seen velocity at t1, ground frame [m/s]
    double dynamic_pressure = 0.0;   // of the apparent wind at t1 [Pa]
    double prev_vx = 0.0, prev_vy = 0.0, prev_r = 0.0;
  };
  static cfd::FlowOptions flow_options(const base::Scenario& scenario, int threads, double frame_speed);

 public:
  /// Throws InputError (time.step) when the exchange step is too long for the grid's Courant
  /// limit: what the constructor checks first, without building the grid.
  static void check_time_step(const base::Scenario& scenario);

 private:

  double frame_speed_;
  double h_;
  int min_substeps_;
  cfd::FlowOptions options_;
  cfd::FlowSolver flow_;
  std::vector<Body> cars_;
  std::vector<exchange::AeroOutput> out_;
  int substeps_;
  double courant_ = 0.0;
  double divergence_ = 0.0;
  long total_substeps_ = 0;
  double dt_;
  long diverge_in_step_ = 0;
};

}  // namespace overtake::coupled
