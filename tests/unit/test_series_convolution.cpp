// The whole-series FFT block convolution (SeriesConvolution, docs/convolution.md "One-shot series
// convolution") equals the direct lag sum y_i[n] = Δt Σ_k Σ_m K_k[m] x_j(k)[n − m].
// References: kernels::direct_convolution (the plain O(N·L) sum per kernel, summed per output here) and the
// step-by-step DirectConvolution engine; both are independent of any FFT.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <thread>
#include <vector>

#include "../support/uniform_draw.hpp"
#include "seaway/kernels/partitioned_convolution.hpp"
#include "seaway/kernels/rng.hpp"

namespace seaway::kernels {
namespace {

// Uniform numbers on (−1, 1) from Philox; `stream_id` separates kernels from inputs.
class Draw : public test::UniformDraw {
 public:
  explicit Draw(std::uint32_t stream_id) : UniformDraw(20261214, stream_id) {}
};

struct Problem {
  std::size_t inputs = 1, outputs = 1;
  std::vector<ConvolutionKernel> kernels;
  std::vector<std::vector<double>> x;  // [input][sample]; inputs no kernel reads are left empty
};

// `lengths[k]` taps for kernel k, which reads input (stride·k + 1) mod inputs and adds into output k mod
// outputs; inputs that no kernel reads stay empty.
Problem random_problem(std::size_t inputs, std::size_t outputs, const std::vector<std::size_t>& lengths,
                       std::size_t samples, std::size_t stride = 1) {
  Draw kernel_draw(1), input_draw(2);
  Problem p;
  p.inputs = inputs, p.outputs = outputs;
  p.x.assign(inputs, {});
  for (std::size_t k = 0; k < lengths.size(); ++k) {
    std::vector<double> taps(lengths[k]);
    // A decaying envelope like a retardation kernel's, so that early and late lags both matter.
    for (std::size_t m = 0; m < taps.size(); ++m)
      taps[m] = kernel_draw() * std::exp(-3.0 * double(m) / double(taps.size()));
    p.kernels.push_back({k % outputs, (stride * k + 1) % inputs, std::move(taps)});
  }
  for (const auto& kernel : p.kernels) {
    auto& series = p.x[kernel.input];
    if (!series.empty()) continue;
    series.resize(samples);
    for (auto& v : series) v = input_draw();
  }
  return p;
}

// The reference: per output, the sum over its kernels of direct_convolution(K_k, x_j(k)).
std::vector<std::vector<double>> reference(const Problem& p, double dt) {
  std::size_t samples = 0;
  for (const auto& series : p.x) samples = std::max(samples, series.size());
  std::vector<std::vector<double>> y(p.outputs, std::vector<double>(samples, 0.0));
  for (const auto& kernel : p.kernels) {
    const auto part = direct_convolution(kernel.taps, p.x[kernel.input], dt);
    for (std::size_t n = 0; n < samples; ++n) y[kernel.output][n] += part[n];
  }
  return y;
}

// max |y − reference| / RMS(reference) over all outputs and samples.
double relative_error(const std::vector<std::vector<double>>& y, const std::vector<std::vector<double>>& ref) {
  double max_error = 0, sum_square = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    EXPECT_EQ(y[i].size(), ref[i].size());
    for (std::size_t n = 0; n < ref[i].size() && n < y[i].size(); ++n) {
      max_error = std::max(max_error, std::abs(y[i][n] - ref[i][n]));
      sum_square += ref[i][n] * ref[i][n], ++count;
    }
  }
  return max_error / std::sqrt(sum_square / double(count));
}

TEST(SeriesConvolution, MatchesDirectSumForAnyFftLength) {
  // 6 inputs (1, 3, 5 read, 0, 2, 4 empty), 4 outputs, 9 kernels from 1 tap to longer than the series;
  // N = 1337 is not a power of two.
  const std::vector<std::size_t> lengths{1, 7, 64, 333, 801, 1000, 2500, 3, 129};
  const auto p = random_problem(6, 4, lengths, 1337, 2);
  const double dt = 0.05;
  const auto ref = reference(p, dt);
  // Automatic P, the smallest allowed (B = 1: one new sample per block), a few in between, and one-shot lengths
  // (N + L − 1 = 3836 ≤ 4096: a single block) and beyond.
  for (std::size_t fft : {std::size_t{0}, std::size_t{4096}, std::size_t{8192}, std::size_t{16384}}) {
    const SeriesConvolution engine(p.inputs, p.outputs, p.kernels, dt, fft);
    std::vector<std::vector<double>> y;
    engine.convolve(p.x, y);
    EXPECT_LT(relative_error(y, ref), 1e-12) << "fft_length " << engine.fft_length();
  }
  const std::vector<std::size_t> short_lengths{1, 7, 64, 333, 801, 100, 250, 3, 129};
  const auto q = random_problem(6, 4, short_lengths, 1337, 2);
  const auto ref_q = reference(q, dt);
  for (std::size_t fft : {std::size_t{0}, std::size_t{1024}, std::size_t{2048}}) {
    const SeriesConvolution engine(q.inputs, q.outputs, q.kernels, dt, fft);
    std::vector<std::vector<double>> y;
    engine.convolve(q.x, y);
    EXPECT_GT(engine.block(), 0u);
    EXPECT_LT(relative_error(y, ref_q), 1e-12) << "fft_length " << engine.fft_length();
  }
}

TEST(SeriesConvolution, SmallestBlockIsExact) {
  // P = L: one new sample per block (B = 1), the most block boundaries.
  const auto p = random_problem(2, 2, {16, 5, 9}, 77);
  const SeriesConvolution engine(p.inputs, p.outputs, p.kernels, 0.3, 16);
  EXPECT_EQ(engine.block(), 1u);
  std::vector<std::vector<double>> y;
  engine.convolve(p.x, y);
  EXPECT_LT(relative_error(y, reference(p, 0.3)), 1e-12);
}

TEST(SeriesConvolution, MatchesTheStepEngineAndAutomaticLengthIsLong) {
  // The 12-input, 20-output layout of the modal loads (76 kernels of 801 taps, every input read) against
  // DirectConvolution stepped over the series: y[n] = evaluate(x[n]) before commit(x[n]).
  std::vector<std::size_t> lengths(76, 801);
  const auto p = random_problem(12, 20, lengths, 5003, 5);
  const double dt = 0.05;
  const SeriesConvolution engine(p.inputs, p.outputs, p.kernels, dt);
  EXPECT_GE(engine.fft_length(), 2048u);  // a block of ≥ L new samples: far less work than B = 1
  std::vector<std::vector<double>> y;
  engine.convolve(p.x, y);
  DirectConvolution direct(p.inputs, p.outputs, p.kernels, dt);
  std::vector<std::vector<double>> stepped(p.outputs);
  std::vector<double> value(p.inputs), out(p.outputs);
  for (std::size_t n = 0; n < 5003; ++n) {
    for (std::size_t j = 0; j < p.inputs; ++j) value[j] = p.x[j].empty() ? 0.0 : p.x[j][n];
    direct.evaluate(value, out);
    direct.commit(value);
    for (std::size_t i = 0; i < p.outputs; ++i) stepped[i].push_back(out[i]);
  }
  EXPECT_LT(relative_error(y, stepped), 1e-12);
}

TEST(SeriesConvolution, ShortSeriesUnusedOutputsAndReusedBuffers) {
  const auto p = random_problem(3, 3, {40, 12}, 1);  // kernels into outputs 0 and 1 only
  const SeriesConvolution engine(p.inputs, p.outputs, p.kernels, 2.0);
  // Stale contents and wrong sizes in y are overwritten.
  std::vector<std::vector<double>> y(5, std::vector<double>(9, 42.0));
  engine.convolve(p.x, y);
  ASSERT_EQ(y.size(), 3u);
  const auto ref = reference(p, 2.0);
  for (std::size_t i = 0; i < 3; ++i) {
    ASSERT_EQ(y[i].size(), 1u);
    EXPECT_NEAR(y[i][0], ref[i][0], 1e-14 * (1 + std::abs(ref[i][0])));
  }
  EXPECT_EQ(y[2][0], 0.0);  // no kernel adds into output 2
  // An empty series gives empty outputs.
  std::vector<std::vector<double>> empty(3);
  engine.convolve(empty, y);
  for (const auto& series : y) EXPECT_TRUE(series.empty());
}

TEST(SeriesConvolution, BitwiseRepeatableAcrossThreads) {
  const auto p = random_problem(4, 3, {801, 400, 801, 17, 801}, 20011);
  const SeriesConvolution engine(p.inputs, p.outputs, p.kernels, 0.05);
  std::vector<std::vector<double>> a, b;
  engine.convolve(p.x, a);
  std::thread worker([&] { engine.convolve(p.x, b); });
  worker.join();
  EXPECT_EQ(a, b);
}

TEST(SeriesConvolution, RejectsBadArguments) {
  EXPECT_THROW(SeriesConvolution(1, 1, {}, 1.0), std::invalid_argument);
  EXPECT_THROW(SeriesConvolution(1, 1, {{0, 1, {1.0}}}, 1.0), std::invalid_argument);
  EXPECT_THROW(SeriesConvolution(1, 1, {{1, 0, {1.0}}}, 1.0), std::invalid_argument);
  EXPECT_THROW(SeriesConvolution(1, 1, {{0, 0, std::vector<double>(9, 1.0)}}, 1.0, 8), std::invalid_argument);
  EXPECT_THROW(SeriesConvolution(1, 1, {{0, 0, {1.0}}}, 1.0, 12), std::invalid_argument);
  const SeriesConvolution engine(2, 1, {{0, 0, {1.0}}, {0, 1, {1.0}}}, 1.0);
  std::vector<std::vector<double>> y;
  EXPECT_THROW(engine.convolve({{1.0, 2.0}}, y), std::invalid_argument);         // one series per input
  EXPECT_THROW(engine.convolve({{1.0, 2.0}, {1.0}}, y), std::invalid_argument);  // unequal lengths
}

}  // namespace
}  // namespace seaway::kernels
