// The loads' memory convolved after the run (docs/time_domain.md "Loads' memory after the run"; issue 5
// "Benchmark"): the sectional loads of the modal simulator, whose memory part is a whole-series FFT block
// convolution of the stored memory inputs, agree with the direct-sum option (ModalSimulatorOptions::direct_sum:
// every memory term a plain lag sum committed step by step, an independent implementation of the same
// y_i[n] = Δt Σ_k Σ_m K_k[m] x_j(k)[n − m]) to round-off; the output is bitwise repeatable; and a run that ends
// early (capsize) reports the loads of the steps it ran, equal to those of the same sea run to the end.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "seaway/engine/modal/modal_model.hpp"
#include "seaway/spectra/parametric_spectra.hpp"
#include "test_modal_fixture.hpp"

namespace {

using namespace seaway;

// An irregular oblique sea (JONSWAP Hs 5 m, Tp 10 s, repeat period 600 s, heading 135°: bow
// quartering, so every load of every cut is excited).
engine::SeaCase oblique_sea() {
  return test::jonswap_sea(5.0, 10.0, 135.0, 600.0, kernels::RealizationRng(5, 0, 3));
}

engine::RunSettings run_settings(bool linear) {
  engine::RunSettings settings;
  settings.dt = 0.05;
  settings.duration = 400.0;
  settings.ramp = 20.0;
  settings.linear = linear;
  return settings;
}

// The load outputs (5 per cut) of a simulator.
std::vector<std::string> load_names(const engine::ModalSimulator& sim) {
  std::vector<std::string> out;
  for (const auto& name : sim.outputs()) {
    if (name != "surge" && name != "sway" && name != "heave" && name != "roll" && name != "pitch" && name != "yaw") {
      out.push_back(name);
    }
  }
  return out;
}

double rms(const std::vector<double>& x) {
  double sum = 0;
  for (double v : x) sum += v * v;
  return std::sqrt(sum / double(x.size()));
}

// max_n |a[n] − b[n]| / RMS(b) over the common length (which must be the length of both).
double relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  double max_error = 0;
  for (std::size_t n = 0; n < std::min(a.size(), b.size()); ++n) max_error = std::max(max_error, std::abs(a[n] - b[n]));
  return max_error / rms(b);
}

class ModalLoadsAfterRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    vessel_ = new engine::Vessel(test::merchant_vessel(13, 0.05));
    engine::ModalSimulatorOptions options;
    fft_ = new engine::ModalSimulator(*vessel_, speed_, options);
    options.direct_sum = true;
    direct_ = new engine::ModalSimulator(*vessel_, speed_, options);
  }
  static void TearDownTestSuite() {
    delete fft_, delete direct_, delete vessel_;
    fft_ = direct_ = nullptr, vessel_ = nullptr;
  }
  static constexpr double speed_ = 5.0;  // [m/s], Fn 0.146 on the 120 m hull
  static engine::Vessel* vessel_;
  static engine::ModalSimulator *fft_, *direct_;
};
engine::Vessel* ModalLoadsAfterRun::vessel_ = nullptr;
engine::ModalSimulator* ModalLoadsAfterRun::fft_ = nullptr;
engine::ModalSimulator* ModalLoadsAfterRun::direct_ = nullptr;

TEST_F(ModalLoadsAfterRun, NonlinearAndLinearLoadsMatchTheDirectSum) {
  const auto sea = oblique_sea();
  const auto names = load_names(*fft_);
  ASSERT_EQ(names.size(), 15u);  // 3 cuts × (vsf, hsf, tm, vbm, hbm)
  for (bool linear : {false, true}) {
    const auto settings = run_settings(linear);
    auto ws = fft_->make_workspace();
    const auto a = fft_->run(sea, settings, names, *ws);
    const auto b = direct_->run(sea, settings, names, *ws);
    ASSERT_EQ(a.status, engine::RunStatus::completed);
    ASSERT_EQ(b.status, engine::RunStatus::completed);
    double worst = 0;
    for (std::size_t o = 0; o < names.size(); ++o) {
      ASSERT_EQ(a.series[o].size(), 8001u);
      EXPECT_GT(rms(b.series[o]), 0.0) << names[o];
      // Round-off of the two convolutions (~1e-15 of the memory part), carried by the dynamics over 400 s.
      const double difference = relative_difference(a.series[o], b.series[o]);
      worst = std::max(worst, difference);
      EXPECT_LT(difference, 1e-9) << names[o] << (linear ? " linear" : "");
    }
    std::printf("%s: largest |after-run - direct sum| / RMS over the 15 loads: %.3g\n", linear ? "linear" : "nonlinear",
                worst);
  }
}

TEST_F(ModalLoadsAfterRun, BitwiseRepeatableOnTwoThreadsAndWithReusedWorkspace) {
  const auto sea = oblique_sea();
  const auto settings = run_settings(false);
  const auto [a, b] = test::run_on_two_threads(*fft_, sea, settings);
  EXPECT_EQ(a.series, b.series);
  // A reused workspace (buffers holding the previous run) gives the same bits, and a subset of the outputs in
  // another order the same values as the full set.
  auto ws = fft_->make_workspace();
  const auto first = fft_->run(sea, settings, {}, *ws);
  const auto second = fft_->run(sea, settings, {}, *ws);
  EXPECT_EQ(first.series, second.series);
  EXPECT_EQ(first.series, a.series);
  const std::vector<std::string> subset{"tm_x30", "roll", "vbm_x-30"};
  const auto part = fft_->run(sea, settings, subset, *ws);
  for (std::size_t o = 0; o < subset.size(); ++o) {
    const auto at = std::find(first.names.begin(), first.names.end(), subset[o]);
    ASSERT_NE(at, first.names.end()) << subset[o];
    EXPECT_EQ(part.series[o], first.series[std::size_t(at - first.names.begin())]) << subset[o];
  }
}

TEST_F(ModalLoadsAfterRun, EarlyCapsizeKeepsTheLoadsOfTheStepsRun) {
  const auto sea = oblique_sea();
  const auto full_settings = run_settings(false);
  auto names = load_names(*fft_);
  names.push_back("roll");
  auto ws = fft_->make_workspace();
  const auto full = fft_->run(sea, full_settings, names, *ws);
  ASSERT_EQ(full.status, engine::RunStatus::completed);
  // A "capsize" angle of 0.8 of the largest roll of the full run ends the same run early.
  double max_roll = 0;
  for (double v : full.series.back()) max_roll = std::max(max_roll, std::abs(v));
  auto short_settings = full_settings;
  short_settings.capsize_angle = 0.8 * max_roll;
  names.pop_back();
  const auto cut = fft_->run(sea, short_settings, names, *ws);
  const auto direct = direct_->run(sea, short_settings, names, *ws);
  ASSERT_EQ(cut.status, engine::RunStatus::capsized);
  ASSERT_LT(cut.end_time, full_settings.duration - 10.0);
  ASSERT_GT(cut.end_time, full_settings.ramp);
  EXPECT_EQ(direct.status, engine::RunStatus::capsized);
  EXPECT_EQ(direct.end_time, cut.end_time);
  const std::size_t steps = cut.series[0].size();
  EXPECT_EQ(steps, std::size_t(std::llround(cut.end_time / full_settings.dt)));  // t_0 .. t_end − dt
  double worst_full = 0, worst_direct = 0;
  for (std::size_t o = 0; o < names.size(); ++o) {
    ASSERT_EQ(cut.series[o].size(), steps);
    // The memory is causal: the first steps of the full run are the same states and the same sums (the FFT
    // blocks differ, so equal to round-off, not bitwise).
    const std::vector<double> prefix(full.series[o].begin(), full.series[o].begin() + std::ptrdiff_t(steps));
    const double to_full = relative_difference(cut.series[o], prefix);
    const double to_direct = relative_difference(cut.series[o], direct.series[o]);
    worst_full = std::max(worst_full, to_full), worst_direct = std::max(worst_direct, to_direct);
    EXPECT_LT(to_full, 1e-12) << names[o];
    EXPECT_LT(to_direct, 1e-9) << names[o];
  }
  std::printf("capsize at %.2f s: largest difference / RMS to the full run %.3g, to the direct sum %.3g\n",
              cut.end_time, worst_full, worst_direct);
}

}  // namespace
