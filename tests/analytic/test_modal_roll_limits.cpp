// The weakly nonlinear roll of the modal model on the case of issue 21 (examples/merchant_lewis.toml, JONSWAP
// Tp 8 s, long-crested, 135°, 7.72 m/s, seed 5; docs/time_domain.md "Capsize or numerical divergence"):
//  - the small-sea limit: the nonlinear roll tends to the linear one as Hs → 0, at second order: the part of the
//    roll the nonlinear model adds, std(φ_nl − φ_lin), is a second-order response (∝ Hs²) against the first-order
//    φ_lin (∝ Hs), so their ratio halves when Hs halves (reference: the perturbation expansion of a weakly
//    nonlinear system, x = ε x₁ + ε² x₂ + …);
//  - convergence in dt: halving the default dt changes the roll standard deviation by less than 2 % (with and
//    without --fk-instantaneous, Hs 2 m).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "seaway/engine/modal/modal_model.hpp"
#include "seaway/spectra/parametric_spectra.hpp"
#include "test_modal_fixture.hpp"

namespace {

using namespace seaway;
constexpr double pi = std::numbers::pi;

engine::SeaCase issue_sea(double hs) {
  spectra::DiscretisationSettings discretisation;
  discretisation.repeat_period = 1200.0;
  engine::SeaCase sea;
  const spectra::Jonswap spectrum(hs, 8.0, 3.3, spectra::JonswapNormalisation::dnv);
  sea.realization =
      spectra::draw_realization(spectrum, spectra::LongCrested(), discretisation, kernels::RealizationRng(5, 0, 0));
  sea.heading = 135.0 * pi / 180.0;
  sea.repeat_period = discretisation.repeat_period;
  return sea;
}

std::vector<double> roll(const engine::ModalSimulator& sim, double hs, bool linear, double dt, double duration) {
  engine::RunSettings settings;
  settings.dt = dt, settings.duration = duration, settings.ramp = 20.0, settings.linear = linear;
  auto ws = sim.make_workspace();
  auto result = sim.run(issue_sea(hs), settings, std::vector<std::string>{"roll"}, *ws);
  EXPECT_EQ(result.status, engine::RunStatus::completed) << result.reason;
  std::vector<double> out;
  for (std::size_t j = 0; j < result.series[0].size(); ++j) {
    if (double(j) * dt >= 100.0) out.push_back(result.series[0][j]);  // after the transient
  }
  return out;
}

double std_dev(const std::vector<double>& x) {
  double m = 0, m2 = 0;
  for (double v : x) m += v, m2 += v * v;
  m /= double(x.size());
  return std::sqrt(m2 / double(x.size()) - m * m);
}

TEST(ModalRollLimits, NonlinearRollTendsToLinearAtSecondOrderInHs) {
  const auto vessel = test::merchant_vessel();
  const engine::ModalSimulator sim(vessel, 7.72, {});
  std::vector<double> excess;
  for (const double hs : {0.04, 0.02, 0.01}) {
    const auto nl = roll(sim, hs, false, 0.05, 600.0), lin = roll(sim, hs, true, 0.05, 600.0);
    ASSERT_EQ(nl.size(), lin.size());
    std::vector<double> d(nl.size());
    for (std::size_t j = 0; j < nl.size(); ++j) d[j] = nl[j] - lin[j];
    excess.push_back(std_dev(d) / std_dev(lin));
    std::printf("Hs %.3f m: std(nl - lin)/std(lin) = %.5f, std(nl)/std(lin) = %.5f\n", hs, excess.back(),
                std_dev(nl) / std_dev(lin));
  }
  // Halving Hs halves the relative excess (second order); the ratio nonlinear / linear tends to 1.
  EXPECT_NEAR(excess[0] / excess[1], 2.0, 0.2);
  EXPECT_NEAR(excess[1] / excess[2], 2.0, 0.2);
  EXPECT_LT(excess[2], excess[1]);
}

TEST(ModalRollLimits, HalvingDtChangesRollStdLessThanTwoPercent) {
  const auto vessel = test::merchant_vessel();
  engine::ModalSimulatorOptions on;
  on.fk_instantaneous = true;
  for (const bool fk : {false, true}) {
    const engine::ModalSimulator sim(vessel, 7.72, fk ? on : engine::ModalSimulatorOptions{});
    const double coarse = std_dev(roll(sim, 2.0, false, 0.05, 400.0));
    const double fine = std_dev(roll(sim, 2.0, false, 0.025, 400.0));
    std::printf("fk %d: roll std %.6g rad (dt 0.05 s), %.6g (0.025 s)\n", int(fk), coarse, fine);
    EXPECT_NEAR(fine, coarse, 0.02 * coarse) << "fk " << fk;
  }
}

}  // namespace
