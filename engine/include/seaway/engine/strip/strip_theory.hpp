#pragma once
/// \file
/// Salvesen-Tuck-Faltinsen strip theory (Salvesen, Tuck & Faltinsen 1970, "Ship motions and sea loads",
/// Trans. SNAME 78, Tables 1-2, without transom terms) in the frame of DESIGN §3: added mass A(ω_e, U),
/// damping B(ω_e, U), Froude-Krylov plus diffraction excitation in oblique waves, hydrostatic restoring,
/// the mass matrix about the origin, and the RAOs of the coupled equations
/// [−ω_e²(M + A) + iω_e B + C] X = F per unit wave amplitude, phases relative to the wave at the origin.
///
/// Surge has no strip-theory radiation: its added mass is a fixed fraction of the mass and its damping
/// zero, its excitation Froude-Krylov only — an approximation, documented as such. The pitch excitation
/// keeps the z n1 part of n5 = z n1 − x n3 in the Froude-Krylov moment (the surge pressure gradient acting
/// at the depth of the immersed volume), which the long-wave limit pitch/(k ζa) → 1 needs.

#include <Eigen/Core>
#include <array>
#include <complex>
#include <memory>
#include <vector>

#include "seaway/engine/hydro2d/frank_close_fit.hpp"
#include "seaway/engine/strip/ikeda_roll_damping.hpp"
#include "seaway/engine/vessel/vessel.hpp"

namespace seaway::engine {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6cd = Eigen::Matrix<std::complex<double>, 6, 1>;

/// Options of the strip model.
struct StripOptions {
  int panels_per_side = 12;                 ///< close-fit panels per half section
  double surge_added_mass_fraction = 0.05;  ///< A11 / mass [-] (approximate)
  /// Add the STF transom terms (Salvesen, Tuck & Faltinsen 1970, the end terms with the aft section's a^A, b^A at
  /// x_A, the aftmost station) to A and B at forward speed. Zero for a pointed stern (dry aft station).
  bool transom_terms = false;
  /// Wave amplitude ζa [m] at which the amplitude-dependent viscous roll damping is linearised (the roll
  /// amplitude is ζa |X4|); the RAOs stay per unit amplitude. 1 m unless set.
  double wave_amplitude = 1.0;
};

/// Added mass and damping of the whole ship, modes 1..6 as indices 0..5 (SI: kg, kg·m, kg·m²; per s).
struct StripCoefficients {
  double omega_e = 0.0;  ///< encounter frequency [rad/s]
  double speed = 0.0;    ///< forward speed U [m/s]
  Matrix6d added_mass = Matrix6d::Zero();
  Matrix6d damping = Matrix6d::Zero();
};

/// The linear response to a regular wave of unit amplitude.
struct StripResponse {
  double omega = 0.0;    ///< wave frequency [rad/s]
  double omega_e = 0.0;  ///< encounter frequency [rad/s]
  double beta = 0.0;     ///< heading [rad], 0 following, π head seas
  double speed = 0.0;    ///< [m/s]
  StripCoefficients coefficients;
  Vector6cd excitation = Vector6cd::Zero();  ///< F per unit amplitude [N/m, N·m/m]
  Vector6cd rao = Vector6cd::Zero();         ///< X per unit amplitude [m/m, rad/m]
};

/// Per-station wave excitation per unit length and unit amplitude, with the phase e^{−ikx cos β}.
struct StationExcitation {
  std::vector<std::array<std::complex<double>, 3>> froude_krylov;  ///< sway, heave, roll [N/m, N·m/m per m]
  std::vector<std::array<std::complex<double>, 3>> diffraction;    ///< iω_e G_j(x), G_j = ρ∫φ_D n_j dl
  std::vector<std::complex<double>> surge;                         ///< surge FK [N/m per m]
  std::vector<std::complex<double>> surge_moment;  ///< its z-moment ∫∫ z (−∂p0/∂x) dA [N per m]
  /// The z-moment of the wave pressure over the section area, ∫∫ z p0 dA [N·m per m]: what the pressure
  /// would do on a cut face at the station (docs/strip_theory.md "Sectional loads").
  std::vector<std::complex<double>> cut_face_moment;
};

/// Integrals of e^{kz} cos(k y sin β) over the wetted section area (both halves), by the trapezoidal rule on
/// the half contour: `area` = ∫∫ e^{kz} cos(ky sin β) dA [m²], `moment` = ∫∫ z e^{kz} cos(ky sin β) dA [m³]
/// (k = 0: the area and its first moment about the waterline, A z_B).
struct SectionWaveIntegrals {
  std::complex<double> area;
  std::complex<double> moment;
};
[[nodiscard]] SectionWaveIntegrals section_wave_integrals(const SectionContour& wetted, double k, double sin_beta);

/// ∫∫ z e^{kz} cos(k y sin β) dA over the wetted section area (both halves), by 4-point Gauss–Legendre on each
/// straight piece of the half contour (y linear in z there): exact to round-off for the static moment (k = 0)
/// and for wall-sided pieces to O((k Δz)⁸) [m³]. The cut-face pressure moment of the sectional loads.
[[nodiscard]] double section_pressure_moment(const SectionContour& wetted, double k, double sin_beta);

/// The strip model of one vessel: a close-fit solver per immersed station.
class StripModel {
 public:
  /// Throws InputError for a vessel with fewer than two immersed stations.
  StripModel(const Vessel& vessel, const StripOptions& options);

  /// 2D solutions of every immersed station at ω_e [rad/s] (for ω_e < 0: at |ω_e|, potentials and beam-sea
  /// forces conjugated), in the order of solvers().
  [[nodiscard]] std::vector<SectionSolution> sections(double omega_e) const;
  /// A and B at ω_e from precomputed sections (STF Table 1).
  [[nodiscard]] StripCoefficients coefficients(const std::vector<SectionSolution>& sections, double omega_e,
                                               double speed) const;
  /// A and B at ω_e [rad/s], speed U [m/s].
  [[nodiscard]] StripCoefficients coefficients(double omega_e, double speed) const;
  /// Exciting forces per unit wave amplitude (STF Table 2, FK + diffraction), from the sections at ω_e.
  [[nodiscard]] Vector6cd excitation(const std::vector<SectionSolution>& sections, double omega, double beta,
                                     double speed) const;
  /// The per-station excitation terms (the integrands of excitation()).
  [[nodiscard]] StationExcitation station_excitation(const std::vector<SectionSolution>& sections, double omega,
                                                     double beta, double speed) const;
  /// The response to a unit-amplitude wave of frequency ω [rad/s] from heading β [rad] at speed U [m/s].
  /// For ω_e < 0 (waves overtaking the ship) the Hermitian continuation is used (sections at |ω_e|,
  /// potentials conjugated), so x(t) = Re{X e^{iω_e t}} stays the convention; at ω_e = 0 the RAO is NaN.
  /// Viscous roll damping: B44 += viscous_roll_damping(), linearised on the roll amplitude ζa |X4| at the
  /// options' wave amplitude ζa: for fractions by fixed-point iteration to 1e-8, for Ikeda's components by a
  /// TOMS 748 root of |X4(φa)| ζa = φa.
  [[nodiscard]] StripResponse response(double omega, double beta, double speed) const;

  /// Mass matrix about the origin of DESIGN §3 [kg, kg·m, kg·m²].
  [[nodiscard]] const Matrix6d& mass_matrix() const { return mass_; }
  /// Hydrostatic restoring matrix about the origin [N/m, N, N·m].
  [[nodiscard]] const Matrix6d& restoring() const { return restoring_; }
  /// Station positions (all stations; dry ones contribute zero) [m].
  [[nodiscard]] const std::vector<double>& x() const { return x_; }
  /// Index into solvers() per station, −1 for a dry station.
  [[nodiscard]] const std::vector<int>& solver_of_station() const { return solver_of_station_; }
  /// Wetted contour per station (empty: dry).
  [[nodiscard]] const std::vector<SectionContour>& wetted() const { return wetted_; }
  /// Viscous roll damping added to B44 at ω_e for the roll RAO amplitude `roll_amplitude` [rad/m] (roll amplitude
  /// φa = ζa · roll_amplitude at the options' wave amplitude ζa) [N·m·s]: 2 ζ1 √((M44 + A44) C44) +
  /// (8/3π) |ω_e| φa ζ2 (M44 + A44) from the fractions, plus with model = "ikeda" Ikeda's components at
  /// (|ω_e|, φa, U) (ikeda_roll_damping.hpp; the wave part is the radiation damping already in B).
  [[nodiscard]] double viscous_roll_damping(const StripCoefficients& c, double roll_amplitude) const;
  /// Ikeda's method for this vessel (model = "ikeda"), or null.
  [[nodiscard]] const IkedaRollDamping* ikeda() const { return ikeda_.get(); }
  /// Water density [kg/m³] and gravity [m/s²].
  [[nodiscard]] double rho() const { return rho_; }
  [[nodiscard]] double g() const { return g_; }
  /// The close-fit solvers, one per immersed station.
  [[nodiscard]] const std::vector<FrankCloseFit>& solvers() const { return solvers_; }

 private:
  void add_transom_terms(StripCoefficients& out, const std::vector<SectionSolution>& sections) const;
  std::vector<double> x_;
  std::vector<FrankCloseFit> solvers_;
  Matrix6d mass_ = Matrix6d::Zero();
  Matrix6d restoring_ = Matrix6d::Zero();
  double rho_ = 1025.0, g_ = 9.80665;
  double roll_linear_ = 0.0, roll_quadratic_ = 0.0;
  std::shared_ptr<const IkedaRollDamping> ikeda_;  // model = "ikeda"
  double wave_amplitude_ = 1.0;
  std::vector<int> solver_of_station_;  // index into solvers_, −1 for a dry station
  std::vector<SectionContour> wetted_;  // wetted contour per station (empty: dry)
  double surge_added_mass_ = 0.0;
  bool transom_terms_ = false;
};

}  // namespace seaway::engine
