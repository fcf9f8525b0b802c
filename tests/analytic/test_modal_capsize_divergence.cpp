// Capsize or numerical divergence in the modal simulator (docs/time_domain.md "Capsize or numerical divergence";
// issue 21): a run whose time step is far too large for its stiffest term is a numerical failure, never a capsize;
// a vessel with negative GM in a beam sea capsizes, and the reason names the GZ curve's angle passed and the roll
// energy. The campaign rows take to_string(status) as the stable first word of their failure reason.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "seaway/engine/modal/modal_model.hpp"
#include "seaway/engine/vessel/hydrostatics.hpp"
#include "test_modal_fixture.hpp"

namespace {

using namespace seaway;
constexpr double pi = std::numbers::pi;

engine::SimulationResult beam_sea_run(const engine::ModalSimulator& sim, double dt, double duration) {
  engine::RunSettings settings;
  settings.dt = dt;
  settings.duration = duration;
  settings.ramp = duration < 20.0 ? 5.0 : 10.0;
  auto ws = sim.make_workspace();
  return sim.run_regular(1.0, 0.5, pi / 2, settings, std::vector<std::string>{"sway", "roll"}, *ws);
}

TEST(ModalCapsizeDivergence, StepFarTooLargeIsANumericalDivergence) {
  // A sway restraint of period 0.2 s (ω = 31.4 rad/s, half of critical damping) with dt = 0.1 s: ω dt = 3.1, where
  // Heun's amplification factor |1 + z + z²/2| at z = ω dt (−0.5 ± 0.866 i) is 2.9 with a negative real part, so
  // sway alternates in sign and grows from step to step (a numerical instability, not a motion of the ship).
  auto vessel = test::merchant_vessel();
  engine::ModalSimulatorOptions options;
  options.model.restraint_period_sway = 0.2;
  const engine::ModalSimulator sim(vessel, 0.0, options);
  const auto run = beam_sea_run(sim, 0.1, 120.0);
  ASSERT_NE(run.status, engine::RunStatus::completed);
  EXPECT_NE(run.status, engine::RunStatus::capsized) << run.reason;
  EXPECT_EQ(std::string(engine::to_string(run.status)), "numerical divergence") << run.reason;
  EXPECT_NE(run.reason.find("step frequency"), std::string::npos) << run.reason;
  EXPECT_LT(run.end_time, 60.0) << run.reason;  // found early, long before |sway| reaches the 1000 m bound
  // The same vessel and sea at dt = 0.02 s (ω dt = 0.63) completes.
  const auto fine = beam_sea_run(sim, 0.02, 15.0);
  EXPECT_EQ(fine.status, engine::RunStatus::completed) << fine.reason;
}

TEST(ModalCapsizeDivergence, NegativeGmInABeamSeaIsACapsize) {
  // KG 9.0 m instead of 7.2 m: GM = 0.365 − 1.8 = −1.4 m (examples/merchant_lewis.toml), GZ < 0 at small heel.
  auto spec = engine::read_vessel_file(std::string(SEAWAY_SOURCE_DIR) + "/examples/merchant_lewis.toml");
  spec.stations = 21;
  spec.kg = 9.0;
  spec.gm.reset();
  const auto vessel = engine::build_vessel(spec);
  const auto gz = engine::gz_curve(vessel.hull, vessel.mass.kg, {2.0 * pi / 180.0});
  ASSERT_LT(gz[0].gz, 0.0);  // negative initial stability
  const engine::ModalSimulator sim(vessel, 0.0, {});
  const auto run = beam_sea_run(sim, 0.05, 300.0);
  ASSERT_EQ(run.status, engine::RunStatus::capsized) << run.reason;
  EXPECT_EQ(std::string(engine::to_string(run.status)), "capsize");
  EXPECT_NE(run.reason.find("deg passed"), std::string::npos) << run.reason;
  EXPECT_NE(run.reason.find("roll energy"), std::string::npos) << run.reason;
  EXPECT_NE(run.reason.find("at t = "), std::string::npos) << run.reason;
  // The angle passed is the GZ curve's vanishing angle when below the 60° capsize angle.
  const double vanishing = sim.vanishing_angle();
  if (std::isfinite(vanishing) && vanishing < pi / 3) {
    EXPECT_NE(run.reason.find("vanishing stability"), std::string::npos) << run.reason;
  }
}

TEST(ModalCapsizeDivergence, VanishingAngleOfTheExampleMatchesItsGzCurve) {
  // The angle of vanishing stability is the zero of the vessel's own GZ curve (vessel/hydrostatics.hpp): GZ is
  // positive 1° below it and negative 1° above it.
  const auto vessel = test::merchant_vessel();
  const engine::ModalSimulator sim(vessel, 0.0, {});
  const double v = sim.vanishing_angle();
  ASSERT_TRUE(v > 0.0 && v < pi / 2) << v;
  const auto gz = engine::gz_curve(vessel.hull, vessel.mass.kg, {v - pi / 180.0, v + pi / 180.0});
  EXPECT_GT(gz[0].gz, 0.0);
  EXPECT_LT(gz[1].gz, 0.0);
}

}  // namespace
