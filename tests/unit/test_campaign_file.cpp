// The campaign file: the key table in docs/campaigns.md matches the code's, defaults, and the expansion of a
// scatter diagram into conditions against a brute-force count of the IACS Rec. 34 table
// (tests/data/reference/iacs_rec34_north_atlantic.csv).

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <numeric>
#include <sstream>

#include "seaway/engine/campaign/campaign.hpp"
#include "seaway/spectra/scatter_diagram.hpp"

namespace {

const std::string iacs = std::string(SEAWAY_DATA_DIR) + "/reference/iacs_rec34_north_atlantic.csv";

TEST(CampaignFile, DocsHoldTheCurrentKeyTable) {
  std::ifstream in(std::string(SEAWAY_SOURCE_DIR) + "/docs/campaigns.md");
  ASSERT_TRUE(in) << "docs/campaigns.md missing";
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const std::string begin = "<!-- BEGIN campaign keys -->\n", end = "<!-- END campaign keys -->";
  const auto from = text.find(begin), to = text.find(end);
  ASSERT_NE(from, std::string::npos);
  ASSERT_NE(to, std::string::npos);
  EXPECT_EQ(text.substr(from + begin.size(), to - from - begin.size()), seaway::engine::campaign_keys_markdown());
}

TEST(CampaignFile, CoverKeepsTheMostProbableCellsAndReportsTheRest) {
  const std::string text = "[vessel]\nwamit = \"x\"\nmass_file = \"y\"\n[seas]\nscatter = \"" + iacs +
                           "\"\nprobability_cover = 0.95\n[headings]\nvalues = [90, 135, 180]\nprobabilities = [1, 1, 2]\n"
                           "[speeds]\nvalues = [0, 5]\n";
  const auto spec = seaway::engine::parse_campaign(text, "test.toml", "");
  EXPECT_EQ(spec.duration, 1200.0);  // the documented defaults
  EXPECT_EQ(spec.realizations, 2);
  const auto plan = seaway::engine::expand_campaign(spec);
  // Brute force: sort the cell probabilities, take them until 95 % is reached.
  const auto diagram = seaway::spectra::read_scatter_diagram(iacs);
  std::vector<double> p;
  for (const auto& c : diagram.cells()) p.push_back(c.probability);
  std::sort(p.rbegin(), p.rend());
  std::size_t kept = 0;
  double sum = 0;
  while (sum < 0.95 * (1 - 1e-12)) sum += p[kept++];
  EXPECT_EQ(plan.cells_total, p.size());
  EXPECT_EQ(plan.cells_kept, kept);
  EXPECT_NEAR(plan.skipped_probability, 1 - sum, 1e-12);
  ASSERT_EQ(plan.conditions.size(), kept * 3 * 2);
  double total = 0;
  for (const auto& c : plan.conditions) total += c.probability;
  EXPECT_NEAR(total, sum, 1e-12);  // cell × heading × speed weights, each normalised
  EXPECT_NEAR(plan.conditions[0].probability / plan.conditions[4].probability, 0.5, 1e-12);  // 90° vs 180°
  for (std::size_t i = 0; i < plan.conditions.size(); ++i) EXPECT_EQ(plan.conditions[i].id, std::int64_t(i));
}

TEST(CampaignFile, ListedStatesAreNormalised) {
  const std::string text =
      "[vessel]\nwamit = \"x\"\nmass_file = \"y\"\n[seas]\n[[seas.states]]\nhs = 2\ntp = 8\nprobability = 3\n"
      "[[seas.states]]\nhs = 4\ntz = 7\nprobability = 1\n";
  const auto plan = seaway::engine::expand_campaign(seaway::engine::parse_campaign(text, "t.toml", ""));
  ASSERT_EQ(plan.conditions.size(), 2u);
  EXPECT_NEAR(plan.conditions[0].probability, 0.75, 1e-15);
  EXPECT_EQ(plan.conditions[0].tp, 8.0);
  EXPECT_EQ(plan.conditions[1].tz, 7.0);
  EXPECT_EQ(plan.skipped_probability, 0.0);
}

}  // namespace
