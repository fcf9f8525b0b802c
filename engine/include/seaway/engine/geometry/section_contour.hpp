#pragma once
/// \file
/// 2D ship sections in the (y, z) plane of DESIGN §3 (y to port, z up, z = 0 the calm waterline): the
/// half contour as given, its validation, the wetted part below a waterline, and the symmetric panel
/// discretisation the close-fit method uses.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "seaway/kernels/error.hpp"

namespace seaway::engine {

/// One point of a half section: half-breadth y ≥ 0 [m] and height z [m] (up, from the calm waterline).
struct ContourPoint {
  double y = 0.0;  ///< half-breadth, port side [m]
  double z = 0.0;  ///< height above the calm waterline [m]
};

/// A half section from keel to deck (port side), points ordered upwards.
struct SectionContour {
  std::vector<ContourPoint> points;  ///< keel first, z non-decreasing [m]
};

/// Checks a half contour: at least two points, finite, y ≥ 0, z non-decreasing from keel to deck and no
/// two non-adjacent segments meeting. `file` names the source in messages ("contour" if empty);
/// `row_lines[i]`, when given, is the line of point i. Throws InputError, e.g.
/// "hull.csv:12: z = -3: contour is not monotonic from keel to deck; allowed: z non-decreasing from keel to deck".
void validate_contour(const SectionContour& contour, const std::string& file, const std::vector<int>& row_lines);

/// The wetted part below z = 0, from the keel (on the centre plane, y = 0) to the waterline point. The
/// first point is moved to y = 0 if the contour starts off the centre plane (a flat bottom). Throws
/// InputError if the section does not reach below the waterline or above it.
[[nodiscard]] SectionContour wetted_contour(const SectionContour& contour);

/// The wetted half contour of a semicircle of radius `radius` [m], `segments` equal chords from the keel
/// (0, −R) to the waterline (R, 0). Throws InputError (key `key`) unless radius > 0.
[[nodiscard]] SectionContour semicircle_contour(double radius, int segments, const std::string& key = "radius");

/// Sectional area below z = 0 [m²] of the full (both sides) section.
[[nodiscard]] double wetted_area(const SectionContour& wetted);

/// One straight panel of the full (mirrored) wetted contour.
struct Panel {
  Eigen::Vector2d start;   ///< (y, z) [m]
  Eigen::Vector2d end;     ///< (y, z) [m]
  Eigen::Vector2d middle;  ///< collocation point (y, z) [m]
  Eigen::Vector2d normal;  ///< unit normal pointing into the fluid
  double length = 0.0;     ///< [m]
};

/// Panels of the full wetted section from the starboard waterline round the keel to the port waterline,
/// about `panels_per_side` on each side, equal in length within each segment of the given contour.
/// The original vertices (chines) are kept; each segment gets a share of panels proportional to its length
/// (at least one).
[[nodiscard]] std::vector<Panel> panelize(const SectionContour& wetted, int panels_per_side);

/// Panels on the interior waterline z = 0 between the two waterline points (the lid), normal pointing
/// up, `count` equal panels; empty if the waterline breadth is zero.
[[nodiscard]] std::vector<Panel> lid_panels(double half_breadth, int count);

}  // namespace seaway::engine
