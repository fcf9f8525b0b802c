// seaway simulate VESSEL.toml (the strip modal-potential model) on invalid input: exit 2 and the exact message
// (docs/conventions.md, docs/time_domain.md "Modal simulator"), for the example merchant hull.

#include <gtest/gtest.h>

#include <string>

#include "../support/run_cli.hpp"

namespace {

using seaway::test::run_cli;

const std::string vessel = std::string(SEAWAY_SOURCE_DIR) + "/examples/merchant_lewis.toml";
const std::string regular = "simulate " + vessel + " --regular --amplitude 1 --omega 0.6 ";

TEST(SimulateModalInput, TimeStepTooLargeForTheStations) {
  // The limit π/(2 ω_band) with ω_band the top of the stations' damping band (here the grid top,
  // √(2 g 12 / B) = 3.616 rad/s for B = 18 m), and ω_n dt ≤ 1 for the natural frequencies.
  const auto r = run_cli(regular + "--dt 1 --duration 100");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "seaway: error: command line: --dt = 1: too large for the stations' highest relevant frequency (3.616 "
            "rad/s); allowed: 0 < dt <= 0.434 s\n");
}

TEST(SimulateModalInput, DurationShorterThanTheRamp) {
  const auto r = run_cli(regular + "--duration 10 --ramp 20");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "seaway: error: command line: --duration = 10: not longer than the ramp; allowed: duration > ramp = 20 "
            "s\n");
}

TEST(SimulateModalInput, UnknownOutputName) {
  const auto r = run_cli(regular + "--duration 100 --outputs heave,bogus");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "seaway: error: command line: --outputs = bogus: unknown output; allowed: surge, sway, heave, roll, pitch, "
            "yaw, vsf_x-30, hsf_x-30, tm_x-30, vbm_x-30, hbm_x-30, vsf_x0, hsf_x0, tm_x0, vbm_x0, hbm_x0, vsf_x30, "
            "hsf_x30, tm_x30, vbm_x30, hbm_x30, z@X:Y:Z, vel_z@X:Y:Z, acc_z@X:Y:Z, relmot@X:Y\n");
}

TEST(SimulateModalInput, KernelRefusedByTheQualityGate) {
  // A gate no kernel can pass: the first refused entry is named with its station and its RMS error.
  const auto r = run_cli(regular + "--duration 100 --kernel-gate 1e-9");
  EXPECT_EQ(r.exit_code, 2);
  // The value is the measured RMS error of the rebuilt damping; it is read back and checked for what the gate
  // claims (above the 1e-9 limit that refused it, and below the default 2 % with which the same kernel passes),
  // and the rest of the message is exact.
  const std::string head = "seaway: error: command line: station 1 (x = -55 m) b22 = ";
  const std::string tail =
      ": memory kernel refused by the quality gate (RMS error of the rebuilt damping); allowed: <= 1e-09 (a smaller "
      "--dt does not make the refused kernels pass)\n";
  ASSERT_EQ(r.err.rfind(head, 0), 0u) << r.err;
  ASSERT_GT(r.err.size(), head.size() + tail.size()) << r.err;
  EXPECT_EQ(r.err.substr(r.err.size() - tail.size()), tail) << r.err;
  const double value = std::stod(r.err.substr(head.size(), r.err.size() - head.size() - tail.size()));
  EXPECT_GT(value, 1e-9);
  EXPECT_LT(value, 0.02);
}

TEST(SimulateModalInput, KernelRefusedAtACoarseStepNamesAStepThatPasses) {
  // dt = 0.39 s is inside the step limit (0.434 s, above) but the damping above the Nyquist frequency π/dt
  // = 8.06 rad/s aliases into the band of the stations' kernels: the gate refuses, and says which dt passes.
  const std::string run = "simulate " + vessel + " --regular --amplitude 1 --omega 0.2 --duration 60 ";
  const auto r = run_cli(run + "--dt 0.39");
  EXPECT_EQ(r.exit_code, 2);
  const std::string marker = "(the refused kernels pass with --dt <= ";
  const auto at = r.err.find(marker);
  ASSERT_NE(at, std::string::npos) << r.err;
  EXPECT_NE(r.err.find("memory kernel refused by the quality gate"), std::string::npos) << r.err;
  const double dt = std::stod(r.err.substr(at + marker.size()));
  EXPECT_LT(dt, 0.39);
  EXPECT_GT(dt, 0.1);
  // The step named in the message does pass.
  const auto pass = run_cli(run + "--dt " + std::to_string(dt));
  EXPECT_EQ(pass.exit_code, 0) << pass.err;
}

}  // namespace

namespace {

TEST(SimulateModalInput, InitialRollBeyondTheCapsizeAngle) {
  const auto r = run_cli(regular + "--duration 100 --initial-roll 70");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "seaway: error: command line: --initial-roll = 70: out of range; allowed: |roll| < capsize angle = 60 "
            "deg\n");
}

}  // namespace
