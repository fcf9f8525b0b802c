#pragma once
/// \file
/// The Simulator (simulator.hpp) of the global Cummins model of an imported hydrodynamic database
/// (cummins_model.hpp): built once from the database, the body and the time step (the memory kernels are
/// sampled at dt), then any number of realizations run from several threads at once.
///
/// Outputs, for each active mode MODE ∈ {surge, sway, heave, roll, pitch, yaw}: MODE [m or rad],
/// MODE_velocity [m/s or rad/s], MODE_acceleration [m/s² or rad/s²]. Accelerations are the central
/// difference of the velocity samples (one-sided at the ends), error O(dt²).

#include <memory>
#include <string>
#include <vector>

#include "seaway/engine/cummins/cummins_model.hpp"
#include "seaway/engine/database/hydro_database.hpp"
#include "seaway/engine/database/memory_kernel_set.hpp"
#include "seaway/engine/timedomain/simulator.hpp"

namespace seaway::engine {

/// What the Cummins simulator is built with.
struct CumminsSimulatorOptions {
  double dt = 0.05;         ///< time step and kernel sampling step [s]; run() refuses another dt
  bool direct_sum = false;  ///< direct O(L) memory convolution instead of the partitioned FFT engine
};

/// The frequency below which 99.5 % of ∫|b_ii| dω lies over the body's active diagonal damping entries, the
/// upper end of the kernels' check band (equal 0.5 % tails, docs/memory_kernels.md) [rad/s].
[[nodiscard]] double damping_band(const HydroDatabase& db, const CumminsBody& body);

/// The global Cummins model behind the Simulator interface (zero forward speed only).
class CumminsSimulator final : public Simulator {
 public:
  /// Computes the memory kernels at options.dt and enforces their quality gate (NumericalError);
  /// InputError when dt cannot resolve the damping band or the natural frequencies.
  CumminsSimulator(HydroDatabase db, CumminsBody body, CumminsSimulatorOptions options = {});

  [[nodiscard]] std::vector<std::string> outputs() const override;
  [[nodiscard]] std::vector<std::string> default_outputs() const override;
  void check(const RunSettings& settings, std::span<const std::string> outputs) const override;
  [[nodiscard]] std::unique_ptr<SimulatorWorkspace> make_workspace() const override;
  [[nodiscard]] SimulationResult run(const SeaCase& sea, const RunSettings& settings,
                                     std::span<const std::string> outputs,
                                     SimulatorWorkspace& workspace) const override;
  [[nodiscard]] std::complex<double> transfer_function(const std::string& output, double omega,
                                                       double heading) const override;
  [[nodiscard]] double speed() const override { return 0.0; }

  /// The largest dt the model accepts for this body and database [s]: π over the upper end of the damping
  /// band (99.5 % of ∫|b_ii| dω) and 1/ω_n of the stiffest active mode.
  [[nodiscard]] static double step_limit(const HydroDatabase& db, const CumminsBody& body);
  [[nodiscard]] const HydroDatabase& database() const { return db_; }

 private:
  HydroDatabase db_;
  CumminsBody body_;
  CumminsSimulatorOptions options_;
  MemoryKernelSet kernels_;
};

}  // namespace seaway::engine
