// The CLI options added for issue 3's remaining parts, against the library they print:
//  - `seaway hydrostatics VESSEL --heel … --free-trim`: the rows of gz_curve_free_trim (GZ [m], trim [deg]);
//  - `seaway hydro VESSEL --quantity coefficients --transom`: STF with the transom terms (the box barge's square
//    stern), equal to StripModel with StripOptions::transom_terms and different from the default.

#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "seaway/engine/vessel/hydrostatics.hpp"
#include "seaway/engine/strip/strip_theory.hpp"
#include "seaway/engine/vessel/vessel_file.hpp"

namespace {

std::vector<std::string> run_lines(const std::string& args) {
  const std::string command = std::string(SEAWAY_EXE) + " " + args + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string out;
  char buffer[4096];
  while (pipe && fgets(buffer, sizeof buffer, pipe.get()) != nullptr) out += buffer;
  std::vector<std::string> lines;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(HullCliOptions, FreeTrimGzRowsAreTheLibraryCurve) {
  const std::string path = std::string(SEAWAY_SOURCE_DIR) + "/examples/merchant_lewis.toml";
  const auto lines = run_lines("hydrostatics " + path + " --heel 0:40:20 --free-trim");
  ASSERT_EQ(lines.size(), 4U);
  EXPECT_EQ(lines[0], "heel,gz,trim");
  const auto vessel = seaway::engine::build_vessel(seaway::engine::read_vessel_file(path));
  const auto curve =
      seaway::engine::gz_curve_free_trim(vessel.hull, vessel.mass.kg, vessel.mass.lcg,
                                         {0.0, 20.0 * std::numbers::pi / 180.0, 40.0 * std::numbers::pi / 180.0});
  for (std::size_t k = 0; k < 3; ++k) {
    double heel = 0, gz = 0, trim = 0;
    ASSERT_EQ(std::sscanf(lines[k + 1].c_str(), "%lg,%lg,%lg", &heel, &gz, &trim), 3) << lines[k + 1];
    EXPECT_DOUBLE_EQ(gz, curve[k].gz);
    EXPECT_DOUBLE_EQ(trim, curve[k].trim * 180.0 / std::numbers::pi);
  }
}

TEST(HullCliOptions, TransomFlagAddsTheTransomTerms) {
  const std::string path = std::string(SEAWAY_SOURCE_DIR) + "/examples/box_barge.toml";
  const auto plain = run_lines("hydro " + path + " --speed 5 --omega 0.5:0.6:0.1 --quantity coefficients");
  const auto transom = run_lines("hydro " + path + " --speed 5 --omega 0.5:0.6:0.1 --quantity coefficients --transom");
  ASSERT_EQ(plain.size(), 3U);
  ASSERT_EQ(transom.size(), 3U);
  EXPECT_EQ(transom[0], plain[0]);
  EXPECT_NE(transom[1], plain[1]);
  // Column 10 is B33 (omega_e, A11, B11, A22, B22, A24, B24, A26, B26, A33, B33, ...).
  const auto field = [](const std::string& line, int index) {
    std::stringstream in(line);
    std::string cell;
    for (int k = 0; k <= index; ++k) std::getline(in, cell, ',');
    return std::stod(cell);
  };
  const auto vessel = seaway::engine::build_vessel(seaway::engine::read_vessel_file(path));
  seaway::engine::StripOptions options;
  options.transom_terms = true;
  const seaway::engine::StripModel model(vessel, options);
  const auto c = model.coefficients(0.5, 5.0);
  EXPECT_DOUBLE_EQ(field(transom[1], 10), c.damping(2, 2));
  EXPECT_DOUBLE_EQ(field(transom[1], 9), c.added_mass(2, 2));
}

}  // namespace
