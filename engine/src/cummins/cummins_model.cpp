// The global Cummins model (docs/time_domain.md "Global Cummins model").

#include "seaway/engine/cummins/cummins_model.hpp"

#include <Eigen/Dense>
#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "seaway/kernels/error.hpp"

namespace seaway::engine {

namespace {

// Linear interpolation of tabulated values at ω, clamped to the first and last entries.
struct Bracket {
  std::size_t lo = 0, hi = 0;
  double w = 0;  // weight of hi
};

Bracket bracket(const std::vector<double>& omega, double w) {
  if (w <= omega.front()) return {0, 0, 0.0};
  if (w >= omega.back()) return {omega.size() - 1, omega.size() - 1, 0.0};
  const auto it = std::upper_bound(omega.begin(), omega.end(), w);
  const auto hi = static_cast<std::size_t>(it - omega.begin());
  return {hi - 1, hi, (w - omega[hi - 1]) / (omega[hi] - omega[hi - 1])};
}

Eigen::MatrixXd interpolate(const std::vector<Eigen::MatrixXd>& table, const Bracket& b) {
  return (1.0 - b.w) * table[b.lo] + b.w * table[b.hi];
}

Eigen::MatrixXd restrict(const Eigen::MatrixXd& full, const std::vector<std::size_t>& modes) {
  const auto n = static_cast<Eigen::Index>(modes.size());
  Eigen::MatrixXd out(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      out(i, j) =
          full(static_cast<Eigen::Index>(modes[std::size_t(i)]), static_cast<Eigen::Index>(modes[std::size_t(j)]));
    }
  }
  return out;
}

const ExcitingForces& heading_entry(const HydroDatabase& db, double heading) {
  if (db.exciting.empty()) {
    throw InputError({db.source, 0, 0}, "exciting forces", "none", "the database has no exciting forces",
                     "a WAMIT .3 file");
  }
  for (const auto& entry : db.exciting) {
    const double diff = std::remainder(entry.heading - heading, 2.0 * std::numbers::pi);
    if (std::abs(diff) < 1e-6) return entry;
  }
  std::ostringstream degrees;
  degrees << std::setprecision(10) << heading * 180.0 / std::numbers::pi;
  throw InputError({}, "--heading", degrees.str(), "no exciting forces at this heading", "a heading of the database");
}

std::size_t active_index(const std::vector<std::size_t>& modes, std::size_t mode) {
  const auto it = std::find(modes.begin(), modes.end(), mode);
  return it == modes.end() ? modes.size() : static_cast<std::size_t>(it - modes.begin());
}

std::size_t half_samples(const CumminsSettings& settings) {
  return 2 * static_cast<std::size_t>(std::llround(settings.duration / settings.dt)) + 3;
}

}  // namespace

std::complex<double> exciting_force(const HydroDatabase& db, std::size_t mode, double omega, double heading) {
  const auto& entry = heading_entry(db, heading);
  if (omega > entry.omega.back()) return {0.0, 0.0};
  const auto b = bracket(entry.omega, omega);
  const auto col = static_cast<Eigen::Index>(mode);
  return (1.0 - b.w) * entry.force(static_cast<Eigen::Index>(b.lo), col) +
         b.w * entry.force(static_cast<Eigen::Index>(b.hi), col);
}

ExcitationSeries synthesize_excitation(const HydroDatabase& db, const CumminsBody& body,
                                       const spectra::Realization& realization, double heading,
                                       const spectra::SeaEnvironment& environment, double repeat_period,
                                       const CumminsSettings& settings) {
  const double half = 0.5 * settings.dt;
  const auto grid = spectra::make_synthesis_grid(settings.duration, half, repeat_period, "--");
  const spectra::EncounterSea sea(realization, 0.0, heading, environment, grid, "--");
  const auto elevation = spectra::wave_coefficients(sea, spectra::WaveQuantity::elevation, {});
  spectra::Synthesizer synthesizer(grid);
  ExcitationSeries out{half, {}};
  std::vector<std::complex<double>> c(elevation.size());
  for (const std::size_t mode : body.modes) {
    for (std::size_t n = 0; n < c.size(); ++n) {
      const auto& component = sea.components()[n];
      c[n] = elevation[n] * exciting_force(db, mode, component.wave.omega, component.heading);
    }
    out.force.emplace_back(grid.samples);
    synthesizer.synthesize(sea, c, out.force.back());
  }
  return out;
}

ExcitationSeries regular_excitation(const HydroDatabase& db, const CumminsBody& body, double amplitude, double omega,
                                    double heading, const CumminsSettings& settings) {
  ExcitationSeries out{0.5 * settings.dt, {}};
  const std::size_t samples = half_samples(settings);
  for (const std::size_t mode : body.modes) {
    const std::complex<double> x = amplitude * exciting_force(db, mode, omega, heading);
    auto& series = out.force.emplace_back(samples);
    for (std::size_t j = 0; j < samples; ++j) {
      series[j] = std::real(x * std::exp(std::complex<double>(0.0, omega * out.half_step * double(j))));
    }
  }
  return out;
}

CumminsModel::CumminsModel(const HydroDatabase& db, const MemoryKernelSet& kernels, CumminsBody body,
                           ExcitationSeries excitation, double ramp)
    : body_(std::move(body)), excitation_(std::move(excitation)), ramp_(ramp) {
  for (const std::size_t mode : body_.modes) {
    const auto m = static_cast<Eigen::Index>(mode);
    if (mode >= db.modes) {
      throw InputError({}, "modes", std::to_string(mode + 1), "mode not in the database", "1..6");
    }
    if (!(body_.mass(m, m) > 0.0)) {
      throw InputError({}, "mass", std::to_string(body_.mass(m, m)), "must be positive for an active mode",
                       "> 0 kg (or kg·m² for rotations)");
    }
  }
  if (excitation_.force.size() != body_.modes.size() || !(excitation_.half_step > 0.0)) {
    throw std::invalid_argument("CumminsModel: one excitation series per active mode and a positive step needed");
  }
  const Eigen::MatrixXd left = restrict(body_.mass + kernels.a_inf, body_.modes);
  inverse_mass_ = left.inverse();
  stiffness_ = restrict(body_.stiffness, body_.modes);
  damping_ = restrict(body_.linear_damping, body_.modes);
  for (auto kernel : kernels.convolution_kernels()) {
    const auto out = active_index(body_.modes, kernel.output), in = active_index(body_.modes, kernel.input);
    if (out == body_.modes.size() || in == body_.modes.size()) continue;
    kernel.output = out, kernel.input = in;
    kernels_.push_back(std::move(kernel));
  }
}

void CumminsModel::memory_input(std::span<const double> state, std::span<double> input) const {
  for (std::size_t i = 0; i < modes(); ++i) input[i] = state[modes() + i];
}

double CumminsModel::excitation(std::size_t active, double t) const {
  const auto j = static_cast<std::size_t>(std::llround(t / excitation_.half_step));
  const auto& series = excitation_.force[active];
  const double f = j < series.size() ? series[j] : 0.0;
  return f * ramp_factor(t, ramp_);
}

void CumminsModel::derivative(double t, std::span<const double> state, std::span<const double> memory,
                              std::span<double> rates) const {
  const auto n = static_cast<Eigen::Index>(modes());
  const Eigen::Map<const Eigen::VectorXd> x(state.data(), n), v(state.data() + n, n);
  Eigen::VectorXd force = -stiffness_ * x - damping_ * v;
  for (Eigen::Index i = 0; i < n; ++i) {
    force[i] += excitation(std::size_t(i), t) - (memory.empty() ? 0.0 : memory[std::size_t(i)]);
  }
  const Eigen::VectorXd acceleration = inverse_mass_ * force;
  for (Eigen::Index i = 0; i < n; ++i) {
    rates[std::size_t(i)] = v[i];
    rates[std::size_t(n + i)] = acceleration[i];
  }
}

namespace {

MemoryConvolution make_memory(const CumminsModel& model, const CumminsSettings& settings) {
  if (model.convolution_kernels().empty()) return {};
  if (settings.direct_sum) {
    return MemoryConvolution(
        kernels::DirectConvolution(model.modes(), model.modes(), model.convolution_kernels(), settings.dt));
  }
  return MemoryConvolution(
      kernels::PartitionedConvolution(model.modes(), model.modes(), model.convolution_kernels(), settings.dt));
}

void record(const CumminsModel& model, double t, std::span<const double> state, CumminsResult& result) {
  result.time.push_back(t);
  for (std::size_t i = 0; i < model.modes(); ++i) {
    result.position[i].push_back(state[i]);
    result.velocity[i].push_back(state[model.modes() + i]);
    result.excitation[i].push_back(model.excitation(i, t));
  }
}

// A recorded reason when the state is no longer valid, else empty.
RunStatus check_state(std::span<const double> state, std::size_t modes, double limit) {
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (!std::isfinite(state[i])) return RunStatus::non_finite;
    if (i < modes && std::abs(state[i]) > limit) return RunStatus::diverged;
  }
  return RunStatus::completed;
}

}  // namespace

CumminsResult run_cummins(const CumminsModel& model, const CumminsSettings& settings, std::vector<double> initial) {
  CumminsResult result;
  result.position.resize(model.modes());
  result.velocity.resize(model.modes());
  result.excitation.resize(model.modes());
  MemoryConvolution memory = make_memory(model, settings);
  RungeKutta4 stepper(model, settings.dt);
  const auto steps = static_cast<std::size_t>(std::llround(settings.duration / settings.dt));
  for (std::size_t n = 0;; ++n) {
    const double t = double(n) * settings.dt;
    result.end_time = t;
    result.status = check_state(initial, model.modes(), settings.divergence);
    if (result.status != RunStatus::completed) {
      result.reason = (result.status == RunStatus::non_finite
                           ? "non-finite state at t = "
                           : "divergence (|x| > " + std::to_string(settings.divergence) + ") at t = ") +
                      std::to_string(t) + " s";
      return result;
    }
    record(model, t, initial, result);
    if (n == steps) return result;
    stepper.step(model, t, initial, memory);
  }
}

Eigen::VectorXcd frequency_response(const HydroDatabase& db, const CumminsBody& body, double omega, double heading) {
  const auto b = bracket(db.omega, omega);
  const Eigen::MatrixXcd a =
      restrict(body.mass + interpolate(db.added_mass, b), body.modes).cast<std::complex<double>>();
  const Eigen::MatrixXcd d =
      restrict(interpolate(db.damping, b) + body.linear_damping, body.modes).cast<std::complex<double>>();
  const Eigen::MatrixXcd c = restrict(body.stiffness, body.modes).cast<std::complex<double>>();
  const std::complex<double> iw(0.0, omega);
  const Eigen::MatrixXcd system = -omega * omega * a + iw * d + c;
  Eigen::VectorXcd force(static_cast<Eigen::Index>(body.modes.size()));
  for (std::size_t i = 0; i < body.modes.size(); ++i) {
    force[Eigen::Index(i)] = exciting_force(db, body.modes[i], omega, heading);
  }
  return system.partialPivLu().solve(force);
}

std::complex<double> decay_root(const HydroDatabase& db, const CumminsBody& body, std::size_t mode) {
  const auto m = static_cast<Eigen::Index>(mode);
  const double mass = body.mass(m, m), c = body.stiffness(m, m), bv = body.linear_damping(m, m);
  const auto a = db.added_mass_entry(mode, mode), b = db.damping_entry(mode, mode);
  // a(ω), b(ω) and their slopes at the real part, from the table (piecewise linear).
  const auto local = [&](double w, const std::vector<double>& f) {
    const auto br = bracket(db.omega, w);
    const std::size_t lo = std::min(br.lo, db.omega.size() - 2);
    const double slope = (f[lo + 1] - f[lo]) / (db.omega[lo + 1] - db.omega[lo]);
    return std::pair{(1.0 - br.w) * f[br.lo] + br.w * f[br.hi], slope};
  };
  const auto dispersion = [&](std::complex<double> w) {
    const auto [a0, a1] = local(w.real(), a);
    const auto [b0, b1] = local(w.real(), b);
    const std::complex<double> dw = w - w.real(), i(0.0, 1.0);
    const std::complex<double> am = mass + a0 + a1 * dw, bw = b0 + bv + b1 * dw;
    const std::complex<double> value = -w * w * am + i * w * bw + c;
    const std::complex<double> derivative = -2.0 * w * am - w * w * a1 + i * bw + i * w * b1;
    return std::pair{value, derivative};
  };
  const double guess = std::sqrt(c / (mass + a[a.size() / 2]));
  return boost::math::tools::complex_newton(dispersion, std::complex<double>(guess, 0.01 * guess));
}

}  // namespace seaway::engine
