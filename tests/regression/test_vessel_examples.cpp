// Every shipped vessel example (examples/*.toml with a [hull] table) simulates with the default options of
// `seaway simulate` (dt 0.05 s, the default kernel gate) in an irregular sea scaled to its length: JONSWAP with
// the peak wavelength equal to the length, Tp = √(2πL/g), and Hs = L/50 (docs/time_domain.md "CLI").

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../support/run_cli.hpp"

namespace {

using seaway::test::run_cli;

std::vector<std::filesystem::path> vessel_examples() {
  std::vector<std::filesystem::path> out;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(SEAWAY_SOURCE_DIR) + "/examples")) {
    if (entry.path().extension() != ".toml") continue;
    std::ifstream in(entry.path());
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("[hull]", 0) == 0) {
        out.push_back(entry.path());
        break;
      }
    }
  }
  return out;
}

// The "length" of `seaway hydrostatics` [m].
double vessel_length(const std::filesystem::path& file) {
  const auto r = run_cli("hydrostatics " + file.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto at = r.out.find("\"length\":");
  if (at == std::string::npos) return NAN;
  return std::stod(r.out.substr(at + 9));
}

TEST(VesselExamples, EachSimulatesWithDefaultOptionsInASeaScaledToItsLength) {
  const auto files = vessel_examples();
  ASSERT_GE(files.size(), 5u);  // box barge, merchant, parametric roll, Wigley I and III
  for (const auto& file : files) {
    const double length = vessel_length(file);
    ASSERT_TRUE(std::isfinite(length) && length > 0.0) << file;
    const double tp = std::sqrt(2.0 * std::acos(-1.0) * length / 9.80665);
    std::ostringstream args;
    args.precision(6);
    args << "simulate " << file.string() << " --type jonswap --hs " << length / 50.0 << " --tp " << tp
         << " --duration 30";
    const auto r = run_cli(args.str());
    EXPECT_EQ(r.exit_code, 0) << file << ": " << r.err;
    EXPECT_EQ(r.err.find("realization failed"), std::string::npos) << file << ": " << r.err;
    // A header and one row per step of 0.05 s to 30 s, every value finite.
    std::istringstream csv(r.out);
    std::string line;
    std::size_t rows = 0;
    bool finite = true;
    std::getline(csv, line);
    while (std::getline(csv, line)) {
      ++rows;
      std::istringstream fields(line);
      std::string field;
      while (std::getline(fields, field, ',')) finite = finite && std::isfinite(std::stod(field));
    }
    EXPECT_EQ(rows, 601u) << file;
    EXPECT_TRUE(finite) << file;
  }
}

}  // namespace
