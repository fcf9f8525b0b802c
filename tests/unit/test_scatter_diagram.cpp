// Scatter diagrams read from the IACS Rec. 34 layout (spectra/scatter_diagram.hpp).

#include <gtest/gtest.h>

#include <filesystem>
#include <numeric>

#include "seaway/spectra/scatter_diagram.hpp"

using namespace seaway::spectra;

namespace {
const std::string iacs = std::string(SEAWAY_DATA_DIR) + "/reference/iacs_rec34_north_atlantic.csv";
}

TEST(ScatterDiagram, ReadsIacsRec34) {
  if (!std::filesystem::exists(iacs)) GTEST_SKIP() << "no " << iacs;
  const auto d = read_scatter_diagram(iacs);
  // IACS Rec. 34 (Rev. 1, 2001), North Atlantic: Hs rows 0.5..16.5 m, Tz columns 1.5..18.5 s,
  // total 99 999.8 occurrences (the file's header says so; the sum row and column are ignored).
  ASSERT_EQ(d.hs().size(), 17u);
  ASSERT_EQ(d.period().size(), 18u);
  EXPECT_EQ(d.period_kind(), ScatterPeriod::tz);
  EXPECT_NEAR(d.total_count(), 99999.8, 1e-6);
  EXPECT_NEAR(d.probability(2, 7), 7449.5 / 99999.8, 1e-15);  // Hs 2.5 m, Tz 8.5 s
  const auto hs = d.hs_marginal();
  EXPECT_NEAR(std::accumulate(hs.begin(), hs.end(), 0.0), 1.0, 1e-12);
  // Row sums as printed in the table (rounded there to 0.1 occurrences).
  EXPECT_NEAR(hs[1] * 99999.8, 22575.4, 0.15);
  EXPECT_NEAR(hs[16] * 99999.8, 0.9, 0.05);
  const auto tz = d.period_marginal();
  EXPECT_NEAR(tz[7] * 99999.8, 24878.8, 0.15);  // the col_sum row, Tz = 8.5 s
  double cells = 0.0;
  for (const auto& c : d.cells()) cells += c.probability;
  EXPECT_NEAR(cells, 1.0, 1e-12);
}
