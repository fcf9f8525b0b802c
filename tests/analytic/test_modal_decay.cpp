// Calm-water behaviour of the modal time-domain model (issue 5 "Must hold: Calm water", "Time step",
// "Bitwise reproducibility"): free heave, pitch and roll decays against the free decay the frequency-domain twin
// predicts (the inverse Fourier transform of its H(ω), engine/modal_decay.hpp), the roll damping against the
// input fraction, the return to the hydrostatic equilibrium of the hydrostatics module, the dt convergence
// order and bitwise reproducible runs.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <thread>

#include "seaway/engine/vessel/hydrostatics.hpp"
#include "seaway/engine/modal/modal_decay.hpp"
#include "seaway/engine/modal/modal_model.hpp"
#include "seaway/kernels/error.hpp"
#include "test_modal_fixture.hpp"

namespace {

using namespace seaway;
using Complex = std::complex<double>;

// Period and decay rate of a free decay: the mean spacing of the first `cycles` + 1 up-crossings of zero
// (linear interpolation between samples) and the log decrement of the positive peaks over the same cycles
// (σ = ln(x_0/x_m)/(m T)). Both series of a comparison go through this same estimator.
struct Decay {
  double period = 0, rate = 0;
};
Decay measure(const std::vector<double>& x, double dt, int cycles) {
  std::vector<double> crossings, peaks;
  for (std::size_t j = 1; j + 1 < x.size(); ++j) {
    if (x[j - 1] < 0.0 && x[j] >= 0.0) crossings.push_back((double(j - 1) + x[j - 1] / (x[j - 1] - x[j])) * dt);
    if (x[j] > x[j - 1] && x[j] >= x[j + 1] && x[j] > 0) peaks.push_back(x[j]);
  }
  Decay d;
  if (int(crossings.size()) <= cycles || int(peaks.size()) <= cycles) return d;
  d.period = (crossings[std::size_t(cycles)] - crossings[0]) / cycles;
  d.rate = std::log(peaks[0] / peaks[std::size_t(cycles)]) / (cycles * d.period);
  return d;
}

TEST(ModalDecay, TwinSystemIsTheOneTheResponseSolves) {
  // modal_system() rebuilds S(ω) from the twin's A, B and its constant parts; S·X must give back the exciting
  // force for the twin's own RAO X (ModalSections::response), else the decay prediction is not the twin's.
  const auto vessel = test::merchant_vessel(21, 0.05);
  const engine::ModalSections sections(vessel, {});
  for (double beta : {std::numbers::pi, 0.5 * std::numbers::pi, 0.75 * std::numbers::pi}) {
    for (double omega : {0.3, 0.9, 1.5}) {
      const auto r = sections.response(omega, beta, 0.0);
      const engine::Vector6cd residual = engine::modal_system(sections, omega) * r.rao - r.excitation;
      EXPECT_LT(residual.norm(), 1e-9 * r.excitation.norm()) << "omega " << omega << " beta " << beta;
    }
  }
  // Invalid quadrature settings are refused before any work (docs/conventions.md message format).
  auto message = [&](const engine::FreeDecayOptions& o) {
    try {
      const engine::TwinFreeDecay twin(sections, o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message({0.0, 0.04, 0.0}), "command line: d_omega = 0: not positive; allowed: d_omega > 0 rad/s");
  EXPECT_EQ(message({0.002, -1.0, 0.0}),
            "command line: coefficient_step = -1: not positive; allowed: coefficient_step > 0 rad/s");
  EXPECT_EQ(message({0.002, 0.04, -2.0}), "command line: omega_max = -2: negative; allowed: omega_max >= 0 rad/s");
}

TEST(ModalDecay, HeavePitchAndRollDecaysMatchTheTwinsFreeDecay) {
  // The prediction of the frequency-domain model is the free decay it implies: the twin released from the
  // same offset at rest, x(t) = −(2/π)∫ Im[H(ω)] S(0) x0 / ω cos ωt dω (engine/modal_decay.hpp), the exact linear
  // solution with A(ω), B(ω). Its period and decay rate are measured with the same estimator as the
  // time-domain run's. (The root of det S(ω) with A, B taken at Re ω is not that decay: for heave it gives
  // 6.67 s against the decay's 6.38 s, docs/time_domain.md "Modal simulator: free decays".)
  const auto vessel = test::merchant_vessel(21, 0.05);
  engine::RunSettings settings;
  settings.dt = 0.05;
  settings.ramp = 1.0;
  settings.linear = true;
  std::unique_ptr<engine::TwinFreeDecay> twin;
  struct Case {
    int dof;
    double offset;
    const char* name;
    int cycles;       // up-crossings used: while the amplitude is above ~5 % of the offset
    double duration;  // [s]
  };
  for (const Case& c :
       {Case{2, 0.3, "heave", 3, 80.0}, Case{4, 0.005, "pitch", 3, 80.0}, Case{3, 0.1, "roll", 5, 200.0}}) {
    engine::ModalSimulatorOptions options;
    options.initial.assign(12, 0.0);
    options.initial[std::size_t(c.dof)] = c.offset;
    const engine::ModalSimulator sim(vessel, 0.0, options);
    if (!twin) twin = std::make_unique<engine::TwinFreeDecay>(sim.sections());
    auto ws = sim.make_workspace();
    settings.duration = c.duration;
    // A calm sea: a regular wave of zero amplitude is refused, so a vanishing one is used.
    const auto result = sim.run_regular(1e-12, 0.5, std::numbers::pi, settings, {{c.name}}, *ws);
    ASSERT_EQ(result.status, engine::RunStatus::completed);
    const auto& td = result.series[0];
    engine::Vector6d x0 = engine::Vector6d::Zero();
    x0(c.dof) = c.offset;
    const auto fd6 = twin->decay(x0, settings.dt, td.size());
    std::vector<double> fd(fd6.size());
    for (std::size_t j = 0; j < fd.size(); ++j) fd[j] = fd6[j](c.dof);
    // The quadrature gives back the offset at t = 0 (x(0) = H(0) S(0) x0 = x0).
    EXPECT_NEAR(fd[0] / c.offset, 1.0, 1e-4) << c.name;
    const auto a = measure(td, settings.dt, c.cycles), b = measure(fd, settings.dt, c.cycles);
    ASSERT_GT(b.period, 0.0) << c.name;
    // Issue 5: the natural period within 2 %; the decay rate within 2 % as well.
    EXPECT_NEAR(a.period / b.period, 1.0, 0.02) << c.name << " period " << a.period << " s vs " << b.period;
    EXPECT_NEAR(a.rate / b.rate, 1.0, 0.02) << c.name << " rate " << a.rate << " 1/s vs " << b.rate;
    // The whole record: within 1 % of the offset at every sample (the period alone would not show a wrong
    // amplitude or a slow drift).
    double worst = 0;
    for (std::size_t j = 0; j < td.size(); ++j) worst = std::max(worst, std::abs(td[j] - fd[j]));
    EXPECT_LT(worst, 0.01 * c.offset) << c.name;
    RecordProperty(std::string(c.name) + "_period_td", std::to_string(a.period));
    RecordProperty(std::string(c.name) + "_period_twin", std::to_string(b.period));
    std::printf(
        "%s: period %.5f s (time domain) vs %.5f s (twin), %+.3f %%; rate %.5f vs %.5f 1/s; max |diff| "
        "%.3g of the offset\n",
        c.name, a.period, b.period, 100.0 * (a.period / b.period - 1.0), a.rate, b.rate, worst / c.offset);
    if (c.dof == 3) {
      // The roll damping is the input fraction ζ1 = 0.05 plus the (small) wave damping: ζ from the
      // log decrement δ = σT, ζ = δ/√(4π² + δ²), minus the wave part B44(ω)/(2√((I44 + A44(ω)) C44)) of the
      // twin at the decay's frequency.
      const double delta = a.rate * a.period,
                   zeta = delta / std::sqrt(4.0 * std::numbers::pi * std::numbers::pi + delta * delta);
      const double w = 2.0 * std::numbers::pi / a.period;
      const auto r = sim.sections().response(w, 0.5 * std::numbers::pi, 0.0);
      const double inertia = sim.sections().mass()(3, 3) + r.added_mass(3, 3);
      const double zeta_wave = r.damping(3, 3) / (2.0 * std::sqrt(inertia * sim.sections().restoring()(3, 3)));
      std::printf("roll: zeta %.5f, wave part %.5f, viscous %.5f (input 0.05)\n", zeta, zeta_wave, zeta - zeta_wave);
      EXPECT_NEAR(zeta - zeta_wave, 0.05, 0.001);
    }
  }
}

// The extinction curve of a roll decay: per half cycle between successive extrema φ_n, φ_n+1 (|φ| > 0.01 rad)
// of mean φm, the straight-line fit Δφ/φm = a + b φm (least squares).
struct Extinction {
  double a = 0, b = 0, omega = 0;  // intercept [-], slope [1/rad], mean frequency π/(half period) [rad/s]
  std::size_t extrema = 0;
};
Extinction extinction(const std::vector<double>& x, double dt) {
  std::vector<double> extrema, times;
  for (std::size_t j = 1; j + 1 < x.size(); ++j) {
    if ((x[j] - x[j - 1]) * (x[j + 1] - x[j]) < 0.0 && std::abs(x[j]) > 0.01) {
      extrema.push_back(std::abs(x[j]));
      times.push_back(double(j) * dt);
    }
  }
  Extinction e;
  e.extrema = extrema.size();
  if (extrema.size() < 3) return e;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = double(extrema.size() - 1);
  for (std::size_t i = 0; i + 1 < extrema.size(); ++i) {
    const double m = 0.5 * (extrema[i] + extrema[i + 1]), y = (extrema[i] - extrema[i + 1]) / m;
    sx += m, sy += y, sxx += m * m, sxy += m * y;
  }
  e.b = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  e.a = (sy - e.b * sx) / n;
  e.omega = std::numbers::pi / ((times.back() - times.front()) / n);
  return e;
}

TEST(ModalDecay, QuadraticRollDampingFollowsTheEquivalentLinearisation) {
  // Nonlinear roll decays from 0.15 rad with ζ1 = 0.05 and ζ2 = 0.5 or 0 (moment ζ2 (I44 + A44) |φ̇|φ̇). The
  // energy balance of the equivalent linearisation (B_eq = (8/3π) ω φa B2; Himeno 1981, the extinction
  // curve) gives per half cycle Δφ/φm = a + b φm with a = 2 tanh(πζ/(2√(1 − ζ²))) (linear: φ_n+1/φ_n =
  // e^{−σT/2}; ζ = ζ1 plus the twin's wave damping) and b = (4/3) ζ2 from the quadratic term. The run with
  // ζ2 = 0 gives the slope the large-angle hydrostatics alone produce; the difference is the quadratic part.
  const double zeta1 = 0.05, zeta2 = 0.5;
  engine::RunSettings settings;
  settings.dt = 0.05;
  settings.duration = 160.0;
  settings.ramp = 1.0;
  std::array<Extinction, 2> fits;
  double zeta = 0;
  for (int q = 0; q < 2; ++q) {
    engine::ModalSimulatorOptions options;
    options.initial.assign(12, 0.0);
    options.initial[3] = 0.15;
    const engine::ModalSimulator sim(test::merchant_vessel(21, zeta1, q == 0 ? 0.0 : zeta2), 0.0, options);
    auto ws = sim.make_workspace();
    const auto result = sim.run_regular(1e-12, 0.5, std::numbers::pi, settings, {{"roll"}}, *ws);
    ASSERT_EQ(result.status, engine::RunStatus::completed);
    fits[std::size_t(q)] = extinction(result.series[0], settings.dt);
    ASSERT_GE(fits[std::size_t(q)].extrema, 6u);
    const auto r = sim.sections().response(fits[std::size_t(q)].omega, 0.5 * std::numbers::pi, 0.0);
    const double inertia = sim.sections().mass()(3, 3) + r.added_mass(3, 3);
    zeta = zeta1 + r.damping(3, 3) / (2.0 * std::sqrt(inertia * sim.sections().restoring()(3, 3)));
    std::printf("zeta2 = %.2f: extinction a = %.5f, b = %.5f over %zu extrema; B2/(I44 + A44) = %.5f\n",
                q == 0 ? 0.0 : zeta2, fits[std::size_t(q)].a, fits[std::size_t(q)].b, fits[std::size_t(q)].extrema,
                sim.sections().roll_damping_quadratic() / inertia);
  }
  const double a = 2.0 * std::tanh(std::numbers::pi * zeta / (2.0 * std::sqrt(1.0 - zeta * zeta)));
  std::printf("expected a = %.5f, quadratic slope %.5f; measured %.5f\n", a, 4.0 / 3.0 * zeta2, fits[1].b - fits[0].b);
  EXPECT_NEAR(fits[0].a / a, 1.0, 0.05);
  EXPECT_NEAR(fits[1].a / a, 1.0, 0.05);
  EXPECT_NEAR((fits[1].b - fits[0].b) / (4.0 / 3.0 * zeta2), 1.0, 0.05);
  // Brute force of the linearisation's own error: φ̈ + 2ζω φ̇ + ζ2 |φ̇|φ̇ + ω²φ = 0 from 0.15 rad (RK4, dt/5),
  // through the same fit: the quadratic slope of the model within 2 % of this one's.
  const double w = fits[1].omega / std::sqrt(1.0 - zeta * zeta), h = settings.dt / 5.0;
  auto rate = [&](double p, double v) { return -2.0 * zeta * w * v - zeta2 * std::abs(v) * v - w * w * p; };
  std::vector<double> x;
  double p = 0.15, v = 0.0;
  for (std::size_t j = 0; j <= std::size_t(settings.duration / h); ++j) {
    if (j % 5 == 0) x.push_back(p);
    const double k1p = v, k1v = rate(p, v);
    const double k2p = v + 0.5 * h * k1v, k2v = rate(p + 0.5 * h * k1p, v + 0.5 * h * k1v);
    const double k3p = v + 0.5 * h * k2v, k3v = rate(p + 0.5 * h * k2p, v + 0.5 * h * k2v);
    const double k4p = v + h * k3v, k4v = rate(p + h * k3p, v + h * k3v);
    p += h / 6.0 * (k1p + 2.0 * k2p + 2.0 * k3p + k4p), v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
  }
  const auto sdof = extinction(x, settings.dt);
  std::printf("one-degree-of-freedom brute force: a = %.5f, b = %.5f\n", sdof.a, sdof.b);
  EXPECT_NEAR((fits[1].b - fits[0].b) / sdof.b, 1.0, 0.02);
  EXPECT_NEAR(fits[1].a / sdof.a, 1.0, 0.02);
}

TEST(ModalDecay, ReturnsToTheHydrostaticEquilibrium) {
  // Released from 0.3 m heave, 2° roll and 0.3° pitch, the nonlinear model settles at the calm-water floating
  // position of the hydrostatics module (`seaway hydrostatics`: the free-trim equilibrium at zero heel of
  // gz_curve_free_trim, at the displacement ∇ the vessel is built for): heave −level, pitch = trim, roll 0.
  const auto vessel = test::merchant_vessel(21, 0.1);
  const auto equilibrium = engine::gz_curve_free_trim(vessel.hull, vessel.mass.kg, vessel.mass.lcg, {0.0}).front();
  const auto hydro = engine::compute_hydrostatics(vessel.hull, vessel.mass.kg);
  engine::ModalSimulatorOptions options;
  options.initial.assign(12, 0.0);
  options.initial[2] = 0.3, options.initial[3] = 2.0 * std::numbers::pi / 180, options.initial[4] = 0.005;
  const engine::ModalSimulator sim(vessel, 0.0, options);
  // The vessel floats at its displacement: ρ∇ = m (0.1 %).
  EXPECT_NEAR(sim.sections().strip().rho() * hydro.volume / vessel.mass.mass, 1.0, 1e-3);
  engine::RunSettings settings;
  settings.dt = 0.05;
  settings.duration = 300.0;
  settings.ramp = 1.0;
  auto ws = sim.make_workspace();
  const auto result = sim.run_regular(1e-12, 0.5, std::numbers::pi, settings, {{"heave", "roll", "pitch"}}, *ws);
  ASSERT_EQ(result.status, engine::RunStatus::completed);
  // The mean over the last two roll periods (2 × 22 s) removes what is left of the oscillation.
  auto tail_mean = [&](std::size_t o) {
    const auto& x = result.series[o];
    const std::size_t n = std::size_t(44.0 / settings.dt);
    double sum = 0;
    for (std::size_t j = x.size() - n; j < x.size(); ++j) sum += x[j];
    return sum / double(n);
  };
  std::printf("settled: heave %.4g m (expected %.4g), roll %.4g rad, pitch %.4g rad (expected %.4g)\n", tail_mean(0),
              -equilibrium.level, tail_mean(1), tail_mean(2), equilibrium.trim);
  EXPECT_NEAR(tail_mean(0), -equilibrium.level, 1e-4);  // heave [m]: 0.03 % of the offset
  EXPECT_NEAR(tail_mean(1), 0.0, 1e-5);                 // roll [rad]: 0.03 % of the offset
  EXPECT_NEAR(tail_mean(2), equilibrium.trim, 2e-6);    // pitch [rad]: 0.04 % of the offset
}

TEST(ModalDecay, TimeStepConvergenceShowsSecondOrder) {
  // Heave decay at dt, dt/2, dt/4: the error ratio e(dt)/e(dt/2) against the dt/4 run tends to 2^p; the
  // stepper with memory is second order (docs/time_domain.md "Integrator").
  const auto vessel = test::merchant_vessel(21, 0.05);
  engine::ModalSimulatorOptions options;
  options.initial.assign(12, 0.0);
  options.initial[2] = 0.3;
  const engine::ModalSimulator sim(vessel, 0.0, options);
  auto ws = sim.make_workspace();
  std::vector<double> at_end;
  for (double dt : {0.1, 0.05, 0.025}) {
    engine::RunSettings settings;
    settings.dt = dt;
    settings.duration = 20.0;
    settings.ramp = 1.0;
    settings.linear = true;
    const auto r = sim.run_regular(1e-12, 0.5, std::numbers::pi, settings, {{"heave"}}, *ws);
    at_end.push_back(r.series[0][std::size_t(std::llround(12.0 / dt))]);
  }
  const double ratio = std::abs(at_end[0] - at_end[2]) / std::abs(at_end[1] - at_end[2]);
  // Richardson with the finest as reference: ratio = (2^p·... ) ≈ (4^p − 1)/(2^p − 1)·... = 2^p + 1 for p = 2 → 5.
  EXPECT_GT(ratio, 3.5);
  EXPECT_LT(ratio, 7.0);
}

TEST(ModalDecay, RunsAreBitwiseReproducibleAcrossThreads) {
  const auto vessel = test::merchant_vessel(15, 0.05);
  const engine::ModalSimulator sim(vessel, 5.0, {});
  engine::SeaCase sea;
  sea.realization.d_omega = 2.0 * std::numbers::pi / 600.0;
  for (std::uint32_t n = 50; n < 150; ++n) {
    sea.realization.components.push_back({n, n * sea.realization.d_omega, 0.05, 0.1 * n, 0.0});
  }
  sea.heading = 150.0 * std::numbers::pi / 180.0;
  sea.repeat_period = 600.0;
  engine::RunSettings settings;
  settings.dt = 0.05;
  settings.duration = 100.0;
  sim.check(settings, {});
  const auto [a, b] = test::run_on_two_threads(sim, sea, settings);
  ASSERT_EQ(a.series.size(), b.series.size());
  for (std::size_t o = 0; o < a.series.size(); ++o) EXPECT_EQ(a.series[o], b.series[o]) << a.names[o];
}

// A result handed back to the workspace (SimulatorWorkspace::recycle, as campaign workers and the benchmark do)
// is reused by the next run without changing a bit of it: the series memory is the recycled one.
TEST(ModalDecay, RecycledResultSeriesAreReusedAndChangeNothing) {
  const auto vessel = test::merchant_vessel(15, 0.05);
  const engine::ModalSimulator sim(vessel, 5.0, {});
  engine::RunSettings settings;
  settings.dt = 0.05;
  settings.duration = 60.0;
  auto ws = sim.make_workspace();
  const auto first = sim.run_regular(1.0, 0.6, 150.0 * std::numbers::pi / 180.0, settings, {}, *ws);
  auto copy = first;
  std::vector<const double*> buffers;
  for (const auto& x : copy.series) buffers.push_back(x.data());
  ws->recycle(std::move(copy));
  EXPECT_TRUE(copy.series.empty());
  const auto second = sim.run_regular(1.0, 0.6, 150.0 * std::numbers::pi / 180.0, settings, {}, *ws);
  ASSERT_EQ(second.series.size(), first.series.size());
  std::size_t reused = 0;
  for (std::size_t o = 0; o < second.series.size(); ++o) {
    EXPECT_EQ(second.series[o], first.series[o]) << second.names[o];
    reused += std::count(buffers.begin(), buffers.end(), second.series[o].data());
  }
  EXPECT_EQ(reused, second.series.size());
}

}  // namespace
