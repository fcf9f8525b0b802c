// The global Cummins model behind the Simulator interface (cummins_simulator.hpp).
#include "seaway/engine/cummins/cummins_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "seaway/kernels/error.hpp"

namespace seaway::engine {

namespace {

const char* const mode_names[] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

enum class Kind { position, velocity, acceleration };

struct OutputRef {
  std::size_t active = 0;  // index into body.modes
  Kind kind = Kind::position;
};

bool find_output(const CumminsBody& body, const std::string& name, OutputRef& ref) {
  for (std::size_t i = 0; i < body.modes.size(); ++i) {
    const std::string mode = mode_names[body.modes[i]];
    if (name == mode) return ref = {i, Kind::position}, true;
    if (name == mode + "_velocity") return ref = {i, Kind::velocity}, true;
    if (name == mode + "_acceleration") return ref = {i, Kind::acceleration}, true;
  }
  return false;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// Central differences of v sampled every dt; one-sided second-order differences at both ends.
std::vector<double> differentiate(const std::vector<double>& v, double dt) {
  const std::size_t n = v.size();
  std::vector<double> a(n, 0.0);
  if (n < 3) return a;
  for (std::size_t j = 1; j + 1 < n; ++j) a[j] = (v[j + 1] - v[j - 1]) / (2 * dt);
  a[0] = (-3 * v[0] + 4 * v[1] - v[2]) / (2 * dt);
  a[n - 1] = (3 * v[n - 1] - 4 * v[n - 2] + v[n - 3]) / (2 * dt);
  return a;
}

class EmptyWorkspace final : public SimulatorWorkspace {};

}  // namespace

double damping_band(const HydroDatabase& db, const CumminsBody& body) {
  double band = 0;
  for (const std::size_t i : body.modes) {
    const auto b = db.damping_entry(i, i);
    std::vector<double> cumulative(b.size(), 0.0);
    for (std::size_t k = 1; k < b.size(); ++k) {
      cumulative[k] = cumulative[k - 1] + 0.5 * (std::abs(b[k]) + std::abs(b[k - 1])) * (db.omega[k] - db.omega[k - 1]);
    }
    for (std::size_t k = 0; k < b.size(); ++k) {
      if (cumulative[k] >= 0.995 * cumulative.back()) {
        band = std::max(band, db.omega[k]);
        break;
      }
    }
  }
  return band;
}

double CumminsSimulator::step_limit(const HydroDatabase& db, const CumminsBody& body) {
  const double band = damping_band(db, body);
  double limit = band > 0 ? std::numbers::pi / band : 1e9;
  for (const std::size_t i : body.modes) {
    const auto m = static_cast<Eigen::Index>(i);
    const double a_inf = db.added_mass_infinite ? (*db.added_mass_infinite)(m, m) : db.added_mass.back()(m, m);
    const double omega_n = std::sqrt(std::max(0.0, body.stiffness(m, m)) / (body.mass(m, m) + a_inf));
    if (omega_n > 0) limit = std::min(limit, 1.0 / omega_n);
  }
  return limit;
}

CumminsSimulator::CumminsSimulator(HydroDatabase db, CumminsBody body, CumminsSimulatorOptions options)
    : db_(std::move(db)), body_(std::move(body)), options_(options) {
  const double limit = step_limit(db_, body_);
  if (!(options_.dt > 0) || options_.dt > limit) {
    throw InputError({}, "dt", format_value(options_.dt),
                     "too large to resolve the memory kernels and natural frequencies",
                     "0 < dt <= " + format_value(std::floor(limit * 1e3) / 1e3) + " s");
  }
  kernels::RetardationOptions kernel_options;
  kernel_options.dt = options_.dt;
  kernels_ = compute_memory_kernels(db_, kernel_options);
  for (const std::size_t i : body_.modes) {
    for (const std::size_t j : body_.modes) {
      if (kernels_.entries[i][j]) kernels::require_accepted(*kernels_.entries[i][j]);
    }
  }
}

std::vector<std::string> CumminsSimulator::outputs() const {
  std::vector<std::string> names;
  for (const char* suffix : {"", "_velocity", "_acceleration"}) {
    for (const std::size_t m : body_.modes) names.push_back(std::string(mode_names[m]) + suffix);
  }
  return names;
}

std::vector<std::string> CumminsSimulator::default_outputs() const {
  std::vector<std::string> names;
  for (const std::size_t m : body_.modes) names.emplace_back(mode_names[m]);
  return names;
}

void CumminsSimulator::check(const RunSettings& settings, std::span<const std::string> outputs) const {
  if (settings.dt != options_.dt) {
    throw InputError({}, "simulation.dt", format_value(settings.dt),
                     "differs from the dt the memory kernels were sampled at", format_value(options_.dt) + " s");
  }
  if (!(settings.duration > settings.ramp)) {
    throw InputError({}, "simulation.duration", format_value(settings.duration), "not longer than the ramp",
                     "duration > ramp = " + format_value(settings.ramp) + " s");
  }
  if (settings.transient < 0 || settings.transient >= settings.duration) {
    throw InputError({}, "simulation.transient", format_value(settings.transient), "out of range",
                     "0 <= transient < duration s");
  }
  OutputRef ref;
  for (const auto& name : outputs) {
    if (!find_output(body_, name, ref))
      throw InputError({}, "responses.outputs", name, "unknown output", joined(this->outputs()));
  }
}

std::unique_ptr<SimulatorWorkspace> CumminsSimulator::make_workspace() const {
  // The Cummins model keeps its convolution state inside run_cummins; nothing is reused across runs.
  return std::make_unique<EmptyWorkspace>();
}

SimulationResult CumminsSimulator::run(const SeaCase& sea, const RunSettings& settings,
                                       std::span<const std::string> outputs, SimulatorWorkspace& /*workspace*/) const {
  CumminsSettings cs;
  cs.dt = settings.dt;
  cs.duration = settings.duration;
  cs.ramp = settings.ramp;
  cs.transient = settings.transient;
  cs.direct_sum = options_.direct_sum;
  spectra::SeaEnvironment environment;
  environment.g = db_.g, environment.rho = db_.rho;
  const CumminsModel model(
      db_, kernels_, body_,
      synthesize_excitation(db_, body_, sea.realization, sea.heading, environment, sea.repeat_period, cs), cs.ramp);
  auto run = run_cummins(model, cs, std::vector<double>(model.state_size(), 0.0));
  SimulationResult result;
  result.dt = settings.dt;
  result.status = run.status;
  result.end_time = run.end_time;
  result.reason = run.reason;
  for (const auto& name : outputs) {
    OutputRef ref;
    if (!find_output(body_, name, ref))
      throw InputError({}, "responses.outputs", name, "unknown output", joined(this->outputs()));
    result.names.push_back(name);
    switch (ref.kind) {
      case Kind::position:
        result.series.push_back(run.position[ref.active]);
        break;
      case Kind::velocity:
        result.series.push_back(run.velocity[ref.active]);
        break;
      case Kind::acceleration:
        result.series.push_back(differentiate(run.velocity[ref.active], settings.dt));
        break;
    }
  }
  return result;
}

std::complex<double> CumminsSimulator::transfer_function(const std::string& output, double omega,
                                                         double heading) const {
  OutputRef ref;
  if (!find_output(body_, output, ref)) throw InputError({}, "output", output, "unknown output", joined(outputs()));
  const std::complex<double> x = frequency_response(db_, body_, omega, heading)[static_cast<Eigen::Index>(ref.active)];
  const std::complex<double> i_omega(0.0, omega);
  switch (ref.kind) {
    case Kind::position:
      return x;
    case Kind::velocity:
      return i_omega * x;
    case Kind::acceleration:
      return i_omega * i_omega * x;
  }
  return x;
}

}  // namespace seaway::engine
