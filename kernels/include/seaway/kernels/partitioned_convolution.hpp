#pragma once
/// \file
/// Causal convolution of many kernels with few inputs by a non-uniformly partitioned FFT
/// (DESIGN §7, docs/convolution.md):
///
///   y_i[n] = Δt · Σ_k∈kernels(i) Σ_{m=0}^{L_k−1} K_k[m] x_{j(k)}[n − m],   x[n < 0] = 0.
///
/// Lags [0, head) are summed directly; older lags are covered by FFT partitions whose block size
/// doubles from level to level (head, 2·head, 4·head, …, at most `max_block`). Each level keeps a
/// frequency-domain delay line of input-block spectra: every input block is transformed once and
/// shared by all kernels that read it, and every output is transformed back once per block.
///
/// Time stepping: step n evaluates "history + stage value" any number of times (Runge–Kutta
/// stages) with evaluate(), then commits the final value of x[n] once with commit().

#include <complex>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "seaway/kernels/fft.hpp"

namespace seaway::kernels {

/// One kernel K_k: it reads input `input` and adds into output `output`.
struct ConvolutionKernel {
  std::size_t output = 0;    ///< index of the output y_i it adds into
  std::size_t input = 0;     ///< index of the input x_j it reads
  std::vector<double> taps;  ///< K[m], m = 0..L−1 [output unit / (input unit · s)]
};

/// The partition scheme of the engine.
struct PartitionOptions {
  std::size_t head = 16;                 ///< lags summed directly; a power of two ≥ 2
  std::size_t partitions_per_level = 1;  ///< FFT partitions of each block size (the last level may have fewer)
  std::size_t max_block = 8192;          ///< largest FFT block (power of two ≥ head); later levels repeat it
};

/// One FFT partition: the lags [start, start + block·count) in `count` sub-blocks of `block` lags.
struct PartitionLevel {
  std::size_t block = 0;  ///< block size B of this level [samples]; FFT length 2B
  std::size_t start = 0;  ///< first lag covered by the level
  std::size_t count = 0;  ///< number of partitions of size `block` in the level
};

/// Operation counters, accumulated by commit() since construction or reset().
struct ConvolutionCounters {
  std::uint64_t steps = 0;          ///< committed steps
  std::uint64_t head_macs = 0;      ///< real multiply-adds of the direct head
  std::uint64_t spectral_macs = 0;  ///< complex multiply-adds in the frequency domain
  std::uint64_t fft_count = 0;      ///< forward plus inverse FFTs executed
  std::uint64_t fft_points = 0;     ///< Σ FFT length over the executed FFTs
  /// A flop estimate: 2 per real MAC, 8 per complex MAC, 2.5·n·log2 n per real FFT of length n.
  double flop_estimate = 0;
};

/// The partitioned FFT convolution engine. Not thread-safe per instance (one per worker).
class PartitionedConvolution {
 public:
  /// An engine with `inputs` inputs and `outputs` outputs, time step `dt` [s] (the Δt factor of
  /// the sum). Throws std::invalid_argument on an index out of range, an empty kernel list, or
  /// options that are not powers of two.
  PartitionedConvolution(std::size_t inputs, std::size_t outputs, std::vector<ConvolutionKernel> kernels, double dt,
                         PartitionOptions options = {});
  ~PartitionedConvolution();
  PartitionedConvolution(PartitionedConvolution&&) noexcept;
  PartitionedConvolution& operator=(PartitionedConvolution&&) noexcept;
  PartitionedConvolution(const PartitionedConvolution&) = delete;
  PartitionedConvolution& operator=(const PartitionedConvolution&) = delete;

  /// y[n] for the current step n with x[n] = `stage` (one value per input); writes one value per
  /// output into `out`. The history part is precomputed, so this costs one head tap per kernel.
  void evaluate(std::span<const double> stage, std::span<double> out) const;

  /// Commits x[n] = `value` and advances to step n + 1 (transforms completed input blocks).
  void commit(std::span<const double> value);

  /// Forgets all history (x[n] = 0 for n < 0 again) and the counters.
  void reset();

  /// The index n of the step being evaluated (number of committed samples).
  [[nodiscard]] std::uint64_t step() const;
  /// The longest kernel length L [taps].
  [[nodiscard]] std::size_t length() const;
  /// The FFT levels covering lags [head, L).
  [[nodiscard]] const std::vector<PartitionLevel>& levels() const;
  /// Total number of FFT partitions over all levels.
  [[nodiscard]] std::size_t partition_count() const;
  /// Operation counters since construction or reset().
  [[nodiscard]] const ConvolutionCounters& counters() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// The plain O(L)-per-step direct sum with the same step interface: the reference and the baseline.
class DirectConvolution {
 public:
  /// As PartitionedConvolution; throws std::invalid_argument on an index out of range.
  DirectConvolution(std::size_t inputs, std::size_t outputs, std::vector<ConvolutionKernel> kernels, double dt);
  /// y[n] with x[n] = `stage`.
  void evaluate(std::span<const double> stage, std::span<double> out) const;
  /// Commits x[n] = `value`.
  void commit(std::span<const double> value);
  /// The index of the step being evaluated.
  [[nodiscard]] std::uint64_t step() const { return step_; }

 private:
  std::size_t inputs_, outputs_;
  std::vector<ConvolutionKernel> kernels_;
  double dt_;
  std::size_t window_;                        // history window per input (≥ L), stored twice for contiguity
  std::vector<std::vector<double>> history_;  // per input: 2·window, newest at position_ and position_ + window_
  std::size_t position_ = 0;
  std::uint64_t step_ = 0;
};

/// Convolves one whole series: y[n] = Δt Σ_m K[m] x[n − m], n = 0..x.size()−1 (direct sum).
[[nodiscard]] std::vector<double> direct_convolution(std::span<const double> kernel, std::span<const double> x,
                                                     double dt);

/// The same sum over whole, already known series (a post-run convolution, docs/convolution.md "One-shot
/// series convolution"):
///
///   y_i[n] = Δt · Σ_k∈kernels(i) Σ_{m=0}^{L_k−1} K_k[m] x_{j(k)}[n − m],   n = 0..N−1,  x[n < 0] = 0,
///
/// by FFT block convolution (overlap-add): the series are cut into blocks of B = P − L + 1 samples, each
/// block of each used input is transformed once (zero-padded to the FFT length P, a power of two), the
/// spectra are multiplied by the kernel spectra and summed per output in the frequency domain, and every
/// output block is transformed back once. The kernel spectra are made once, at construction, so one engine
/// serves any number of series of any length; a series with N + L − 1 ≤ P is a single one-shot transform.
/// convolve() is const and thread-safe (FFTW's new-array execution, scratch buffers per call).
class SeriesConvolution {
 public:
  /// An engine with `inputs` inputs, `outputs` outputs and time step `dt` [s] (the Δt factor of the sum).
  /// `fft_length` P: 0 chooses the power of two of the least estimated work per output sample for a long
  /// series; otherwise a power of two ≥ the longest kernel L. Throws std::invalid_argument on an index out of
  /// range, an empty kernel list or an invalid `fft_length`.
  SeriesConvolution(std::size_t inputs, std::size_t outputs, std::vector<ConvolutionKernel> kernels, double dt,
                    std::size_t fft_length = 0);

  /// Convolves the series x[j] = x_j[0..N−1] (`x.size()` = inputs; every input a kernel reads must hold the
  /// same number N of samples, unused inputs may be empty) into y[i] = y_i[0..N−1] [output unit]: `y` is
  /// resized to `outputs` series of N samples, each overwritten (an output without kernels is zero). Reuse
  /// `y` from call to call to avoid reallocating. Throws std::invalid_argument on mismatched series.
  void convolve(const std::vector<std::vector<double>>& x, std::vector<std::vector<double>>& y) const;

  /// The FFT length P [samples].
  [[nodiscard]] std::size_t fft_length() const { return fft_length_; }
  /// The new samples per block, B = P − L + 1.
  [[nodiscard]] std::size_t block() const { return fft_length_ - length_ + 1; }
  /// The longest kernel length L [taps].
  [[nodiscard]] std::size_t length() const { return length_; }
  /// The inputs some kernel reads, ascending (the series convolve() needs filled).
  [[nodiscard]] const std::vector<std::size_t>& used_inputs() const { return used_inputs_; }

 private:
  std::size_t inputs_, outputs_, length_, fft_length_;
  std::vector<ConvolutionKernel> kernels_;                       // sorted by output (taps dropped after the transform)
  std::vector<std::size_t> used_inputs_;                         // the inputs some kernel reads, ascending
  std::vector<std::size_t> input_slot_;                          // [input] its index in used_inputs_
  std::vector<FftBuffer<std::complex<double>>> kernel_spectra_;  // [kernel] Δt/P · FFT_P(K), P/2 + 1 bins
  RealForwardFft forward_;
  RealInverseFft inverse_;
};

}  // namespace seaway::kernels
