// Campaign results against independent references (issue 7 "Must hold"): the long-term Monte Carlo response
// at 1e-8 per peak against the long-term integration of Rayleigh short-term peak distributions from the
// model's own transfer function (linear sphere heave), and the operability tables against their definition.

#include <gtest/gtest.h>

#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <numbers>

#include "seaway/engine/cummins/cummins_body_file.hpp"
#include "seaway/engine/cummins/cummins_simulator.hpp"
#include "seaway/engine/database/wamit_reader.hpp"
#include "seaway/spectra/spectral_moments.hpp"
#include "seaway/spectra/spectrum_factory.hpp"
#include "test_campaign_fixture.hpp"

namespace {

using seaway::test::run_cli;
using seaway::test::temp_db;

std::string iacs_seas(double cover) {
  return "scatter = \"" + std::string(SEAWAY_DATA_DIR) + "/reference/iacs_rec34_north_atlantic.csv\"\n" +
         "probability_cover = " + std::to_string(cover) + "\n";
}

struct Row {
  double hs, tz, probability;
};

std::vector<Row> conditions(const std::string& db) {
  seaway::db::Connection con(db, seaway::db::OpenMode::read_only);
  auto q = con.prepare("SELECT hs, tz, probability FROM conditions ORDER BY condition_id");
  std::vector<Row> out;
  while (q.step()) out.push_back({q.column_double(0), q.column_double(1), q.column_double(2)});
  return out;
}

double long_term_value(const std::string& db, const std::string& quantity, const std::string& column) {
  seaway::db::Connection con(db, seaway::db::OpenMode::read_only);
  auto q = con.prepare("SELECT " + column + " FROM long_term_results WHERE response = 'heave' AND quantity = '" +
                       quantity + "' AND argument = 1e-8");
  EXPECT_TRUE(q.step()) << quantity;
  return q.column_double(0);
}

TEST(CampaignResults, LongTermHeaveAtOneInHundredMillionMatchesSpectralRayleighIntegration) {
  seaway::test::SphereCampaign campaign;
  campaign.seas = iacs_seas(0.3);
  campaign.realizations = 4;
  campaign.duration = 630;
  campaign.outputs = "[\"heave\"]";
  campaign.extra = "[long_term]\nbootstrap = 100\npeak_model = \"rayleigh\"\nprobability_levels = [1e-8]\n";
  const auto db = temp_db("long_term");
  const auto run = run_cli("run " + campaign.write() + " --db " + db + " --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.output;

  // The reference, independent of the campaign code: the continuous JONSWAP (γ = 3.3) of each cell, the
  // frequency-domain heave RAO of the same database and body (X = F/(−ω²(M + A) + iωB + C)), the response
  // moments m0, m2 by quadrature, Rayleigh peaks at the zero up-crossing rate ν0 = √(m2/m0)/2π (Rice 1944 in the
  // narrow-band limit), and Q_LT(x) = Σ p ν0 exp(−x²/2m0) / Σ p ν0 = 1e-8 solved by bisection.
  seaway::engine::WamitOptions options;
  options.prefix = std::string(SEAWAY_DATA_DIR) + "/reference/wamit_sphere/sphere";
  auto hydro = seaway::engine::WamitReader(options).read();
  auto body = seaway::engine::read_cummins_body(seaway::test::sphere_body_file(), hydro);
  const seaway::engine::CumminsSimulator simulator(hydro, body);
  struct Cell {
    double p, nu, m0;
  };
  std::vector<Cell> cells;
  for (const auto& c : conditions(db)) {
    seaway::spectra::SpectrumSpec spec;
    spec.type = "jonswap";
    spec.values = {{"hs", c.hs}, {"tz", c.tz}, {"gamma", 3.3}};
    const auto spectrum = seaway::spectra::make_spectrum(spec);
    const auto h2 = [&](double w) { return std::norm(simulator.transfer_function("heave", w, 0.0)); };
    const double m0 = seaway::spectra::weighted_integral(*spectrum, h2, 0.05, 6.0);
    const double m2 = seaway::spectra::weighted_integral(
        *spectrum, [&](double w) { return h2(w) * w * w; }, 0.05, 6.0);
    cells.push_back({c.probability, std::sqrt(m2 / m0) / (2 * std::numbers::pi), m0});
  }
  ASSERT_EQ(cells.size(), 5u);
  const auto q_lt = [&](double x) {
    double num = 0, den = 0;
    for (const auto& c : cells) num += c.p * c.nu * std::exp(-x * x / (2 * c.m0)), den += c.p * c.nu;
    return num / den;
  };
  double lo = 0, hi = 50;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (q_lt(mid) > 1e-8 ? lo : hi) = mid;
  }
  const double reference = 0.5 * (lo + hi);
  const double mc = long_term_value(db, "level_at_probability", "value");
  const double se = long_term_value(db, "level_at_probability", "standard_error");
  const double spectral = long_term_value(db, "spectral_level_at_probability", "value");
  std::cout << "long-term heave at 1e-8: Monte Carlo " << mc << " ± " << se << " m, reference " << reference
            << " m, campaign's spectral " << spectral << " m\n";
  EXPECT_GT(se, 0.0);
  EXPECT_NEAR(mc, reference, 3 * se);
  // The campaign's own spectral reference sums the discretised sea (99.9 % of m0): within 0.5 %.
  EXPECT_NEAR(spectral / reference, 1.0, 0.005);
}

struct Operability {
  std::map<double, double> limiting_hs;  // period → Hs
  double percent = 0;
  double percent_from_cells = 0;
  bool flags_consistent = true;
};

Operability operability(double limit) {
  seaway::test::SphereCampaign campaign;
  campaign.seas = iacs_seas(0.7);
  campaign.realizations = 2;
  campaign.duration = 200;
  campaign.outputs = "[\"heave\"]";
  campaign.extra =
      "[long_term]\nbootstrap = 10\npeak_model = \"rayleigh\"\n[[operability.criteria]]\noutput = "
      "\"heave\"\nstatistic = \"rms\"\nlimit = " +
      std::to_string(limit) + "\n";
  const auto db = temp_db("operability");
  const auto run = run_cli("run " + campaign.write() + " --db " + db + " --quiet");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  seaway::db::Connection con(db, seaway::db::OpenMode::read_only);
  Operability out;
  auto limits = con.prepare("SELECT period, limiting_hs FROM operability_limits WHERE heading_deg = 0");
  while (limits.step()) out.limiting_hs[limits.column_double(0)] = limits.column_double(1);
  auto summary = con.prepare("SELECT percent_operable FROM operability_summary");
  EXPECT_TRUE(summary.step());
  out.percent = summary.column_double(0);
  // The definition: the share of the evaluated cells' probability where every criterion holds.
  auto cells = con.prepare(
      "SELECT 100.0 * sum(CASE WHEN o.operable = 1 THEN c.probability ELSE 0 END) / sum(c.probability) "
      "FROM operability_cells o JOIN conditions c USING (condition_id)");
  EXPECT_TRUE(cells.step());
  out.percent_from_cells = cells.column_double(0);
  // Each cell's flag against the Monte Carlo RMS (mean of the realizations' standard deviations).
  auto flags = con.prepare(
      "SELECT o.operable, r.value FROM operability_cells o JOIN condition_results r USING (condition_id) "
      "WHERE r.response = 'heave' AND r.quantity = 'rms'");
  while (flags.step()) out.flags_consistent &= (flags.column_int(0) == 1) == (flags.column_double(1) <= limit);
  return out;
}

TEST(CampaignResults, OperabilityIsMonotoneInTheThresholdAndConsistentWithTheCells) {
  const std::vector<double> limits{0.15, 0.3, 0.6, 5.0};
  std::vector<Operability> results;
  for (const double l : limits) results.push_back(operability(l));
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    EXPECT_GE(r.percent, 0.0);
    EXPECT_LE(r.percent, 100.0);
    EXPECT_NEAR(r.percent, r.percent_from_cells, 1e-9);
    EXPECT_TRUE(r.flags_consistent) << "limit " << limits[i];
    EXPECT_FALSE(r.limiting_hs.empty());
    if (i == 0) continue;
    EXPECT_GE(r.percent, results[i - 1].percent);
    for (const auto& [period, hs] : r.limiting_hs) {
      EXPECT_GE(hs, results[i - 1].limiting_hs.at(period)) << "Tz " << period << ", limit " << limits[i];
    }
  }
  EXPECT_LT(results.front().percent, 100.0);  // the tightest limit stops some cells
  EXPECT_EQ(results.back().percent, 100.0);   // an RMS heave of 5 m is never reached
}

}  // namespace
