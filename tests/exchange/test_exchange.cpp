// The exchange loop driven by an analytic aerodynamic model (loads a known function of the time
// and of the poses it is given), checked in every coupling mode against the vehicle model driven
// by the same loads directly, step by step and to the last bit; contact, divergence and restore.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "overtake/base/relative_state.hpp"
#include "overtake/io/scenario_io.hpp"
#include "overtake/exchange/exchange.hpp"
#include "overtake/vehicle_io/spec_io.hpp"

namespace overtake::exchange {
namespace {

constexpr double kStep = 1e-3;  // [s]

std::string sedan() { return std::string(OVERTAKE_SOURCE_DIR) + "/data/vehicles/sedan.yaml"; }

std::string scenario_yaml(const std::string& coupling, double duration, const std::string& car2 = "x_over_L: -1.0, gap: 1.0, side: left") {
  const std::string forced = coupling == "forced" ? ", forced: {sway_amplitude: 0.2, sway_frequency: 1.5, yaw_amplitude_deg: 1, yaw_frequency: 2}" : "";
  std::ostringstream s;
  s << "kind: overtaking\nname: ex\ntime: {step: " << kStep << ", duration: " << duration << "}\ncoupling: " << coupling
    << "\nroad: {lane_width: 3.5, lanes: 2, right_edge_y: -1.75}\n"
    << "wind: {speed: 10, blows_toward_deg: 90, profile: {type: constant}}\ncars:\n"
    << "  - {name: car1, vehicle: " << sedan() << ", speed: 20.0, y: 0.0" << forced << "}\n"
    << "  - {name: car2, vehicle: " << sedan() << ", speed: 30.0, " << car2 << forced << "}\n"
    << "output: {directory: /tmp/overtake_test_exchange_" << ::getpid() << "}\n";
  return s.str();
}

base::Scenario scenario(const std::string& coupling, double duration = 0.4) {
  return io::parse_scenario(scenario_yaml(coupling, duration), "exchange_test.yaml", std::filesystem::temp_directory_path());
}

// The loads on a car at time t and pose p, body axes at the reference point [N, N m]: a side
// force that turns with the car's yaw and oscillates in time, a yaw moment against the yaw rate,
// a drag that grows with the speed, a roll moment from the side force.
base::AeroLoads analytic_loads(const base::CarPose& p, double t) {
  base::AeroLoads l;
  l.force = Eigen::Vector3d(-0.4 * p.velocity.x() * p.velocity.x(), 600.0 + 300.0 * std::sin(7.0 * t) - 4.0e4 * p.yaw, -50.0);
  l.moment = Eigen::Vector3d(-0.2 * l.force.y(), 30.0, 400.0 * std::cos(5.0 * t) - 3.0e3 * p.yaw_rate);
  return l;
}

class AnalyticAero final : public AeroModel {
 public:
  explicit AnalyticAero(std::size_t cars) : out_(cars), seen_(cars) {}
  void place(double t1, std::span<const AeroInput> cars) override {
    t_ = t1;
    for (std::size_t i = 0; i < cars.size(); ++i) seen_[i] = cars[i].pose;
  }
  void advance(double t1) override {
    if (t1 >= diverge_at_) throw AeroDiverged("analytic model diverged");
    for (std::size_t i = 0; i < out_.size(); ++i) out_[i].loads = analytic_loads(seen_[i], t_);
  }
  const AeroOutput& loads(std::size_t car) const override { return out_[car]; }
  const base::CarPose& seen(std::size_t car) const { return seen_[car]; }
  double diverge_at_ = std::numeric_limits<double>::infinity();

 private:
  std::vector<AeroOutput> out_;
  std::vector<base::CarPose> seen_;
  double t_ = 0.0;
};

void expect_same_pose(const base::CarPose& a, const base::CarPose& b, const std::string& where) {
  EXPECT_EQ(a.position.x(), b.position.x()) << where;
  EXPECT_EQ(a.position.y(), b.position.y()) << where;
  EXPECT_EQ(a.position.z(), b.position.z()) << where;
  EXPECT_EQ(a.roll, b.roll) << where;
  EXPECT_EQ(a.pitch, b.pitch) << where;
  EXPECT_EQ(a.yaw, b.yaw) << where;
  EXPECT_EQ(a.velocity.x(), b.velocity.x()) << where;
  EXPECT_EQ(a.velocity.y(), b.velocity.y()) << where;
  EXPECT_EQ(a.yaw_rate, b.yaw_rate) << where;
}

// The reference: the vehicle models driven directly, the loads of step n (analytic loads of the
// poses the aerodynamics saw) through the start-up ramp, or the prescribed paths.
struct Direct {
  std::vector<vehicle::Vehicle> vehicles;
  std::vector<base::AeroLoads> held;
};

TEST(Exchange, EveryCouplingModeMatchesTheVehicleModelDrivenDirectly) {
  const vehicle::VehicleSpec spec = vehicle_io::load_vehicle_spec(sedan());
  const std::vector<const vehicle::VehicleSpec*> specs{&spec, &spec};
  for (const char* mode : {"two-way", "one-way", "uncoupled", "forced"}) {
    SCOPED_TRACE(mode);
    const base::Scenario sc = scenario(mode);
    const base::OvertakingOptions& ot = sc.overtaking;
    const bool simulated = ot.coupling == base::CouplingMode::two_way || ot.coupling == base::CouplingMode::one_way;
    Exchange ex(sc, specs);
    AnalyticAero aero(2);
    Direct d;
    d.held.resize(2);
    if (simulated)
      for (const auto& c : ot.cars) d.vehicles.emplace_back(spec, vehicle::vehicle_options(c, ot.road, kStep));
    ASSERT_EQ(ex.total_steps(), 400);
    for (long n = 0; n < ex.total_steps(); ++n) {
      ex.step(aero);
      const double t0 = static_cast<double>(n) * kStep, t1 = static_cast<double>(n + 1) * kStep;
      for (std::size_t i = 0; i < 2; ++i) {
        const std::string where = "car " + std::to_string(i) + " step " + std::to_string(n + 1);
        base::CarPlanarState path;
        path.body = ot.cars[i].body;
        base::prescribed_motion(ot.cars[i], ot.coupling, t1, path);
        const base::CarPose on_path = base::pose_of(path, ot.cars[i].body.reference_height);
        base::CarPose moved = on_path;
        if (simulated) {
          base::AeroLoads applied = d.held[i];
          applied.force *= base::load_ramp(t0);
          applied.moment *= base::load_ramp(t0);
          d.vehicles[i].set_aero_loads(applied);
          d.vehicles[i].advance(kStep);
          moved = d.vehicles[i].pose();
        }
        const base::CarPose& seen = ot.coupling == base::CouplingMode::one_way ? on_path : moved;
        d.held[i] = analytic_loads(seen, t1);
        expect_same_pose(ex.record(i).pose, moved, where);
        expect_same_pose(aero.seen(i), seen, where);
        EXPECT_EQ(ex.record(i).aero.loads.force.y(), d.held[i].force.y()) << where;
        EXPECT_EQ(ex.record(i).aero.loads.moment.z(), d.held[i].moment.z()) << where;
        EXPECT_EQ(ex.moved(i).y, moved.position.y()) << where;
        EXPECT_EQ(ex.seen(i).yaw, seen.yaw) << where;
        // The record's relative state is that of the seen poses, with the wind at the seen car.
        const Eigen::Vector2d w = base::CrosswindField(ot.wind).velocity(seen.position.x(), seen.position.y(), t1);
        EXPECT_EQ(ex.record(i).wind.y(), w.y()) << where;
        const base::FeatureRow f = base::to_feature_row(base::car_features(ex.seen(), i, w, sc.air.density, ex.reference_length()));
        for (std::size_t k = 0; k < f.size(); ++k) EXPECT_EQ(ex.record(i).features[k], f[k]) << where << " feature " << k;
      }
      if (::testing::Test::HasFailure()) return;
    }
    // The loads moved the simulated cars, and only them.
    const double drift = std::fabs(ex.moved(0).y - ot.cars[0].y);
    if (ot.coupling == base::CouplingMode::forced) EXPECT_GT(drift, 0.1);
    else if (simulated) EXPECT_GT(drift, 1e-4);
    else EXPECT_EQ(drift, 0.0);
  }
}

TEST(Exchange, ContactIsTheFirstStepTheFootprintsOverlapAndCanEndTheRun) {
  // car2 0.9 m beside car1's centre line (car1 is 1.85 m wide), 1.5 L behind and 10 m/s faster: it
  // runs into car1's side.
  const std::string car2 = "x_over_L: -1.5, y: 0.9";
  for (const bool end : {false, true}) {
    std::string yaml = scenario_yaml("uncoupled", 0.6, car2);
    if (end) yaml.replace(yaml.find("duration: 0.6"), 13, "duration: 0.6, end_at_contact: true");
    const base::Scenario sc = io::parse_scenario(yaml, "exchange_test.yaml", std::filesystem::temp_directory_path());
    Exchange ex(sc, {});
    AnalyticAero aero(2);
    long first_overlap = -1;
    while (!ex.finished()) {
      ex.step(aero);
      if (first_overlap < 0 && base::footprints_overlap(ex.moved(0), ex.moved(1))) first_overlap = ex.steps_done();
      EXPECT_EQ(ex.contact_in_last_step(), ex.steps_done() == first_overlap);
    }
    ASSERT_GT(first_overlap, 0) << "the cars never touched";
    EXPECT_TRUE(ex.contact().happened());
    EXPECT_DOUBLE_EQ(ex.contact().time, static_cast<double>(first_overlap) * kStep);
    EXPECT_EQ(ex.contact_cars(), "car1 and car2");
    EXPECT_EQ(ex.steps_done(), end ? first_overlap : ex.total_steps());
  }
}

TEST(Exchange, DivergenceStopsTheStepWithTheCarAndTheTime) {
  const vehicle::VehicleSpec spec = vehicle_io::load_vehicle_spec(sedan());
  const std::vector<const vehicle::VehicleSpec*> specs{&spec, &spec};
  const base::Scenario sc = scenario("two-way");
  {
    Exchange ex(sc, specs);
    AnalyticAero aero(2);
    aero.diverge_at_ = 0.0105;
    EXPECT_THROW(
        while (!ex.finished()) ex.step(aero), AeroDiverged);
    EXPECT_EQ(ex.steps_done(), 10);  // the step that diverged is not counted
  }
  // Loads that are not finite make the vehicle state NaN: the exchange says which car and when.
  class NanAero final : public AeroModel {
   public:
    void place(double, std::span<const AeroInput>) override {}
    void advance(double t1) override {
      out_.loads.force.y() = t1 > 0.25 ? std::numeric_limits<double>::quiet_NaN() : 0.0;
    }
    const AeroOutput& loads(std::size_t) const override { return out_; }

   private:
    AeroOutput out_;
  } nan_aero;
  Exchange ex(sc, specs);
  try {
    while (!ex.finished()) ex.step(nan_aero);
    FAIL() << "no divergence reported";
  } catch (const VehicleDiverged& e) {
    EXPECT_NE(std::string(e.what()).find("car 'car1'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("t = 0.25"), std::string::npos) << e.what();
  }
}

TEST(Exchange, RestoredFromItsPartsItContinuesBitForBit) {
  const vehicle::VehicleSpec spec = vehicle_io::load_vehicle_spec(sedan());
  const std::vector<const vehicle::VehicleSpec*> specs{&spec, &spec};
  const base::Scenario sc = scenario("two-way");
  Exchange a(sc, specs), b(sc, specs);
  AnalyticAero aa(2), ab(2);
  for (int n = 0; n < 150; ++n) a.step(aa);
  std::vector<std::vector<double>> vehicles;
  std::vector<base::AeroLoads> held;
  for (std::size_t i = 0; i < 2; ++i) {
    vehicles.push_back(a.vehicle_model(i)->checkpoint());
    held.push_back(a.held_loads(i));
  }
  b.restore(150, vehicles, held, std::numeric_limits<double>::quiet_NaN(), "");
  EXPECT_EQ(b.steps_done(), 150);
  while (!a.finished()) {
    a.step(aa);
    b.step(ab);
    for (std::size_t i = 0; i < 2; ++i) expect_same_pose(a.record(i).pose, b.record(i).pose, "step " + std::to_string(a.steps_done()));
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_THROW(b.restore(10, std::span(vehicles).first(1), held, std::numeric_limits<double>::quiet_NaN(), ""), std::invalid_argument);
  EXPECT_THROW(b.restore(10, vehicles, held, 0.01, "car1 and car9"), std::invalid_argument);
}

}  // namespace
}  // namespace overtake::exchange
