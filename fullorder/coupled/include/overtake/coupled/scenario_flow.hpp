// The flow solver's options from a scenario file (air, time step, cfd section): one place for the
// single-body runs and the coupled runs. The freestream is the caller's: it depends on the frame.
#pragma once

#include "overtake/base/scenario.hpp"
#include "overtake/cfd/flow_solver.hpp"

namespace overtake::coupled {

/// Density, viscosity, time step, turbulence model, inflow turbulence and the immersed-surface
/// kernel of `sc`, with `threads` OpenMP threads; freestream zero.
cfd::FlowOptions scenario_flow_options(const base::Scenario& sc, int threads);

}  // namespace overtake::coupled
