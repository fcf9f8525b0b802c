#pragma once
/// \file
/// One realization of one condition, behind an interface (DESIGN §8 "Failures are results", §11): the
/// campaign runner drives any time-domain model through this, whatever its hydrodynamics — the strip
/// modal-potential model of a vessel file or the global Cummins model of an imported WAMIT database.
///
/// A Simulator is built once per vessel and forward speed (all frequency-domain precomputation lives in it)
/// and then runs any number of realizations, from several threads at once: run() is const and thread-safe,
/// and keeps its scratch in the workspace the caller passes (one per thread, reused across realizations,
/// so memory stays flat however many realizations a campaign runs).

#include <complex>
#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "seaway/spectra/realization.hpp"

namespace seaway::engine {

/// Why a run ended.
enum class RunStatus { completed, non_finite, diverged, capsized };

/// The text of a status: "completed", "non_finite", "diverged", "capsized".
[[nodiscard]] const char* to_string(RunStatus status);

/// The sea of one realization as the ship meets it.
struct SeaCase {
  spectra::Realization realization;    ///< wave components, directions relative to the mean wave direction
  double heading = 3.141592653589793;  ///< mean wave heading β [rad] (DESIGN §3: 0 following, π head seas)
  double repeat_period = 10800.0;      ///< T_repeat of the realization's frequency grid [s]
};

/// How one realization is integrated.
struct RunSettings {
  double dt = 0.05;          ///< time step [s], also the output sampling step
  double duration = 3600.0;  ///< simulated time [s]
  double ramp = 20.0;        ///< ramp-in time of the sea [s]
  double transient = 0.0;    ///< time before which nothing enters statistics [s] (callers skip it)
  bool linear = false;       ///< every nonlinear part off (the model's frequency-domain twin solves exactly this)
  double capsize_angle = 1.0471975511965976;  ///< |roll| beyond this ends the run as capsized [rad] (60°)
};

/// The output of one realization: every requested output sampled every dt from t = 0 up to end_time.
struct SimulationResult {
  std::vector<std::string> names;           ///< output names, in the requested order
  std::vector<std::vector<double>> series;  ///< per output, samples at t = n dt [SI: m, rad, m/s², N, N·m]
  double dt = 0.0;                          ///< [s]
  RunStatus status = RunStatus::completed;
  double end_time = 0.0;  ///< the time reached [s]
  std::string reason;     ///< what ended the run early (empty when completed)
};

/// Per-thread scratch of a simulator (FFT buffers, convolution state). Opaque to callers, apart from the
/// optional recycling of finished results.
class SimulatorWorkspace {
 public:
  virtual ~SimulatorWorkspace() = default;
  /// Hands a result the caller no longer needs back, so that the next run() writes its series into memory
  /// that is already mapped (a one-hour run's 21 series are 12 MB: fresh pages cost ≈ 3 % of a realization).
  void recycle(SimulationResult&& result);
  /// `count` empty series, each with at least `capacity` values reserved, recycled ones first (for run()).
  [[nodiscard]] std::vector<std::vector<double>> take_series(std::size_t count, std::size_t capacity);

 private:
  std::vector<std::vector<double>> recycled_;
};

/// A time-domain model of one vessel at one speed, ready to run realizations.
class Simulator {
 public:
  virtual ~Simulator() = default;
  /// Every output name run() accepts, e.g. "heave", "roll", "vbm_x0" (docs/time_domain.md).
  [[nodiscard]] virtual std::vector<std::string> outputs() const = 0;
  /// The outputs of a run that names none.
  [[nodiscard]] virtual std::vector<std::string> default_outputs() const = 0;
  /// Refuses settings the model cannot integrate (a dt beyond the stability limit, a duration shorter than
  /// the ramp) and unknown output names, with InputError naming the key, value and what is allowed.
  virtual void check(const RunSettings& settings, std::span<const std::string> outputs) const = 0;
  /// A fresh workspace for one thread.
  [[nodiscard]] virtual std::unique_ptr<SimulatorWorkspace> make_workspace() const = 0;
  /// Runs one realization. Numerical failures (NaN, divergence, capsize) end the run with a status and a
  /// reason; they never throw. Thread-safe given one workspace per thread.
  [[nodiscard]] virtual SimulationResult run(const SeaCase& sea, const RunSettings& settings,
                                             std::span<const std::string> outputs,
                                             SimulatorWorkspace& workspace) const = 0;
  /// The linear frequency-domain transfer function of an output per unit wave amplitude at wave frequency
  /// ω [rad/s] and heading β [rad], x(t) = Re{H ζa e^{iω_e t}} (the model's own linear limit; used for the
  /// spectral references of a campaign). Throws InputError for an unknown output.
  [[nodiscard]] virtual std::complex<double> transfer_function(const std::string& output, double omega,
                                                               double heading) const = 0;
  /// transfer_function() of several outputs at one frequency and heading, in the order given. The default
  /// calls transfer_function() per output; models with an expensive solve override it with one solve.
  [[nodiscard]] virtual std::vector<std::complex<double>> transfer_functions(std::span<const std::string> outputs,
                                                                             double omega, double heading) const;
  /// The forward speed this simulator was built for [m/s].
  [[nodiscard]] virtual double speed() const = 0;
};

}  // namespace seaway::engine
