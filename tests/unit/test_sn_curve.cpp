// S-N curves (DNV-RP-C203 2016) and Palmgren–Miner damage.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "seaway/kernels/csv.hpp"
#include "seaway/kernels/error.hpp"
#include "seaway/kernels/fatigue.hpp"
#include "seaway/kernels/sn_curve.hpp"

namespace seaway::kernels {
namespace {

double cell(const CsvTable& table, std::size_t row, const std::string& column) {
  const auto& text = table.rows[row][table.column_index(column)];
  return text.empty() ? 0.0 : table.number(row, table.column_index(column));
}

TEST(SnCurve, EmbeddedTableEqualsReferenceCsv) {
  const std::string path = std::string(SEAWAY_DATA_DIR) + "/reference/dnv_rp_c203_sn_curves.csv";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "reference table not present: " << path;
  const auto table = read_csv(path);
  const auto rows = dnv_rp_c203_table();
  ASSERT_EQ(rows.size(), table.rows.size());
  for (std::size_t idx = 0; idx < rows.size(); ++idx) {
    EXPECT_EQ(table.rows[idx][0], rows[idx].environment);
    EXPECT_EQ(table.rows[idx][1], rows[idx].curve);
    EXPECT_EQ(cell(table, idx, "m1"), rows[idx].m1);
    EXPECT_EQ(cell(table, idx, "log_a1"), rows[idx].log_a1);
    EXPECT_EQ(cell(table, idx, "m2"), rows[idx].m2);
    EXPECT_EQ(cell(table, idx, "log_a2"), rows[idx].log_a2);
    EXPECT_EQ(cell(table, idx, "knee_cycles"), rows[idx].knee_cycles);
    EXPECT_EQ(cell(table, idx, "fatigue_limit_mpa"), rows[idx].fatigue_limit_mpa);
  }
}

TEST(SnCurve, ConstantAmplitudeDamageIsNOverNOnBothSlopesAndAtTheKnee) {
  // DNV-RP-C203 Table 2-1, curve D in air: m1 = 3, log a1 = 12.164 (N <= 1e7); m2 = 5, log a2 = 15.606.
  const auto curve = SnCurve::dnv("in_air", "D");
  const double n = 1000;
  const double s_high = 100.0;  // on the first branch
  const double n_high = std::pow(10.0, 12.164 - 3 * std::log10(s_high));
  EXPECT_DOUBLE_EQ(miner_damage(std::vector<RainflowCycle>{{s_high, 0, n}}, curve).damage, n / n_high);
  const double s_low = 30.0;  // on the second branch
  const double n_low = std::pow(10.0, 15.606 - 5 * std::log10(s_low));
  EXPECT_DOUBLE_EQ(miner_damage(std::vector<RainflowCycle>{{s_low, 0, n}}, curve).damage, n / n_low);
  // The knee, anchored on the first branch at N = 1e7: S = 10^((12.164 − 7)/3) = 52.63 MPa (the table's
  // fatigue limit column, which agrees to 0.03 %).
  const double s_knee = curve.knee_stresses().at(0);
  EXPECT_NEAR(s_knee, 52.63, 3e-4 * 52.63);
  EXPECT_NEAR(curve.cycles_at_stress(s_knee), 1e7, 1e-6);
  EXPECT_NEAR(miner_damage(std::vector<RainflowCycle>{{s_knee, 0, n}}, curve).damage, n / 1e7, 1e-15);
  // Just below the knee the published second branch applies: it misses 1e7 by < 0.4 % (rounded log a2).
  EXPECT_NEAR(curve.cycles_at_stress(s_knee * (1 - 1e-12)) / 1e7, 1.0, 4e-3);
  EXPECT_NEAR(curve.stress_at_cycles(curve.cycles_at_stress(s_low)), s_low, 1e-9);
  EXPECT_NEAR(curve.stress_at_cycles(curve.cycles_at_stress(s_high)), s_high, 1e-9);
}

TEST(SnCurve, KneeBranchesMeetWithinTableRounding) {
  for (const auto& row : dnv_rp_c203_table()) {
    if (row.knee_cycles <= 0) continue;
    const auto curve = SnCurve::dnv(row.environment, row.curve);
    const double s = curve.knee_stresses()[0];
    const double log_n2 = row.log_a2 - row.m2 * std::log10(s);
    EXPECT_NEAR(log_n2, std::log10(row.knee_cycles), 0.006) << row.environment << ":" << row.curve;
    if (row.fatigue_limit_mpa > 0) {
      // The published fatigue limits are themselves rounded: they agree with branch 1 to 0.03 % (CSV header note).
      EXPECT_NEAR(s, row.fatigue_limit_mpa, 3e-4 * row.fatigue_limit_mpa) << row.curve;
    }
  }
}

TEST(SnCurve, ThicknessScfAndLoadFactor) {
  // DNV-RP-C203 eq. 2.4.3: log N = log a − m log(Δσ (t/t_ref)^k); t = 50 mm, t_ref = 25 mm, k = 0.2; SCF 1.5,
  // 2 MPa per load unit. A load range of 20 gives Δσ = 60 MPa, corrected 60·2^0.2 = 68.92 MPa (first branch).
  SnCorrections c;
  c.load_to_stress = 2;
  c.scf = 1.5;
  c.thickness = 50;
  const auto curve = SnCurve::dnv("in_air", "D", c);
  const double s = 60 * std::pow(2.0, 0.2);
  EXPECT_DOUBLE_EQ(curve.stress(20), s);
  EXPECT_NEAR(curve.cycles_to_failure(20) / std::pow(10.0, 12.164 - 3 * std::log10(s)), 1.0, 1e-12);
  c.thickness = 20;  // thinner than t_ref: no correction
  EXPECT_DOUBLE_EQ(SnCurve::dnv("in_air", "D", c).stress(20), 60);
}

TEST(SnCurve, SeawaterKneeAndFreeCorrosionSingleSlope) {
  // Table 2-2: seawater with CP, curve F: knee at 1e6 cycles, log a1 = 11.455. Table 2-4: free corrosion F, m = 3.
  const auto sw = SnCurve::dnv("seawater_cp", "F");
  EXPECT_NEAR(sw.cycles_at_stress(sw.knee_stresses()[0]), 1e6, 1e-6);
  EXPECT_NEAR(sw.cycles_at_stress(40) / std::pow(10.0, 15.091 - 5 * std::log10(40.0)), 1.0, 1e-14);
  const auto fc = SnCurve::dnv("free_corrosion", "F");
  EXPECT_TRUE(fc.knee_stresses().empty());
  EXPECT_DOUBLE_EQ(fc.cycles_at_stress(10), std::pow(10.0, 11.378 - 3 * std::log10(10.0)));
}

TEST(SnCurve, CustomSingleAndMultiSlope) {
  const auto single = SnCurve::parse("custom:3,12");
  EXPECT_DOUBLE_EQ(single.cycles_at_stress(100), 1e6);
  const auto two = SnCurve::parse("custom:3,12,5,16,1e7");
  EXPECT_NEAR(two.knee_stresses()[0], std::pow(10.0, 5.0 / 3.0), 1e-9);
  EXPECT_DOUBLE_EQ(two.cycles_at_stress(10), 1e11);  // 10^(16 − 5)
  const auto three = SnCurve::parse("custom:3,12,5,16,1e7,7,20,1e9");
  EXPECT_EQ(three.segments().size(), 3u);
  EXPECT_DOUBLE_EQ(three.cycles_at_stress(1), 1e20);
}

TEST(SnCurve, RejectsUnknownNamesAndBadFactors) {
  EXPECT_THROW((void)SnCurve::parse("dnv:in_air:Z"), InputError);
  EXPECT_THROW((void)SnCurve::parse("dnv:in_oil:D"), InputError);
  EXPECT_THROW((void)SnCurve::parse("iso:D"), InputError);
  EXPECT_THROW((void)SnCurve::parse("custom:3"), InputError);
  SnCorrections c;
  c.load_to_stress = -1;
  try {
    (void)SnCurve::dnv("in_air", "D", c);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "command line: --scale = -1: scale factor must be positive; allowed: > 0 MPa per load unit");
  }
}

TEST(Fatigue, GoodmanRaisesTensileMeanCyclesOnly) {
  const auto curve = SnCurve::parse("custom:3,12");
  MinerOptions goodman{MeanStress::goodman, 400.0};
  // σ_m = 100 MPa: S_eq = S / (1 − 100/400) = 4/3 S (Goodman 1899; e.g. Dowling, Mechanical Behavior of
  // Materials, eq. 9.16). Compressive means are left alone.
  EXPECT_DOUBLE_EQ(cycle_stress({30, 100, 1}, curve, goodman), 40);
  EXPECT_DOUBLE_EQ(cycle_stress({30, -100, 1}, curve, goodman), 30);
  EXPECT_DOUBLE_EQ(cycle_stress({30, 100, 1}, curve, {}), 30);
}

TEST(Fatigue, DamageEquivalentRangeInvertsTheCurve) {
  const auto curve = SnCurve::dnv("in_air", "D");
  const std::vector<RainflowCycle> cycles = {{80, 0, 1000}, {40, 0, 1e5}, {20, 0, 1e6}};
  const auto result = miner_damage(cycles, curve);
  const double s_eq = damage_equivalent_range(result.damage, result.cycles, curve);
  EXPECT_NEAR(result.cycles / curve.cycles_at_stress(s_eq), result.damage, 1e-12 * result.damage);
  // Single slope m = 3: (Σ n S³ / n_ref)^{1/3}, by hand.
  const double by_hand = std::cbrt((1000 * 512000.0 + 1e5 * 64000.0 + 1e6 * 8000.0) / 1e6);
  EXPECT_DOUBLE_EQ(equivalent_range(cycles, curve, 3, 1e6), by_hand);
}

}  // namespace
}  // namespace seaway::kernels
