// The modal model through the executable (docs/time_domain.md "Modal simulator: CLI"): `simulate VESSEL.toml`
// output is bitwise reproducible and its regular-wave heave amplitude is the twin's RAO; `hydro --model modal`
// prints the columns of `--model stf` with the twin's values.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "../support/run_cli.hpp"
#include "seaway/engine/vessel/vessel_file.hpp"
#include "seaway/engine/modal/modal_model.hpp"

namespace {

using seaway::test::run_cli;

const std::string vessel = std::string(SEAWAY_SOURCE_DIR) + "/examples/merchant_lewis.toml";

std::vector<std::vector<double>> rows(const std::string& csv) {
  std::vector<std::vector<double>> out;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) row.push_back(std::stod(f));
    out.push_back(row);
  }
  return out;
}

TEST(ModalCli, SimulateIsBitwiseReproducible) {
  const std::string args = "simulate " + vessel +
                           " --type jonswap --hs 5 --tp 11 --gamma 3.3 --heading 150 --speed 8 --duration 120 "
                           "--dt 0.05 --seed 3 --realization 2 --repeat-period 600";
  const auto a = run_cli(args), b = run_cli(args);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(a.out.substr(0, a.out.find('\n')),
            "t,surge,sway,heave,roll,pitch,yaw,vsf_x-30,hsf_x-30,tm_x-30,vbm_x-30,hbm_x-30,vsf_x0,hsf_x0,tm_x0,vbm_x0,"
            "hbm_x0,vsf_x30,hsf_x30,tm_x30,vbm_x30,hbm_x30");
}

TEST(ModalCli, HydroModalHasTheStfColumnsAndTheTwinsValues) {
  const auto stf = run_cli("hydro " + vessel + " --model stf --speed 0 --heading 150 --omega 0.5:0.7:0.2");
  const auto modal = run_cli("hydro " + vessel + " --model modal --speed 0 --heading 150 --omega 0.5:0.7:0.2");
  ASSERT_EQ(modal.exit_code, 0) << modal.err;
  EXPECT_EQ(stf.out.substr(0, stf.out.find('\n')), modal.out.substr(0, modal.out.find('\n')));
  const auto v = seaway::engine::build_vessel(seaway::engine::read_vessel_file(vessel));
  const seaway::engine::ModalSections twin(v, {});
  const auto table = rows(modal.out);
  ASSERT_EQ(table.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto r = twin.response(table[i][0], 150.0 * std::numbers::pi / 180.0, 0.0);
    EXPECT_DOUBLE_EQ(table[i][6], std::abs(r.rao(2)));   // heave_amp
    EXPECT_DOUBLE_EQ(table[i][10], std::abs(r.rao(4)));  // pitch_amp
  }
}

}  // namespace

namespace {

// `--initial-roll` starts the modal model from a heel in a wave of negligible amplitude: the first sample is the
// given angle exactly (η4(0) = 5° in rad), and the roll then decays (linear roll damping 1 % of critical plus the
// radiation damping of examples/parametric_roll.toml), never exceeding its start.
TEST(ModalCli, InitialRollStartsAFreeRollDecay) {
  const std::string pr = std::string(SEAWAY_SOURCE_DIR) + "/examples/parametric_roll.toml";
  const auto r = run_cli("simulate " + pr +
                         " --regular --amplitude 1e-9 --omega 0.8 --heading 180 --speed 0 --duration 200 --dt 0.1"
                         " --outputs roll --initial-roll 5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto data = rows(r.out);
  ASSERT_GT(data.size(), 1000u);
  EXPECT_DOUBLE_EQ(data.front()[1], 5.0 * std::numbers::pi / 180.0);
  double late = 0;
  for (const auto& row : data) {
    EXPECT_LE(std::abs(row[1]), 5.0 * std::numbers::pi / 180.0 * (1 + 1e-9));
    if (row[0] >= 150) late = std::max(late, std::abs(row[1]));
  }
  EXPECT_LT(late, 0.8 * 5.0 * std::numbers::pi / 180.0);
}

}  // namespace
