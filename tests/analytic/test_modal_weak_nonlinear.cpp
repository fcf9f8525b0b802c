// The weakly nonlinear modal model in small waves (issue 5): its nonlinear parts (hydrostatics and the
// hydrostatic share of the incident pressure on the instantaneous section clipped at the local incident
// surface, rigid-body kinematics, quadratic roll damping off here) differ from the linear model only at second
// order in the wave amplitude, so in small regular waves the nonlinear model's steady response must approach
// the frequency-domain twin (seaway hydro --model modal) like the linear limit does. Reference: the twin, and
// the argument that the nonlinear-minus-linear difference is O(ε) relative (ε = A/T ≈ 0.003 here).
// Beam and oblique seas check the lateral part of the clipped hydrostatics: the pressure ρg(ζ0 + s y − z)
// of a wave of local transverse slope s pushes the section sideways with −ρ g A s at its centroid, which the
// linear model carries through −ρg∫(ζ0 + s y) n dl on the mean contour.
#include <gtest/gtest.h>

#include <span>

#include <Eigen/Dense>

#include <cmath>
#include <numbers>

#include "seaway/engine/modal/modal_model.hpp"
#include "test_modal_fixture.hpp"

namespace {

using namespace seaway;

TEST(ModalWeakNonlinearity, SmallBeamAndObliqueWavesApproachTheTwin) {
  const auto vessel = test::merchant_vessel();
  const engine::ModalSimulator sim(vessel, 0.0, {});
  engine::RunSettings settings;
  settings.dt = 0.05;
  settings.duration = 400.0;
  settings.ramp = 40.0;
  settings.linear = false;
  const std::vector<std::string> outputs{"sway", "heave", "roll", "pitch", "vbm_x0", "hbm_x0"};
  auto workspace = sim.make_workspace();
  double vbm_still = 0;
  for (const auto& [name, value] : sim.still_water_loads()) {
    if (name == "vbm_x0") vbm_still = value;
  }
  const double amplitude = 0.02;
  for (double heading_deg : {90.0, 120.0, 150.0}) {
    const double beta = heading_deg * std::numbers::pi / 180.0;
    for (double omega : {0.6, 0.8}) {
      const auto result = sim.run_regular(amplitude, omega, beta, settings, outputs, *workspace);
      ASSERT_EQ(result.status, engine::RunStatus::completed) << result.reason;
      for (std::size_t o = 0; o < outputs.size(); ++o) {
        // The twin on the kernels' frequency grid (transfer_functions): the same interpolated a', b' and
        // radiation potentials as the time-domain model's memory kernels, so the difference is the nonlinearity.
        auto reference = sim.transfer_functions(std::span(&outputs[o], 1), omega, beta)[0] * amplitude;
        // The nonlinear model reports the loads in body axes (docs/time_domain.md "Sectional loads"),
        // M_b = Rᵀ M, so at roll φ its horizontal bending moment carries −φ M_y of the still-water vertical
        // moment, a first-order term the linear model (in the mean axes) leaves out: added to the reference.
        if (outputs[o] == "hbm_x0") reference -= sim.transfer_function("roll", omega, beta) * amplitude * vbm_still;
        const auto measured = test::harmonic_fit(result.series[o], settings.dt, omega, 200.0);
        // 2 % and 3°, the linear limit's tolerances (issue 5): roll in beam seas off resonance (RAO ≈ 2e-3
        // rad/m) is the small residual of wave moments each ≈ 20× larger, so it checks that the clip's
        // first-order part and the synthesised FK cancel exactly (dynamic_froude_krylov); all are within 1.5 %.
        const double tolerance = 0.02;
        EXPECT_NEAR(std::abs(measured) / std::abs(reference), 1.0, tolerance)
            << outputs[o] << " heading " << heading_deg << " omega " << omega << ": " << std::abs(measured)
            << " against " << std::abs(reference);
        EXPECT_NEAR(std::arg(measured / reference) * 180.0 / std::numbers::pi, 0.0, 3.0)
            << outputs[o] << " heading " << heading_deg << " omega " << omega;
      }
    }
  }
}

}  // namespace
