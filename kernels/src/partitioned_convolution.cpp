#include "seaway/kernels/partitioned_convolution.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <string>

namespace seaway::kernels {

namespace {

using Complex = std::complex<double>;

bool is_power_of_two(std::size_t n) {
  return n != 0 && (n & (n - 1)) == 0;
}

std::vector<PartitionLevel> make_levels(std::size_t length, const PartitionOptions& options) {
  std::vector<PartitionLevel> levels;
  std::size_t start = options.head;
  std::size_t block = options.head;
  while (start < length) {
    const std::size_t needed = (length - start + block - 1) / block;
    const bool capped = block >= options.max_block;
    const std::size_t count = capped ? needed : std::min(options.partitions_per_level, needed);
    levels.push_back({block, start, count});
    start += block * count;
    if (!capped) block *= 2;
  }
  return levels;
}

void check_options(const PartitionOptions& options) {
  if (options.head < 2 || !is_power_of_two(options.head) || !is_power_of_two(options.max_block) ||
      options.max_block < options.head || options.partitions_per_level == 0) {
    throw std::invalid_argument(
        "PartitionedConvolution: head and max_block must be powers of two, 2 <= head <= "
        "max_block, and partitions_per_level >= 1");
  }
}

void check_kernels(std::size_t inputs, std::size_t outputs, const std::vector<ConvolutionKernel>& kernels) {
  if (kernels.empty()) throw std::invalid_argument("convolution: no kernels");
  for (const auto& kernel : kernels) {
    if (kernel.input >= inputs || kernel.output >= outputs) {
      throw std::invalid_argument("convolution: kernel index out of range (input " + std::to_string(kernel.input) +
                                  ", output " + std::to_string(kernel.output) + ")");
    }
  }
}

std::size_t max_length(const std::vector<ConvolutionKernel>& kernels) {
  std::size_t length = 1;
  for (const auto& kernel : kernels) length = std::max(length, kernel.taps.size());
  return length;
}

double tap(const std::vector<double>& taps, std::size_t lag) {
  return lag < taps.size() ? taps[lag] : 0.0;
}

// y += a ⊙ b over `bins` interleaved complex values, written out to avoid the library call of
// std::complex multiplication with its NaN/infinity recovery.
void multiply_accumulate(const double* a, const double* b, double* y, std::size_t bins) {
  for (std::size_t bin = 0; bin < bins; ++bin) {
    const double ar = a[2 * bin], ai = a[2 * bin + 1], br = b[2 * bin], bi = b[2 * bin + 1];
    y[2 * bin] += ar * br - ai * bi;
    y[2 * bin + 1] += ar * bi + ai * br;
  }
}

double* as_doubles(FftBuffer<Complex>& buffer) {
  return reinterpret_cast<double*>(buffer.data());
}
const double* as_doubles(const FftBuffer<Complex>& buffer) {
  return reinterpret_cast<const double*>(buffer.data());
}

}  // namespace

// One level of equal-size partitions: its FFT plans, the delay line of input-block spectra and the
// kernel-partition spectra (pre-scaled by Δt/(2B), the inverse FFT's normalisation).
struct LevelState {
  PartitionLevel level;
  RealForwardFft forward;
  RealInverseFft inverse;
  std::vector<std::vector<FftBuffer<Complex>>> input_spectra;  // [input][block mod count]
  std::vector<std::vector<double>> kernel_spectra;             // [kernel]: parts × (B+1) interleaved complex
  std::vector<std::size_t> kernel_parts;                       // non-zero partitions of each kernel

  LevelState(const PartitionLevel& lvl, std::size_t inputs)
      : level(lvl), forward(2 * lvl.block), inverse(2 * lvl.block), input_spectra(inputs) {}
  [[nodiscard]] std::size_t bins() const { return level.block + 1; }
};

struct PartitionedConvolution::State {
  std::size_t inputs, outputs;
  std::vector<ConvolutionKernel> kernels;
  double dt;
  PartitionOptions options;
  std::size_t length;
  std::vector<PartitionLevel> levels;
  std::vector<LevelState> level_states;
  std::vector<bool> input_used, output_used;
  std::vector<double> lag0;                    // [kernel] Δt·K[0]
  std::vector<std::vector<double>> head_taps;  // [kernel] Δt·K[head−1−q], q = 0..head−2
  // The same taps grouped by input: head_group[input] lists the kernels reading it, head_matrix[input] holds
  // their taps row by row (row q = lag head−1−q, one column per kernel), so the head sums of one input are
  // one vectorisable pass over its history; each kernel's sum keeps the order q = 0, 1, … of head_taps.
  std::vector<std::vector<std::size_t>> head_group;
  std::vector<std::vector<double>> head_matrix;
  std::vector<double> head_sums;                 // [kernel] the head sum of the step being prepared
  std::size_t window;                            // input history ring (stored twice)
  std::vector<std::vector<double>> history;      // [input] 2·window
  std::size_t ring;                              // output overlap-add ring, power of two
  std::vector<std::vector<double>> accumulator;  // [output] ring
  std::vector<double> next_history;              // [output] history part of y[n]
  FftBuffer<double> time_in, time_out;
  FftBuffer<Complex> spectrum;
  std::uint64_t step = 0;
  ConvolutionCounters counters;

  State(std::size_t n_in, std::size_t n_out, std::vector<ConvolutionKernel> k, double step_dt, PartitionOptions opt);
  void build_level(const PartitionLevel& level);
  void build_head();
  void process_block(LevelState& state, std::uint64_t block_index);
  void transform_inputs(LevelState& state, std::uint64_t block_index);
  void add_block_output(LevelState& state, std::size_t output, std::uint64_t block_index);
  void prepare_next_history();
  void count_fft(std::size_t n);
  void clear();
};

PartitionedConvolution::State::State(std::size_t n_in, std::size_t n_out, std::vector<ConvolutionKernel> k,
                                     double step_dt, PartitionOptions opt)
    : inputs(n_in),
      outputs(n_out),
      kernels(std::move(k)),
      dt(step_dt),
      options(opt),
      length(max_length(kernels)),
      levels(make_levels(length, opt)),
      input_used(n_in, false),
      output_used(n_out, false) {
  for (const auto& kernel : kernels) {
    input_used[kernel.input] = true;
    output_used[kernel.output] = true;
  }
  std::size_t max_block = options.head;
  for (const auto& level : levels) max_block = std::max(max_block, level.block);
  window = std::bit_ceil(std::max(options.head, max_block));
  history.assign(inputs, std::vector<double>(2 * window, 0.0));
  ring = std::bit_ceil(length + 2 * max_block + options.head + 1);
  accumulator.assign(outputs, std::vector<double>(ring, 0.0));
  next_history.assign(outputs, 0.0);
  time_in = FftBuffer<double>(2 * max_block);
  time_out = FftBuffer<double>(2 * max_block);
  spectrum = FftBuffer<Complex>(max_block + 1);
  build_head();
  for (const auto& level : levels) build_level(level);
}

void PartitionedConvolution::State::build_head() {
  for (const auto& kernel : kernels) {
    lag0.push_back(dt * tap(kernel.taps, 0));
    std::vector<double> reversed(options.head - 1);
    for (std::size_t q = 0; q + 1 < options.head; ++q) reversed[q] = dt * tap(kernel.taps, options.head - 1 - q);
    head_taps.push_back(std::move(reversed));
  }
  head_group.assign(inputs, {});
  for (std::size_t k = 0; k < kernels.size(); ++k) head_group[kernels[k].input].push_back(k);
  head_matrix.assign(inputs, {});
  for (std::size_t input = 0; input < inputs; ++input) {
    const auto& group = head_group[input];
    auto& matrix = head_matrix[input];
    matrix.assign((options.head - 1) * group.size(), 0.0);
    for (std::size_t q = 0; q + 1 < options.head; ++q) {
      for (std::size_t c = 0; c < group.size(); ++c) matrix[q * group.size() + c] = head_taps[group[c]][q];
    }
  }
  head_sums.assign(kernels.size(), 0.0);
}

void PartitionedConvolution::State::build_level(const PartitionLevel& level) {
  LevelState& state = level_states.emplace_back(level, inputs);
  const std::size_t block = level.block;
  const double scale = dt / static_cast<double>(2 * block);
  for (std::size_t input = 0; input < inputs; ++input) {
    if (!input_used[input]) continue;
    for (std::size_t slot = 0; slot < level.count; ++slot) state.input_spectra[input].emplace_back(block + 1);
  }
  for (const auto& kernel : kernels) {
    // Trailing zero taps (a kernel padded to a common length) need no partitions: a zero partition spectrum
    // would add exact zeros.
    std::size_t support = kernel.taps.size();
    while (support > 0 && kernel.taps[support - 1] == 0.0) --support;
    const std::size_t covered = support > level.start ? support - level.start : 0;
    const std::size_t parts = std::min(level.count, (covered + block - 1) / block);
    std::vector<double> spectra(2 * parts * (block + 1), 0.0);
    for (std::size_t part = 0; part < parts; ++part) {
      time_in.zero();
      for (std::size_t r = 0; r < block; ++r) time_in[r] = scale * tap(kernel.taps, level.start + part * block + r);
      state.forward.execute(time_in, spectrum);
      std::copy_n(as_doubles(spectrum), 2 * (block + 1), spectra.begin() + static_cast<long>(2 * part * (block + 1)));
    }
    state.kernel_spectra.push_back(std::move(spectra));
    state.kernel_parts.push_back(parts);
  }
}

void PartitionedConvolution::State::transform_inputs(LevelState& state, std::uint64_t block_index) {
  const std::size_t block = state.level.block;
  const std::size_t newest = static_cast<std::size_t>(step % window) + window;  // position of x[step]
  for (std::size_t input = 0; input < inputs; ++input) {
    if (!input_used[input]) continue;
    const double* source = history[input].data() + (newest + 1 - block);
    std::copy_n(source, block, time_in.data());
    std::fill_n(time_in.data() + block, block, 0.0);
    state.forward.execute(time_in, state.input_spectra[input][block_index % state.level.count]);
  }
}

void PartitionedConvolution::State::add_block_output(LevelState& state, std::size_t output, std::uint64_t block_index) {
  const std::size_t block = state.level.block;
  const std::size_t bins = state.bins();
  std::fill_n(as_doubles(spectrum), 2 * bins, 0.0);
  bool any = false;
  for (std::size_t k = 0; k < kernels.size(); ++k) {
    if (kernels[k].output != output) continue;
    const auto& delay_line = state.input_spectra[kernels[k].input];
    for (std::size_t part = 0; part < state.kernel_parts[k] && part <= block_index; ++part) {
      const auto& input_spectrum = delay_line[(block_index - part) % state.level.count];
      multiply_accumulate(as_doubles(input_spectrum), state.kernel_spectra[k].data() + 2 * part * bins,
                          as_doubles(spectrum), bins);
      counters.spectral_macs += bins;
      counters.flop_estimate += 8.0 * static_cast<double>(bins);
      any = true;
    }
  }
  if (!any) return;
  state.inverse.execute(spectrum, time_out);
  count_fft(2 * block);
  // Overlap-add of the 2B − 1 samples at steps first … first + 2B − 2 of the ring, in its two contiguous parts.
  const std::uint64_t first = block_index * block + state.level.start;
  double* acc = accumulator[output].data();
  const std::size_t begin = static_cast<std::size_t>(first & (ring - 1)), count = 2 * block - 1;
  const std::size_t before_wrap = std::min(count, ring - begin);
  for (std::size_t r = 0; r < before_wrap; ++r) acc[begin + r] += time_out[r];
  for (std::size_t r = before_wrap; r < count; ++r) acc[r - before_wrap] += time_out[r];
}

void PartitionedConvolution::State::count_fft(std::size_t n) {
  ++counters.fft_count;
  counters.fft_points += n;
  counters.flop_estimate += 2.5 * static_cast<double>(n) * std::log2(static_cast<double>(n));
}

void PartitionedConvolution::State::process_block(LevelState& state, std::uint64_t block_index) {
  transform_inputs(state, block_index);
  for (std::size_t input = 0; input < inputs; ++input) {
    if (!input_used[input]) continue;
    count_fft(2 * state.level.block);
  }
  for (std::size_t output = 0; output < outputs; ++output) {
    if (output_used[output]) add_block_output(state, output, block_index);
  }
}

void PartitionedConvolution::State::prepare_next_history() {
  // After commit of x[step − 1]: y[step] = acc[step] + Σ_{m=1}^{head−1} Δt K[m] x[step − m] + Δt K[0] x[step].
  const std::size_t slot = static_cast<std::size_t>(step & (ring - 1));
  for (std::size_t output = 0; output < outputs; ++output) {
    next_history[output] = accumulator[output][slot];
    accumulator[output][slot] = 0.0;
  }
  const std::size_t oldest = static_cast<std::size_t>((step - 1) % window) + window + 2 - options.head;
  // sum_k = Σ_q taps_k[q] x[q] in the order q = 0, 1, …, computed for all kernels of one input at once.
  std::array<double, 64> sums{};
  for (std::size_t input = 0; input < inputs; ++input) {
    const auto& group = head_group[input];
    const double* x = history[input].data() + oldest;
    const double* matrix = head_matrix[input].data();
    for (std::size_t first = 0; first < group.size(); first += sums.size()) {
      const std::size_t width = std::min(sums.size(), group.size() - first);
      std::fill_n(sums.begin(), width, 0.0);
      for (std::size_t q = 0; q + 1 < options.head; ++q) {
        const double xq = x[q];
        const double* row = matrix + q * group.size() + first;
        for (std::size_t c = 0; c < width; ++c) sums[c] += row[c] * xq;
      }
      for (std::size_t c = 0; c < width; ++c) head_sums[group[first + c]] = sums[c];
    }
  }
  for (std::size_t k = 0; k < kernels.size(); ++k) next_history[kernels[k].output] += head_sums[k];
  counters.head_macs += kernels.size() * (options.head - 1);
  counters.flop_estimate += 2.0 * static_cast<double>(kernels.size() * (options.head - 1));
}

void PartitionedConvolution::State::clear() {
  for (auto& h : history) std::fill(h.begin(), h.end(), 0.0);
  for (auto& a : accumulator) std::fill(a.begin(), a.end(), 0.0);
  std::fill(next_history.begin(), next_history.end(), 0.0);
  for (auto& state : level_states) {
    for (auto& line : state.input_spectra) {
      for (auto& spectrum_slot : line) spectrum_slot.zero();
    }
  }
  step = 0;
  counters = {};
}

PartitionedConvolution::PartitionedConvolution(std::size_t inputs, std::size_t outputs,
                                               std::vector<ConvolutionKernel> kernels, double dt,
                                               PartitionOptions options) {
  check_options(options);
  check_kernels(inputs, outputs, kernels);
  state_ = std::make_unique<State>(inputs, outputs, std::move(kernels), dt, options);
}

PartitionedConvolution::~PartitionedConvolution() = default;
PartitionedConvolution::PartitionedConvolution(PartitionedConvolution&&) noexcept = default;
PartitionedConvolution& PartitionedConvolution::operator=(PartitionedConvolution&&) noexcept = default;

void PartitionedConvolution::evaluate(std::span<const double> stage, std::span<double> out) const {
  const State& s = *state_;
  if (stage.size() < s.inputs || out.size() < s.outputs) throw std::invalid_argument("evaluate: span too small");
  std::copy_n(s.next_history.begin(), s.outputs, out.begin());
  for (std::size_t k = 0; k < s.kernels.size(); ++k) out[s.kernels[k].output] += s.lag0[k] * stage[s.kernels[k].input];
}

void PartitionedConvolution::commit(std::span<const double> value) {
  State& s = *state_;
  if (value.size() < s.inputs) throw std::invalid_argument("commit: span too small");
  const std::size_t position = static_cast<std::size_t>(s.step % s.window);
  for (std::size_t input = 0; input < s.inputs; ++input) {
    s.history[input][position] = value[input];
    s.history[input][position + s.window] = value[input];
  }
  for (auto& level : s.level_states) {
    const std::uint64_t block = level.level.block;
    if ((s.step + 1) % block == 0) s.process_block(level, (s.step + 1) / block - 1);
  }
  ++s.step;
  s.prepare_next_history();
  ++s.counters.steps;
}

void PartitionedConvolution::reset() {
  state_->clear();
}
std::uint64_t PartitionedConvolution::step() const {
  return state_->step;
}
std::size_t PartitionedConvolution::length() const {
  return state_->length;
}
const std::vector<PartitionLevel>& PartitionedConvolution::levels() const {
  return state_->levels;
}

std::size_t PartitionedConvolution::partition_count() const {
  std::size_t count = 0;
  for (const auto& level : state_->levels) count += level.count;
  return count;
}

const ConvolutionCounters& PartitionedConvolution::counters() const {
  return state_->counters;
}

DirectConvolution::DirectConvolution(std::size_t inputs, std::size_t outputs, std::vector<ConvolutionKernel> kernels,
                                     double dt)
    : inputs_(inputs), outputs_(outputs), kernels_(std::move(kernels)), dt_(dt) {
  check_kernels(inputs, outputs, kernels_);
  window_ = max_length(kernels_);
  for (auto& kernel : kernels_) {
    kernel.taps.resize(window_, 0.0);
    std::reverse(kernel.taps.begin() + 1, kernel.taps.end());  // taps[1 + q] = K[L − 1 − q]
  }
  history_.assign(inputs_, std::vector<double>(2 * window_, 0.0));
}

void DirectConvolution::evaluate(std::span<const double> stage, std::span<double> out) const {
  if (stage.size() < inputs_ || out.size() < outputs_) throw std::invalid_argument("evaluate: span too small");
  std::fill_n(out.begin(), outputs_, 0.0);
  // x[n − L + 1 .. n − 1] sit contiguously from (n + 1) mod L in the doubled ring.
  const std::size_t oldest = static_cast<std::size_t>((step_ + 1) % window_);
  for (const auto& kernel : kernels_) {
    const double* x = history_[kernel.input].data() + oldest;
    double sum = kernel.taps[0] * stage[kernel.input];
    for (std::size_t q = 0; q + 1 < window_; ++q) sum += kernel.taps[q + 1] * x[q];
    out[kernel.output] += dt_ * sum;
  }
}

void DirectConvolution::commit(std::span<const double> value) {
  if (value.size() < inputs_) throw std::invalid_argument("commit: span too small");
  const std::size_t position = static_cast<std::size_t>(step_ % window_);
  for (std::size_t input = 0; input < inputs_; ++input) {
    history_[input][position] = value[input];
    history_[input][position + window_] = value[input];
  }
  ++step_;
}

std::vector<double> direct_convolution(std::span<const double> kernel, std::span<const double> x, double dt) {
  std::vector<double> y(x.size(), 0.0);
  for (std::size_t n = 0; n < x.size(); ++n) {
    double sum = 0.0;
    for (std::size_t m = 0; m < kernel.size() && m <= n; ++m) sum += kernel[m] * x[n - m];
    y[n] = dt * sum;
  }
  return y;
}

namespace {

std::size_t used_count(const std::vector<ConvolutionKernel>& kernels, std::size_t ConvolutionKernel::*index,
                       std::size_t count) {
  std::vector<bool> used(count, false);
  for (const auto& kernel : kernels) used[kernel.*index] = true;
  return static_cast<std::size_t>(std::count(used.begin(), used.end(), true));
}

// The FFT length P of the least estimated work per output sample of a long series: per block of
// B = P − L + 1 samples, one real FFT of length P per used input and per used output
// (2.5 P log2 P flops each) and one complex multiply-add (8 flops) per kernel and bin.
std::size_t series_fft_length(std::size_t length, std::size_t ffts, std::size_t kernels) {
  std::size_t best = 0;
  double best_cost = 0;
  for (std::size_t p = std::bit_ceil(std::max<std::size_t>(length, 2)); p <= (std::size_t{1} << 22); p *= 2) {
    const double n = static_cast<double>(p);
    const double work = double(ffts) * 2.5 * n * std::log2(n) + double(kernels) * 8.0 * (n / 2 + 1);
    const double cost = work / double(p - length + 1);
    if (best == 0 || cost < best_cost) best = p, best_cost = cost;
  }
  return best;
}

std::size_t checked_series_fft_length(std::size_t requested, const std::vector<ConvolutionKernel>& kernels,
                                      std::size_t inputs, std::size_t outputs) {
  const std::size_t length = max_length(kernels);
  if (requested == 0) {
    const std::size_t ffts = used_count(kernels, &ConvolutionKernel::input, inputs) +
                             used_count(kernels, &ConvolutionKernel::output, outputs);
    return series_fft_length(length, ffts, kernels.size());
  }
  if (requested < 2 || !is_power_of_two(requested) || requested < length) {
    throw std::invalid_argument(
        "SeriesConvolution: fft_length must be a power of two >= 2 and >= the longest kernel (" +
        std::to_string(length) + " taps)");
  }
  return requested;
}

const std::vector<ConvolutionKernel>& checked(std::size_t inputs, std::size_t outputs,
                                              const std::vector<ConvolutionKernel>& kernels) {
  check_kernels(inputs, outputs, kernels);
  return kernels;
}

}  // namespace

SeriesConvolution::SeriesConvolution(std::size_t inputs, std::size_t outputs, std::vector<ConvolutionKernel> kernels,
                                     double dt, std::size_t fft_length)
    : inputs_(inputs),
      outputs_(outputs),
      length_(max_length(checked(inputs, outputs, kernels))),
      fft_length_(checked_series_fft_length(fft_length, kernels, inputs, outputs)),
      kernels_(std::move(kernels)),
      input_slot_(inputs, 0),
      forward_(fft_length_),
      inverse_(fft_length_) {
  std::stable_sort(kernels_.begin(), kernels_.end(),
                   [](const ConvolutionKernel& a, const ConvolutionKernel& b) { return a.output < b.output; });
  std::vector<bool> used(inputs_, false);
  for (const auto& kernel : kernels_) used[kernel.input] = true;
  for (std::size_t j = 0; j < inputs_; ++j) {
    if (used[j]) input_slot_[j] = used_inputs_.size(), used_inputs_.push_back(j);
  }
  // K̂_k = Δt/P · FFT_P(K_k): the inverse FFT is unnormalised (fft.hpp).
  const std::size_t bins = fft_length_ / 2 + 1;
  FftBuffer<double> taps(fft_length_);
  const double scale = dt / static_cast<double>(fft_length_);
  for (auto& kernel : kernels_) {
    taps.zero();
    std::copy(kernel.taps.begin(), kernel.taps.end(), taps.data());
    FftBuffer<Complex> spectrum(bins);
    forward_.execute(taps, spectrum);
    for (std::size_t bin = 0; bin < bins; ++bin) spectrum[bin] *= scale;
    kernel_spectra_.push_back(std::move(spectrum));
    kernel.taps = {};
  }
}

void SeriesConvolution::convolve(const std::vector<std::vector<double>>& x, std::vector<std::vector<double>>& y) const {
  if (x.size() != inputs_) throw std::invalid_argument("SeriesConvolution::convolve: one series per input expected");
  const std::size_t samples = used_inputs_.empty() ? 0 : x[used_inputs_.front()].size();
  for (std::size_t j : used_inputs_) {
    if (x[j].size() != samples) {
      throw std::invalid_argument("SeriesConvolution::convolve: input " + std::to_string(j) + " has " +
                                  std::to_string(x[j].size()) + " samples, input " +
                                  std::to_string(used_inputs_.front()) + " " + std::to_string(samples));
    }
  }
  y.resize(outputs_);
  for (auto& series : y) {
    series.resize(samples);
    std::fill(series.begin(), series.end(), 0.0);
  }
  const std::size_t p = fft_length_, bins = p / 2 + 1, b = block();
  FftBuffer<double> time(p);
  FftBuffer<Complex> sum(bins);
  std::vector<FftBuffer<Complex>> spectra;
  for (std::size_t s = 0; s < used_inputs_.size(); ++s) spectra.emplace_back(bins);
  for (std::size_t start = 0; start < samples; start += b) {
    // The block x[start, start + B) of every used input, zero-padded to P (no wrap-around: B + L − 1 = P).
    const std::size_t count = std::min(b, samples - start);
    for (std::size_t s = 0; s < used_inputs_.size(); ++s) {
      const double* source = x[used_inputs_[s]].data() + start;
      std::copy(source, source + count, time.data());
      std::fill(time.data() + count, time.data() + p, 0.0);
      forward_.execute(time, spectra[s]);
    }
    // Per output: Σ_k K̂_k X̂_j(k), one inverse FFT, overlap-added into y[start, start + B + L − 1).
    const std::size_t span = std::min(count + length_ - 1, samples - start);
    for (std::size_t k = 0; k < kernels_.size();) {
      const std::size_t output = kernels_[k].output;
      sum.zero();
      for (; k < kernels_.size() && kernels_[k].output == output; ++k) {
        multiply_accumulate(as_doubles(kernel_spectra_[k]), as_doubles(spectra[input_slot_[kernels_[k].input]]),
                            as_doubles(sum), bins);
      }
      inverse_.execute(sum, time);
      double* target = y[output].data() + start;
      for (std::size_t q = 0; q < span; ++q) target[q] += time[q];
    }
  }
}

}  // namespace seaway::kernels
