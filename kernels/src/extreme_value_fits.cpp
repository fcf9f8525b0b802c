#include "seaway/kernels/extreme_value_fits.hpp"

#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "seaway/kernels/nelder_mead.hpp"

namespace seaway::kernels {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kShapeZero = 1e-7;  // |ξ| below this uses the ξ → 0 limit

double mean_of(std::span<const double> x) {
  return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

double sd_of(std::span<const double> x) {
  const double m = mean_of(x);
  double s = 0;
  for (double v : x) s += (v - m) * (v - m);
  return std::sqrt(s / static_cast<double>(x.size() - 1));
}

double gumbel_loglik(double mu, double sigma, std::span<const double> x) {
  if (!(sigma > 0)) return -kInf;
  double l = -static_cast<double>(x.size()) * std::log(sigma);
  for (double v : x) {
    const double z = (v - mu) / sigma;
    l -= z + std::exp(-z);
  }
  return l;
}

// Coles (2001) eq. 3.7.
double gev_loglik(double mu, double sigma, double xi, std::span<const double> x) {
  if (std::abs(xi) < kShapeZero) return gumbel_loglik(mu, sigma, x);
  if (!(sigma > 0)) return -kInf;
  double l = -static_cast<double>(x.size()) * std::log(sigma);
  for (double v : x) {
    const double t = 1 + xi * (v - mu) / sigma;
    if (!(t > 0)) return -kInf;
    l -= (1 + 1 / xi) * std::log(t) + std::pow(t, -1 / xi);
  }
  return l;
}

double weibull_loglik(double gamma, double beta, double alpha, std::span<const double> x) {
  if (!(beta > 0) || !(alpha > 0)) return -kInf;
  double l = static_cast<double>(x.size()) * (std::log(alpha) - alpha * std::log(beta));
  for (double v : x) {
    const double y = v - gamma;
    if (!(y > 0)) return -kInf;
    l += (alpha - 1) * std::log(y) - std::pow(y / beta, alpha);
  }
  return l;
}

double rayleigh_loglik(double sigma, std::span<const double> x) {
  if (!(sigma > 0)) return -kInf;
  double l = 0;
  for (double v : x) {
    if (!(v > 0)) return -kInf;
    l += std::log(v / (sigma * sigma)) - v * v / (2 * sigma * sigma);
  }
  return l;
}

// Coles (2001) eq. 4.10.
double gpd_loglik(double sigma, double xi, std::span<const double> y) {
  if (!(sigma > 0)) return -kInf;
  double l = -static_cast<double>(y.size()) * std::log(sigma);
  for (double v : y) {
    if (v < 0) return -kInf;
    if (std::abs(xi) < kShapeZero) {
      l -= v / sigma;
      continue;
    }
    const double t = 1 + xi * v / sigma;
    if (!(t > 0)) return -kInf;
    l -= (1 + 1 / xi) * std::log(t);
  }
  return l;
}

// Covariance of the natural parameters: the inverse of the numerical Hessian of −ℓ (central differences).
Eigen::MatrixXd observed_covariance(ExtremeModel model, const std::vector<double>& p, std::span<const double> x) {
  const std::size_t k = p.size();
  std::vector<double> h(k);
  for (std::size_t i = 0; i < k; ++i)
    h[i] = 1e-4 * std::max(std::abs(p[i]), 0.1 * std::abs(p[std::min<std::size_t>(1, k - 1)]) + 1e-3);
  const auto f = [&](std::vector<double> q) { return -log_likelihood(model, q, x); };
  Eigen::MatrixXd hessian(k, k);
  const double f0 = f(p);
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = i; j < k; ++j) {
      auto shifted = [&](double si, double sj) {
        auto q = p;
        q[i] += si * h[i];
        q[j] += sj * h[j];
        return f(q);
      };
      const double value =
          i == j ? (shifted(1, 0) - 2 * f0 + shifted(-1, 0)) / (h[i] * h[i])
                 : (shifted(1, 1) - shifted(1, -1) - shifted(-1, 1) + shifted(-1, -1)) / (4 * h[i] * h[j]);
      hessian(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = value;
      hessian(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(i)) = value;
    }
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(hessian);
  if (llt.info() != Eigen::Success || !hessian.allFinite()) {
    return Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(k),
                                     std::numeric_limits<double>::quiet_NaN());
  }
  return llt.solve(Eigen::MatrixXd::Identity(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(k)));
}

ExtremeFit finish_fit(ExtremeModel model, std::vector<double> params, std::span<const double> data) {
  ExtremeFit fit;
  fit.model = model;
  fit.params = std::move(params);
  fit.data.assign(data.begin(), data.end());
  fit.loglik = log_likelihood(model, fit.params, data);
  fit.covariance = observed_covariance(model, fit.params, data);
  return fit;
}

// The profile log-likelihood of the Weibull location γ, with its (β, α), for the density
// f(x) = (α/β) ((x−γ)/β)^{α−1} exp(−((x−γ)/β)^α), x > γ.
struct WeibullProfile {
  double loglik = -kInf, beta = 0, alpha = 0;
};

// The two-parameter Weibull MLE of the excesses y_i = x_i − γ > 0, solved for one γ after another (the
// profile over γ). With l_i = ln y_i, m = mean(l) and u_i = l_i − m, the shape solves
//   g(α) = Σ w_i u_i / Σ w_i − 1/α = 0,  w_i = exp(α u_i)                       (∂ℓ/∂α = 0 with β eliminated)
// where g is increasing (g' = Var_w(u) + 1/α² > 0), so the root is unique; then β = exp(m + ln(Σ w / n)/α),
// i.e. (Σ y^α / n)^{1/α}, and at the MLE Σ (y/β)^α = n, so ℓ = n ln α − nα ln β + (α − 1) n m − n without a
// further pass. The root is found by Newton's method safeguarded by bisection of a sign-change bracket,
// started from the previous γ's shape (Brent's successive γ are close, so 3–4 steps suffice); the weights are
// scaled by exp(−α u_max) against overflow. One log per excess per γ and one exp per excess per step.
class WeibullProfiler {
 public:
  explicit WeibullProfiler(std::span<const double> x) : x_(x), u_(x.size()) {}

  WeibullProfile operator()(double gamma) {
    const auto n = static_cast<double>(x_.size());
    double m = 0;
    for (std::size_t i = 0; i < x_.size(); ++i) {
      const double y = x_[i] - gamma;
      if (!(y > 0)) return {};
      u_[i] = std::log(y);
      m += u_[i];
    }
    m /= n;
    double u_max = -kInf;
    for (auto& u : u_) {
      u -= m;
      u_max = std::max(u_max, u);
    }
    if (!(u_max > 0)) return {};  // all excesses equal: no shape
    struct Sums {
      double g, dg, ddg, log_mean_w;  // g(α), g'(α), g''(α), ln(Σ w / n) with the unscaled w
    };
    const auto sums = [&](double alpha) {
      double s = 0, s1 = 0, s2 = 0, s3 = 0;
      for (const double u : u_) {
        const double w = std::exp(alpha * (u - u_max)), wu = w * u;
        s += w, s1 += wu, s2 += wu * u, s3 += wu * u * u;
      }
      // The weighted mean, variance and third central moment of u: g' = Var_w(u) + 1/α², g'' = κ3 − 2/α³.
      const double mu = s1 / s, var = s2 / s - mu * mu, k3 = s3 / s - 3 * mu * (s2 / s) + 2 * mu * mu * mu;
      const double inv = 1 / alpha;
      return Sums{mu - inv, var + inv * inv, k3 - 2 * inv * inv * inv, std::log(s / n) + alpha * u_max};
    };
    double lo = kShapeMin, hi = kShapeMax;
    double alpha = std::clamp(alpha_, lo, hi);
    auto at = sums(alpha);
    for (int step = 0; step < 200; ++step) {
      (at.g < 0 ? lo : hi) = alpha;
      double next = alpha - 2 * at.g * at.dg / (2 * at.dg * at.dg - at.g * at.ddg);  // Halley
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      const bool converged = std::abs(next - alpha) <= 1e-14 * alpha || hi - lo <= 1e-14 * hi;
      alpha = next;
      at = sums(alpha);
      if (converged) break;
    }
    if (!(alpha > kShapeMin && alpha < kShapeMax) || !std::isfinite(at.g)) return {};
    alpha_ = alpha;
    const double log_beta = m + at.log_mean_w / alpha;
    return {n * (std::log(alpha) - alpha * log_beta + (alpha - 1) * m - 1), std::exp(log_beta), alpha};
  }

 private:
  static constexpr double kShapeMin = 1e-3, kShapeMax = 100;
  std::span<const double> x_;
  std::vector<double> u_;
  double alpha_ = 2;  // the start of the next root search: the last shape found
};

std::vector<double> weibull_mle(std::span<const double> x) {
  const auto [lo_it, hi_it] = std::minmax_element(x.begin(), x.end());
  const double range = *hi_it - *lo_it;
  const double upper = *lo_it - 1e-6 * range;
  const double lower = *lo_it - 5 * range;
  WeibullProfiler profile(x);
  const auto negative = [&](double gamma) { return -profile(gamma).loglik; };
  const auto [gamma, value] = boost::math::tools::brent_find_minima(negative, lower, upper, 40);
  (void)value;
  const auto p = profile(gamma);
  return {gamma, p.beta, p.alpha};
}

// Least squares of ln(−ln(1 − p_i)) = α ln(x_i − γ) − α ln β over the upper tail, γ by Brent's method.
ExtremeFit fit_weibull_tail(std::span<const double> x, double tail_fraction) {
  std::vector<double> sorted(x.begin(), x.end());
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  const std::size_t first =
      n - std::max<std::size_t>(3, static_cast<std::size_t>(tail_fraction * static_cast<double>(n)));
  struct Line {
    double sse = kInf, alpha = 0, beta = 0;
  };
  const auto line = [&](double gamma) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0, m = 0;
    for (std::size_t idx = first; idx < n; ++idx) {
      const double p = static_cast<double>(idx + 1) / static_cast<double>(n + 1);
      const double u = std::log(sorted[idx] - gamma), v = std::log(-std::log(1 - p));
      sx += u, sy += v, sxx += u * u, sxy += u * v, syy += v * v, m += 1;
    }
    const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
    const double intercept = (sy - slope * sx) / m;
    const double sse = syy - intercept * sy - slope * sxy;
    return Line{sse, slope, std::exp(-intercept / slope)};
  };
  const double range = sorted.back() - sorted.front();
  const auto [gamma, value] = boost::math::tools::brent_find_minima(
      [&](double g) { return line(g).sse; }, sorted.front() - 5 * range, sorted.front() - 1e-6 * range, 40);
  (void)value;
  const auto best = line(gamma);
  return finish_fit(ExtremeModel::weibull, {gamma, best.beta, best.alpha}, x);
}

}  // namespace

std::string model_name(ExtremeModel model) {
  switch (model) {
    case ExtremeModel::gumbel:
      return "gumbel";
    case ExtremeModel::gev:
      return "gev";
    case ExtremeModel::weibull:
      return "weibull";
    case ExtremeModel::rayleigh:
      return "rayleigh";
    case ExtremeModel::gpd:
      return "gpd";
  }
  return "unknown";
}

std::vector<std::string> parameter_names(ExtremeModel model) {
  switch (model) {
    case ExtremeModel::gumbel:
      return {"loc", "scale"};
    case ExtremeModel::gev:
      return {"loc", "scale", "shape"};
    case ExtremeModel::weibull:
      return {"loc", "scale", "shape"};
    case ExtremeModel::rayleigh:
      return {"scale"};
    case ExtremeModel::gpd:
      return {"scale", "shape"};
  }
  return {};
}

std::vector<double> ExtremeFit::standard_errors() const {
  std::vector<double> out(params.size());
  for (std::size_t idx = 0; idx < out.size(); ++idx) {
    out[idx] = std::sqrt(covariance(static_cast<Eigen::Index>(idx), static_cast<Eigen::Index>(idx)));
  }
  return out;
}

void check_fit_sample(std::span<const double> x, const InputLocation& where, const std::string& key) {
  if (x.size() < 3) {
    throw InputError(where, key, std::to_string(x.size()) + " values", "too few values for a fit", "at least 3 values");
  }
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  if (*lo == *hi) {
    throw InputError(where, key, format_value(*lo) + " (every value)", "constant series, nothing to fit",
                     "values that vary");
  }
}

double log_likelihood(ExtremeModel model, const std::vector<double>& p, std::span<const double> data) {
  switch (model) {
    case ExtremeModel::gumbel:
      return gumbel_loglik(p[0], p[1], data);
    case ExtremeModel::gev:
      return gev_loglik(p[0], p[1], p[2], data);
    case ExtremeModel::weibull:
      return weibull_loglik(p[0], p[1], p[2], data);
    case ExtremeModel::rayleigh:
      return rayleigh_loglik(p[0], data);
    case ExtremeModel::gpd:
      return gpd_loglik(p[0], p[1], data);
  }
  return -kInf;
}

ExtremeFit fit_gumbel(std::span<const double> x) {
  check_fit_sample(x);
  const double s = sd_of(x);
  const double x_min = *std::min_element(x.begin(), x.end());
  // Likelihood equation for σ (Coles 2001 §3.3.1 with ξ = 0): σ = mean(x) − Σ x e^{−x/σ} / Σ e^{−x/σ}; the
  // weights are taken relative to the smallest value so that none overflows.
  const double m = mean_of(x);
  const auto g = [&](double sigma) {
    double num = 0, den = 0;
    for (double v : x) {
      const double w = std::exp(-(v - x_min) / sigma);
      num += (v - m) * w;
      den += w;
    }
    return sigma + num / den;
  };
  std::uintmax_t iterations = 200;
  const auto [a, b] =
      boost::math::tools::toms748_solve(g, 1e-3 * s, 10 * s, boost::math::tools::eps_tolerance<double>(50), iterations);
  const double sigma = 0.5 * (a + b);
  double sum = 0;
  for (double v : x) sum += std::exp(-(v - x_min) / sigma);
  const double mu = x_min - sigma * std::log(sum / static_cast<double>(x.size()));
  return finish_fit(ExtremeModel::gumbel, {mu, sigma}, x);
}

ExtremeFit fit_gev(std::span<const double> x) {
  check_fit_sample(x);
  const auto gumbel = fit_gumbel(x);
  const auto objective = [&](const std::vector<double>& q) { return -gev_loglik(q[0], std::exp(q[1]), q[2], x); };
  std::vector<double> start = {gumbel.params[0], std::log(gumbel.params[1]), 0.05};
  NelderMeadResult best{start, objective(start), 0, false};
  for (int restart = 0; restart < 4; ++restart) {
    const double scale = gumbel.params[1];
    auto r = nelder_mead(objective, best.x, {0.2 * scale, 0.2, 0.1});
    const bool stable = std::abs(r.value - best.value) < 1e-10 * (1 + std::abs(r.value));
    if (r.value <= best.value) best = r;
    if (stable && restart > 0) break;
  }
  return finish_fit(ExtremeModel::gev, {best.x[0], std::exp(best.x[1]), best.x[2]}, x);
}

ExtremeFit fit_weibull(std::span<const double> x, WeibullMethod method, double tail_fraction) {
  check_fit_sample(x);
  return method == WeibullMethod::mle ? finish_fit(ExtremeModel::weibull, weibull_mle(x), x)
                                      : fit_weibull_tail(x, tail_fraction);
}

std::vector<double> fit_weibull_parameters(std::span<const double> x) {
  check_fit_sample(x);
  return weibull_mle(x);
}

ExtremeFit fit_rayleigh(std::span<const double> x) {
  check_fit_sample(x);
  double s2 = 0;
  for (double v : x) s2 += v * v;
  return finish_fit(ExtremeModel::rayleigh, {std::sqrt(s2 / (2 * static_cast<double>(x.size())))}, x);
}

std::vector<double> cluster_maxima(std::span<const double> series, double threshold, std::size_t run) {
  std::vector<double> out;
  bool in_cluster = false;
  double top = 0;
  std::size_t below = 0;
  for (double v : series) {
    if (v > threshold) {
      top = in_cluster ? std::max(top, v) : v;
      in_cluster = true;
      below = 0;
      continue;
    }
    if (in_cluster && ++below >= run) {
      out.push_back(top);
      in_cluster = false;
    }
  }
  if (in_cluster) out.push_back(top);
  return out;
}

ExtremeFit fit_gpd(std::span<const double> series, double threshold, std::size_t decluster_run) {
  check_fit_sample(series);
  const auto maxima = cluster_maxima(series, threshold, std::max<std::size_t>(1, decluster_run));
  std::vector<double> y;
  for (double v : maxima) y.push_back(v - threshold);
  check_fit_sample(y, {}, "exceedances over --threshold " + format_value(threshold));
  const double m = mean_of(y), v = sd_of(y) * sd_of(y);
  // Method-of-moments start (Hosking & Wallis 1987): ξ = (1 − m²/v)/2, σ = m (m²/v + 1)/2.
  const double xi0 = std::clamp(0.5 * (1 - m * m / v), -0.4, 0.4);
  const double sigma0 = 0.5 * m * (m * m / v + 1);
  const auto objective = [&](const std::vector<double>& q) { return -gpd_loglik(std::exp(q[0]), q[1], y); };
  NelderMeadResult best{{std::log(sigma0), xi0}, kInf, 0, false};
  for (int restart = 0; restart < 3; ++restart) {
    auto r = nelder_mead(objective, best.x, {0.2, 0.1});
    if (r.value <= best.value) best = r;
  }
  auto fit = finish_fit(ExtremeModel::gpd, {std::exp(best.x[0]), best.x[1]}, y);
  fit.threshold = threshold;
  fit.rate = static_cast<double>(y.size()) / static_cast<double>(series.size());
  return fit;
}

double fitted_cdf(const ExtremeFit& fit, const std::vector<double>& p, double x) {
  switch (fit.model) {
    case ExtremeModel::gumbel:
      return std::exp(-std::exp(-(x - p[0]) / p[1]));
    case ExtremeModel::gev: {
      if (std::abs(p[2]) < kShapeZero) return std::exp(-std::exp(-(x - p[0]) / p[1]));
      const double t = 1 + p[2] * (x - p[0]) / p[1];
      if (!(t > 0)) return p[2] > 0 ? 0.0 : 1.0;
      return std::exp(-std::pow(t, -1 / p[2]));
    }
    case ExtremeModel::weibull:
      return x <= p[0] ? 0.0 : 1 - std::exp(-std::pow((x - p[0]) / p[1], p[2]));
    case ExtremeModel::rayleigh:
      return x <= 0 ? 0.0 : 1 - std::exp(-x * x / (2 * p[0] * p[0]));
    case ExtremeModel::gpd: {
      if (x <= fit.threshold) return std::numeric_limits<double>::quiet_NaN();  // below u: not modelled
      const double y = x - fit.threshold;
      const double tail =
          std::abs(p[1]) < kShapeZero ? std::exp(-y / p[0]) : std::pow(std::max(0.0, 1 + p[1] * y / p[0]), -1 / p[1]);
      return 1 - fit.rate * tail;
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double exceedance_level(const ExtremeFit& fit, const std::vector<double>& p, double period) {
  const double yp = -std::log1p(-1 / period);  // −ln(1 − 1/N)
  switch (fit.model) {
    case ExtremeModel::gumbel:
      return p[0] - p[1] * std::log(yp);
    case ExtremeModel::gev:  // Coles (2001) eq. 3.4
      if (std::abs(p[2]) < kShapeZero) return p[0] - p[1] * std::log(yp);
      return p[0] - p[1] / p[2] * (1 - std::pow(yp, -p[2]));
    case ExtremeModel::weibull:
      return p[0] + p[1] * std::pow(std::log(period), 1 / p[2]);
    case ExtremeModel::rayleigh:
      return p[0] * std::sqrt(2 * std::log(period));
    case ExtremeModel::gpd: {  // Coles (2001) eq. 4.13 with ζ_u = λ
      const double nz = period * fit.rate;
      if (std::abs(p[1]) < kShapeZero) return fit.threshold + p[0] * std::log(nz);
      return fit.threshold + p[0] / p[1] * (std::pow(nz, p[1]) - 1);
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

std::vector<MeanResidualLife> mean_residual_life(std::span<const double> x, std::span<const double> thresholds) {
  std::vector<MeanResidualLife> out;
  for (double u : thresholds) {
    std::vector<double> excess;
    for (double v : x) {
      if (v > u) excess.push_back(v - u);
    }
    MeanResidualLife point{u, 0, 0, 0, excess.size()};
    if (!excess.empty()) point.mean_excess = mean_of(excess);
    const double half =
        excess.size() > 1 ? 1.959963984540054 * sd_of(excess) / std::sqrt(static_cast<double>(excess.size())) : 0.0;
    point.lo = point.mean_excess - half;
    point.hi = point.mean_excess + half;
    out.push_back(point);
  }
  return out;
}

}  // namespace seaway::kernels
