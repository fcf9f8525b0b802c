// seaway simulate --wamit end to end: the CSV header, bitwise reproducibility for the same inputs
// (issue 5 "Bitwise reproducibility"), a different realization giving a different sea, and the steady
// regular-wave heave amplitude against the frequency-domain RAO from the same database (engine/cummins_model.hpp).

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "../support/run_cli.hpp"
#include "seaway/engine/cummins/cummins_model.hpp"
#include "seaway/engine/database/wamit_reader.hpp"

namespace {

const std::string sphere = std::string(SEAWAY_DATA_DIR) + "/reference/wamit_sphere/sphere";

std::string body_file() {
  // The sphere of tests/data/reference/wamit_sphere/README.md in heave: m = ρ·261.364 m³, C33 = ρg·78.48768 m².
  const std::string path = ::testing::TempDir() + "simulate_body_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".txt";
  std::ofstream(path) << "modes heave   # active modes\nmass 267898.1\nstiffness 3 3 788943.74\n";
  return path;
}

std::string irregular(const std::string& realization) {
  return "simulate --wamit " + sphere + " --mass-file " + body_file() +
         " --type jonswap --hs 2 --tp 7 --gamma 3.3 --heading 0 --duration 300 --dt 0.05 --seed 3 --realization " +
         realization;
}

TEST(SimulateCli, IrregularRunIsBitwiseReproducible) {
  const auto first = seaway::test::run_cli(irregular("0"));
  const auto second = seaway::test::run_cli(irregular("0"));
  const auto other = seaway::test::run_cli(irregular("1"));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_EQ(first.output.substr(0, first.output.find('\n')), "t,heave");
  EXPECT_EQ(std::count(first.output.begin(), first.output.end(), '\n'), 6002);  // header + 300/0.05 + 1 rows
  EXPECT_EQ(first.output, second.output);
  EXPECT_NE(first.output, other.output);
}

TEST(SimulateCli, RegularWaveAmplitudeMatchesRao) {
  const double omega = 1.0, amplitude = 0.5;
  const auto run = seaway::test::run_cli("simulate --wamit " + sphere + " --mass-file " + body_file() +
                                         " --regular --amplitude 0.5 --omega 1 --heading 0 --duration 200");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::istringstream rows(run.output);
  std::string line;
  std::getline(rows, line);
  double peak = 0;
  while (std::getline(rows, line)) {
    const double t = std::stod(line.substr(0, line.find(',')));
    if (t >= 120.0) peak = std::max(peak, std::abs(std::stod(line.substr(line.find(',') + 1))));
  }
  seaway::engine::WamitOptions options;
  options.prefix = sphere;
  const auto db = seaway::engine::WamitReader(options).read();
  seaway::engine::CumminsBody body;
  body.mass(2, 2) = 267898.1;
  body.stiffness(2, 2) = 788943.74;
  body.modes = {2};
  const double rao = std::abs(seaway::engine::frequency_response(db, body, omega, 0.0)[0]);
  // 1 %: the sampled peak misses the true one by at most 1 − cos(ω dt/2) = 3e-4; the model error is < 0.2 %.
  EXPECT_NEAR(peak / (amplitude * rao), 1.0, 0.01);
}

}  // namespace
