#pragma once
// The submergence correction β′ of seed 000 eqs. 38a–39e applied in the time-domain modal model
// (docs/time_domain.md "Submergence correction in the simulator"; issue 5 "Modal amplitudes").
//
// Per station k and mode l (sway, heave, roll) the modal amplitude is
//   β_kl = (J_k η̇ + U L_k η)_l + r(t) β_w,kl(t)
// (body part, and the ramped wave part synthesised per station and mode), and the corrected amplitude is
//   β′_kl = f_kl(t) β_kl,   f_kl = ∫_S N_l² dl / ∫_S0 N_l² dl   (39e, StationShapeNorms)
// on the instantaneous wetted contour (the station hydrostatics' clip line). The scattering densities of
// seed 000 eq. 36d with β′ in place of β are those of the uncorrected model plus, with δ = β′ − β = (f − 1)β,
//   Δh_k = −μ_k δ̇_k − ∫K̇_k(t − τ) δ_k(τ) dτ,     ΔP_k = μ_k δ_k + ∫(K_k(t − τ) − K_k(T)) δ_k(τ) dτ,
//   δ̇ = ḟ β + (f − 1) β̇,   β̇ = J η̈ + U L η̇ + ṙ β_w + r β̇_w,
// K(t) = ∫₀^t K̇ and T the kernels' last time. The part left out of ΔP, K(T)∫₀^t δ dτ ≈ b'(0)∫δ, is the
// zero-frequency pole b'(0)/(iω) of the 2D sections (heave): it turns any mean of δ into a pitch moment growing
// linearly with time (measured: the mean midship VBM drifts by 4 MN·m per hour at Fn 0.15), the same reason the
// model leaves out U K*(L η) (docs/time_domain.md). The η̈ part of −μ δ̇ is an added mass ΔM = Σ w Jᵀ μ diag(f − 1) J on
// the left; ḟ comes from the moving crossings of the clip line (StationShapeNorms::wetted with rates), ζ̇,
// ∂ζ̇/∂y and β̇_w from 5-point differences of the synthesised series (error O((ω dt)⁴)). The memory parts run
// through the model's convolution engine as extra inputs δ and per-station outputs; the densities go
// through the same global-force and cut-load maps as every other station force, so the sectional loads are
// consistent. Off: nothing of this exists (the model is unchanged bit for bit).

#include <Eigen/Dense>

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "modal_internal.hpp"
#include "modal_submergence.hpp"
#include "seaway/engine/modal/modal_model.hpp"
#include "seaway/kernels/partitioned_convolution.hpp"

namespace seaway::engine::modal_detail {

/// Per-station contours for the norms (built once per simulator).
std::vector<StationShapeNorms> station_shape_norms(const Vessel& vessel);

/// x'(t) at the stage time t = j·half_step of a series sampled like ModalSimulator::Wave (every half_step, or
/// every 2·half_step with `midpoints`): 5-point central differences (4-point at the midpoints), O(h⁴) [unit/s].
double sample_rate(const std::vector<double>& x, std::size_t j, bool midpoints, double half_step);

/// The correction of one run: its state, memory inputs/outputs, forces and densities.
class SubmergenceForce {
 public:
  /// `beta`: the unramped wave amplitudes β_w per station and mode (index 3k + l, empty = zero), `zeta`,
  /// `slope` the station surface series of the run (ModalSimulator::Wave). `unit_factors`: test hook, f ≡ 1.
  SubmergenceForce(const ModalSections& s, const std::vector<StationShapeNorms>& norms, double speed,
                   const std::vector<std::vector<double>>& beta, const std::vector<std::vector<double>>& zeta,
                   const std::vector<std::vector<double>>& slope, double half_step, bool midpoints, double ramp,
                   bool unit_factors);

  /// Extra state: the time t [s] (the memory inputs need it at every stage).
  [[nodiscard]] std::size_t states() const { return 1; }
  /// Extra memory inputs: δ_kl (3n).
  [[nodiscard]] std::size_t inputs() const { return 3 * n_; }
  /// Extra memory outputs: −K̇_k*δ_k (3n) then (K_k − K_k(T))*δ_k (3n).
  [[nodiscard]] std::size_t outputs() const { return 6 * n_; }
  /// The per-station kernels (trapezoidal half tap at lag 0, as the model's other kernels), indices offset.
  [[nodiscard]] std::vector<kernels::ConvolutionKernel> kernels(const std::vector<StationKernels>& station,
                                                                std::size_t input_offset,
                                                                std::size_t output_offset) const;

  /// `state`: the model state; `extra`: its part from states() on.
  void memory_input(std::span<const double> state, std::span<const double> extra, std::span<double> input) const;
  /// Rates of the extra states.
  void rates(std::span<const double> state, std::span<const double> extra, std::span<double> out) const;
  /// Adds the correction's generalised force (without the ΔM η̈ part) to `force` (earth axes, about the
  /// origin, as the other station sums) and keeps ΔM; `memory`: the extra memory outputs.
  void add_force(std::span<const double> state, std::span<const double> extra, std::span<const double> memory,
                 Eigen::Matrix<double, 6, 1>& force) const;
  /// acc solved with `mass` → the solution with mass + ΔM: acc − (mass + ΔM)⁻¹ ΔM acc (exact; unchanged when
  /// ΔM = 0).
  void correct_acceleration(const Eigen::Matrix<double, 6, 6>& mass, Eigen::Matrix<double, 6, 1>& acc) const;
  /// Adds the correction's densities (with the −μ (f − 1) J η̈ part of `acc`) to the station densities.
  void add_densities(std::span<const double> state, std::span<const double> extra, std::span<const double> memory,
                     const Eigen::Matrix<double, 6, 1>& acc, std::vector<Density<double>>& d) const;

  /// The factors f_kl of the last stage evaluated (tests, diagnostics).
  [[nodiscard]] const std::vector<std::array<double, 3>>& factors() const { return f_; }

 private:
  void stage(std::span<const double> state, std::span<const double> extra) const;
  const ModalSections& s_;
  const std::vector<StationShapeNorms>& norms_;
  double speed_;
  const std::vector<std::vector<double>>& beta_;
  const std::vector<std::vector<double>>& zeta_;
  const std::vector<std::vector<double>>& slope_;
  double half_step_;
  bool midpoints_;
  double ramp_;
  bool unit_;
  std::size_t n_;
  // The last stage: its key (t, η, η̇) and per station f, ḟ, β, δ, δ̇ without the η̈ part.
  mutable std::array<double, 13> key_{};
  mutable bool have_ = false;
  mutable std::vector<std::array<double, 3>> f_, fdot_, beta_now_, delta_, delta_dot_;
  mutable Eigen::Matrix<double, 6, 6> added_ = Eigen::Matrix<double, 6, 6>::Zero();
  mutable bool any_added_ = false;
  mutable std::vector<Density<double>> d_;
};

}  // namespace seaway::engine::modal_detail
