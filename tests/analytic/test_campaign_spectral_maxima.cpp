// Per-condition extremes of a campaign against closed forms and brute force (issue 7 "Results": fits, return
// levels and the spectral (linear) references next to the Monte Carlo values), on the linear WAMIT sphere in heave:
//  - the Monte Carlo mean of the record maxima against the Rice expected maximum (Cartwright & Longuet-Higgins
//    1956) of the same spectral moments, within the reported standard error;
//  - the POT/GPD fit of the peaks against a brute-force maximisation of the GPD likelihood (Coles 2001 eq. 4.10)
//    of cluster maxima declustered here, and its 3-hour level against the Rayleigh most probable maximum.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#include "test_campaign_fixture.hpp"

namespace {

using seaway::test::run_cli;
using seaway::test::temp_db;

double phi(double x) {
  return 0.5 * std::erfc(-x / std::numbers::sqrt2);
}

// CDF of the peaks of a Gaussian process in η = x/√m0, bandwidth ε (Cartwright & Longuet-Higgins 1956, the
// integral of their eq. 5.8): Φ(η/ε) − √(1−ε²) e^{−η²/2} Φ(η√(1−ε²)/ε).
double rice_cdf(double eta, double epsilon) {
  const double r = std::sqrt(1 - epsilon * epsilon);
  return phi(eta / epsilon) - r * std::exp(-eta * eta / 2) * phi(eta * r / epsilon);
}

// E[max of N independent peaks] in units of √m0: ∫_0^12 (1 − F^N) dη − ∫_−8^0 F^N dη, each by the
// trapezoidal rule with 10⁵ steps.
double rice_expected_max(double n, double epsilon) {
  const auto trapezoid = [](auto f, double a, double b) {
    const int steps = 100000;
    const double h = (b - a) / steps;
    double sum = 0.5 * (f(a) + f(b));
    for (int k = 1; k < steps; ++k) sum += f(a + k * h);
    return sum * h;
  };
  const auto fn = [&](double eta) { return std::pow(rice_cdf(eta, epsilon), n); };
  return trapezoid([&](double eta) { return 1 - fn(eta); }, 0.0, 12.0) - trapezoid(fn, -8.0, 0.0);
}

struct Quantity {
  double value = std::nan(""), se = std::nan("");
};

Quantity quantity(seaway::db::Connection& con, const std::string& name) {
  auto q = con.prepare(
      "SELECT value, standard_error FROM condition_results WHERE condition_id = 0 AND response = 'heave' AND "
      "quantity = ?1");
  q.bind(1, name);
  Quantity out;
  if (q.step()) out = {q.column_double(0), q.column_is_null(1) ? std::nan("") : q.column_double(1)};
  return out;
}

TEST(CampaignSpectralMaxima, RecordMaximumMatchesRiceAndGpdMatchesBruteForceLikelihood) {
  seaway::test::SphereCampaign campaign;
  campaign.seas = "[[seas.states]]\nhs = 2.0\ntz = 6.0\nprobability = 1\n";
  campaign.realizations = 40;
  campaign.duration = 630;
  campaign.outputs = "[\"heave\"]";
  campaign.extra =
      "[statistics]\nfits = [\"gumbel\", \"gpd\"]\npot_quantile = 0.9\n[long_term]\nbootstrap = 10\npeak_model = "
      "\"rayleigh\"\n";
  const auto db = temp_db("spectral_maxima");
  const auto run = run_cli("run " + campaign.write() + " --db " + db + " --threads 2 --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  seaway::db::Connection con(db, seaway::db::OpenMode::read_only);
  auto ref = con.prepare("SELECT m0, m2, m4, nu0, mpm_rayleigh FROM spectral_references WHERE response = 'heave'");
  ASSERT_TRUE(ref.step());
  const double m0 = ref.column_double(0), m2 = ref.column_double(1), m4 = ref.column_double(2);
  const double nu0 = ref.column_double(3), mpm = ref.column_double(4);

  // Rice: ν_p T peaks, ε = √(1 − m2²/(m0 m4)), T = 600 s after the transient.
  const double t = 600, epsilon = std::sqrt(1 - m2 * m2 / (m0 * m4));
  const double n_peaks = std::sqrt(m4 / m2) / (2 * std::numbers::pi) * t;
  const double rice = std::sqrt(m0) * rice_expected_max(n_peaks, epsilon);
  const auto spectral = quantity(con, "spectral_expected_max");
  const auto mc = quantity(con, "mean_max");
  std::cout << "record maximum: Monte Carlo " << mc.value << " ± " << mc.se << " m, Rice " << rice << " m (campaign's "
            << spectral.value << "), epsilon " << epsilon << ", N " << n_peaks << "\n";
  EXPECT_NEAR(spectral.value / rice, 1.0, 1e-5);
  EXPECT_GT(mc.se, 0.0);
  EXPECT_NEAR(mc.value, rice, 3 * mc.se);

  // POT: the threshold, declustering and GPD likelihood written out here.
  std::vector<std::vector<double>> peaks;
  auto p = con.prepare("SELECT peaks FROM realization_peaks WHERE response = 'heave' ORDER BY realization_index");
  while (p.step()) {
    const auto blob = p.column_blob(0);
    std::vector<double> x(blob.size() / sizeof(double));
    std::memcpy(x.data(), blob.data(), blob.size());
    peaks.push_back(std::move(x));
  }
  ASSERT_EQ(peaks.size(), 40u);
  std::vector<double> all;
  for (const auto& x : peaks) all.insert(all.end(), x.begin(), x.end());
  std::sort(all.begin(), all.end());
  const double pos = 0.9 * double(all.size() - 1);
  const auto lo = static_cast<std::size_t>(pos);
  const double u = all[lo] + (pos - double(lo)) * (all[lo + 1] - all[lo]);
  std::vector<double> y;  // cluster excesses: a cluster is a run of successive peaks above u in one record
  for (const auto& x : peaks) {
    double top = 0;
    bool in_cluster = false;
    for (const double v : x) {
      if (v > u) {
        top = in_cluster ? std::max(top, v) : v, in_cluster = true;
      } else if (in_cluster) {
        y.push_back(top - u), in_cluster = false;
      }
    }
    if (in_cluster) y.push_back(top - u);
  }
  const auto loglik = [&](double sigma, double xi) {
    double l = -double(y.size()) * std::log(sigma);
    for (const double v : y) {
      const double z = 1 + xi * v / sigma;
      if (z <= 0) return -1e300;
      l -= std::abs(xi) < 1e-9 ? v / sigma : (1 + 1 / xi) * std::log(z);
    }
    return l;
  };
  // A zooming grid over (σ, ξ): 201 × 201 points, then ten times finer around the best, three times.
  double best_s = 0.5, best_x = 0, span_s = 0.5, span_x = 0.5, best = -1e300;
  for (int pass = 0; pass < 4; ++pass) {
    const double cs = best_s, cx = best_x;
    for (int i = 0; i <= 200; ++i) {
      for (int j = 0; j <= 200; ++j) {
        const double s = cs + span_s * (i - 100) / 100.0, x = cx + span_x * (j - 100) / 100.0;
        if (s <= 0) continue;
        const double l = loglik(s, x);
        if (l > best) best = l, best_s = s, best_x = x;
      }
    }
    span_s /= 10, span_x /= 10;
  }
  const auto threshold = quantity(con, "gpd_threshold");
  const auto scale = quantity(con, "gpd_scale"), shape = quantity(con, "gpd_shape");
  const auto rate = quantity(con, "gpd_rate"), level = quantity(con, "gpd_level_target");
  std::cout << "GPD: u " << threshold.value << " (" << u << "), clusters " << y.size() << ", sigma " << scale.value
            << " (" << best_s << "), xi " << shape.value << " (" << best_x << "), 3-hour level " << level.value << " ± "
            << level.se << " m, Rayleigh MPM " << mpm << " m\n";
  EXPECT_EQ(threshold.value, u);
  EXPECT_NEAR(rate.value, double(y.size()) / double(all.size()), 1e-15);
  EXPECT_NEAR(scale.value, best_s, 2e-3 * best_s);
  EXPECT_NEAR(shape.value, best_x, 2e-3);
  // For Rayleigh peaks the excesses over a high u are nearly exponential with scale m0/u (Coles 2001 §4.2:
  // the Gumbel domain, ξ = 0): the fitted ξ is small, σ near m0/u.
  EXPECT_LT(std::abs(shape.value), 3 * shape.se + 0.05);
  EXPECT_NEAR(scale.value, m0 / u, 3 * scale.se + 0.1 * m0 / u);
  // The level with one cluster above it in 3 h against √(2 m0 ln(ν0 T)) (clusters of grouped peaks count once,
  // so the GPD level lies at or a little below the Rayleigh one: 3 %).
  EXPECT_GT(level.se, 0.0);
  EXPECT_NEAR(level.value, mpm, 3 * level.se + 0.03 * mpm);
  EXPECT_GT(nu0, 0.0);
}

}  // namespace
