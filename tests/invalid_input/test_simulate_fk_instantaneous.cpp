// seaway simulate --fk-instantaneous on invalid input: exit 2 and the exact message (docs/conventions.md,
// docs/time_domain.md "Froude–Krylov on the instantaneous contour").

#include <gtest/gtest.h>

#include <string>

#include "../support/run_cli.hpp"

namespace {

using seaway::test::run_cli;

const std::string vessel = std::string(SEAWAY_SOURCE_DIR) + "/examples/merchant_lewis.toml";

TEST(SimulateFkInstantaneousInput, NotWithLinear) {
  const auto r =
      run_cli("simulate " + vessel + " --regular --amplitude 1 --omega 0.6 --duration 100 --linear --fk-instantaneous");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "seaway: error: command line: --fk-instantaneous = true: not with --linear (the linear model has no "
            "instantaneous contour); allowed: --fk-instantaneous or --linear, not both\n");
}

TEST(SimulateFkInstantaneousInput, NotWithTheCumminsModel) {
  // Refused before any file is read (the prefix need not exist).
  const auto r = run_cli(
      "simulate --wamit nowhere/sphere --mass-file body.txt --regular --amplitude 1 --omega 0.6 "
      "--fk-instantaneous");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "seaway: error: command line: --fk-instantaneous = true: only for the modal model of a vessel file; "
            "allowed: VESSEL.toml instead of --wamit\n");
}

TEST(SimulateIntegratorInput, UnknownScheme) {
  const auto r =
      run_cli("simulate " + vessel + " --regular --amplitude 1 --omega 0.6 --duration 100 --integrator euler");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "seaway: error: command line: --integrator = euler: unknown integrator; allowed: heun or rk4\n");
}

TEST(SimulateIntegratorInput, CumminsModelStepsWithRk4) {
  const auto r = run_cli(
      "simulate --wamit nowhere/sphere --mass-file body.txt --regular --amplitude 1 --omega 0.6 --integrator heun");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(
      r.err,
      "seaway: error: command line: --integrator = heun: the global Cummins model steps with rk4; allowed: rk4\n");
}

}  // namespace
