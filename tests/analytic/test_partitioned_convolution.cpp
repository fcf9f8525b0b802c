// The partitioned FFT convolution equals the direct lag sum (DESIGN §7, issue 4 "Exactness").
// Reference: a brute-force triple loop written here, y_i[n] = Δt Σ_k Σ_m K_k[m] x_j(k)[n − m].

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "../support/uniform_draw.hpp"
#include "seaway/kernels/partitioned_convolution.hpp"
#include "seaway/kernels/rng.hpp"

namespace seaway::kernels {
namespace {

// Uniform numbers on (−1, 1) from Philox; `stream_id` separates kernels from inputs.
class Draw : public test::UniformDraw {
 public:
  explicit Draw(std::uint32_t stream_id) : UniformDraw(20261213, stream_id) {}
};

std::vector<double> random_vector(std::size_t n, Draw& draw) {
  std::vector<double> v(n);
  for (auto& value : v) value = draw();
  return v;
}

struct Problem {
  std::size_t inputs = 1, outputs = 1;
  std::vector<ConvolutionKernel> kernels;
  std::vector<std::vector<double>> x;  // [step][input]
};

// The brute-force output at step n with x[n] replaced by `stage`.
std::vector<double> brute_force(const Problem& p, std::size_t n, const std::vector<double>& stage, double dt) {
  std::vector<double> y(p.outputs, 0.0);
  for (const auto& kernel : p.kernels) {
    double sum = kernel.taps[0] * stage[kernel.input];
    for (std::size_t m = 1; m < kernel.taps.size() && m <= n; ++m) sum += kernel.taps[m] * p.x[n - m][kernel.input];
    y[kernel.output] += dt * sum;
  }
  return y;
}

// Runs the engine over all steps; returns max |engine − brute force| / RMS(brute force).
double relative_error(const Problem& p, const PartitionOptions& options, double dt, std::size_t check_stride = 1) {
  PartitionedConvolution engine(p.inputs, p.outputs, p.kernels, dt, options);
  std::vector<double> y(p.outputs);
  double max_error = 0.0, sum_square = 0.0;
  std::size_t checked = 0;
  for (std::size_t n = 0; n < p.x.size(); ++n) {
    if (n % check_stride == 0 || n + 1 == p.x.size()) {
      engine.evaluate(p.x[n], y);
      const auto reference = brute_force(p, n, p.x[n], dt);
      for (std::size_t i = 0; i < p.outputs; ++i) {
        max_error = std::max(max_error, std::abs(y[i] - reference[i]));
        sum_square += reference[i] * reference[i];
        ++checked;
      }
    }
    engine.commit(p.x[n]);
  }
  return max_error / std::sqrt(sum_square / static_cast<double>(checked));
}

Problem random_problem(std::size_t inputs, std::size_t outputs, std::vector<std::size_t> lengths, std::size_t steps) {
  Draw kernel_draw(1), input_draw(2);
  Problem p;
  p.inputs = inputs;
  p.outputs = outputs;
  for (std::size_t k = 0; k < lengths.size(); ++k) {
    p.kernels.push_back({k % outputs, (k * 7 + k / outputs) % inputs, random_vector(lengths[k], kernel_draw)});
  }
  for (std::size_t n = 0; n < steps; ++n) p.x.push_back(random_vector(inputs, input_draw));
  return p;
}

TEST(PartitionedConvolution, MatchesDirectSumForManyLayouts) {
  const std::vector<PartitionOptions> layouts = {{2, 1, 2}, {2, 2, 64}, {4, 1, 1024}, {8, 3, 32}, {32, 2, 8192}};
  for (const auto& options : layouts) {
    for (std::size_t length : {1, 2, 3, 17, 100, 257, 1000}) {
      const auto p = random_problem(2, 3, {length, length / 2 + 1, 5, length, length}, length + 300);
      EXPECT_LE(relative_error(p, options, 0.05), 1e-12)
          << "head " << options.head << " per level " << options.partitions_per_level << " max block "
          << options.max_block << " L " << length;
    }
  }
}

// Every partition boundary b: kernels of length b − 1, b, b + 1 and a unit impulse at lags b − 1 and b
// (the output must be the input delayed by that lag).
TEST(PartitionedConvolution, ExactAtEveryPartitionBoundary) {
  const PartitionOptions options{4, 2, 64};
  const std::size_t length = 700;
  PartitionedConvolution layout_probe(1, 1, {{0, 0, std::vector<double>(length, 1.0)}}, 1.0, options);
  std::vector<std::size_t> boundaries{options.head};
  for (const auto& level : layout_probe.levels()) {
    for (std::size_t part = 1; part <= level.count; ++part) boundaries.push_back(level.start + part * level.block);
  }
  ASSERT_GE(boundaries.size(), 10u);
  for (std::size_t boundary : boundaries) {
    if (boundary > length) continue;
    auto p = random_problem(1, 3, {boundary - 1, boundary, boundary + 1}, boundary + 200);
    EXPECT_LE(relative_error(p, options, 1.0), 1e-12) << "boundary " << boundary;
    for (std::size_t lag : {boundary - 1, boundary}) {
      std::vector<double> impulse(lag + 1, 0.0);
      impulse[lag] = 1.0;
      p.kernels = {{0, 0, impulse}};
      p.outputs = 1;
      EXPECT_LE(relative_error(p, options, 1.0), 1e-12) << "impulse at lag " << lag;
    }
  }
}

// L up to 2^15 taps (the bound), default layout; checked every 3rd step past the whole kernel.
TEST(PartitionedConvolution, MatchesDirectSumAtLength2To15) {
  const std::size_t length = std::size_t{1} << 15;
  const auto p = random_problem(2, 1, {length, length - 1}, length + 2100);
  EXPECT_LE(relative_error(p, PartitionOptions{}, 0.05, 3), 1e-12);
}

// Runge–Kutta stages: several provisional values of x[n] are evaluated, then a different value is
// committed; each evaluation equals the direct sum with that stage value and the committed history.
TEST(PartitionedConvolution, StageEvaluationSeesStageValue) {
  const auto p = random_problem(3, 2, {300, 150, 299, 64}, 900);
  PartitionedConvolution engine(p.inputs, p.outputs, p.kernels, 0.1, PartitionOptions{8, 2, 128});
  Draw stage_draw(3);
  std::vector<double> y(p.outputs);
  double max_error = 0.0;
  for (std::size_t n = 0; n < p.x.size(); ++n) {
    for (int stage = 0; stage < 4; ++stage) {
      const auto value = random_vector(p.inputs, stage_draw);
      engine.evaluate(value, y);
      const auto reference = brute_force(p, n, value, 0.1);
      for (std::size_t i = 0; i < p.outputs; ++i) max_error = std::max(max_error, std::abs(y[i] - reference[i]));
    }
    engine.commit(p.x[n]);
  }
  EXPECT_LE(max_error, 1e-12 * 10.0);  // outputs are O(10): 300 taps × O(1) × Δt 0.1, random signs
}

TEST(PartitionedConvolution, ResetRestartsFromZeroHistory) {
  const auto p = random_problem(1, 1, {200}, 400);
  PartitionedConvolution engine(1, 1, p.kernels, 1.0, PartitionOptions{4, 2, 32});
  std::vector<double> first(p.x.size()), second(p.x.size()), y(1);
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t n = 0; n < p.x.size(); ++n) {
      engine.evaluate(p.x[n], y);
      (pass == 0 ? first : second)[n] = y[0];
      engine.commit(p.x[n]);
    }
    engine.reset();
  }
  EXPECT_EQ(first, second);
}

TEST(PartitionedConvolution, WholeSeriesReferenceIsTheLagSum) {
  const std::vector<double> kernel{1.0, 2.0, 3.0};
  const std::vector<double> x{1.0, 0.0, -1.0, 2.0};
  // y[n] = Δt Σ_m K[m] x[n − m], by hand: 1·1; 1·0 + 2·1; 1·(−1) + 2·0 + 3·1; 1·2 + 2·(−1) + 3·0; × 0.5
  const std::vector<double> expected{0.5, 1.0, 1.0, 0.0};
  EXPECT_EQ(direct_convolution(kernel, x, 0.5), expected);
}

TEST(PartitionedConvolution, DirectConvolutionClassMatchesBruteForce) {
  const auto p = random_problem(2, 2, {50, 20, 1}, 120);
  DirectConvolution direct(p.inputs, p.outputs, p.kernels, 0.2);
  std::vector<double> y(p.outputs);
  for (std::size_t n = 0; n < p.x.size(); ++n) {
    direct.evaluate(p.x[n], y);
    const auto reference = brute_force(p, n, p.x[n], 0.2);
    for (std::size_t i = 0; i < p.outputs; ++i) EXPECT_NEAR(y[i], reference[i], 1e-13);
    direct.commit(p.x[n]);
  }
}

// Cost without timing: the per-step work (head MACs + spectral complex MACs + FFT points) counted by
// the engine grows by a bounded increment per doubling of L, i.e. like log L, while L grows 64-fold.
TEST(PartitionedConvolution, PerStepWorkGrowsLogarithmically) {
  const std::size_t steps = std::size_t{1} << 17;
  std::vector<double> work, partitions;
  for (std::size_t log_length = 10; log_length <= 16; ++log_length) {
    const std::size_t length = std::size_t{1} << log_length;
    PartitionedConvolution engine(1, 1, {{0, 0, std::vector<double>(length, 1.0)}}, 1.0,
                                  PartitionOptions{32, 2, std::size_t{1} << 20});
    const std::vector<double> zero{0.0};
    for (std::size_t n = 0; n < steps; ++n) engine.commit(zero);
    const auto& c = engine.counters();
    work.push_back(static_cast<double>(c.head_macs + c.spectral_macs + c.fft_points) / static_cast<double>(steps));
    partitions.push_back(static_cast<double>(engine.partition_count()));
  }
  const double first_increment = work[1] - work[0];
  for (std::size_t k = 1; k < work.size(); ++k) {
    EXPECT_EQ(partitions[k] - partitions[k - 1], 2.0) << "2 partitions per level: one level per doubling";
    const double increment = work[k] - work[k - 1];
    EXPECT_GT(increment, 0.5 * first_increment);
    EXPECT_LT(increment, 1.5 * first_increment) << "a linear-cost method would double the increment each time";
  }
  EXPECT_LT(work.back() / work.front(), 3.0);  // L grew 64×
}

TEST(PartitionedConvolution, RejectsBadOptionsAndIndices) {
  const std::vector<ConvolutionKernel> kernels{{0, 0, {1.0}}};
  EXPECT_THROW(PartitionedConvolution(1, 1, kernels, 1.0, PartitionOptions{3, 2, 64}), std::invalid_argument);
  EXPECT_THROW(PartitionedConvolution(1, 1, kernels, 1.0, PartitionOptions{64, 2, 32}), std::invalid_argument);
  EXPECT_THROW(PartitionedConvolution(1, 1, {{1, 0, {1.0}}}, 1.0), std::invalid_argument);
  EXPECT_THROW(DirectConvolution(1, 1, {{0, 2, {1.0}}}, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace seaway::kernels
