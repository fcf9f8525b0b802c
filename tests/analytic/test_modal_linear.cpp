// The linear limit of the modal time-domain model (issue 5 "Must hold: Linear limit"): with settings.linear,
// small regular waves, the steady-state amplitude and phase of heave, pitch, roll and the midship vertical
// bending moment match the frequency-domain twin (seaway hydro --model modal) within 2 % and 3°.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <numbers>

#include "seaway/engine/modal/modal_model.hpp"
#include "test_modal_fixture.hpp"

namespace {

using namespace seaway;

double degrees(double rad) {
  return rad * 180.0 / std::numbers::pi;
}

class ModalLinearLimit : public ::testing::TestWithParam<double> {};

TEST_P(ModalLinearLimit, RegularWaveResponseMatchesTheTwin) {
  const auto vessel = test::merchant_vessel();
  const double froude = GetParam();
  const double speed = froude * std::sqrt(9.80665 * vessel.hull.length);
  const engine::ModalSimulator sim(vessel, speed, {});
  for (double heading_deg : {180.0, 150.0, 90.0, 30.0}) {
    const double beta = heading_deg * std::numbers::pi / 180.0;
    engine::RunSettings settings;
    settings.dt = 0.05;
    settings.duration = 400.0;
    settings.ramp = 40.0;
    settings.linear = true;
    const std::vector<std::string> outputs{"heave", "roll", "pitch", "vbm_x0"};
    auto workspace = sim.make_workspace();
    const double amplitude = 0.05;
    for (double omega : {0.45, 0.6, 0.8}) {
      const double we = omega - omega * omega / 9.80665 * speed * std::cos(beta);
      const auto result = sim.run_regular(amplitude, omega, beta, settings, outputs, *workspace);
      ASSERT_EQ(result.status, engine::RunStatus::completed) << result.reason;
      for (std::size_t o = 0; o < outputs.size(); ++o) {
        const auto reference = sim.transfer_function(outputs[o], omega, beta) * amplitude;
        // Roll is not excited in head and following seas: skip where the twin's roll is negligible.
        if (outputs[o] == "roll" && std::abs(reference) < 1e-6 * amplitude) continue;
        const auto measured = test::harmonic_fit(result.series[o], settings.dt, we, 200.0);
        EXPECT_NEAR(std::abs(measured) / std::abs(reference), 1.0, 0.02)
            << outputs[o] << " Fn " << froude << " heading " << heading_deg << " omega " << omega;
        EXPECT_NEAR(degrees(std::arg(measured / reference)), 0.0, 3.0)
            << outputs[o] << " Fn " << froude << " heading " << heading_deg << " omega " << omega;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(SpeedsAndHeadings, ModalLinearLimit, ::testing::Values(0.0, 0.2));

}  // namespace
