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
  fo.interface_kernel = sc.cfd.interface_kernel == base::InterfaceKernel::smooth ? InterfaceKernel::smooth : InterfaceKernel::linear;
  fo.interface_width = sc.cfd.interface_width_cells;
  return fo;
}

}  // namespace overtake::cfd
