// Extreme-value fits: a published data set, an independent brute-force optimisation, parameter recovery on
// samples drawn from known distributions, closed forms of derived quantities.

#include <gtest/gtest.h>

#include <boost/math/distributions/extreme_value.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/rayleigh.hpp>
#include <boost/math/distributions/weibull.hpp>

#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "seaway/kernels/csv.hpp"
#include "seaway/kernels/extreme_value_fits.hpp"
#include "seaway/kernels/extreme_value_inference.hpp"
#include "seaway/kernels/rng.hpp"

namespace seaway::kernels {
namespace {

std::vector<double> port_pirie() {
  const std::string path = std::string(SEAWAY_DATA_DIR) + "/reference/portpirie_annual_maxima.csv";
  if (!std::filesystem::exists(path)) return {};
  const auto table = read_csv(path);
  return table.numeric_column(table.column_index("SeaLevel"));
}

// Independent maximisation of the GEV likelihood (Coles 2001 eq. 3.7, written out here): a grid search over
// (μ, σ, ξ) that is zoomed around the best node ten times.
std::vector<double> brute_force_gev(const std::vector<double>& x) {
  const auto loglik = [&](double mu, double sigma, double xi) {
    double l = -static_cast<double>(x.size()) * std::log(sigma);
    for (double v : x) {
      const double t = 1 + xi * (v - mu) / sigma;
      if (t <= 0) return -1e300;
      l -= (1 + 1 / xi) * std::log(t) + std::pow(t, -1 / xi);
    }
    return l;
  };
  double mu = 3.9, sigma = 0.2, xi = -0.1, w_mu = 0.5, w_sigma = 0.15, w_xi = 0.5;
  for (int zoom = 0; zoom < 12; ++zoom) {
    double best = -1e300, bm = mu, bs = sigma, bx = xi;
    for (int i = -10; i <= 10; ++i) {
      for (int j = -10; j <= 10; ++j) {
        for (int k = -10; k <= 10; ++k) {
          const double m = mu + w_mu * i / 10, s = sigma + w_sigma * j / 10, e = xi + w_xi * k / 10 + 1e-9;
          if (s <= 0) continue;
          const double l = loglik(m, s, e);
          if (l > best) best = l, bm = m, bs = s, bx = e;
        }
      }
    }
    mu = bm, sigma = bs, xi = bx;
    w_mu *= 0.3, w_sigma *= 0.3, w_xi *= 0.3;
  }
  return {mu, sigma, xi};
}

TEST(ExtremeValueFits, GevOnPortPirieMatchesColesAndBruteForce) {
  const auto x = port_pirie();
  if (x.empty()) GTEST_SKIP() << "Port Pirie data not present";
  const auto fit = fit_gev(x);
  // Coles (2001) §3.4.1: μ = 3.87 (se 0.028), σ = 0.198 (0.020), ξ = −0.050 (0.098); ℓ = 4.34 (printed as the
  // negative log-likelihood −4.34); z_100 = 4.69 with delta-method 95 % interval [4.38, 5.00]. Tolerances: the
  // rounding of the printed values.
  EXPECT_NEAR(fit.params[0], 3.87, 0.005);
  EXPECT_NEAR(fit.params[1], 0.198, 0.0005);
  EXPECT_NEAR(fit.params[2], -0.050, 0.0005);
  const auto se = fit.standard_errors();
  EXPECT_NEAR(se[0], 0.028, 0.0005);
  EXPECT_NEAR(se[1], 0.020, 0.0005);
  EXPECT_NEAR(se[2], 0.098, 0.0005);
  EXPECT_NEAR(fit.loglik, 4.34, 0.005);
  const auto z100 = return_level(fit, 100, 0.95, IntervalMethod::delta);
  EXPECT_NEAR(z100.level, 4.69, 0.005);
  EXPECT_NEAR(z100.lo, 4.38, 0.005);
  EXPECT_NEAR(z100.hi, 5.00, 0.005);
  const auto brute = brute_force_gev(x);
  EXPECT_NEAR(fit.params[0], brute[0], 1e-5);
  EXPECT_NEAR(fit.params[1], brute[1], 1e-5);
  EXPECT_NEAR(fit.params[2], brute[2], 1e-4);
}

TEST(ExtremeValueFits, ProfileBoundsSitAtTheChiSquareDrop) {
  const auto x = port_pirie();
  if (x.empty()) GTEST_SKIP() << "Port Pirie data not present";
  const auto fit = fit_gev(x);
  const auto z = return_level(fit, 100);
  // Independent check of each bound: maximise ℓ over (σ, ξ) on a fine grid with μ fixed by the return level
  // (Coles 2001 §3.3.3); 2(ℓ̂ − ℓ_p) must equal χ²₁(0.95) = 3.8415.
  for (double bound : {z.lo, z.hi}) {
    double best = -1e300;
    for (double sigma = 0.10; sigma < 0.40; sigma += 0.0005) {
      for (double xi = -0.6; xi < 0.8; xi += 0.0025) {
        const double yp = -std::log1p(-1.0 / 100);
        const double mu = bound + sigma / xi * (1 - std::pow(yp, -xi));
        best = std::max(best, log_likelihood(ExtremeModel::gev, {mu, sigma, xi}, x));
      }
    }
    EXPECT_NEAR(2 * (fit.loglik - best), 3.8415, 0.02);  // grid resolution
  }
  // The profile interval is asymmetric (longer upper tail) for a return level, unlike the delta interval.
  EXPECT_GT(z.hi - z.level, z.level - z.lo);
}

// Samples drawn by inverse CDF from RealizationRng uniforms.
std::vector<double> draw(const std::function<double(double)>& quantile, std::size_t n, std::uint32_t seed) {
  const RealizationRng rng(77, seed, 0);
  std::vector<double> x(n);
  for (std::size_t idx = 0; idx < n; ++idx)
    x[idx] = quantile(rng.uniform(Stream::phase, static_cast<std::uint32_t>(idx)));
  return x;
}

// Over many seeds, each estimate lies within 1.96 standard errors of the truth about 95 % of the time.
void expect_recovery(const std::function<ExtremeFit(const std::vector<double>&)>& fitter,
                     const std::function<double(double)>& quantile, const std::vector<double>& truth, std::size_t n,
                     int seeds) {
  std::vector<int> inside(truth.size(), 0);
  std::vector<double> mean(truth.size(), 0.0);
  for (int seed = 0; seed < seeds; ++seed) {
    const auto fit = fitter(draw(quantile, n, static_cast<std::uint32_t>(seed)));
    const auto se = fit.standard_errors();
    for (std::size_t k = 0; k < truth.size(); ++k) {
      inside[k] += std::abs(fit.params[k] - truth[k]) < 1.96 * se[k];
      mean[k] += fit.params[k] / seeds;
    }
  }
  for (std::size_t k = 0; k < truth.size(); ++k) {
    // Binomial(seeds, 0.95): with 100 seeds the 99.9 % range of the count is about 88..100; MLE asymptotics
    // at n = 200-400 bring the coverage a little below nominal for shape parameters, hence 0.86.
    EXPECT_GE(inside[k], static_cast<int>(0.86 * seeds)) << "parameter " << k;
    EXPECT_NEAR(mean[k], truth[k], 0.1 * std::abs(truth[k]) + 0.02) << "parameter " << k;
  }
}

TEST(ExtremeValueFits, GumbelRecoversParameters) {
  const boost::math::extreme_value_distribution<double> d(10.0, 2.0);
  expect_recovery([](const auto& x) { return fit_gumbel(x); }, [&](double u) { return boost::math::quantile(d, u); },
                  {10.0, 2.0}, 200, 100);
}

TEST(ExtremeValueFits, GevRecoversParameters) {
  // GEV quantile, Coles (2001) eq. 3.4: z = μ − σ/ξ [1 − (−ln u)^{−ξ}].
  const double mu = 10, sigma = 2, xi = 0.1;
  expect_recovery([](const auto& x) { return fit_gev(x); },
                  [&](double u) { return mu - sigma / xi * (1 - std::pow(-std::log(u), -xi)); }, {mu, sigma, xi}, 300,
                  100);
}

TEST(ExtremeValueFits, WeibullRecoversParameters) {
  const boost::math::weibull_distribution<double> d(2.5, 3.0);  // shape α, scale β; location γ = 1
  expect_recovery([](const auto& x) { return fit_weibull(x); },
                  [&](double u) { return 1.0 + boost::math::quantile(d, u); }, {1.0, 3.0, 2.5}, 400, 60);
}

// The 3-parameter Weibull MLE (profile over the location, shape by a safeguarded Halley iteration, closed-form
// profile log-likelihood) against an independent maximisation of the likelihood written out from the density
// f(x) = (α/β)((x−γ)/β)^{α−1} exp(−((x−γ)/β)^α): a zoomed grid search over (γ, β, α). Sample: 560 peaks, the
// size of a pooled condition of the merchant campaign (5 realizations × ≈ 112 peaks).
TEST(ExtremeValueFits, WeibullMleMatchesBruteForceMaximisation) {
  const boost::math::weibull_distribution<double> d(1.7, 3.0);
  const auto x = draw([&](double u) { return 0.5 + boost::math::quantile(d, u); }, 560, 11);
  const auto loglik = [&](double gamma, double beta, double alpha) {
    double l = 0;
    for (double v : x) {
      const double y = v - gamma;
      if (y <= 0 || beta <= 0 || alpha <= 0) return -1e300;
      l += std::log(alpha / beta) + (alpha - 1) * std::log(y / beta) - std::pow(y / beta, alpha);
    }
    return l;
  };
  double g = 0.5, b = 3.0, a = 1.7, wg = 0.4, wb = 1.0, wa = 0.8;
  double best = -1e300;
  for (int zoom = 0; zoom < 14; ++zoom) {
    double bg = g, bb = b, ba = a;
    for (int i = -10; i <= 10; ++i) {
      for (int j = -10; j <= 10; ++j) {
        for (int k = -10; k <= 10; ++k) {
          const double l = loglik(g + wg * i / 10, b + wb * j / 10, a + wa * k / 10);
          if (l > best) best = l, bg = g + wg * i / 10, bb = b + wb * j / 10, ba = a + wa * k / 10;
        }
      }
    }
    g = bg, b = bb, a = ba;
    wg *= 0.3, wb *= 0.3, wa *= 0.3;
  }
  const auto fit = fit_weibull(x);
  // The reported log-likelihood (closed form at the profile MLE) is the written-out sum at the parameters.
  EXPECT_NEAR(fit.loglik, loglik(fit.params[0], fit.params[1], fit.params[2]), 1e-9 * std::abs(fit.loglik));
  // No higher likelihood than the fit's anywhere the grid search looked, and the same maximiser.
  EXPECT_GE(fit.loglik, best - 1e-7);
  EXPECT_NEAR(fit.params[0], g, 1e-4);
  EXPECT_NEAR(fit.params[1], b, 1e-4);
  EXPECT_NEAR(fit.params[2], a, 1e-4);
  // The parameters-only entry point of the bootstraps gives the same numbers.
  EXPECT_EQ(fit_weibull_parameters(x), fit.params);
}

TEST(ExtremeValueFits, WeibullTailLeastSquaresRecoversParameters) {
  // Least squares on the upper 30 % with plotting positions i/(n+1): consistent, less efficient than MLE, so
  // checked on a large sample (n = 20000) against the truth with a tolerance of a few per cent.
  const boost::math::weibull_distribution<double> d(1.8, 2.0);
  const auto x = draw([&](double u) { return 0.5 + boost::math::quantile(d, u); }, 20000, 3);
  const auto fit = fit_weibull(x, WeibullMethod::tail_least_squares, 0.3);
  EXPECT_NEAR(fit.params[2], 1.8, 0.15);
  EXPECT_NEAR(fit.params[1], 2.0, 0.2);
  EXPECT_NEAR(fit.params[0], 0.5, 0.25);
  // What the tail fit is for: the upper quantiles. The 1-in-1e4 level to 2 %.
  const double truth = 0.5 + 2.0 * std::pow(std::log(1e4), 1 / 1.8);
  EXPECT_NEAR(exceedance_level(fit, fit.params, 1e4) / truth, 1.0, 0.02);
}

TEST(ExtremeValueFits, RayleighRecoversScale) {
  const boost::math::rayleigh_distribution<double> d(1.5);
  expect_recovery([](const auto& x) { return fit_rayleigh(x); }, [&](double u) { return boost::math::quantile(d, u); },
                  {1.5}, 200, 100);
}

TEST(ExtremeValueFits, GpdRecoversParametersAndRate) {
  // Independent excesses (run length 1 on i.i.d. data): GPD quantile y = σ/ξ [(1 − u)^{−ξ} − 1] above u = 0,
  // mixed with 3 of 4 values below the threshold.
  const double sigma = 1.0, xi = 0.15;
  const auto quantile = [&](double u) {
    if (u < 0.75) return -1.0 - u;  // below the threshold
    return sigma / xi * (std::pow(1 - (u - 0.75) / 0.25, -xi) - 1);
  };
  // Interleave so that exceedances stay isolated (each cluster one value): even indices below the threshold.
  expect_recovery(
      [](const auto& x) {
        std::vector<double> series;
        for (double v : x) {
          series.push_back(v);
          series.push_back(-5.0);
        }
        return fit_gpd(series, 0.0);
      },
      quantile, {sigma, xi}, 1600, 60);
  std::vector<double> series = {-1, 2, -1, 3, 4, -1, -1, 5};
  EXPECT_EQ(cluster_maxima(series, 0.0, 1), (std::vector<double>{2, 4, 5}));
  EXPECT_EQ(cluster_maxima(series, 0.0, 2), (std::vector<double>{4, 5}));
}

TEST(ExtremeValueFits, MeanResidualLifeIsLinearForGpd) {
  // Coles (2001) eq. 4.9: for a GPD above u0, E[X − u | X > u] = (σ + ξ (u − u0)) / (1 − ξ).
  const double sigma = 1.0, xi = 0.2;
  const auto x = draw([&](double u) { return sigma / xi * (std::pow(1 - u, -xi) - 1); }, 200000, 5);
  const std::vector<double> thresholds = {0.0, 0.5, 1.0, 1.5};
  for (const auto& point : mean_residual_life(x, thresholds)) {
    const double expected = (sigma + xi * point.threshold) / (1 - xi);
    EXPECT_NEAR(point.mean_excess, expected, 2.5 * (point.hi - point.mean_excess) / 1.96);
    EXPECT_GT(point.hi, point.lo);
  }
}

TEST(ExtremeValueFits, GumbelMaximumForTargetDurationClosedForms) {
  // Maximum of k Gumbel(μ, σ) blocks is Gumbel(μ + σ ln k, σ): mode μ + σ ln k, mean μ + σ (ln k + γ_E),
  // p-quantile μ + σ ln k − σ ln(−ln p). k = 3.5 (a target duration 3.5 times the simulated block).
  ExtremeFit fit;
  fit.model = ExtremeModel::gumbel;
  fit.params = {10.0, 2.0};
  fit.covariance = Eigen::MatrixXd::Identity(2, 2) * 0.01;
  const double k = 3.5, shift = 2.0 * std::log(k);
  const MaximumDistribution max(fit, k);
  EXPECT_NEAR(max.most_probable().value, 10 + shift, 1e-5);
  EXPECT_NEAR(max.expected().value, 10 + shift + 2.0 * std::numbers::egamma, 1e-8);
  EXPECT_NEAR(max.quantile(0.9).value, 10 + shift - 2.0 * std::log(-std::log(0.9)), 1e-9);
  // Delta method: the mode μ + σ ln k has variance Var μ + (ln k)² Var σ with the identity·0.01 covariance.
  EXPECT_NEAR(max.most_probable().standard_error, 0.1 * std::sqrt(1 + std::log(k) * std::log(k)), 1e-4);
}

TEST(ExtremeValueFits, CartwrightLonguetHigginsReferences) {
  // ε = 1: the peaks are Gaussian; ε → 0: Rayleigh (Cartwright & Longuet-Higgins 1956, §3).
  const boost::math::normal n01;
  EXPECT_NEAR(rice_peak_cdf(0.7, 1.0), boost::math::cdf(n01, 0.7), 1e-12);
  EXPECT_NEAR(rice_peak_cdf(1.3, 1e-9), 1 - std::exp(-1.3 * 1.3 / 2), 1e-9);
  // Rayleigh, exact: E[max of N] ≈ √(2 ln N) + γ/√(2 ln N); the asymptotic form is within 1 % at N = 1000.
  for (double eps : {0.0, 0.3, 0.6}) {
    const double exact = expected_maximum_of_peaks(1000, eps);
    EXPECT_NEAR(clh_expected_maximum(1000, eps) / exact, 1.0, 0.01) << eps;
  }
  EXPECT_DOUBLE_EQ(rayleigh_most_probable_maximum(1000), std::sqrt(2 * std::log(1000.0)));
}

TEST(ExtremeValueFits, BroadBandExpectedMaximumIsFiniteUpToGaussianPeaks) {
  // Broad-band responses (ε → 1, e.g. a roll or bending record with a wide spectrum) put the Rice CDF's lower
  // tail into cancellation; the full merchant campaign hit a NaN there. At ε = 1 the peaks are Gaussian, and
  // E[max of N iid N(0,1)] = ∫_0^∞ (1 − Φ^N) − ∫_{−∞}^0 Φ^N, computed here by the trapezoidal rule on [−12, 12].
  const boost::math::normal n01;
  const double n = 500;
  double gaussian = 0, h = 1e-4;
  for (double x = -12; x < 12; x += h) {
    const auto g = [&](double y) {
      const double f = std::pow(boost::math::cdf(n01, y), n);
      return y >= 0 ? 1 - f : -f;
    };
    gaussian += 0.5 * h * (g(x) + g(x + h));
  }
  double previous = 0;
  for (double eps : {0.5, 0.9, 0.99, 0.9999, 1 - 1e-12}) {
    const double e = expected_maximum_of_peaks(n, eps);
    ASSERT_TRUE(std::isfinite(e)) << eps;
    if (previous > 0) {
      EXPECT_LT(e, previous) << eps;  // broader band: lower peaks, lower expected maximum
    }
    previous = e;
  }
  EXPECT_NEAR(expected_maximum_of_peaks(n, 1 - 1e-12), gaussian, 1e-4);
}

TEST(ExtremeValueFits, RejectsTooFewAndConstantSamples) {
  EXPECT_THROW((void)fit_gev(std::vector<double>{1, 2}), InputError);
  try {
    check_fit_sample(std::vector<double>{4, 4, 4}, {"x.csv", 0, 0}, "hs");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "x.csv: hs = 4 (every value): constant series, nothing to fit; allowed: values that vary");
  }
}

}  // namespace
}  // namespace seaway::kernels
