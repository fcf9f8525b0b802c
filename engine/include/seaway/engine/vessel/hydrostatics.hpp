#pragma once
/// \file
/// Hydrostatics from the stations (DESIGN §5): volume, centres, waterplane, metacentric radii and heights,
/// form coefficients, sectional area and breadth, and the GZ curve at large heel. Integrals over x by the
/// trapezoidal rule over the stations; section properties exact for the polygonal contours.

#include <Eigen/Core>
#include <vector>

#include "seaway/engine/geometry/polygon_clip.hpp"
#include "seaway/engine/vessel/hull.hpp"

namespace seaway::engine {

/// The closed full section (both sides, closed by the deck) of a half contour, counter-clockwise, (y, z) [m].
[[nodiscard]] std::vector<Eigen::Vector2d> section_polygon(const SectionContour& contour);

/// Upright hydrostatics at the hull's calm waterline z = 0, with the centre of gravity at height `kg` above
/// the lowest keel point.
struct Hydrostatics {
  double volume = 0.0;                    ///< displaced volume ∇ [m³]
  double lcb = 0.0;                       ///< x of the centre of buoyancy, positive forward of midship [m]
  double kb = 0.0;                        ///< centre of buoyancy above the keel [m]
  double vcb = 0.0;                       ///< z of the centre of buoyancy (negative: below the waterline) [m]
  double awp = 0.0;                       ///< waterplane area [m²]
  double lcf = 0.0;                       ///< x of the centre of flotation [m]
  double bmt = 0.0;                       ///< transverse metacentric radius I_T/∇ [m]
  double bml = 0.0;                       ///< longitudinal metacentric radius I_L/∇ (about the LCF) [m]
  double kg = 0.0;                        ///< centre of gravity above the keel [m]
  double gmt = 0.0;                       ///< KB + BM_T − KG [m]
  double gml = 0.0;                       ///< KB + BM_L − KG [m]
  double length = 0.0;                    ///< L between perpendiculars [m]
  double breadth = 0.0;                   ///< largest waterline breadth B [m]
  double draft = 0.0;                     ///< largest draft T below the waterline [m]
  double cb = 0.0;                        ///< ∇/(L B T) [-]
  double cm = 0.0;                        ///< A_midship/(B T) [-]
  double cwp = 0.0;                       ///< A_wp/(L B) [-]
  std::vector<double> x;                  ///< station positions [m]
  std::vector<double> sectional_area;     ///< immersed area per station [m²]
  std::vector<double> waterline_breadth;  ///< full waterline breadth per station [m]
  std::vector<double> section_vcb;        ///< z of each station's immersed centroid [m]
};

/// Hydrostatics of `hull` at its waterline z = 0 with KG `kg` [m] above the keel.
[[nodiscard]] Hydrostatics compute_hydrostatics(const Hull& hull, double kg);

/// One point of the GZ curve.
struct GzPoint {
  double heel = 0.0;   ///< heel angle, positive starboard down [rad]
  double gz = 0.0;     ///< righting arm, positive restoring [m]
  double level = 0.0;  ///< waterline height in the heeled frame that keeps the displacement [m]
};

/// GZ at each heel angle [rad] at constant displacement and fixed trim, from the heeled immersed areas of the
/// full sections (hull closed by its deck). `kg` [m] above the keel. Throws NumericalError if the
/// displacement cannot be kept (the hull is submerged).
[[nodiscard]] std::vector<GzPoint> gz_curve(const Hull& hull, double kg, const std::vector<double>& heel);

/// One point of the GZ curve with free trim.
struct GzTrimPoint {
  double heel = 0.0;   ///< heel angle, positive starboard down [rad]
  double gz = 0.0;     ///< righting arm, positive restoring [m]
  double trim = 0.0;   ///< equilibrium trim angle θ, positive bow down [rad]
  double level = 0.0;  ///< height of the waterplane above the body origin, along earth vertical [m]
};

/// GZ at each heel angle [rad] at constant displacement (the upright volume at z = 0) with free trim: the trim
/// is found so that the centre of buoyancy lies on the vertical through G (LCB under LCG), G at x = `lcg` [m],
/// `kg` [m] above the keel, on the centre plane. The hull is rotated roll first, then pitch (rigid_body.hpp), and
/// each full section is clipped by the heeled, trimmed waterplane. Nested bracketed root searches (TOMS 748):
/// trim outside, waterplane height inside. Throws NumericalError if no equilibrium is bracketed within ±30° trim.
[[nodiscard]] std::vector<GzTrimPoint> gz_curve_free_trim(const Hull& hull, double kg, double lcg,
                                                          const std::vector<double>& heel);

}  // namespace seaway::engine
