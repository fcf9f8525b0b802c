// seaway simulate --wamit (global Cummins model) on invalid input: exit 2 and the exact message
// (docs/conventions.md, docs/time_domain.md "CLI"). The database is the WAMIT sphere; the NaN case
// edits one damping value of a copy of sphere.1.

#include <gtest/gtest.h>

#include "../support/run_cli.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

// A scratch directory per test for the files a test writes (bodies, an edited copy of the database).
fs::path scratch() {
  const fs::path dir = fs::path(::testing::TempDir()) / "seaway_simulate_input" /
                       ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(dir);
  return dir;
}

using seaway::test::run_cli;

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = (scratch() / name).string();
  std::ofstream(path) << text;
  return path;
}

const std::string sphere = std::string(SEAWAY_DATA_DIR) + "/reference/wamit_sphere/sphere";

// The sphere of tests/data/reference/wamit_sphere/README.md in heave: m = ρ·261.364 m³, C33 = ρg·78.48768 m².
std::string body_file() {
  return write_file("sphere_body.txt", "modes heave\nmass 267898.1\nstiffness 3 3 788943.74\n");
}

std::string regular(const std::string& extra) {
  return "simulate --wamit " + sphere + " --mass-file " + body_file() +
         " --regular --omega 1.2 --heading 0 --duration 100 " + extra;
}

TEST(SimulateInput, TimeStepTooLargeForKernelsAndNaturalPeriod) {
  // The limit is min(π/ω_band, 1/ω_n); for the sphere the damping band (99.5 % of ∫B33 dω below 6.67 rad/s)
  // binds: π/6.67 = 0.471 s, while 1/ω_n = 0.69 s.
  const auto r = run_cli(regular("--dt 1.5"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "seaway: error: command line: --dt = 1.5: too large to resolve the memory kernels and natural "
            "frequencies; allowed: 0 < dt <= 0.471 s\n");
}

TEST(SimulateInput, NegativeMass) {
  const auto path = write_file("negative_mass.txt", "modes heave\nmass -5\n");
  const auto r = run_cli("simulate --wamit " + sphere + " --mass-file " + path +
                         " --regular --omega 1.2 --heading 0 --duration 100");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "seaway: error: " + path + ":2: mass = -5: must be positive; allowed: > 0 kg\n");
}

TEST(SimulateInput, NanInHydrodynamicTable) {
  const fs::path dir = scratch() / "nan";
  fs::create_directories(dir);
  std::ifstream in(sphere + ".1");
  std::ofstream out(dir / "sphere.1");
  std::string line;
  int number = 0, edited = 0;
  std::size_t column = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream fields(line);
    double period = 0;
    int i = 0, j = 0;
    if (edited == 0 && number > 3000 && (fields >> period >> i >> j) && period > 0 && i == 3 && j == 3) {
      line = line.substr(0, line.rfind(' ')) + " NaN";  // B33 of that period
      edited = number;
      column = line.rfind("NaN") + 1;
    }
    out << line << '\n';
  }
  out.close();
  fs::copy_file(sphere + ".3", dir / "sphere.3", fs::copy_options::overwrite_existing);
  const auto r = run_cli("simulate --wamit " + (dir / "sphere").string() + " --mass-file " + body_file() +
                         " --regular --omega 1.2 --heading 0 --duration 100");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "seaway: error: " + (dir / "sphere.1").string() + ":" + std::to_string(edited) + ":" +
                       std::to_string(column) + ": B = NaN: not a number; allowed: a finite number\n");
}

TEST(SimulateInput, DurationNotLongerThanRamp) {
  const auto r = run_cli("simulate --wamit " + sphere + " --mass-file " + body_file() +
                         " --regular --omega 1.2 --heading 0 --duration 10 --ramp 20");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "seaway: error: command line: --duration = 10: not longer than the ramp; allowed: duration > "
            "ramp = 20 s\n");
}

TEST(SimulateInput, UnknownOutput) {
  const auto r = run_cli(regular("--outputs heave,roll"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "seaway: error: command line: --outputs = roll: unknown output; allowed: heave, heave_velocity, "
            "heave_force\n");
}

TEST(SimulateInput, HeadingNotInDatabase) {
  const auto r = run_cli("simulate --wamit " + sphere + " --mass-file " + body_file() +
                         " --regular --omega 1.2 --heading 180 --duration 100");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "seaway: error: command line: --heading = 180: no exciting forces at this heading; allowed: a "
            "heading of the database\n");
}

}  // namespace
