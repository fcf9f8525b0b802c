#pragma once
/// \file
/// Rigid-body rotation kinematics valid at large angles (DESIGN §3, §8 "Rigid-body dynamics";
/// docs/time_domain.md "Kinematics").
///
/// Conventions. Euler angles η4 = φ (roll), η5 = θ (pitch), η6 = ψ (yaw) [rad], right-handed about the
/// x (forward), y (port) and z (up) axes of DESIGN §3: positive roll is starboard down, positive pitch is
/// bow down, positive yaw turns the bow to port. The body-to-earth rotation applies roll first, then
/// pitch, then yaw (z-y'-x'' order): R = Rz(ψ) Ry(θ) Rx(φ), so v_earth = R v_body. Body angular velocity
/// ω_b = (p, q, r) relates to the Euler rates by ω_b = T(φ, θ) (φ̇, θ̇, ψ̇) (Fossen 2011, eq. 2.26-2.29);
/// the inverse is singular only at θ = ±90°.
///
/// Dynamics (docs/time_domain.md "Large-angle rigid-body dynamics"). Generalised coordinates
/// q = (x, y, z, φ, θ, ψ): the earth position of the body origin and the Euler angles. The centre of mass G
/// sits at g (body axes) from the origin. With ω_e = W q̇_a the earth angular velocity, W = R T, and
/// r = R g, the kinetic energy ½ m |ṗ + ω_e × r|² + ½ ω_bᵀ I_G ω_b = ½ q̇ᵀ M(q) q̇ gives by Lagrange's
/// equations (Goldstein, Classical Mechanics, §1.4; Fossen 2011 §3.3 for the Euler-angle form)
///
///   M(q) q̈ + c(q, q̇) = Q,   M = [[m I, −m [r×] W], [m Wᵀ[r×], Tᵀ I_O T]],   I_O = I_G + m(|g|² I − g gᵀ),
///   c = [m(ω̇₀ × r + ω_e × (ω_e × r)); Wᵀ(I_Oe ω̇₀ + ω_e × I_Oe ω_e)],  ω̇₀ = R Ṫ q̇_a,  I_Oe = R I_O Rᵀ,
///
/// c = Ṁ q̇ − ½ ∂(q̇ᵀ M q̇)/∂q (the Coriolis, centripetal and gyroscopic terms). Q is the generalised force:
/// an earth-axes force F on the origin gives Q_p = F, an earth-axes moment M about the origin gives
/// Q_a = Wᵀ M (virtual work M·δθ_e with δθ_e = W δq_a). At q = 0, M(0) is the constant small-angle mass
/// matrix about the origin of strip theory (mass_matrix_of in strip_theory.cpp).

#include <Eigen/Core>

namespace seaway::engine {

/// Euler angles [rad] in the order roll, pitch, yaw.
using EulerAngles = Eigen::Vector3d;

/// R = Rz(ψ) Ry(θ) Rx(φ): body axes to earth axes.
[[nodiscard]] Eigen::Matrix3d rotation_matrix(const EulerAngles& angles);

/// T(φ, θ) with ω_body = T · (φ̇, θ̇, ψ̇) [rad/s].
[[nodiscard]] Eigen::Matrix3d euler_rate_to_body_rate(const EulerAngles& angles);

/// (φ̇, θ̇, ψ̇) = T⁻¹ ω_body [rad/s]; throws NumericalError when |cos θ| < 1e-9 (gimbal lock).
[[nodiscard]] Eigen::Vector3d euler_rates(const EulerAngles& angles, const Eigen::Vector3d& body_rate);

/// Euler's equations of a rigid body about its centre of mass in body axes:
/// I ω̇ + ω × (I ω) = m_body, returns ω̇ [rad/s²] for inertia I [kg·m²] and moment m_body [N·m].
[[nodiscard]] Eigen::Vector3d angular_acceleration(const Eigen::Matrix3d& inertia, const Eigen::Vector3d& body_rate,
                                                   const Eigen::Vector3d& moment);

/// 6-vectors and 6×6 matrices of the generalised coordinates (surge, sway, heave, roll, pitch, yaw).
using RigidVector6 = Eigen::Matrix<double, 6, 1>;
using RigidMatrix6 = Eigen::Matrix<double, 6, 6>;

/// A rigid body's mass properties.
struct RigidBodyInertia {
  double mass = 0.0;                                      ///< m [kg]
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();       ///< G from the body origin, body axes [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();  ///< I_G about G, body axes [kg·m²]
};

/// W = R T: the earth angular velocity ω_e = W (φ̇, θ̇, ψ̇) [rad/s].
[[nodiscard]] Eigen::Matrix3d euler_rate_to_earth_rate(const EulerAngles& angles);

/// The generalised force Q_a = Wᵀ M of a moment M about the body origin in earth axes [N·m].
[[nodiscard]] Eigen::Vector3d generalised_moment(const EulerAngles& angles, const Eigen::Vector3d& earth_moment);

/// The rigid-body terms of Lagrange's equations at (q, q̇); only the angles of q enter.
struct RigidBodyTerms {
  RigidMatrix6 mass = RigidMatrix6::Zero();                ///< M(q) [kg, kg·m, kg·m²], exactly symmetric
  RigidVector6 coriolis = RigidVector6::Zero();            ///< c(q, q̇) [N, N·m]
  double kinetic_energy = 0.0;                             ///< ½ q̇ᵀ M q̇ [J] (RigidBody::terms: only on request)
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< R (equal to rotation_matrix())
  Eigen::Matrix3d earth_rate = Eigen::Matrix3d::Identity();  ///< W = R T (equal to euler_rate_to_earth_rate())
  Eigen::Vector3d body_rate = Eigen::Vector3d::Zero();       ///< ω_b = T (φ̇, θ̇, ψ̇) [rad/s]
};

/// M(q), c(q, q̇) and the kinetic energy for the angles (roll, pitch, yaw) [rad] and the rates
/// q̇ = (ẋ, ẏ, ż, φ̇, θ̇, ψ̇) [m/s, rad/s].
[[nodiscard]] RigidBodyTerms rigid_body_terms(const RigidBodyInertia& body, const EulerAngles& angles,
                                              const RigidVector6& rates);

/// A body prepared for repeated evaluation of its terms (the per-stage model evaluation of the modal
/// simulator): the inertia about the origin I_O is formed once. The Coriolis terms are evaluated in body
/// axes, c = [m R(a_b × g + ω_b × (ω_b × g)); Tᵀ(I_O a_b + ω_b × I_O ω_b)] with a_b = Ṫ q̇_a (equal to the
/// earth-axes form of the file comment since R is a rotation: R u × R v = R(u × v), ω_e = R ω_b, ω̇₀ = R a_b).
class RigidBody {
 public:
  explicit RigidBody(const RigidBodyInertia& body = {});
  /// The terms at the angles [rad] and rates q̇ [m/s, rad/s] into `out`; the kinetic energy only with
  /// `kinetic_energy` (else left at 0).
  void terms(const EulerAngles& angles, const RigidVector6& rates, RigidBodyTerms& out,
             bool kinetic_energy = true) const;
  [[nodiscard]] const RigidBodyInertia& inertia() const { return body_; }

 private:
  RigidBodyInertia body_;
  Eigen::Matrix3d inertia_origin_ = Eigen::Matrix3d::Identity();  // I_O [kg·m²]
};

/// M(q) alone.
[[nodiscard]] RigidMatrix6 rigid_body_mass_matrix(const RigidBodyInertia& body, const EulerAngles& angles);

}  // namespace seaway::engine
