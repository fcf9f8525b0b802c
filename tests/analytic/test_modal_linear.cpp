// The linear limit of the modal time-domain model (issue 5 "Must hold: Linear limit"): with settings.linear,
// small regular waves, the steady-state amplitude and phase of heave, pitch, roll and the midship vertical
// bending moment match the frequency-domain twin (seaway hydro --model modal) within 2 % and 3° (plus 0.2 % of the
// output's largest amplitude for small remainders, below).
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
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
    // Each output's scale: its largest twin amplitude over the frequencies of this heading and of head seas. Small
    // remainders of cancelling forces (beam-sea pitch and VBM of the near-symmetric hull, a few % of their head-sea
    // values) are compared within 0.2 % of that scale in addition to 2 % and 3° of their own value: there the
    // twin's interpolated a', b' and potentials (transfer_functions) and the exact close-fit solves of regular
    // waves differ by that much.
    std::vector<double> scale(outputs.size(), 0.0);
    for (double b : {beta, std::numbers::pi}) {
      for (double omega : {0.45, 0.6, 0.8}) {
        const auto h = sim.transfer_functions(outputs, omega, b);
        for (std::size_t o = 0; o < outputs.size(); ++o) scale[o] = std::max(scale[o], std::abs(h[o]));
      }
    }
    for (double omega : {0.45, 0.6, 0.8}) {
      const double we = omega - omega * omega / 9.80665 * speed * std::cos(beta);
      const auto result = sim.run_regular(amplitude, omega, beta, settings, outputs, *workspace);
      ASSERT_EQ(result.status, engine::RunStatus::completed) << result.reason;
      for (std::size_t o = 0; o < outputs.size(); ++o) {
        const auto reference = sim.transfer_function(outputs[o], omega, beta) * amplitude;
        // Roll is not excited in head and following seas: skip where the twin's roll is negligible.
        if (outputs[o] == "roll" && std::abs(reference) < 1e-6 * amplitude) continue;
        const auto measured = test::harmonic_fit(result.series[o], settings.dt, we, 200.0);
        const double floor = 0.002 * scale[o] * amplitude / std::abs(reference);  // relative to the value
        EXPECT_NEAR(std::abs(measured) / std::abs(reference), 1.0, 0.02 + floor)
            << outputs[o] << " Fn " << froude << " heading " << heading_deg << " omega " << omega;
        EXPECT_NEAR(degrees(std::arg(measured / reference)), 0.0, 3.0 + degrees(floor))
            << outputs[o] << " Fn " << froude << " heading " << heading_deg << " omega " << omega;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(SpeedsAndHeadings, ModalLinearLimit, ::testing::Values(0.0, 0.2));

}  // namespace
