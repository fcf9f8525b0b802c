// The results step streams the database condition by condition (docs/campaigns.md "Memory of the results
// step"); its long-term numbers must be those of the whole-campaign, in-memory library path it replaced:
// kernels::long_term_from_peaks, kernels::bootstrap_return_levels and kernels::bootstrap_lifetime_damage called
// here on every peak and damage read back from the database. Bitwise, for few realizations per condition (equal
// resamples share a fit) and for many (more than 64: every replicate fitted), for Rayleigh and Weibull peaks.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>

#include "../analytic/test_campaign_fixture.hpp"
#include "seaway/kernels/long_term.hpp"

namespace {

using seaway::test::run_cli;
using seaway::test::temp_db;

// Every condition with at least 3 peaks of `response`, its done realizations in key order.
std::vector<seaway::kernels::ConditionRealizations> read_back(const std::string& db, const std::string& response,
                                                              double duration) {
  seaway::db::Connection con(db, seaway::db::OpenMode::read_only);
  std::map<std::int64_t, seaway::kernels::ConditionRealizations> by_id;
  auto c = con.prepare("SELECT condition_id, probability FROM conditions ORDER BY condition_id");
  while (c.step()) by_id[c.column_int(0)] = {c.column_double(1), duration, {}, {}};
  auto p = con.prepare(
      "SELECT p.condition_id, p.peaks, s.damage FROM realization_peaks p JOIN realization_statistics s USING "
      "(condition_id, realization_index, response) WHERE p.response = ?1 ORDER BY p.condition_id, "
      "p.realization_index");
  p.bind(1, response);
  while (p.step()) {
    const auto blob = p.column_blob(1);
    std::vector<double> peaks(blob.size() / sizeof(double));
    if (!peaks.empty()) std::memcpy(peaks.data(), blob.data(), blob.size());
    auto& r = by_id.at(p.column_int(0));
    r.peaks.push_back(std::move(peaks));
    r.damage.push_back(p.column_double(2));
  }
  std::vector<seaway::kernels::ConditionRealizations> out;
  for (auto& [id, r] : by_id) {
    std::size_t n = 0;
    for (const auto& x : r.peaks) n += x.size();
    if (n >= 3) out.push_back(std::move(r));
  }
  return out;
}

struct Stored {
  double value, standard_error, lo, hi;
};

Stored stored(const std::string& db, const std::string& response, const std::string& quantity, double argument) {
  seaway::db::Connection con(db, seaway::db::OpenMode::read_only);
  auto q = con.prepare(
      "SELECT value, standard_error, lo, hi FROM long_term_results WHERE response = ?1 AND quantity = ?2 AND "
      "argument = ?3");
  q.bind(1, response).bind(2, quantity).bind(3, argument);
  EXPECT_TRUE(q.step()) << response << " " << quantity << " " << argument;
  return {q.column_double(0), q.column_double(1), q.column_double(2), q.column_double(3)};
}

void expect_same(const Stored& s, const seaway::kernels::BootstrapEstimate& e, const std::string& what) {
  EXPECT_EQ(s.value, e.estimate) << what;
  EXPECT_EQ(s.standard_error, e.standard_error) << what;
  EXPECT_EQ(s.lo, e.lo) << what;
  EXPECT_EQ(s.hi, e.hi) << what;
}

void check_against_library(int realizations, double duration, const std::string& model_name, int bootstrap) {
  seaway::test::SphereCampaign campaign;
  campaign.seas =
      "[[seas.states]]\nhs = 1.5\ntz = 5.5\nprobability = 0.6\n[[seas.states]]\nhs = 3.0\ntz = 7.0\nprobability = "
      "0.4\n";
  campaign.realizations = realizations;
  campaign.duration = duration;
  campaign.outputs = "[\"heave\"]";
  campaign.extra = "[[responses.fatigue]]\noutput = \"heave\"\nstress_factor = 20.0\n[long_term]\nbootstrap = " +
                   std::to_string(bootstrap) + "\npeak_model = \"" + model_name +
                   "\"\nreturn_periods = [1, 25]\nprobability_levels = [1e-6, 1e-8]\n";
  const auto db = temp_db("stream_" + model_name);
  const auto run = run_cli("run " + campaign.write() + " --db " + db + " --threads 2 --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.output;

  const double t_sim = duration - 30;  // the fixture's transient
  const auto data = read_back(db, "heave", t_sim);
  ASSERT_EQ(data.size(), 2u);
  ASSERT_EQ(data[0].peaks.size(), static_cast<std::size_t>(realizations));
  const auto model =
      model_name == "rayleigh" ? seaway::kernels::PeakModel::rayleigh : seaway::kernels::PeakModel::weibull;
  const auto distribution = seaway::kernels::long_term_from_peaks(data, model);
  const double rate = distribution.mean_rate();
  EXPECT_EQ(stored(db, "heave", "mean_peak_rate", 0).value, rate);
  // The results step's periods: 1/(q ν̄) for the levels per peak, then the return periods in years.
  const std::vector<double> q{1e-6, 1e-8}, years{1, 25};
  std::vector<double> periods;
  for (const double v : q) periods.push_back(1.0 / (v * rate * seaway::kernels::kSecondsPerYear));
  periods.insert(periods.end(), years.begin(), years.end());
  const auto levels = seaway::kernels::bootstrap_return_levels(data, model, periods, bootstrap, 7);
  for (std::size_t i = 0; i < q.size(); ++i)
    expect_same(stored(db, "heave", "level_at_probability", q[i]), levels[i], "level at " + std::to_string(q[i]));
  for (std::size_t i = 0; i < years.size(); ++i)
    expect_same(stored(db, "heave", "return_level", years[i]), levels[q.size() + i], "return level");
  const auto damage =
      seaway::kernels::bootstrap_lifetime_damage(data, 25 * seaway::kernels::kSecondsPerYear, bootstrap, 7);
  expect_same(stored(db, "heave", "lifetime_damage", 25), damage, "lifetime damage");
  EXPECT_GT(levels[0].standard_error, 0.0);
  EXPECT_GT(damage.standard_error, 0.0);
}

TEST(CampaignResultsStream, FewRealizationsWeibullEqualsTheWholeCampaignBootstrap) {
  check_against_library(3, 330, "weibull", 40);
}

TEST(CampaignResultsStream, ManyRealizationsRayleighEqualsTheWholeCampaignBootstrap) {
  check_against_library(70, 100, "rayleigh", 20);
}

}  // namespace
