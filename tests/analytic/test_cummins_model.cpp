// The global Cummins model on the WAMIT sphere (DESIGN §8 "Global Cummins model"), against references
// computed independently from the same database:
//  - free heave decay: the complex root of the frequency-domain dispersion −ω²(M + a(ω)) + iωb(ω) + C = 0
//    (Cummins 1962 §4: the time-domain equation is the Fourier image of the frequency-domain one; a, b
//    continued off the real axis by their local Taylor expansion), and the partitioned convolution against
//    the direct sum (DESIGN §7: exact within round-off);
//  - regular waves: the steady amplitude and phase against H = X/(−ω²(M + A) + iωB + C);
//  - the linear limit in a long irregular sea: variance against Σ|H|²a_n²/2 of the same components and
//    ∫|H|²S dω with the sampling error of a record of length T (Bendat & Piersol 2010, eq. 8.115:
//    Var σ̂² ≈ (2π/T)∫S² dω for a one-sided S in rad/s), and the Welch spectrum against |H|²S.
// Sphere data: tests/data/reference/wamit_sphere/README.md (mass = ρ·261.364 m³, C33 = ρg·78.48768 m²).

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "seaway/engine/cummins/cummins_model.hpp"
#include "seaway/engine/database/wamit_reader.hpp"
#include "seaway/kernels/error.hpp"
#include "seaway/kernels/welch.hpp"
#include "seaway/spectra/parametric_spectra.hpp"

namespace seaway::engine {
namespace {

const HydroDatabase& sphere() {
  static const HydroDatabase db = [] {
    WamitOptions options;
    options.prefix = std::string(SEAWAY_DATA_DIR) + "/reference/wamit_sphere/sphere";
    return WamitReader(options).read();
  }();
  return db;
}

CumminsBody heave_body(const HydroDatabase& db) {
  CumminsBody body;
  body.mass(2, 2) = db.rho * 261.364;
  body.stiffness(2, 2) = db.rho * db.g * 78.48768;
  body.modes = {2};
  return body;
}

const MemoryKernelSet& kernels_at(double dt) {
  static const MemoryKernelSet set = [] {
    kernels::RetardationOptions options;
    options.dt = 0.05;
    auto s = compute_memory_kernels(sphere(), options);
    s.require_accepted();
    return s;
  }();
  EXPECT_EQ(dt, 0.05);  // the tests run at the kernels' step
  return set;
}

CumminsResult decay(double dt, bool direct) {
  CumminsSettings settings;
  settings.dt = dt;
  settings.duration = 40.0;
  settings.direct_sum = direct;
  const auto body = heave_body(sphere());
  ExcitationSeries none{0.5 * dt, {std::vector<double>{}}};
  const CumminsModel model(sphere(), kernels_at(dt), body, none, 1.0);
  return run_cummins(model, settings, {1.0, 0.0});
}

// Up-crossing times (linear interpolation) and the positive peak values of a series.
struct Cycles {
  std::vector<double> up, peaks;
};
Cycles cycles(const std::vector<double>& t, const std::vector<double>& x) {
  Cycles c;
  for (std::size_t n = 1; n + 1 < x.size(); ++n) {
    if (x[n - 1] < 0.0 && x[n] >= 0.0) c.up.push_back(t[n - 1] + (t[n] - t[n - 1]) * -x[n - 1] / (x[n] - x[n - 1]));
    if (x[n] > 0.0 && x[n] >= x[n - 1] && x[n] > x[n + 1]) {
      // parabolic peak through three samples
      const double a = 0.5 * (x[n - 1] - 2 * x[n] + x[n + 1]), b = 0.5 * (x[n + 1] - x[n - 1]);
      c.peaks.push_back(x[n] - b * b / (4 * a));
    }
  }
  return c;
}

TEST(CumminsModel, FreeHeaveDecayMatchesFrequencyDomainRoot) {
  const auto root = decay_root(sphere(), heave_body(sphere()), 2);
  const auto run = decay(0.05, false);
  ASSERT_EQ(run.status, RunStatus::completed);
  const auto c = cycles(run.time, run.position[0]);
  ASSERT_GE(c.up.size(), 4u);
  ASSERT_GE(c.peaks.size(), 3u);
  // The first up-crossings and peaks after the release carry the memory transient; use cycles 2-4.
  const double period = (c.up[3] - c.up[1]) / 2.0;
  const double sigma = std::log(c.peaks[1] / c.peaks[2]) / period;
  const double period_fd = 2.0 * std::numbers::pi / root.real();
  std::cout << "damped period: time domain " << period << " s, frequency domain " << period_fd << " s; decay rate "
            << sigma << " vs " << root.imag() << " 1/s\n";
  EXPECT_NEAR(period / period_fd, 1.0, 0.02);  // issue 5: within 2 %
  // The decay of a frequency-dependent system is not exactly exponential; 5 % on the rate.
  EXPECT_NEAR(sigma / root.imag(), 1.0, 0.05);
}

TEST(CumminsModel, PartitionedConvolutionEqualsDirectSum) {
  const auto fast = decay(0.05, false), slow = decay(0.05, true);
  ASSERT_EQ(fast.position[0].size(), slow.position[0].size());
  double worst = 0;
  for (std::size_t n = 0; n < fast.position[0].size(); ++n) {
    worst = std::max(worst, std::abs(fast.position[0][n] - slow.position[0][n]));
  }
  EXPECT_LT(worst, 1e-10);  // DESIGN §7: exact to the direct sum within round-off
}

TEST(CumminsModel, RegularWaveResponseMatchesFrequencyDomainRao) {
  const auto& db = sphere();
  const auto body = heave_body(db);
  CumminsSettings settings;
  settings.duration = 240.0;
  settings.ramp = 20.0;
  const auto set = kernels_at(settings.dt);
  for (const double omega : {0.6, 1.2, 1.45, 1.6, 2.2}) {
    const CumminsModel model(db, set, body, regular_excitation(db, body, 0.5, omega, 0.0, settings), settings.ramp);
    const auto run = run_cummins(model, settings, {0.0, 0.0});
    ASSERT_EQ(run.status, RunStatus::completed);
    // Least-squares fit x = Re{X e^{iωt}} over t ≥ 120 s (the transient decays as e^{−σt}, σ ≈ 0.2/s).
    double cc = 0, ss = 0, cs = 0, xc = 0, xs = 0;
    for (std::size_t n = 0; n < run.time.size(); ++n) {
      if (run.time[n] < 120.0) continue;
      const double c = std::cos(omega * run.time[n]), s = std::sin(omega * run.time[n]), x = run.position[0][n];
      cc += c * c, ss += s * s, cs += c * s, xc += x * c, xs += x * s;
    }
    const double det = cc * ss - cs * cs;
    const std::complex<double> x((xc * ss - xs * cs) / det, -(xs * cc - xc * cs) / det);
    const std::complex<double> h = 0.5 * frequency_response(db, body, omega, 0.0)[0];
    std::cout << "omega " << omega << ": |X|/|H| = " << std::abs(x) / std::abs(h) << ", phase error "
              << std::remainder(std::arg(x) - std::arg(h), 2 * std::numbers::pi) * 180 / std::numbers::pi << " deg\n";
    // 0.5 %, 0.5° (measured ≤ 0.17 %, 0.12°): the trapezoidal memory quadrature errs by (ω dt)²/12 < 1e-3,
    // the kernels' rebuilt a(ω), b(ω) by up to 0.6 % of their maxima (their check), most of it off resonance.
    EXPECT_NEAR(std::abs(x) / std::abs(h), 1.0, 0.005) << "omega " << omega;
    EXPECT_NEAR(std::remainder(std::arg(x) - std::arg(h), 2 * std::numbers::pi) * 180 / std::numbers::pi, 0.0, 0.5)
        << "omega " << omega;
  }
}

// Coupled surge/heave/pitch: the cross kernels K̇15, K̇51 run through the engine and the 3×3 system must
// reproduce the 3×3 frequency-domain solve. Body (self-consistent, both sides use it): m = ρ·261.364 m³,
// C33 and C55 = ρg·522.9197 m⁴ from the README, Iyy = 0.4 m·25 m², a surge spring of period 100 s.
TEST(CumminsModel, CoupledSurgeHeavePitchRegularWaveMatchesRao) {
  const auto& db = sphere();
  CumminsBody body = heave_body(db);
  for (Eigen::Index i = 0; i < 3; ++i) body.mass(i, i) = body.mass(2, 2);
  body.mass(4, 4) = 0.4 * body.mass(2, 2) * 25.0;
  body.stiffness(4, 4) = db.rho * db.g * 522.9197;
  body.stiffness(0, 0) = (body.mass(0, 0) + (*db.added_mass_infinite)(0, 0)) * std::pow(2 * std::numbers::pi / 100, 2);
  body.modes = {0, 2, 4};
  CumminsSettings settings;
  settings.duration = 400.0;
  settings.ramp = 20.0;
  const auto& set = kernels_at(settings.dt);
  for (const double omega : {0.8, 1.3}) {
    const CumminsModel model(db, set, body, regular_excitation(db, body, 0.5, omega, 0.0, settings), settings.ramp);
    ASSERT_GE(model.convolution_kernels().size(), 5u);  // the diagonal three plus the surge-pitch couplings
    const auto run = run_cummins(model, settings, std::vector<double>(6, 0.0));
    ASSERT_EQ(run.status, RunStatus::completed);
    const Eigen::VectorXcd h = 0.5 * frequency_response(db, body, omega, 0.0);
    for (std::size_t mode = 0; mode < 3; ++mode) {
      // Fit Re{X e^{iωt}} over t ≥ 250 s. The surge spring's lightly damped transient (period 100 s) is
      // left in the record and is nearly orthogonal to the wave frequency over the window: 1 %, 1°
      // (measured ≤ 0.3 %, 0.19°).
      double cc = 0, ss = 0, cs = 0, xc = 0, xs = 0;
      for (std::size_t n = 0; n < run.time.size(); ++n) {
        if (run.time[n] < 250.0) continue;
        const double c = std::cos(omega * run.time[n]), s = std::sin(omega * run.time[n]);
        const double x = run.position[mode][n];
        cc += c * c, ss += s * s, cs += c * s, xc += x * c, xs += x * s;
      }
      const double det = cc * ss - cs * cs;
      const std::complex<double> x((xc * ss - xs * cs) / det, -(xs * cc - xc * cs) / det);
      const auto hm = h[static_cast<Eigen::Index>(mode)];
      std::cout << "omega " << omega << " mode " << body.modes[mode] + 1 << ": |X|/|H| = " << std::abs(x) / std::abs(hm)
                << ", phase error "
                << std::remainder(std::arg(x) - std::arg(hm), 2 * std::numbers::pi) * 180 / std::numbers::pi
                << " deg\n";
      EXPECT_NEAR(std::abs(x) / std::abs(hm), 1.0, 0.01) << "omega " << omega << " mode " << mode;
      EXPECT_NEAR(std::remainder(std::arg(x) - std::arg(hm), 2 * std::numbers::pi) * 180 / std::numbers::pi, 0.0, 1.0);
    }
  }
}

TEST(CumminsModel, IrregularSeaHeaveMatchesLinearLimit) {
  const auto& db = sphere();
  const auto body = heave_body(db);
  const spectra::Jonswap spectrum(2.0, 7.0, 3.3, spectra::JonswapNormalisation::exact);
  spectra::DiscretisationSettings discretisation;
  discretisation.repeat_period = 10800.0;
  const auto realization =
      spectra::draw_realization(spectrum, spectra::LongCrested(), discretisation, kernels::RealizationRng(11, 0, 0));
  CumminsSettings settings;
  settings.duration = 10800.0;
  settings.ramp = 30.0;
  settings.transient = 200.0;
  const auto excitation = synthesize_excitation(db, body, realization, 0.0, {}, discretisation.repeat_period, settings);
  const CumminsModel model(db, kernels_at(settings.dt), body, excitation, settings.ramp);
  const auto run = run_cummins(model, settings, {0.0, 0.0});
  ASSERT_EQ(run.status, RunStatus::completed);
  std::vector<double> x;
  for (std::size_t n = 0; n < run.time.size(); ++n) {
    if (run.time[n] >= settings.transient) x.push_back(run.position[0][n]);
  }
  double mean = 0, var = 0;
  for (const double v : x) mean += v;
  mean /= double(x.size());
  for (const double v : x) var += (v - mean) * (v - mean);
  var /= double(x.size());
  // The same components through H: the discrete linear-limit variance of this realization.
  double discrete = 0;
  for (const auto& c : realization.components) {
    discrete += 0.5 * c.amplitude * c.amplitude * std::norm(frequency_response(db, body, c.omega, 0.0)[0]);
  }
  // ∫|H|²S dω and ∫(|H|²S)² dω by the trapezoidal rule on a fine grid.
  double m0 = 0, s2 = 0;
  const double dw = 0.001;
  for (double w = 0.2; w < 4.0; w += dw) {
    const double r = std::norm(frequency_response(db, body, w, 0.0)[0]) * spectrum.density(w);
    m0 += r * dw, s2 += r * r * dw;
  }
  const double record = settings.duration - settings.transient;
  const double sigma_rel = std::sqrt(2.0 * std::numbers::pi * s2 / record) / m0;
  std::cout << "heave variance: time domain " << var << " m², same components " << discrete << ", integral " << m0
            << " (1σ sampling " << 100 * sigma_rel << " %)\n";
  // Random phases with deterministic amplitudes: over the whole repeat period the record's variance equals
  // the components' sum; the 200 s transient cut leaves a window of 10600 s (a sampling error of order
  // 3 % · √(200/10600) ≈ 0.4 %), and the regular-wave test's per-frequency error (< 1 %) enters |H|²: 2 %.
  EXPECT_NEAR(var / discrete, 1.0, 0.02);
  EXPECT_NEAR(var / m0, 1.0, 3.0 * sigma_rel);
  // Welch spectrum against |H|²S in the energetic band, averaged over bands of 0.1 rad/s: with K segments
  // the estimate's relative standard error is about 1/√K per bin, less over a band of several bins.
  const std::size_t segment = 4096;
  const auto psd = kernels::welch_psd(x, settings.dt, segment);
  for (double lo = 0.6; lo < 1.4; lo += 0.2) {
    double est = 0, ref = 0;
    for (std::size_t k = 0; k < psd.omega.size(); ++k) {
      if (psd.omega[k] < lo || psd.omega[k] >= lo + 0.2) continue;
      est += psd.density[k];
      ref += std::norm(frequency_response(db, body, psd.omega[k], 0.0)[0]) * spectrum.density(psd.omega[k]);
    }
    EXPECT_NEAR(est / ref, 1.0, 0.15) << "band " << lo;
  }
}

TEST(CumminsModel, NonFiniteStateEndsRunWithReason) {
  const auto& db = sphere();
  auto body = heave_body(db);
  body.stiffness(2, 2) = -body.stiffness(2, 2) * 50.0;  // unstable: the heave grows exponentially
  CumminsSettings settings;
  settings.duration = 200.0;
  settings.divergence = 100.0;
  ExcitationSeries none{0.5 * settings.dt, {std::vector<double>{}}};
  const CumminsModel model(db, kernels_at(settings.dt), body, none, 1.0);
  const auto run = run_cummins(model, settings, {0.01, 0.0});
  EXPECT_EQ(run.status, RunStatus::diverged);
  EXPECT_LT(run.end_time, 200.0);
  EXPECT_NE(run.reason.find("divergence"), std::string::npos);
  const auto nan_run = run_cummins(model, settings, {std::nan(""), 0.0});
  EXPECT_EQ(nan_run.status, RunStatus::non_finite);
  EXPECT_EQ(nan_run.end_time, 0.0);
}

TEST(CumminsModel, RefusesNonPositiveMass) {
  auto body = heave_body(sphere());
  body.mass(2, 2) = -1.0;
  ExcitationSeries none{0.025, {std::vector<double>{}}};
  EXPECT_THROW(CumminsModel(sphere(), kernels_at(0.05), body, none, 1.0), InputError);
}

}  // namespace
}  // namespace seaway::engine
