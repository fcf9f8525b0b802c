#pragma once
/// \file
/// Curved geometry of the close-fit body panels: each straight panel of panelize() stands for a circular arc
/// through its two end points, with the curvature of the contour there (the circle through three consecutive panel
/// nodes, averaged over the panel's two ends; zero at a corner). The flat panels' normal-velocity influence has an
/// O(h) consistency error on a curved contour (the neighbouring chords bend away from the collocation point more
/// abruptly than the contour does: on a circle the row sum of the influence matrix misses 2π by about 0.65 of the
/// turning angle per panel), which made the sectional coefficients converge only at first order; integrating
/// the Rankine part ln r ± ln r' of the normal derivative over the arcs removes it (second order, see
/// docs/strip_theory.md "Panel geometry").

#include <Eigen/Core>
#include <vector>

#include "seaway/engine/geometry/section_contour.hpp"

namespace seaway::engine {

/// A circular arc through a panel's end points.
struct PanelArc {
  Eigen::Vector2d start;   ///< (y, z) [m], the panel's start
  Eigen::Vector2d end;     ///< (y, z) [m], the panel's end
  Eigen::Vector2d normal;  ///< unit normal of the chord (into the fluid)
  double curvature = 0.0;  ///< signed curvature [1/m]; > 0 bulges along `normal` (a convex body)
};

/// Turning angle above which a panel node is a corner (a chine, the keel of a V, the waterline of a flared
/// section against its image): the arcs next to it take no curvature from it [rad].
inline constexpr double kCornerTurn = 0.5;

/// The arcs of the body panels (starboard waterline → keel → port waterline, as panelize() lays them out).
/// At the waterline ends the contour continues as its mirror image in z = 0 (the image of the Green function).
[[nodiscard]] std::vector<PanelArc> panel_arcs(const std::vector<Panel>& body);

/// The point of `arc` at parameter s ∈ [0, 1] (s = ½ the arc's middle) [m].
[[nodiscard]] Eigen::Vector2d arc_point(const PanelArc& arc, double s);

/// Length of `arc` [m].
[[nodiscard]] double arc_length(const PanelArc& arc);

/// n·∇_P ∫_arc ln|P − Q| ds_Q (`image` false) or n·∇_P ∫_arc ln|P − Q̄| ds_Q (Q̄ the image of Q in z = 0) at the
/// field point P = `field` with unit normal `n` [-]. With `self`, P is the arc's own middle approached from the
/// normal side: π + κ ℓ/2 (the kernel is κ/2 for P and Q on one circle). Otherwise the chord's closed form plus
/// the arc-minus-chord difference by composite Gauss–Legendre, refined near P.
[[nodiscard]] double arc_normal_derivative(const PanelArc& arc, const Eigen::Vector2d& field, const Eigen::Vector2d& n,
                                           bool image, bool self);

}  // namespace seaway::engine
