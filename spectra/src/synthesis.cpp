#include "seaway/spectra/synthesis.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <stdexcept>

#include "seaway/kernels/error.hpp"

namespace seaway::spectra {

namespace {
constexpr double two_pi = 2.0 * std::numbers::pi;
}

double SynthesisGrid::d_omega() const {
  return two_pi / repeat_period;
}

SynthesisGrid make_synthesis_grid(double duration, double dt, double repeat_period, const std::string& key_prefix) {
  const std::string dt_key = key_prefix + "dt";
  if (!(dt > 0.0)) throw InputError({}, dt_key, format_value(dt), "time step must be positive", "dt > 0 s");
  if (!(duration > 0.0)) {
    throw InputError({}, key_prefix + "duration", format_value(duration), "duration must be positive", "> 0 s");
  }
  if (dt >= duration) {
    throw InputError({}, dt_key, format_value(dt), "time step is not smaller than the duration",
                     "0 < dt < duration = " + format_value(duration) + " s");
  }
  if (duration > repeat_period * (1.0 + 1e-12)) {
    throw InputError({}, key_prefix + "duration", format_value(duration), "longer than the repeat period",
                     "duration <= repeat period = " + format_value(repeat_period) + " s");
  }
  const double ratio = repeat_period / dt;
  const double n = std::round(ratio);
  if (std::abs(ratio - n) > 1e-9 * ratio || n < 4 || n > 1 << 30) {
    throw InputError({}, dt_key, format_value(dt), "the repeat period is not a whole multiple of dt",
                     "dt = " + format_value(repeat_period) + " s / N for a whole number N");
  }
  SynthesisGrid grid;
  grid.dt = dt;
  grid.repeat_period = repeat_period;
  grid.fft_length = static_cast<std::size_t>(n);
  grid.samples = static_cast<std::size_t>(std::floor(duration / dt + 1e-9)) + 1;
  return grid;
}

EncounterSea::EncounterSea(const Realization& realization, double speed, double heading,
                           const SeaEnvironment& environment, const SynthesisGrid& grid, const std::string& key_prefix)
    : grid_(grid), environment_(environment), speed_(speed) {
  const double d_omega = grid.d_omega();
  const auto nyquist_bin = static_cast<std::int64_t>(grid.fft_length / 2);
  components_.reserve(realization.components.size());
  double fastest = 0.0;  // the largest |ω_e| [rad/s]
  std::int64_t highest_bin = 0;
  for (const auto& wave : realization.components) {
    PlacedComponent placed;
    placed.wave = wave;
    placed.k = wave_number(wave.omega, environment.g, environment.depth);
    placed.heading = heading + wave.direction;
    placed.omega_e = encounter_frequency(wave.omega, placed.k, speed, std::cos(placed.heading));
    placed.bin = std::llround(placed.omega_e / d_omega);
    fastest = std::max(fastest, std::abs(placed.omega_e));
    highest_bin = std::max(highest_bin, std::abs(placed.bin));
    components_.push_back(placed);
  }
  if (highest_bin > nyquist_bin) {
    throw InputError(
        {}, key_prefix + "dt", format_value(grid.dt),
        "the highest encounter frequency, " + format_value(fastest) + " rad/s, is above the Nyquist frequency pi/dt",
        "dt <= " + format_value(std::numbers::pi / fastest) + " s");
  }
}

double drop_fast_encounter_components(Realization& realization, double speed, double heading,
                                      const SeaEnvironment& environment, double omega_e_max) {
  double dropped = 0.0;
  auto& components = realization.components;
  std::erase_if(components, [&](const WaveComponent& wave) {
    const double k = wave_number(wave.omega, environment.g, environment.depth);
    const double omega_e = encounter_frequency(wave.omega, k, speed, std::cos(heading + wave.direction));
    if (std::abs(omega_e) < omega_e_max) return false;
    dropped += 0.5 * wave.amplitude * wave.amplitude;
    return true;
  });
  return dropped;
}

double EncounterSea::max_frequency_shift() const {
  double shift = 0.0;
  for (const auto& c : components_) {
    shift = std::max(shift, std::abs(static_cast<double>(c.bin) * grid_.d_omega() - c.omega_e));
  }
  return shift;
}

namespace {

struct DepthProfile {
  double horizontal;  // cosh k(z+h)/sinh kh, or e^{kz}
  double vertical;    // sinh k(z+h)/sinh kh, or e^{kz}
  double pressure;    // cosh k(z+h)/cosh kh, or e^{kz}
};

DepthProfile depth_profile(double k, double z, double depth) {
  if (!std::isfinite(depth) || k * depth > 350.0) {
    const double e = std::exp(k * z);
    return {e, e, e};
  }
  if (k == 0.0) return {0.0, 0.0, 1.0};
  const double s = std::sinh(k * depth);
  return {std::cosh(k * (z + depth)) / s, std::sinh(k * (z + depth)) / s,
          std::cosh(k * (z + depth)) / std::cosh(k * depth)};
}

bool is_kinematic(WaveQuantity quantity) {
  return quantity != WaveQuantity::elevation;
}

// H_n without the spatial phase: Airy theory for ζ = a cos θ, θ = ωt − k·x + φ
// (velocity u = ω a F_h cos θ along the propagation, w = ω a F_v sin(k·x − ωt) ↔ iω F_v,
// accelerations ↔ iω × velocity, p = ρ g a F_p cos θ).
std::complex<double> transfer(WaveQuantity quantity, const PlacedComponent& c, const DepthProfile& f,
                              const SeaEnvironment& environment) {
  using namespace std::complex_literals;
  const double omega = c.wave.omega;
  const double cb = std::cos(c.heading), sb = std::sin(c.heading);
  switch (quantity) {
    case WaveQuantity::elevation:
      return 1.0;
    case WaveQuantity::velocity_x:
      return omega * f.horizontal * cb;
    case WaveQuantity::velocity_y:
      return omega * f.horizontal * sb;
    case WaveQuantity::velocity_z:
      return 1i * omega * f.vertical;
    case WaveQuantity::acceleration_x:
      return 1i * omega * omega * f.horizontal * cb;
    case WaveQuantity::acceleration_y:
      return 1i * omega * omega * f.horizontal * sb;
    case WaveQuantity::acceleration_z:
      return -omega * omega * f.vertical;
    case WaveQuantity::pressure:
      return environment.rho * environment.g * f.pressure;
  }
  return 0.0;
}

}  // namespace

std::vector<std::complex<double>> wave_coefficients(const EncounterSea& sea, WaveQuantity quantity,
                                                    const FramePoint& point) {
  if (is_kinematic(quantity) && point.z > 0.0) {
    throw InputError({}, "point", format_value(point.z), "kinematics are defined below the calm water line only",
                     "z <= 0 m");
  }
  const auto& environment = sea.environment();
  if (is_kinematic(quantity) && std::isfinite(environment.depth) && point.z < -environment.depth) {
    throw InputError({}, "point", format_value(point.z), "below the sea bed", ">= -depth m");
  }
  std::vector<std::complex<double>> out;
  out.reserve(sea.components().size());
  for (const auto& c : sea.components()) {
    const double spatial = c.k * (point.x * std::cos(c.heading) + point.y * std::sin(c.heading));
    const auto profile = depth_profile(c.k, point.z, environment.depth);
    const std::complex<double> phase = std::polar(c.wave.amplitude, c.wave.phase - spatial);
    out.push_back(phase * transfer(quantity, c, profile, environment));
  }
  return out;
}

Synthesizer::Synthesizer(const SynthesisGrid& grid)
    : Synthesizer(std::make_shared<const kernels::RealInverseFft>(grid.fft_length), grid) {}

Synthesizer::Synthesizer(std::shared_ptr<const kernels::RealInverseFft> plan, const SynthesisGrid& grid)
    : plan_(std::move(plan)), grid_(grid), spectrum_(grid.fft_length / 2 + 1), series_(grid.fft_length) {
  if (plan_->size() != grid.fft_length) throw std::invalid_argument("Synthesizer: plan length differs from grid");
}

void Synthesizer::synthesize(const EncounterSea& sea, std::span<const std::complex<double>> coefficients,
                             std::span<double> out) {
  if (coefficients.size() != sea.components().size() || out.size() < grid_.samples) {
    throw std::invalid_argument("Synthesizer::synthesize: size mismatch");
  }
  spectrum_.zero();
  const auto n = grid_.fft_length;
  const auto& components = sea.components();
  for (std::size_t idx = 0; idx < components.size(); ++idx) {
    const auto bin = static_cast<std::size_t>(std::abs(components[idx].bin));
    const auto c = components[idx].bin < 0 ? std::conj(coefficients[idx]) : coefficients[idx];
    // Re{c e^{iθ}} is carried by X_m = c/2 and its Hermitian mirror; bins 0 and N/2 are real.
    if (bin == 0 || 2 * bin == n) {
      spectrum_[bin] += c.real();
    } else {
      spectrum_[bin] += 0.5 * c;
    }
  }
  plan_->execute(spectrum_, series_);
  // out[j] = series_[j mod N], copied period by period (no division per sample).
  for (std::size_t first = 0; first < grid_.samples; first += n) {
    std::copy_n(series_.data(), std::min(n, grid_.samples - first), out.begin() + static_cast<std::ptrdiff_t>(first));
  }
}

void direct_synthesis(const EncounterSea& sea, std::span<const std::complex<double>> coefficients,
                      std::span<double> out) {
  const auto& grid = sea.grid();
  const double d_omega = grid.d_omega();
  const auto& components = sea.components();
  for (std::size_t j = 0; j < grid.samples; ++j) out[j] = 0.0;
  for (std::size_t idx = 0; idx < components.size(); ++idx) {
    const auto c = components[idx].bin < 0 ? std::conj(coefficients[idx]) : coefficients[idx];
    const double omega = d_omega * static_cast<double>(std::abs(components[idx].bin));
    const double amplitude = std::abs(c), phase = std::arg(c);
    for (std::size_t j = 0; j < grid.samples; ++j) {
      out[j] += amplitude * std::cos(omega * (static_cast<double>(j) * grid.dt) + phase);
    }
  }
}

}  // namespace seaway::spectra
