#pragma once
/// \file
/// Hydrostatic force on the stations' instantaneous wetted sections (issue 5 "Froude–Krylov and
/// hydrostatics", DESIGN §8; docs/time_domain.md "Station hydrostatics"): each station's full section is
/// placed by heave, roll and pitch (R of rigid_body.hpp, any roll), clipped at the local undisturbed
/// incident-wave surface across the station, and its buoyancy ρ g A dx acts at the clipped centroid.
///
/// The surface across a station is the level ζ(x_k) taken at the station's earth position, so the clip
/// line is straight in the station plane (exact in calm water and for waves long against the breadth).
/// Strips are integrated over x by the trapezoidal rule.

#include <Eigen/Core>

#include <functional>
#include <vector>

#include "seaway/engine/geometry/polygon_clip.hpp"
#include "seaway/engine/geometry/rigid_body.hpp"
#include "seaway/engine/vessel/hull.hpp"

namespace seaway::engine {

/// Buoyancy of the whole hull in earth axes, moments about the body origin (midship, calm waterline).
struct HydrostaticLoad {
  double volume = 0;                                 ///< immersed volume [m³]
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< [N], earth axes
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  ///< about the body origin, earth axes [N·m]
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< centre of buoyancy, earth axes relative to the origin [m]
};

/// The load on one station, per unit length, earth axes.
struct StationLoad {
  double x = 0.0;                                    ///< station position in body axes [m]
  double strip = 0.0;                                ///< trapezoidal integration weight (strip length) [m]
  double area = 0.0;                                 ///< immersed (clipped) section area [m²]
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< force per unit length [N/m]
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  ///< about the displaced body origin, per unit length [N·m/m]
};

/// One regular deep-water component of the incident wave frozen at one instant: elevation
/// ζ = a cos(k (X cos β + Y sin β) + phase) at earth (X, Y) [m] (β of DESIGN §3: the direction of propagation
/// from the ship's course, 180° head seas), dynamic pressure ρ g a e^{kZ} cos(k (X cos β + Y sin β) + phase).
/// For a component of frequency ω at time t, phase = ε − ω t.
struct WaveComponent {
  double amplitude = 0.0;   ///< a [m]
  double wavenumber = 0.0;  ///< k = ω²/g [rad/m]
  double heading = 0.0;     ///< β [rad]
  double phase = 0.0;       ///< [rad]
};

/// The hull's closed sections, prepared once.
class StationHydrostatics {
 public:
  /// Needs at least two stations; ρ [kg/m³], g [m/s²].
  StationHydrostatics(const Hull& hull, double rho, double g);
  /// The load at heave [m] and attitude (roll, pitch, yaw) [rad] under the surface z = ζ(x) [m] (x earth
  /// frame, along the ship's course; an empty function is calm water).
  [[nodiscard]] HydrostaticLoad load(double heave, const EulerAngles& attitude,
                                     const std::function<double(double)>& elevation = {}) const;

  /// The same buoyancy station by station: per unit length ρ g A_k e_Z at each station's clipped centroid, and
  /// its moment about the displaced body origin (0, 0, heave). Σ strip·force equals load().force; Σ strip·moment
  /// equals load().moment (the heave offset of the moment point does not change the moment of a vertical force).
  [[nodiscard]] std::vector<StationLoad> station_loads(double heave, const EulerAngles& attitude,
                                                       const std::function<double(double)>& elevation = {}) const;

  /// Froude–Krylov option (issue 5, "slower, for verification"): the total incident-wave pressure
  /// p = −ρ g Z + Σ ρ g a e^{kZ} cos(k (X cos β + Y sin β) + phase) (deep water, no stretching above Z = 0)
  /// integrated over each station's instantaneous wetted contour, F = −∮ p n dl per unit length, plus the
  /// longitudinal part −∫∫ (∇p·e_x') dA e_x' over the wet region (e_x' the body x axis in earth axes; in 3D it is
  /// carried by the x component of the hull normal, and with it a trimmed hull in calm water gets ρ g A e_Z). The
  /// body sits at earth position `position` = (surge, sway, heave) [m] of its origin and `attitude` [rad]; a
  /// contour point is wet where its Z lies below the incident elevation ζ(X, Y) at that point (crossings linear
  /// along each contour segment); wet pieces by 4-point Gauss–Legendre, the wet region (pieces joined by chords)
  /// by Radon's 7-point triangle rule. Moments about the displaced body origin. `area` is the wet region's. With
  /// no components this is the calm-water buoyancy of station_loads().
  [[nodiscard]] std::vector<StationLoad> froude_krylov_loads(const Eigen::Vector3d& position,
                                                             const EulerAngles& attitude,
                                                             const std::vector<WaveComponent>& wave) const;

  /// Σ strip·force and Σ strip·moment of station loads [N], [N·m]; volume Σ strip·area [m³]; centre left zero.
  [[nodiscard]] static HydrostaticLoad sum(const std::vector<StationLoad>& stations);

  [[nodiscard]] double rho() const { return rho_; }  ///< [kg/m³]
  [[nodiscard]] double g() const { return g_; }      ///< [m/s²]

 private:
  std::vector<double> x_;
  std::vector<double> strip_;
  std::vector<std::vector<Eigen::Vector2d>> sections_;  // closed full sections (y, z), counter-clockwise
  double rho_, g_;
};

/// Area [m²] and centroid (y, z) [m] of the part of a closed polygon where n·p ≤ level: the geometry layer's
/// clipper (geometry/polygon_clip.hpp) under the name the time-domain code uses.
using ClippedSection = AreaProperties;
[[nodiscard]] inline ClippedSection clip_section(const std::vector<Eigen::Vector2d>& polygon,
                                                 const Eigen::Vector2d& normal, double level) {
  return clipped_area(polygon, normal, level);
}

/// A floating body's static equilibrium at a prescribed heel under the station buoyancy and its weight.
struct StaticEquilibrium {
  double heave = 0.0;                                        ///< of the body origin [m]
  double pitch = 0.0;                                        ///< trim angle, positive bow down [rad]
  HydrostaticLoad buoyancy;                                  ///< load() at that position
  Eigen::Vector3d moment_about_g = Eigen::Vector3d::Zero();  ///< buoyancy + gravity about G, earth axes [N·m]
  double gz = 0.0;  ///< righting arm −M_x/(m g) about G, positive restoring at positive heel [m]
};

/// Heave (and, with `free_trim`, pitch) at which the station buoyancy carries the weight m g and, with free trim,
/// has no pitch moment about G, at roll `heel` [rad] under the elevation ζ(x) (empty: calm water). `mass` [kg],
/// `g_body` the centre of gravity (x, y, z) in body axes [m]. Newton iteration from the upright position with a
/// finite-difference Jacobian, to |ΔF| ≤ 1e-10 m g; throws NumericalError if it does not converge.
[[nodiscard]] StaticEquilibrium static_equilibrium(const StationHydrostatics& model, double mass,
                                                   const Eigen::Vector3d& g_body, double heel, bool free_trim,
                                                   const std::function<double(double)>& elevation = {});

}  // namespace seaway::engine
