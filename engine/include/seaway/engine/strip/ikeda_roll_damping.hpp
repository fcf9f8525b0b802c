#pragma once
/// \file
/// Ikeda's component method for the viscous roll damping of a ship (Ikeda, Himeno & Tanaka 1978, "A prediction
/// method for ship roll damping", Univ. Osaka Prefecture, Dept. of Naval Architecture, report 00405; Himeno 1981,
/// "Prediction of ship roll damping — state of the art", Univ. Michigan NA&ME report 239; the same steps in ITTC
/// Recommended Procedure 7.5-02-07-04.5 (2011), "Numerical estimation of roll damping", §2.2):
///
///   B44 = B_W + B_F + B_E + B_L + B_BKN + B_BKH.
///
/// The wave part B_W is the radiation damping the strip theory computes; it is not part of this module (adding it
/// here would count it twice). Every other component is given as an equivalent linear damping moment coefficient
/// [N·m·s/rad] at roll frequency ω and amplitude φa, and split as
///
///   B_eq(ω, φa) = B1(ω) + (8/(3π)) ω φa B2(ω),
///
/// so that the time-domain moment B1 φ̇ + B2 |φ̇| φ̇ dissipates the same energy per cycle at that amplitude.
/// The formulas, their sources and what each needs are in docs/strip_theory.md "Viscous roll damping".
///
/// Conventions: OG is the distance of the centre of gravity (the roll axis) below the calm waterline, positive
/// downward as in Ikeda's papers (OG = −z_G in the frame of DESIGN §3). Per-station quantities use the local
/// draft d, waterline breadth B and area coefficient σ = A/(B d).

#include <vector>

#include "seaway/engine/vessel/vessel.hpp"

namespace seaway::engine {

/// One component's equivalent linear damping, split into its linear and quadratic parts.
struct RollDampingPart {
  double linear = 0.0;     ///< B1, the part independent of the amplitude [N·m·s/rad]
  double quadratic = 0.0;  ///< B2 of the moment B2 |φ̇| φ̇ [N·m·s²/rad²]
  /// B1 + (8/(3π)) ω φa B2 [N·m·s/rad] at ω [rad/s] and φa [rad].
  [[nodiscard]] double equivalent(double omega, double amplitude) const;
};

/// Ikeda's viscous components at one (ω, φa, U).
struct IkedaComponents {
  RollDampingPart friction;             ///< B_F: Kato's skin friction, Tamiya's speed factor
  RollDampingPart eddy;                 ///< B_E: Ikeda's sectional eddy making, reduced with speed
  RollDampingPart lift;                 ///< B_L: Ikeda's hull lift at forward speed (linear)
  RollDampingPart bilge_keel_normal;    ///< B_BKN: the normal force on the bilge keels
  RollDampingPart bilge_keel_pressure;  ///< B_BKH: the hull pressure the bilge keels create
  /// The sum of the five parts.
  [[nodiscard]] RollDampingPart total() const;
};

/// Ikeda's sectional eddy-making coefficient C_R of a section with half-breadth-to-draft ratio H0 = B/(2d),
/// area coefficient σ, roll axis OG/d below the waterline and bilge radius R/d (Ikeda, Himeno & Tanaka 1978;
/// Himeno 1981 eqs. for C_R, C_P, γ), with the Lewis form of the part of the section below the roll axis
/// (H0' = H0/(1 − OG/d), σ' = (σ − OG/d)/(1 − OG/d), σ' clamped into the conventional Lewis range).
/// Negative values are returned as 0 (an eddy cannot feed energy into the roll).
[[nodiscard]] double eddy_coefficient(double h0, double sigma, double og_over_d, double bilge_radius_over_d);

/// The girth integrals of Ikeda's hull-pressure model of a bilge keel on a section of half-breadth ratio H0,
/// bilge radius R/d = m1, roll axis OG/d = m2, negative-pressure length S0/d (Ikeda, Komatsu, Himeno & Tanaka
/// 1976; Himeno 1981): I = −A C_p⁻ + B C_p⁺ of the pressure moment ∫ C_p l dG / d².
struct HullPressureIntegrals {
  double a = 0.0;  ///< A = (m3 + m4) m8 − m7² [-]
  double b = 0.0;  ///< B = m4³/(3(H0 − 0.215 m1)) + (1 − m1)²(2 m3 − m2)/(6(1 − 0.215 m1)) + m1(m3 m5 + m4 m6) [-]
};
[[nodiscard]] HullPressureIntegrals hull_pressure_integrals(double h0, double m1, double m2, double s0_over_d);

/// The per-station geometry the method uses (immersed stations only).
struct IkedaStation {
  double x = 0.0;             ///< station position [m]
  double breadth = 0.0;       ///< waterline breadth B [m]
  double draft = 0.0;         ///< local draft d [m]
  double sigma = 0.0;         ///< area coefficient A/(B d) [-]
  double girth = 0.0;         ///< wetted girth, both sides [m]
  double bilge_radius = 0.0;  ///< R [m]: the input, or 2d √(H0 (1 − σ)/(4 − π)) (area-equivalent), ≤ min(d, B/2)
  double keel_distance = 0.0;  ///< r_b: distance from G to the bilge keel root [m]
};

/// Ikeda's method for one vessel (its stations, loading and mass model, the [roll_damping] inputs).
class IkedaRollDamping {
 public:
  /// Geometry from the vessel's immersed stations; the bilge keel extent is clipped to the hull.
  explicit IkedaRollDamping(const Vessel& vessel);

  /// The components at roll frequency ω [rad/s] (> 0), amplitude φa [rad] (≥ 0) and speed U [m/s].
  [[nodiscard]] IkedaComponents components(double omega, double amplitude, double speed) const;

  [[nodiscard]] const std::vector<IkedaStation>& stations() const { return stations_; }
  /// Wetted surface S = ∫ girth dx [m²].
  [[nodiscard]] double wetted_surface() const { return wetted_surface_; }
  /// Kato's mean friction radius r_f = ((0.887 + 0.145 C_B) S/L − 2 OG)/π [m].
  [[nodiscard]] double friction_radius() const { return friction_radius_; }
  /// OG: the roll axis below the waterline [m] (−z_G).
  [[nodiscard]] double og() const { return og_; }
  [[nodiscard]] const IkedaParameters& parameters() const { return parameters_; }

 private:
  IkedaParameters parameters_;
  std::vector<IkedaStation> stations_;
  double rho_ = 1025.0, og_ = 0.0;
  double length_ = 0.0, breadth_ = 0.0, draft_ = 0.0, cm_ = 0.0;
  double wetted_surface_ = 0.0, friction_radius_ = 0.0;
};

}  // namespace seaway::engine
