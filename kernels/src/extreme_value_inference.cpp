#include "seaway/kernels/extreme_value_inference.hpp"

#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/quadrature/tanh_sinh.hpp>
#include <boost/math/tools/minima.hpp>

#include <cmath>
#include <limits>
#include <numbers>

#include "seaway/kernels/nelder_mead.hpp"

namespace seaway::kernels {

namespace {

constexpr double kShapeZero = 1e-7;

double normal_quantile(double confidence) {
  return boost::math::quantile(boost::math::normal(), 0.5 * (1 + confidence));
}

// Delta method: √(∇g' Σ ∇g) with a central-difference gradient in the natural parameters.
template <class G>
double delta_error(const ExtremeFit& fit, G&& g) {
  const std::size_t k = fit.params.size();
  double var = 0;
  std::vector<double> grad(k);
  for (std::size_t i = 0; i < k; ++i) {
    const double h = 1e-5 * std::max(std::abs(fit.params[i]), 1e-2);
    auto up = fit.params, down = fit.params;
    up[i] += h;
    down[i] -= h;
    grad[i] = (g(up) - g(down)) / (2 * h);
  }
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = 0; j < k; ++j) {
      var += grad[i] * grad[j] * fit.covariance(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
    }
  }
  return std::sqrt(var);
}

// The natural parameters with the return level z for `period` imposed, from the remaining free parameters
// (Coles 2001 §3.3.3: μ eliminated for GEV/Gumbel, σ for GPD, β for Weibull, σ for Rayleigh).
std::vector<double> params_at_level(const ExtremeFit& fit, double z, const std::vector<double>& free, double period) {
  const double yp = -std::log1p(-1 / period);
  switch (fit.model) {
    case ExtremeModel::gumbel: {
      const double sigma = std::exp(free[0]);
      return {z + sigma * std::log(yp), sigma};
    }
    case ExtremeModel::gev: {
      const double sigma = std::exp(free[0]), xi = free[1];
      const double mu = std::abs(xi) < kShapeZero ? z + sigma * std::log(yp) : z + sigma / xi * (1 - std::pow(yp, -xi));
      return {mu, sigma, xi};
    }
    case ExtremeModel::weibull: {
      const double gamma = free[0], alpha = std::exp(free[1]);
      return {gamma, (z - gamma) / std::pow(std::log(period), 1 / alpha), alpha};
    }
    case ExtremeModel::rayleigh:
      return {z / std::sqrt(2 * std::log(period))};
    case ExtremeModel::gpd: {
      const double xi = free[0], nz = period * fit.rate;
      const double sigma = std::abs(xi) < kShapeZero ? (z - fit.threshold) / std::log(nz)
                                                     : (z - fit.threshold) * xi / (std::pow(nz, xi) - 1);
      return {sigma, xi};
    }
  }
  return {};
}

std::vector<double> free_of(const ExtremeFit& fit) {
  const auto& p = fit.params;
  switch (fit.model) {
    case ExtremeModel::gumbel:
      return {std::log(p[1])};
    case ExtremeModel::gev:
      return {std::log(p[1]), p[2]};
    case ExtremeModel::weibull:
      return {p[0], std::log(p[2])};
    case ExtremeModel::rayleigh:
      return {};
    case ExtremeModel::gpd:
      return {p[1]};
  }
  return {};
}

std::vector<double> free_steps(const ExtremeFit& fit) {
  switch (fit.model) {
    case ExtremeModel::gumbel:
      return {0.1};
    case ExtremeModel::gev:
      return {0.1, 0.05};
    case ExtremeModel::weibull:
      return {0.1 * fit.params[1], 0.1};
    case ExtremeModel::rayleigh:
      return {};
    case ExtremeModel::gpd:
      return {0.05};
  }
  return {};
}

// The profile log-likelihood ℓ_p(z) = max over the free parameters, warm-started from the last optimum.
class Profile {
 public:
  Profile(const ExtremeFit& fit, double period) : fit_(fit), period_(period), warm_(free_of(fit)) {}
  double operator()(double z) {
    const auto objective = [&](const std::vector<double>& free) {
      return -log_likelihood(fit_.model, params_at_level(fit_, z, free, period_), fit_.data);
    };
    if (warm_.empty()) return -objective(warm_);
    NelderMeadResult best{warm_, objective(warm_), 0, false};
    auto r = nelder_mead(objective, warm_, free_steps(fit_));
    r = nelder_mead(objective, r.x, free_steps(fit_));  // restart: guards against a collapsed simplex
    if (!std::isfinite(r.value)) r = nelder_mead(objective, free_of(fit_), free_steps(fit_));
    if (r.value < best.value) best = r;
    if (std::isfinite(best.value)) warm_ = best.x;
    return -best.value;
  }

 private:
  const ExtremeFit& fit_;
  double period_;
  std::vector<double> warm_;
};

double profile_bound(const ExtremeFit& fit, double period, double level, double step, double target, double sign) {
  Profile profile(fit, period);
  const auto g = [&](double z) { return profile(z) - target; };
  double inner = level, outer = level + sign * step;
  for (int expand = 0; g(outer) > 0; ++expand) {
    if (expand > 40) throw NumericalError("profile likelihood: return-level bound not bracketed");
    inner = outer;
    outer = level + sign * step * std::pow(2.0, expand + 1);
  }
  // Bisection on the bracket (inside: above the target, outside: below). It needs only the sign of the
  // profile, so the small warm-start dependence of each inner optimisation cannot break the bracket.
  for (int iteration = 0; iteration < 60 && std::abs(outer - inner) > 1e-5 * step; ++iteration) {
    const double mid = 0.5 * (inner + outer);
    (g(mid) > 0 ? inner : outer) = mid;
  }
  return 0.5 * (inner + outer);
}

// F^{-1} of one value, by the closed form of each model.
double value_quantile(const ExtremeFit& fit, const std::vector<double>& p, double u) {
  return exceedance_level(fit, p, 1 / (1 - u));
}

double max_quantile(const ExtremeFit& fit, const std::vector<double>& p, double count, double prob) {
  return value_quantile(fit, p, std::pow(prob, 1 / count));
}

double max_expected(const ExtremeFit& fit, const std::vector<double>& p, double count, double) {
  if (fit.model == ExtremeModel::gev && p[2] >= 1) return std::numeric_limits<double>::infinity();
  boost::math::quadrature::tanh_sinh<double> integrator;
  // E[max] = ∫_0^1 G^{-1}(v) dv with G = F^count. The quantile is infinite only at abscissae within rounding of
  // 0 or 1 (tanh-sinh samples there), where the integrable log or power singularity contributes nothing.
  return integrator.integrate(
      [&](double v) {
        const double q = max_quantile(fit, p, count, v);
        return std::isfinite(q) ? q : 0.0;
      },
      0.0, 1.0);
}

double max_mode(const ExtremeFit& fit, const std::vector<double>& p, double count, double) {
  // Block maxima: the maximum of k blocks is GEV(μ + σ(k^ξ − 1)/ξ, σ k^ξ, ξ) (Gumbel: μ + σ ln k, σ), whose mode
  // is μ_k + σ_k((1 + ξ)^{−ξ} − 1)/ξ (Coles 2001 §3.1.3 max-stability); closed form, so the delta method is exact.
  if (fit.model == ExtremeModel::gumbel || (fit.model == ExtremeModel::gev && std::abs(p[2]) < kShapeZero)) {
    return p[0] + p[1] * std::log(count);
  }
  if (fit.model == ExtremeModel::gev) {
    const double xi = p[2], sigma_k = p[1] * std::pow(count, xi);
    const double mu_k = p[0] + p[1] * (std::pow(count, xi) - 1) / xi;
    return mu_k + sigma_k * (std::pow(1 + xi, -xi) - 1) / xi;
  }
  // Maximise ln g(x) = ln count + ln f(x) + (count − 1) ln F(x) with f by central differences of F.
  const auto log_density = [&](double x) {
    const double h = 1e-6 * (1 + std::abs(x));
    const double f = (fitted_cdf(fit, p, x + h) - fitted_cdf(fit, p, x - h)) / (2 * h);
    const double cdf = fitted_cdf(fit, p, x);
    if (!(f > 0) || !(cdf > 0)) return std::numeric_limits<double>::infinity();
    return -(std::log(f) + (count - 1) * std::log(cdf));
  };
  const double lo = max_quantile(fit, p, count, 0.01), hi = max_quantile(fit, p, count, 0.95);
  return boost::math::tools::brent_find_minima(log_density, lo, hi, 40).first;
}

}  // namespace

ReturnLevel return_level(const ExtremeFit& fit, double period, double confidence, IntervalMethod method) {
  ReturnLevel out;
  out.period = period;
  out.level = exceedance_level(fit, fit.params, period);
  out.standard_error = delta_error(fit, [&](const std::vector<double>& p) { return exceedance_level(fit, p, period); });
  if (method == IntervalMethod::delta || !std::isfinite(out.standard_error)) {
    const double z = normal_quantile(confidence);
    out.lo = out.level - z * out.standard_error;
    out.hi = out.level + z * out.standard_error;
    return out;
  }
  const double target = fit.loglik - 0.5 * boost::math::quantile(boost::math::chi_squared(1.0), confidence);
  const double step = std::max(out.standard_error, 1e-6 * std::abs(out.level));
  out.lo = profile_bound(fit, period, out.level, step, target, -1.0);
  out.hi = profile_bound(fit, period, out.level, step, target, +1.0);
  return out;
}

MaximumDistribution::MaximumDistribution(const ExtremeFit& fit, double count, double confidence)
    : fit_(&fit), count_(count), z_(normal_quantile(confidence)) {}

Estimate MaximumDistribution::with_error(Functional f, double argument) const {
  Estimate e;
  e.value = f(*fit_, fit_->params, count_, argument);
  e.standard_error = delta_error(*fit_, [&](const std::vector<double>& p) { return f(*fit_, p, count_, argument); });
  e.lo = e.value - z_ * e.standard_error;
  e.hi = e.value + z_ * e.standard_error;
  return e;
}

Estimate MaximumDistribution::most_probable() const {
  return with_error(max_mode, 0.0);
}
Estimate MaximumDistribution::quantile(double p) const {
  return with_error(max_quantile, p);
}
Estimate MaximumDistribution::expected() const {
  return with_error(max_expected, 0.0);
}

double rice_peak_cdf(double eta, double epsilon) {
  const boost::math::normal n01;
  const double root = std::sqrt(1 - epsilon * epsilon);
  if (epsilon <= 0) return eta <= 0 ? 0.0 : 1 - std::exp(-eta * eta / 2);
  return boost::math::cdf(n01, eta / epsilon) -
         root * std::exp(-eta * eta / 2) * boost::math::cdf(n01, eta * root / epsilon);
}

double expected_maximum_of_peaks(double n_peaks, double epsilon) {
  // E[max] = ∫_0^∞ (1 − F^N) dη − ∫_{−∞}^0 F^N dη. In the lower tail the two terms of F cancel to rounding
  // (both decay as e^{−η²/2ε²}), so F can come out as a tiny negative number: it is clamped to [0, 1].
  const auto power = [&](double eta) {
    const double f = rice_peak_cdf(eta, epsilon);
    if (!(f > 0)) return 0.0;
    return f >= 1 ? 1.0 : std::exp(n_peaks * std::log(f));
  };
  const auto complement = [&](double eta) {
    const double f = rice_peak_cdf(eta, epsilon);
    if (!(f > 0)) return 1.0;
    return f >= 1 ? 0.0 : -std::expm1(n_peaks * std::log(f));
  };
  boost::math::quadrature::tanh_sinh<double> integrator;
  const auto upper = integrator.integrate(complement, 0.0, std::numeric_limits<double>::infinity());
  if (epsilon <= 0) return upper;
  return upper - integrator.integrate(power, -std::numeric_limits<double>::infinity(), 0.0);
}

double clh_expected_maximum(double n_peaks, double epsilon) {
  const double a = std::sqrt(2 * std::log(std::sqrt(1 - epsilon * epsilon) * n_peaks));
  return a + std::numbers::egamma / a;
}

double rayleigh_most_probable_maximum(double n_peaks) {
  return std::sqrt(2 * std::log(n_peaks));
}

}  // namespace seaway::kernels
