// Rejected result settings of a campaign (docs/campaigns.md "Results"): an unknown fit and a POT threshold
// quantile out of range, with their exact message (file:line) and exit code 2 of `seaway check`.

#include <gtest/gtest.h>

#include <algorithm>

#include "../analytic/test_campaign_fixture.hpp"

namespace {

using seaway::test::run_cli;

void expect_refused(const std::string& statistics, const std::string& needle, const std::string& message) {
  seaway::test::SphereCampaign campaign;
  campaign.extra = "[statistics]\n" + statistics;
  const auto text = campaign.text();
  const auto file = seaway::test::write_temp_file("results_input.toml", text);
  const auto at = text.find(needle);
  ASSERT_NE(at, std::string::npos);
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
  const auto r = run_cli("check " + file);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.err, "seaway: error: " + file + ":" + std::to_string(line) + ": " + message + "\n");
}

TEST(CampaignResultsInput, UnknownFitIsRefusedWithTheAllowedOnes) {
  expect_refused("fits = [\"gumbel\", \"pot\"]\n", "fits",
                 "statistics.fits = \"pot\": unknown value; allowed: gumbel, gev, gpd");
}

TEST(CampaignResultsInput, PotQuantileOutsideHalfToOneIsRefused) {
  expect_refused("fits = [\"gpd\"]\npot_quantile = 1.0\n", "pot_quantile",
                 "statistics.pot_quantile = 1: out of range; allowed: 0.5 <= pot_quantile < 1");
  expect_refused("pot_quantile = 0.3\n", "pot_quantile",
                 "statistics.pot_quantile = 0.3: out of range; allowed: 0.5 <= pot_quantile < 1");
}

}  // namespace
