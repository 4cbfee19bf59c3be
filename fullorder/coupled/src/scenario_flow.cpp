#include "overtake/coupled/scenario_flow.hpp"

namespace overtake::coupled {

cfd::FlowOptions scenario_flow_options(const base::Scenario& sc, int threads) {
  cfd::FlowOptions fo;
  fo.density = sc.air.density;
  fo.viscosity = sc.air.kinematic_viscosity;
  fo.dt = sc.time.step;
  fo.threads = threads;
  fo.turbulence = sc.cfd.turbulence == base::TurbulenceModel::laminar ? cfd::Turbulence::laminar : cfd::Turbulence::rng_k_epsilon;
  fo.inflow_turbulence_intensity = sc.cfd.inflow_turbulence_intensity;
  fo.inflow_length_scale = sc.cfd.inflow_length_scale;
  switch (sc.cfd.interface_kernel) {
    case base::InterfaceKernel::linear: fo.interface_kernel = cfd::InterfaceKernel::linear; break;
    case base::InterfaceKernel::smooth: fo.interface_kernel = cfd::InterfaceKernel::smooth; break;
    case base::InterfaceKernel::area: fo.interface_kernel = cfd::InterfaceKernel::area; break;
    case base::InterfaceKernel::markers: fo.interface_kernel = cfd::InterfaceKernel::markers; break;
  }
  fo.interface_width = sc.cfd.interface_width_cells;
  fo.marker_retraction = sc.cfd.marker_retraction_cells;
  fo.marker_passes = sc.cfd.marker_passes;
  switch (sc.cfd.pressure_solver) {
    case base::PressureSolverChoice::automatic: fo.pressure_solver = cfd::PressureSolver::automatic; break;
    case base::PressureSolverChoice::cholmod: fo.pressure_solver = cfd::PressureSolver::cholmod; break;
    case base::PressureSolverChoice::diagonalization: fo.pressure_solver = cfd::PressureSolver::diagonalization; break;
  }
  fo.plan_view_relaxation = sc.cfd.plan_view_relaxation_rate;
  return fo;
}

}  // namespace overtake::coupled
