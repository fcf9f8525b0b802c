#pragma once
/// \file
/// The global Cummins model of an imported 3D hydrodynamic database (DESIGN §8 "Global Cummins model",
/// docs/time_domain.md): for the active modes S,
///
///   (M + A∞) ẍ + Σ_j ∫₀^t K̇_ij(t − τ) ẋ_j(τ) dτ + B_v ẋ + C x = r(t) F_exc(t)     (Cummins 1962, eq. 25)
///
/// with K̇ from B(ω) (Ogilvie 1964), the convolution through the partitioned FFT engine, F_exc synthesised
/// by FFT from the database's exciting-force transfer functions, and r(t) a smooth ramp-in. Its
/// frequency-domain twin is X = F/(−ω²(M + A(ω)) + iωB(ω) + iωB_v + C).

#include <Eigen/Core>

#include <complex>
#include <cstddef>
#include <string>
#include <vector>

#include "seaway/engine/database/hydro_database.hpp"
#include "seaway/engine/timedomain/integrator.hpp"
#include "seaway/engine/database/memory_kernel_set.hpp"
#include "seaway/engine/timedomain/simulator.hpp"
#include "seaway/spectra/realization.hpp"
#include "seaway/spectra/synthesis.hpp"

namespace seaway::engine {

/// The rigid body and its active modes, all 6×6 about the database's reference point.
struct CumminsBody {
  Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(6, 6);            ///< rigid-body mass matrix M [kg, kg·m, kg·m²]
  Eigen::MatrixXd stiffness = Eigen::MatrixXd::Zero(6, 6);       ///< hydrostatic (and mooring) stiffness C
  Eigen::MatrixXd linear_damping = Eigen::MatrixXd::Zero(6, 6);  ///< extra viscous damping B_v
  std::vector<std::size_t> modes;                                ///< active modes, 0-based, ascending
};

/// How a Cummins run is carried out.
struct CumminsSettings {
  double dt = 0.05;         ///< time step [s]; also the kernel sampling step
  double duration = 600.0;  ///< simulated time [s]
  double ramp = 20.0;       ///< ramp-in time of the excitation [s]: r = ½(1 − cos πt/T_ramp)
  double transient = 0.0;   ///< time before which nothing enters statistics [s]
  double divergence = 1e3;  ///< a |x_i| above this [m or rad] ends the run as diverged
  bool direct_sum = false;  ///< use the O(L) direct convolution instead of the partitioned engine
};

/// The time series of a run, sampled every dt from t = 0.
struct CumminsResult {
  std::vector<double> time;                     ///< [s]
  std::vector<std::vector<double>> position;    ///< per active mode x_i(t) [m or rad]
  std::vector<std::vector<double>> velocity;    ///< per active mode ẋ_i(t) [m/s or rad/s]
  std::vector<std::vector<double>> excitation;  ///< per active mode r(t) F_i(t) [N or N·m]
  RunStatus status = RunStatus::completed;
  double end_time = 0;  ///< the time reached [s]
  std::string reason;   ///< what ended the run early (empty when completed)
};

/// The exciting force of each active mode, sampled every dt/2 from t = 0 (the stepper's stage times).
struct ExcitationSeries {
  double half_step = 0;                    ///< sample spacing dt/2 [s]
  std::vector<std::vector<double>> force;  ///< per active mode [N or N·m], before the ramp
};

/// X_i(ω, β) by linear interpolation in ω (zero above the table, the first value below) at the
/// database heading within 1e-6 rad of β (no interpolation between headings yet).
/// Throws InputError when no exciting forces or no heading matches.
[[nodiscard]] std::complex<double> exciting_force(const HydroDatabase& db, std::size_t mode, double omega,
                                                  double heading);

/// F_exc(t) for a realization seen at zero speed: c_n = a_n e^{iφ_n} X(ω_n, β_n), synthesised by FFT on
/// the grid of step dt/2 (DESIGN §4; ω_e = ω at U = 0).
[[nodiscard]] ExcitationSeries synthesize_excitation(const HydroDatabase& db, const CumminsBody& body,
                                                     const spectra::Realization& realization, double heading,
                                                     const spectra::SeaEnvironment& environment, double repeat_period,
                                                     const CumminsSettings& settings);

/// F_exc(t) = Re{A X(ω, β) e^{iωt}} of a regular wave of amplitude A [m] and frequency ω [rad/s].
[[nodiscard]] ExcitationSeries regular_excitation(const HydroDatabase& db, const CumminsBody& body, double amplitude,
                                                  double omega, double heading, const CumminsSettings& settings);

/// The Cummins equations as a DynamicModel: state (x_S, ẋ_S), memory input ẋ_S, output the radiation memory force.
class CumminsModel final : public DynamicModel {
 public:
  /// Checks the body against the database and factorises M + A∞. Throws InputError for a non-positive
  /// diagonal mass or a mode outside the database; std::invalid_argument unless `excitation` holds one series
  /// per active mode.
  CumminsModel(const HydroDatabase& db, const MemoryKernelSet& kernels, CumminsBody body, ExcitationSeries excitation,
               double ramp);

  [[nodiscard]] std::size_t state_size() const override { return 2 * modes(); }
  [[nodiscard]] std::size_t memory_inputs() const override { return modes(); }
  [[nodiscard]] std::size_t memory_outputs() const override { return modes(); }
  void memory_input(std::span<const double> state, std::span<double> input) const override;
  void derivative(double t, std::span<const double> state, std::span<const double> memory,
                  std::span<double> rates) const override;

  [[nodiscard]] std::size_t modes() const { return body_.modes.size(); }
  /// r(t) F_i(t) at a stage time t (a multiple of dt/2) [N or N·m].
  [[nodiscard]] double excitation(std::size_t active, double t) const;
  /// The active kernels of the set with inputs and outputs renumbered to the active modes.
  [[nodiscard]] std::vector<kernels::ConvolutionKernel> convolution_kernels() const { return kernels_; }

 private:
  CumminsBody body_;
  ExcitationSeries excitation_;
  double ramp_;
  Eigen::MatrixXd inverse_mass_;  // (M + A∞)⁻¹ over the active modes
  Eigen::MatrixXd stiffness_, damping_;
  std::vector<kernels::ConvolutionKernel> kernels_;
};

/// Runs the model from `initial` (x_S then ẋ_S, size 2|S|). Non-finite states and divergence end the run
/// with a recorded status; they never throw.
[[nodiscard]] CumminsResult run_cummins(const CumminsModel& model, const CumminsSettings& settings,
                                        std::vector<double> initial);

/// The frequency-domain twin: X_S(ω) per unit wave amplitude [m/m, rad/m], A(ω), B(ω) interpolated linearly.
[[nodiscard]] Eigen::VectorXcd frequency_response(const HydroDatabase& db, const CumminsBody& body, double omega,
                                                  double heading);

/// The complex free-decay root ω = ω_d + iσ of −ω²(M + a(ω)) + iω(b(ω) + b_v) + c = 0 for one mode, with
/// a and b continued off the real axis by their local linear Taylor expansion (Newton, Boost.Math);
/// x ∝ Re e^{iωt}: damped period 2π/ω_d [s], decay rate σ [1/s].
[[nodiscard]] std::complex<double> decay_root(const HydroDatabase& db, const CumminsBody& body, std::size_t mode);

}  // namespace seaway::engine
