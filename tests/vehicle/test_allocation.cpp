// The exchange step allocates nothing (docs/vehicle.md, STYLE rule 7), and an exchange step
// split into sub-steps reproduces the same steps taken one exchange at a time.
//
// Global operator new is replaced in this test executable by a counting version, so any C++
// allocation on the hot path is seen; SUNDIALS allocates with malloc, which glibc's mallinfo2
// (bytes in use) catches when an allocation is kept.
#include <gtest/gtest.h>

#include "counting_allocator.hpp"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "overtake/vehicle_io/spec_io.hpp"
#include "overtake/vehicle/vehicle.hpp"


using namespace overtake;
using namespace overtake::vehicle;
using namespace overtake::vehicle_io;

namespace {
const VehicleSpec& sedan() {
  static const VehicleSpec s = load_vehicle_spec(std::string(OVERTAKE_SOURCE_DIR) + "/data/vehicles/sedan.yaml");
  return s;
}

base::AeroLoads side_load(double t) {
  base::AeroLoads a;
  a.force.y() = 800.0 * std::sin(2.0 * t);
  a.moment.z() = 300.0 * std::sin(2.0 * t);
  return a;
}
}  // namespace

TEST(VehicleAllocation, ExchangeStepAllocatesNothing) {
  for (const bool lane_keeping : {false, true}) {
    VehicleOptions o;
    o.speed = 20.0;
    if (lane_keeping) o.driver.mode = base::DriverMode::lane_keeping;
    Vehicle car(sedan(), o);
    for (int n = 0; n < 10; ++n) car.advance(1e-3);  // first calls may set up ARKODE's workspace
#if defined(__GLIBC__)
    const std::size_t heap_before = mallinfo2().uordblks;
#endif
    const long before = overtake::test::allocation_count();
    for (int n = 0; n < 2000; ++n) {
      car.set_aero_loads(side_load(car.time()));
      car.advance(1e-3);
    }
    EXPECT_EQ(overtake::test::allocation_count() - before, 0) << (lane_keeping ? "lane keeping" : "fixed steering");
#if defined(__GLIBC__)
    EXPECT_EQ(mallinfo2().uordblks, heap_before);
#endif
  }
}

TEST(VehicleIntegrator, SubSteppedExchangeReproducesSingleSteps) {
  // One 2 ms exchange = two 1 ms sub-steps (max_step 1 ms) with the inputs held; the same as
  // two 1 ms exchanges with the same held inputs, bit for bit. (Guards the restart before each
  // sub-step: ARKODE 6.4 would otherwise reuse a last-stage f as the next first stage.)
  VehicleOptions o;
  o.speed = 20.0;
  o.exchange_step = 2e-3;
  VehicleSpec spec = sedan();
  spec.integrator.max_step = 1e-3;
  Vehicle a(spec, o), b(spec, o);
  for (int n = 0; n < 500; ++n) {
    const base::AeroLoads load = side_load(a.time());
    a.set_aero_loads(load);
    a.advance(2e-3);
    b.set_aero_loads(load);
    b.advance(1e-3);
    b.advance(1e-3);
  }
  EXPECT_EQ(a.stats().steps, b.stats().steps);
  const auto ya = a.state(), yb = b.state();
  for (std::size_t i = 0; i < ya.size(); ++i) EXPECT_EQ(ya[i], yb[i]) << "state " << i;
}
