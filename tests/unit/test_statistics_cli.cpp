// The rainflow, fatigue and extremes commands end to end (SEAWAY_EXE): output format and values against the
// library results and the references of the library tests.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "../support/run_cli.hpp"

namespace seaway {
namespace {

std::string write(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / ("seaway_stats_cli_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

// The number after "key": in a flat JSON text (NaN if absent).
double json_number(const std::string& text, const std::string& key) {
  const auto at = text.find("\"" + key + "\":");
  if (at == std::string::npos) return std::nan("");
  return std::strtod(text.c_str() + at + key.size() + 3, nullptr);
}

// ASTM E1049-85 Fig. 6 history with a time column.
const std::string kAstm = "t,load\n0,-2\n1,1\n2,-3\n3,5\n4,-1\n5,3\n6,-4\n7,4\n8,-2\n";

TEST(StatisticsCli, RainflowPrintsCyclesOfTheAstmExample) {
  const auto path = write("astm.csv", kAstm);
  auto result = test::run_cli("rainflow " + path);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_EQ(result.output, "range,mean,count\n4,1,1\n3,-0.5,0.5\n4,-1,0.5\n8,1,0.5\n9,0.5,0.5\n8,0,0.5\n6,1,0.5\n");
  result = test::run_cli("rainflow " + path + " --column load --residue repeat");
  EXPECT_EQ(result.output, "range,mean,count\n4,1,1\n3,-0.5,1\n7,0.5,1\n9,0.5,1\n");
  result = test::run_cli("rainflow " + path + " --residue none");
  EXPECT_EQ(result.output, "range,mean,count\n4,1,1\n");
}

TEST(StatisticsCli, FatigueJsonOfTheAstmExample) {
  // Custom single slope m = 3, log a = 12, load-to-stress 10 MPa/unit: D = Σ n (10 S)³ / 1e12 over the ASTM
  // cycles (4:1.5, 3:0.5, 6:0.5, 8:1, 9:0.5) = 1000 (96 + 13.5 + 108 + 512 + 364.5) / 1e12 = 1.094e-6;
  // 4 cycles; duration 8 s from the time column.
  const auto path = write("astm2.csv", kAstm);
  const auto result = test::run_cli("fatigue " + path + " --sn custom:3,12 --scale 10");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NEAR(json_number(result.output, "damage"), 1.094e-6, 1e-18) << result.output;
  EXPECT_EQ(json_number(result.output, "cycles"), 4.0);
  EXPECT_NEAR(json_number(result.output, "damage_rate_per_s"), 1.094e-6 / 8, 1e-19);
  // Equivalent range: 4 cycles of S_eq give the same damage: S_eq = (1.094e-6 · 1e12 / 4)^{1/3} MPa.
  EXPECT_NEAR(json_number(result.output, "equivalent_range"), std::cbrt(1.094e6 / 4), 1e-9);
}

TEST(StatisticsCli, SpectralFatigueJson) {
  std::string spectrum = "omega,S\n";
  for (int idx = 1; idx <= 400; ++idx) {
    const double w = 0.01 * idx;
    spectrum += std::to_string(w) + "," + std::to_string(w > 0.9 && w < 1.1 ? 5.0 : 0.0) + "\n";
  }
  const auto path = write("spectrum.csv", spectrum);
  for (const std::string method : {"narrowband", "dirlik", "tovo-benasciutti"}) {
    const auto result = test::run_cli("fatigue --spectrum " + path + " --method " + method +
                                      " --sn dnv:in_air:D --scale 20 --duration 10800");
    EXPECT_EQ(result.exit_code, 0) << result.output;
    EXPECT_EQ(result.output.rfind("{\"damage\":", 0), 0u) << result.output;
  }
}

TEST(StatisticsCli, ExtremesGevOnPortPirie) {
  const std::string path = std::string(SEAWAY_DATA_DIR) + "/reference/portpirie_annual_maxima.csv";
  if (!std::filesystem::exists(path)) GTEST_SKIP();
  const auto result = test::run_cli("extremes " + path + " --fit gev --return-periods 10,100");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  // Coles (2001) §3.4.1: μ = 3.87, σ = 0.198, ξ = −0.050 (checked to rounding in test_extreme_value_fits).
  EXPECT_EQ(result.output.rfind("{\"fit\":\"gev\",\"params\":{\"loc\":3.87", 0), 0u) << result.output;
  EXPECT_NE(result.output.find("\"scale\":0.198"), std::string::npos);
  EXPECT_NE(result.output.find("\"shape\":-0.050"), std::string::npos);
  EXPECT_NE(result.output.find("\"return_levels\":[{\"period\":10,\"level\":4.29"), std::string::npos);
  EXPECT_NE(result.output.find("{\"period\":100,\"level\":4.68"), std::string::npos);
}

}  // namespace
}  // namespace seaway
