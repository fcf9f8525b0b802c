#pragma once
/// \file
/// The free decay the modal model's frequency-domain twin predicts (docs/time_domain.md "Modal simulator: free
/// decays"): the hull held at rest at an offset x0 for all t < 0 and released at t = 0 in calm water, U = 0.
///
/// With S(ω) = −ω²(M + A(ω)) + iω(B(ω) + B_v + B_r) + C + K_r the twin's 6×6 system (`ModalSections::response`)
/// and H = S⁻¹, releasing the hull is a step −F0 of the holding force F0 = S(0) x0 = (C + K_r) x0. For a causal
/// real response h(t) ↔ H(ω), h(t) = −(2/π)∫₀^∞ Im H(ω) sin ωt dω (t > 0), and x(t) = x0 − ∫₀ᵗ h(τ) dτ F0 gives
///
///   x(t) = −(2/π) ∫₀^∞ Im[H(ω)] F0 / ω · cos ωt dω,   x(0) = H(0) F0 = x0,
///
/// the exact linear solution with the frequency-dependent A(ω), B(ω) (no pole or Taylor continuation). The
/// integrand is smooth and finite at ω → 0 (it tends to C⁻¹B(0) x0); it is integrated by Filon's rule for a
/// piecewise-linear integrand (exact for cos ωt times a linear function on each panel).

#include <Eigen/Core>

#include <complex>
#include <vector>

#include "seaway/engine/modal/modal_model.hpp"

namespace seaway::engine {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6cd = Eigen::Matrix<std::complex<double>, 6, 6>;

/// The twin's 6×6 system S(ω) at U = 0 and ω > 0 [rad/s] (units of the rows: N, N·m per m or rad of the
/// columns): −ω²(M + A) + iω(B + B_v + B_r) + C + K_r, with M including the constant surge added mass, A and B
/// from `ModalSections::response` (exact close-fit solves), B_v the linear viscous roll damping and K_r, B_r
/// the soft restraints. `response(ω).rao` = S⁻¹ F_exc (tested).
[[nodiscard]] Matrix6cd modal_system(const ModalSections& sections, double omega);

/// Settings of `TwinFreeDecay`.
struct FreeDecayOptions {
  double d_omega = 0.002;          ///< Filon panel width [rad/s]; resolves resonances down to ζ ω_n ≈ 10 dω
  double coefficient_step = 0.04;  ///< spacing of the exact close-fit solves [rad/s]; A, B cubic B-splines between
  double omega_max = 0;            ///< top of the integral [rad/s]; 0: the top of the sections' a', b' grid
};

/// The twin's transfer matrix H(ω) = S(ω)⁻¹ tabulated once on the Filon nodes ω_j = j dω (A and B solved exactly
/// every `coefficient_step`, ω²A and ωB interpolated by cubic B-splines through them and (0, 0), Boost.Math), then the
/// free decay from any offset.
class TwinFreeDecay {
 public:
  /// Throws InputError for d_omega ≤ 0, coefficient_step ≤ 0 or omega_max < 0.
  explicit TwinFreeDecay(const ModalSections& sections, const FreeDecayOptions& options = {});
  /// The free decay from x0 (η1..η6 [m, rad]) at rest, sampled at t_j = j dt [s], j = 0..samples−1: one vector
  /// of the six motions per sample. Throws InputError for dt ≤ 0 or samples = 0.
  [[nodiscard]] std::vector<Vector6d> decay(const Vector6d& x0, double dt, std::size_t samples) const;
  /// H(ω_j) at the nodes j = 1..N (index j − 1) [m/N, rad/(N·m), …].
  [[nodiscard]] const std::vector<Matrix6cd>& transfer() const { return h_; }
  /// The node spacing dω [rad/s] (the last node is the top of the integral).
  [[nodiscard]] double step() const { return step_; }

 private:
  Matrix6d holding_;  // C + K_r: F0 = S(0) x0
  double step_ = 0;
  std::vector<Matrix6cd> h_;
};

}  // namespace seaway::engine
