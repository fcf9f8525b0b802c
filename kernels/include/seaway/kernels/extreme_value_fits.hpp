#pragma once
/// \file
/// Maximum-likelihood fits of extreme-value and peak distributions (DESIGN §9), with the covariance of the
/// estimates from the observed information (numerical Hessian of the log-likelihood at the optimum).
///  - Gumbel: F = exp(−exp(−(x−μ)/σ)).
///  - GEV in the convention of Coles (2001, An Introduction to Statistical Modeling of Extreme Values, eq. 3.2):
///    F = exp{−[1 + ξ (x−μ)/σ]^{−1/ξ}}, ξ > 0 heavy (Fréchet) tail, ξ < 0 bounded (Weibull type).
///  - 3-parameter Weibull of peaks: F = 1 − exp(−((x−γ)/β)^α), x > γ; by MLE (the location profiled by Brent's
///    method, the 2-parameter MLE for each location solved exactly) or by least squares on the upper tail.
///  - Rayleigh: F = 1 − exp(−x²/(2σ²)).
///  - GPD of declustered threshold excesses (Coles 2001 §4.3): P(X > u + y | X > u) = (1 + ξ y/σ)^{−1/ξ}.

#include <Eigen/Dense>

#include <span>
#include <string>
#include <vector>

#include "seaway/kernels/error.hpp"

namespace seaway::kernels {

enum class ExtremeModel { gumbel, gev, weibull, rayleigh, gpd };

/// The name of a model as on the command line (gumbel, gev, weibull, rayleigh, gpd).
[[nodiscard]] std::string model_name(ExtremeModel model);
/// The parameter names of a model, in the order of ExtremeFit::params:
/// gumbel {loc, scale}; gev {loc, scale, shape}; weibull {loc, scale, shape}; rayleigh {scale}; gpd {scale, shape}.
[[nodiscard]] std::vector<std::string> parameter_names(ExtremeModel model);

/// A fitted distribution.
struct ExtremeFit {
  ExtremeModel model = ExtremeModel::gumbel;
  std::vector<double> params;  ///< natural parameters [unit of x, or - for shapes]
  Eigen::MatrixXd covariance;  ///< covariance of params (inverse observed information); NaN if singular
  double loglik = 0;           ///< maximised log-likelihood
  std::vector<double> data;    ///< the values fitted (gpd: the excesses over the threshold)
  double threshold = 0;        ///< gpd: the threshold u [unit]
  double rate = 1;             ///< gpd: clusters per observation λ; 1 for the other models
  [[nodiscard]] std::vector<double> standard_errors() const;  ///< √diag(covariance)
};

/// Checks a sample for fitting: at least 3 finite values that are not all equal. Throws InputError
/// "<where>: <key> = <n> values: too few values for a fit; allowed: at least 3 values" or
/// "<where>: <key> = <v> (every value): constant series, nothing to fit; allowed: values that vary".
void check_fit_sample(std::span<const double> x, const InputLocation& where = {}, const std::string& key = "sample");

/// Log-likelihood of natural parameters `params` for `data` (−inf outside the support or for bad parameters).
[[nodiscard]] double log_likelihood(ExtremeModel model, const std::vector<double>& params,
                                    std::span<const double> data);

/// Gumbel MLE (the scale solves the likelihood equation by TOMS 748; the location follows in closed form).
[[nodiscard]] ExtremeFit fit_gumbel(std::span<const double> maxima);
/// GEV MLE (Nelder–Mead on (μ, ln σ, ξ) from the Gumbel fit, restarted until stable).
[[nodiscard]] ExtremeFit fit_gev(std::span<const double> maxima);

/// How the Weibull is fitted.
enum class WeibullMethod { mle, tail_least_squares };
/// 3-parameter Weibull of peaks. `tail_fraction` (least squares only): the upper fraction of the sorted sample
/// fitted, with plotting positions i/(n+1).
[[nodiscard]] ExtremeFit fit_weibull(std::span<const double> peaks, WeibullMethod method = WeibullMethod::mle,
                                     double tail_fraction = 0.3);
/// The parameters {location γ, scale β, shape α} of fit_weibull(peaks) by MLE, the same numbers, without the
/// covariance (which costs about a third of a fit): for the long-term bootstraps' many replicate fits.
[[nodiscard]] std::vector<double> fit_weibull_parameters(std::span<const double> peaks);
/// Rayleigh MLE σ² = Σx²/(2n).
[[nodiscard]] ExtremeFit fit_rayleigh(std::span<const double> peaks);
/// GPD MLE of the excesses over `threshold` of the cluster maxima of `series` (runs declustering with run
/// length `decluster_run`, Coles 2001 §5.3.2). rate = clusters / observations.
[[nodiscard]] ExtremeFit fit_gpd(std::span<const double> series, double threshold, std::size_t decluster_run = 1);

/// Cumulative distribution of one value (gpd: of one observation, 1 − λ(1 + ξ(x−u)/σ)^{−1/ξ} above u).
[[nodiscard]] double fitted_cdf(const ExtremeFit& fit, const std::vector<double>& params, double x);
/// The level exceeded with probability 1/period by one value (one block, one peak, one observation).
[[nodiscard]] double exceedance_level(const ExtremeFit& fit, const std::vector<double>& params, double period);

/// One point of a mean-residual-life plot (Coles 2001 §4.3.1).
struct MeanResidualLife {
  double threshold = 0;    ///< u [unit]
  double mean_excess = 0;  ///< mean of x − u over x > u [unit]
  double lo = 0, hi = 0;   ///< 95 % normal interval of the mean excess [unit]
  std::size_t count = 0;   ///< values above u
};
/// The mean excess over each threshold (for threshold choice: linear in u above a valid GPD threshold).
[[nodiscard]] std::vector<MeanResidualLife> mean_residual_life(std::span<const double> x,
                                                               std::span<const double> thresholds);

/// Cluster maxima of the runs above `threshold` (a cluster ends after `run` values at or below it).
[[nodiscard]] std::vector<double> cluster_maxima(std::span<const double> series, double threshold, std::size_t run);

}  // namespace seaway::kernels
