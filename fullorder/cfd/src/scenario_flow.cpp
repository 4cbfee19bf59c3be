#include "overtake/cfd/scenario_flow.hpp"

namespace overtake::cfd {

FlowOptions scenario_flow_options(const base::Scenario& sc, int threads) {
  FlowOptions fo;
  fo.density = sc.air.density;
  fo.viscosity = sc.air.kinematic_viscosity;
  fo.dt = sc.time.step;
  fo.threads = threads;
  fo.turbulence = sc.cfd.turbulence == base::TurbulenceModel::laminar ? Turbulence::laminar : Turbulence::rng_k_epsilon;
  fo.inflow_turbulence_intensity = sc.cfd.inflow_turbulence_intensity;
  fo.inflow_length_scale = sc.cfd.inflow_length_scale;
  switch (sc.cfd.interface_kernel) {
    case base::InterfaceKernel::linear: fo.interface_kernel = InterfaceKernel::linear; break;
    case base::InterfaceKernel::smooth: fo.interface_kernel = InterfaceKernel::smooth; break;
    case base::InterfaceKernel::area: fo.interface_kernel = InterfaceKernel::area; break;
    case base::InterfaceKernel::markers: fo.interface_kernel = InterfaceKernel::markers; break;
  }
  fo.interface_width = sc.cfd.interface_width_cells;
  fo.marker_retraction = sc.cfd.marker_retraction_cells;
  fo.marker_passes = sc.cfd.marker_passes;
  switch (sc.cfd.pressure_solver) {
    case base::PressureSolverChoice::automatic: fo.pressure_solver = PressureSolver::automatic; break;
    case base::PressureSolverChoice::cholmod: fo.pressure_solver = PressureSolver::cholmod; break;
    case base::PressureSolverChoice::diagonalization: fo.pressure_solver = PressureSolver::diagonalization; break;
  }
  fo.plan_view_relaxation = sc.cfd.plan_view_relaxation_rate;
  return fo;
}

}  // namespace overtake::cfd
