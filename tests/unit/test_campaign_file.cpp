// The campaign file: the key table in docs/campaigns.md matches the code's, defaults, and the expansion of a
// scatter diagram into conditions against a brute-force count of the IACS Rec. 34 table
// (tests/data/reference/iacs_rec34_north_atlantic.csv).

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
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
  const std::string text =
      "[vessel]\nwamit = \"x\"\nmass_file = \"y\"\n[seas]\nscatter = \"" + iacs +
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

// The values a documented default stands for (docs/campaigns.md, the "default" column): a number, a string in
// quotes, true/false, or a list "[a, b]" of them.
std::vector<std::string> documented_values(std::string text) {
  if (text.size() >= 2 && text.front() == '[' && text.back() == ']') text = text.substr(1, text.size() - 2);
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    item.erase(0, item.find_first_not_of(' '));
    if (item.size() >= 2 && item.front() == '"' && item.back() == '"') item = item.substr(1, item.size() - 2);
    out.push_back(item);
  }
  return out;
}

std::vector<std::string> values(const std::vector<double>& v) {
  std::vector<std::string> out;
  for (const double x : v) {
    std::ostringstream text;
    text.precision(17);
    text << x;
    out.push_back(text.str());
  }
  return out;
}
std::vector<std::string> values(double v) {
  return values(std::vector<double>{v});
}
std::vector<std::string> values(const std::vector<std::string>& v) {
  return v;
}
std::vector<std::string> values(const std::string& v) {
  return {v};
}
std::vector<std::string> values(bool v) {
  return {v ? "true" : "false"};
}

// Two value lists equal: numbers by value, anything else as text.
void expect_same_values(const std::vector<std::string>& documented, const std::vector<std::string>& applied,
                        const std::string& key) {
  ASSERT_EQ(documented.size(), applied.size()) << key;
  for (std::size_t i = 0; i < documented.size(); ++i) {
    char* end = nullptr;
    const double d = std::strtod(documented[i].c_str(), &end);
    if (end && *end == '\0' && !documented[i].empty()) {
      EXPECT_EQ(d, std::strtod(applied[i].c_str(), nullptr)) << key;
    } else {
      EXPECT_EQ(documented[i], applied[i]) << key;
    }
  }
}

// Every documented default is the value a file that leaves the key out gets, in the campaign's tables and in the
// elements of its arrays of tables (a sea state, a fatigue cut, an operability criterion).
TEST(CampaignFile, AKeyLeftOutGetsItsDocumentedDefault) {
  const std::string text =
      "[vessel]\nwamit = \"x\"\nmass_file = \"y\"\n[seas]\n[[seas.states]]\nhs = 2\ntp = 8\n"
      "[[responses.fatigue]]\noutput = \"heave\"\n[[operability.criteria]]\noutput = \"heave\"\nlimit = 1\n";
  const auto s = seaway::engine::parse_campaign(text, "t.toml", "");
  ASSERT_EQ(s.states.size(), 1u);
  ASSERT_EQ(s.fatigue.size(), 1u);
  ASSERT_EQ(s.criteria.size(), 1u);
  const std::map<std::string, std::vector<std::string>> applied{
      {"name", values(s.name)},
      {"vessel.rho", values(s.rho)},
      {"vessel.g", values(s.g)},
      {"vessel.ulen", values(s.ulen)},
      {"seas.states[].probability", values(s.states[0].probability)},
      {"seas.spectrum", values(s.spectrum)},
      {"seas.gamma", values(s.gamma)},
      {"seas.spreading", values(s.spreading)},
      {"seas.probability_cover", values(s.probability_cover)},
      {"seas.min_cell_probability", values(s.min_cell_probability)},
      {"headings.values", values(s.headings_deg)},
      {"speeds.values", values(s.speeds)},
      {"simulation.duration", values(s.duration)},
      {"simulation.dt", values(s.dt)},
      {"simulation.ramp", values(s.ramp)},
      {"simulation.transient", values(s.transient)},
      {"simulation.repeat_period", values(s.repeat_period)},
      {"simulation.energy_fraction", values(s.energy_fraction)},
      {"simulation.realizations", values(double(s.realizations))},
      {"simulation.seed", values(double(s.seed))},
      {"simulation.linear", values(s.linear)},
      {"responses.histogram_bins", values(double(s.histogram_bins))},
      {"responses.fatigue[].sn", values(s.fatigue[0].sn)},
      {"responses.fatigue[].stress_factor", values(s.fatigue[0].stress_factor)},
      {"responses.fatigue[].scf", values(s.fatigue[0].scf)},
      {"statistics.fits", values(s.fits)},
      {"statistics.target_duration", values(s.target_duration)},
      {"statistics.pot_quantile", values(s.pot_quantile)},
      {"long_term.life_years", values(s.life_years)},
      {"long_term.return_periods", values(s.return_periods)},
      {"long_term.probability_levels", values(s.probability_levels)},
      {"long_term.bootstrap", values(double(s.bootstrap))},
      {"long_term.peak_model", values(s.peak_model)},
      {"operability.criteria[].statistic", values(s.criteria[0].statistic)},
      {"storage.series_budget_mb", values(s.series_budget_mb)},
  };
  std::size_t with_value = 0;
  for (const auto& k : seaway::engine::campaign_keys()) {
    const auto it = applied.find(k.path);
    const bool documented_value = k.default_text != "—" && k.default_text.rfind("required", 0) != 0 &&
                                  k.default_text != "uniform" && k.default_text != "the model's defaults";
    EXPECT_EQ(it != applied.end(), documented_value) << k.path << " (default " << k.default_text << ")";
    if (it == applied.end()) continue;
    ++with_value;
    expect_same_values(documented_values(k.default_text), it->second, k.path);
  }
  EXPECT_EQ(with_value, applied.size());
  // The keys without a value leave their field empty: uniform weights, the model's default outputs.
  EXPECT_TRUE(s.heading_probabilities.empty());
  EXPECT_TRUE(s.speed_probabilities.empty());
  EXPECT_TRUE(s.outputs.empty());
}

}  // namespace
