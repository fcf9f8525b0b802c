// Memory kernels against a closed-form pair (issue 4 "Kernel round trip", DESIGN §7).
//
// K̇(t) = e^{−αt} cos βt has, with b(ω) = ∫₀^∞ K̇ cos ωt dt and a(ω) − A∞ = −(1/ω)∫₀^∞ K̇ sin ωt dt
// (standard Laplace-transform integrals, e.g. Gradshteyn & Ryzhik 3.893):
//   b(ω)      = ½ [α/(α² + (ω−β)²) + α/(α² + (ω+β)²)]
//   a(ω) − A∞ = −(1/2ω) [(ω+β)/(α² + (ω+β)²) + (ω−β)/(α² + (ω−β)²)]
//   K(t)      = ∫₀^t K̇ = [α + e^{−αt}(β sin βt − α cos βt)] / (α² + β²)

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "seaway/kernels/error.hpp"
#include "seaway/kernels/retardation_kernel.hpp"

namespace seaway::kernels {
namespace {

constexpr double kAlpha = 1.0, kBeta = 2.0, kAInf = 3.0;

double b_exact(double w) {
  return 0.5 * (kAlpha / (kAlpha * kAlpha + (w - kBeta) * (w - kBeta)) +
                kAlpha / (kAlpha * kAlpha + (w + kBeta) * (w + kBeta)));
}
double a_exact(double w) {
  return kAInf - 0.5 / w *
                     ((w + kBeta) / (kAlpha * kAlpha + (w + kBeta) * (w + kBeta)) +
                      (w - kBeta) / (kAlpha * kAlpha + (w - kBeta) * (w - kBeta)));
}
double kdot_exact(double t) {
  return std::exp(-kAlpha * t) * std::cos(kBeta * t);
}
double k_exact(double t) {
  return (kAlpha + std::exp(-kAlpha * t) * (kBeta * std::sin(kBeta * t) - kAlpha * std::cos(kBeta * t))) /
         (kAlpha * kAlpha + kBeta * kBeta);
}

// A non-uniform grid on (0, top] rad/s, denser at low frequency: ω_k = top (k/N)^2.
DampingTable analytic_table(std::size_t nodes, double top = 100.0) {
  DampingTable table;
  table.name = "B33";
  table.diagonal = true;
  for (std::size_t k = 1; k <= nodes; ++k) {
    const double w = top * std::pow(static_cast<double>(k) / static_cast<double>(nodes), 2.0);
    table.omega.push_back(w);
    table.b.push_back(b_exact(w));
    table.a.push_back(a_exact(w));
  }
  return table;
}

TEST(RetardationKernel, FilonIsExactForLinearTimesCosine) {
  // ∫₀^π x cos(3x) dx = [x sin 3x / 3 + cos 3x / 9]₀^π = (cos 3π − 1)/9 = −2/9 (by parts).
  const std::vector<double> x{0.0, 1.0, 1.7, std::numbers::pi};
  const auto integrals = filon_integrals(x, x, 3.0);
  EXPECT_NEAR(integrals.cos_integral, -2.0 / 9.0, 1e-14);
  // ∫₀^π x sin(3x) dx = [−x cos 3x / 3 + sin 3x / 9]₀^π = π/3.
  EXPECT_NEAR(integrals.sin_integral, std::numbers::pi / 3.0, 1e-14);
  // t → 0: the trapezoid ∫ x dx = π²/2, and ∫ x sin(xt) dx → t π³/3.
  const auto small = filon_integrals(x, x, 1e-9);
  EXPECT_NEAR(small.cos_integral, std::numbers::pi * std::numbers::pi / 2.0, 1e-12);
  EXPECT_NEAR(small.sin_integral, 1e-9 * std::pow(std::numbers::pi, 3) / 3.0, 1e-20);
}

// The kernel from the closed-form b(ω) on a non-uniform 40 000-node grid to 300 rad/s with the fitted
// ω^-p tail. 1e-6: piecewise-linear b with h ≈ 1.2e-3 rad/s at the peak gives h²/12 ∫|b''| ≈ 2e-7; the
// tail's integral b_N ω_N/(p − 1) is off by b_N ω_N δp, δp ≈ 2(3β² − α²)/ω_N² ≈ 2.4e-4 → 8e-7·2/π.
TEST(RetardationKernel, ReproducesAnalyticKernelTo1e6) {
  RetardationOptions options;
  options.dt = 0.05;
  options.tmax = 10.0;
  const auto kernel = compute_retardation_kernel(analytic_table(40000, 300.0), options);
  EXPECT_NEAR(kernel.tail.exponent, 2.0, 0.05);  // b ~ α/ω² at high frequency
  double worst_kdot = 0, worst_k = 0;
  for (std::size_t m = 0; m < kernel.t.size(); ++m) {
    worst_kdot = std::max(worst_kdot, std::abs(kernel.kdot[m] - kdot_exact(kernel.t[m])));
    worst_k = std::max(worst_k, std::abs(kernel.k[m] - k_exact(kernel.t[m])));
  }
  EXPECT_LE(worst_kdot, 1e-6);  // max |K̇| = 1
  EXPECT_LE(worst_k, 1e-6);     // max |K| ≈ 0.4
}

// With A∞ given, the tail exponent is the one that makes the Kramers–Kronig added mass fit a(ω):
// the closed form's b ~ α/ω² must pick p = 2 from {2, 2.5, …, 12, none}, and the kernel stays within 1e-6.
TEST(RetardationKernel, TailChosenByAddedMassWhenAInfIsGiven) {
  RetardationOptions options;
  options.dt = 0.05;
  options.tmax = 10.0;
  auto table = analytic_table(40000, 300.0);
  table.a_inf = kAInf;
  const auto kernel = compute_retardation_kernel(table, options);
  EXPECT_EQ(kernel.tail.exponent, 2.0);
  EXPECT_EQ(kernel.a_inf_source, AddedMassSource::given);
  double worst_kdot = 0;
  for (std::size_t m = 0; m < kernel.t.size(); ++m) {
    worst_kdot = std::max(worst_kdot, std::abs(kernel.kdot[m] - kdot_exact(kernel.t[m])));
  }
  EXPECT_LE(worst_kdot, 1e-6);
}

// a(ω), b(ω) rebuilt from the exact kernel sampled at 1 ms to 40 s (e^{−40} is negligible):
// linear-in-t Filon error dt²/12 ∫|K̇''| ≈ 8e-8·5.
TEST(RetardationKernel, RebuildsAnalyticCoefficientsTo1e6) {
  std::vector<double> t, kdot, omega;
  for (std::size_t m = 0; m <= 40000; ++m) {
    t.push_back(1e-3 * static_cast<double>(m));
    kdot.push_back(kdot_exact(t.back()));
  }
  for (double w = 0.1; w <= 10.0; w += 0.1) omega.push_back(w);
  const auto rebuilt = rebuild_coefficients(t, kdot, kAInf, omega);
  for (std::size_t idx = 0; idx < omega.size(); ++idx) {
    EXPECT_NEAR(rebuilt.b[idx], b_exact(omega[idx]), 1e-6) << omega[idx];
    EXPECT_NEAR(rebuilt.a[idx], a_exact(omega[idx]), 1e-6) << omega[idx];
  }
}

// The check on the computed kernel: A∞ from the Ogilvie least-squares fit, small rebuild errors, the
// truncation time where e^{−αt} falls below the decay tolerance (e^{−t} = 1e-3 → t ≈ 6.9 s).
TEST(RetardationKernel, CheckAcceptsAnalyticKernel) {
  RetardationOptions options;
  options.dt = 0.02;
  options.tmax = 30.0;
  const auto kernel = compute_retardation_kernel(analytic_table(4000), options);
  EXPECT_EQ(kernel.a_inf_source, AddedMassSource::ogilvie_fit);
  EXPECT_NEAR(kernel.a_inf, kAInf, 1e-3);
  EXPECT_TRUE(kernel.check.accepted) << kernel.check.reason;
  // dt = 0.02 s: K̇ linear between samples; the error grows towards π/dt, and b ~ α/ω² keeps the
  // 99 % band reaching ~90 rad/s, so 5e-3 rather than the dt²/12·|K̇''| ≈ 2e-4 of the low band.
  EXPECT_LT(kernel.check.rms_rel_error_b, 5e-3);
  EXPECT_LT(kernel.check.max_rel_error_a, 1e-3);
  EXPECT_GT(kernel.check.t_trunc, 5.0);
  EXPECT_LT(kernel.check.t_trunc, 7.5);
  // truncated area ≤ ∫_T^∞ e^{−αt} dt = 1e-3/α against max b = 0.5 (and a max error found ~4e-3)
  EXPECT_LT(kernel.check.truncation_error, 1e-2);
  EXPECT_NO_THROW(require_accepted(kernel));
}

// The gate: a kernel sampled too coarsely to carry the damping (dt = 1 s against ω up to 100 rad/s,
// beyond Nyquist for most of the band... and truncated at 2 s) misses b by far more than 2 %.
TEST(RetardationKernel, GateRefusesKernelThatMissesTheDamping) {
  RetardationOptions options;
  options.dt = 0.5;
  options.tmax = 2.0;
  const auto kernel = compute_retardation_kernel(analytic_table(2000), options);
  EXPECT_FALSE(kernel.check.accepted);
  EXPECT_GT(kernel.check.rms_rel_error_b, 0.02);
  try {
    require_accepted(kernel);
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& error) {
    EXPECT_NE(std::string(error.what()).find("memory kernel B33 refused by the quality gate: rebuilt damping misses"),
              std::string::npos)
        << error.what();
  }
}

TEST(RetardationKernel, RefusesNaNDamping) {
  auto table = analytic_table(100);
  table.source = "table.csv";
  table.b[10] = NAN;
  try {
    (void)compute_retardation_kernel(table);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()), "table.csv: B33 at omega = " + format_value(table.omega[10]) +
                                             " rad/s = nan: not a finite number; allowed: finite values");
  }
}

TEST(RetardationKernel, RefusesNegativeDiagonalDampingInTheBand) {
  auto table = analytic_table(100);
  table.source = "table.csv";
  table.b[5] = -0.1;
  try {
    (void)compute_retardation_kernel(table);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()), "table.csv: B33 at omega = " + format_value(table.omega[5]) +
                                             " rad/s = -0.1: negative diagonal damping at zero speed; allowed: >= 0");
  }
  table.diagonal = false;  // off-diagonal damping may be negative
  EXPECT_NO_THROW((void)compute_retardation_kernel(table));
}

// The check compares the table with what the trapezoidal convolution of the samples applies. For the samples
// K̇_m = e^{−αm dt} cos(βm dt) that sum is a geometric series: S(ω) = Σ_m K̇_m e^{−iωm dt} = ½ Σ± 1/(1 − z±),
// z± = e^{(−α ± iβ − iω) dt}; b = dt (Re S − ½), a − A∞ = dt Im S / ω. At dt = 0.2 s it differs from the
// continuous b(ω) by the aliasing of the damping above π/dt (Poisson summation), which the check must see.
TEST(RetardationKernel, DiscreteCoefficientsAreTheTrapezoidalConvolutionOfTheSamples) {
  const double dt = 0.2;
  std::vector<double> kdot;
  for (std::size_t m = 0; m < 400; ++m) kdot.push_back(kdot_exact(dt * static_cast<double>(m)));  // to 80 s
  const std::vector<double> omega{0.3, 1.0, 2.0, 5.0, 10.0, 15.0};
  const auto rebuilt = discrete_coefficients(dt, kdot, kAInf, omega);
  for (std::size_t k = 0; k < omega.size(); ++k) {
    std::complex<double> sum{};
    for (double sign : {1.0, -1.0}) {
      const auto z = std::exp(std::complex<double>(-kAlpha, sign * kBeta - omega[k]) * dt);
      sum += 0.5 / (1.0 - z);
    }
    EXPECT_NEAR(rebuilt.b[k], dt * (sum.real() - 0.5), 1e-12) << omega[k];
    EXPECT_NEAR(rebuilt.a[k], kAInf + dt * sum.imag() / omega[k], 1e-12) << omega[k];
  }
  // Well below the Nyquist frequency π/dt = 15.7 rad/s the sum is the continuous b plus the aliasing
  // Σ_{n≠0} b(ω + 2πn/dt) ≈ Σ_{n≠0} α (dt/2πn)² = α dt²/12 (b ≈ α/ω² far above β; ζ(2) = π²/6), the
  // Euler–Maclaurin end term dt²/12·|K̇'(0)| of the trapezoidal rule.
  const double aliasing = kAlpha * dt * dt / 12.0;
  EXPECT_NEAR(rebuilt.b[0] - b_exact(0.3), aliasing, 1e-4);
  EXPECT_NEAR(rebuilt.b[1] - b_exact(1.0), aliasing, 1e-4);
}

// Negative diagonal damping confined to the top of the table, outside the band (a BEM artefact seen
// in the WAMIT sphere above 8.2 rad/s), is cut off and reported, not refused.
TEST(RetardationKernel, CutsNegativeDampingAboveTheBand) {
  auto table = analytic_table(1000);
  table.b[998] = -1e-6;
  table.b[999] = -2e-6;
  const auto kernel = compute_retardation_kernel(table);
  EXPECT_EQ(kernel.check.omega_cut, table.omega[997]);
}

}  // namespace
}  // namespace seaway::kernels
