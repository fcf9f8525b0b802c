// Irregular linear limit of the modal time-domain model (issue 5 "Must hold: Irregular linear"): with
// settings.linear in a JONSWAP sea, the response variance of heave, pitch and midship VBM over many
// realizations matches ∫|H|² S dω with the twin's transfer functions within 3 Monte Carlo standard errors
// (plus 3 % for the linear-limit tolerance of 2 % in amplitude and the kept energy fraction).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "seaway/engine/modal/modal_model.hpp"
#include "seaway/spectra/parametric_spectra.hpp"
#include "test_modal_fixture.hpp"

namespace {

using namespace seaway;

TEST(ModalIrregular, LinearVarianceMatchesTheSpectralIntegral) {
  const auto vessel = test::merchant_vessel(15, 0.05);
  const double speed = 4.0, beta = std::numbers::pi;
  const engine::ModalSimulator sim(vessel, speed, {});
  const spectra::Jonswap spectrum(4.0, 10.0, 3.3, spectra::JonswapNormalisation::exact);
  spectra::DiscretisationSettings discretisation;
  discretisation.repeat_period = 1800.0;
  engine::RunSettings settings;
  settings.dt = 0.05;
  settings.duration = 1800.0;
  settings.ramp = 20.0;
  settings.linear = true;
  const std::vector<std::string> outputs{"heave", "pitch", "vbm_x0"};
  const double transient = 300.0;
  // Reference: ∫|H|² S dω by the trapezoidal rule on 0.2..2.0 rad/s (S(0.2) and S(2.0) are < 1e-4 of the peak).
  std::array<double, 3> expected{};
  const int nodes = 91;
  for (int i = 0; i < nodes; ++i) {
    const double w = 0.2 + 1.8 * i / (nodes - 1), weight = (i == 0 || i == nodes - 1 ? 0.5 : 1.0) * 1.8 / (nodes - 1);
    const auto r = sim.sections().response(w, beta, speed);
    const std::array<std::complex<double>, 3> h{r.rao(2), r.rao(4), r.loads[1][3]};
    for (std::size_t o = 0; o < 3; ++o) expected[o] += weight * std::norm(h[o]) * spectrum.density(w);
  }
  const int realizations = 12;
  std::array<double, 3> sum{}, sum2{};
  auto ws = sim.make_workspace();
  for (int n = 0; n < realizations; ++n) {
    engine::SeaCase sea;
    sea.realization = spectra::draw_realization(spectrum, spectra::LongCrested(), discretisation,
                                                kernels::RealizationRng(7, 0, std::uint32_t(n)));
    sea.heading = beta;
    sea.repeat_period = discretisation.repeat_period;
    const auto result = sim.run(sea, settings, outputs, *ws);
    ASSERT_EQ(result.status, engine::RunStatus::completed);
    for (std::size_t o = 0; o < 3; ++o) {
      double m = 0, m2 = 0, count = 0;
      for (std::size_t j = 0; j < result.series[o].size(); ++j) {
        if (double(j) * settings.dt < transient) continue;
        m += result.series[o][j], m2 += result.series[o][j] * result.series[o][j], count += 1;
      }
      const double variance = m2 / count - (m / count) * (m / count);
      sum[o] += variance, sum2[o] += variance * variance;
    }
  }
  for (std::size_t o = 0; o < 3; ++o) {
    const double mean = sum[o] / realizations;
    const double se = std::sqrt((sum2[o] / realizations - mean * mean) / (realizations - 1));
    std::printf("%s: mean variance %.6g, spectral %.6g, standard error %.3g\n", outputs[o].c_str(), mean, expected[o],
                se);
    EXPECT_NEAR(mean, expected[o], 3.0 * se + 0.03 * expected[o])
        << outputs[o] << " mean " << mean << " expected " << expected[o] << " se " << se;
  }
}

// The default Heun stepper against classical RK4 (docs/time_domain.md "Model and stepper"): the weakly nonlinear
// model in a steep oblique JONSWAP sea (Hs 5 m, Tp 11 s, 150°, 5 m/s), the same realization with both schemes.
// Both are 2nd order with the memory; at dt = 0.05 s their difference is the stepper's own error, which is
// O((ω dt)²) ≈ 1e-3 of the response at wave frequencies (measured: standard deviations within 0.07 %, RMS of
// the difference series ≤ 0.19 % of the standard deviation). Asserted: 0.2 % and 1 %, every default output.
TEST(ModalIrregular, HeunAndRungeKutta4AgreeInASteepObliqueSea) {
  const auto vessel = test::merchant_vessel(15, 0.05);
  engine::ModalSimulatorOptions heun_options, rk4_options;
  heun_options.integrator = engine::StepperKind::heun;
  rk4_options.integrator = engine::StepperKind::runge_kutta4;
  const engine::ModalSimulator heun(vessel, 5.0, heun_options), rk4(vessel, 5.0, rk4_options);
  const engine::SeaCase sea = test::jonswap_sea(5.0, 11.0, 150.0, 1200.0, kernels::RealizationRng(3, 0, 0));
  engine::RunSettings settings;
  settings.dt = 0.05;
  settings.duration = 900.0;
  settings.ramp = 20.0;
  auto ws = heun.make_workspace();
  const auto a = heun.run(sea, settings, {}, *ws);
  const auto b = rk4.run(sea, settings, {}, *ws);
  ASSERT_EQ(a.status, engine::RunStatus::completed) << a.reason;
  ASSERT_EQ(b.status, engine::RunStatus::completed) << b.reason;
  ASSERT_EQ(a.names, b.names);
  const auto first = static_cast<std::size_t>(100.0 / settings.dt);  // after the ramp and the start transient
  for (std::size_t o = 0; o < a.series.size(); ++o) {
    if (a.names[o] == "surge" || a.names[o] == "yaw" || a.names[o] == "sway") continue;  // soft-restrained drift
    double ma = 0, mb = 0, count = 0;
    for (std::size_t j = first; j < a.series[o].size(); ++j) ma += a.series[o][j], mb += b.series[o][j], count += 1;
    ma /= count, mb /= count;
    double va = 0, vb = 0, vd = 0;
    for (std::size_t j = first; j < a.series[o].size(); ++j) {
      const double da = a.series[o][j] - ma, db = b.series[o][j] - mb;
      va += da * da, vb += db * db, vd += (da - db) * (da - db);
    }
    const double sa = std::sqrt(va / count), sb = std::sqrt(vb / count), sd = std::sqrt(vd / count);
    std::printf("%-10s std Heun %.6g, RK4 %.6g (ratio %.5f); RMS difference / std %.2e\n", a.names[o].c_str(), sa, sb,
                sa / sb, sd / sb);
    EXPECT_NEAR(sa / sb, 1.0, 2e-3) << a.names[o];
    EXPECT_LT(sd, 0.01 * sb) << a.names[o];
  }
}

}  // namespace
