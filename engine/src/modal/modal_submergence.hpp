#pragma once
// The submergence correction β′ of the modal amplitudes (seed 000 eqs. 38a–39e; issue 5 "Modal amplitudes";
// docs/time_domain.md "Submergence correction").
//
// The modal amplitude β_l of a normal velocity component v_l = β_l Ψ_l is fixed by the normal equation on the
// instantaneous wetted surface S(t), β_l ∫_S Ψ_l² dS = ∫_S v_l Ψ_l dS (38b). The model evaluates it on the
// mean surface S0 (38c), an O(ε²) error; seed 000 compensates it with the corrected amplitudes
//   β′_l = β_l ∫_S Ψ_l² dS / ∫_S0 Ψ_l² dS                                   (39e),
// i.e. β scaled by the ratio of the shape function's squared norm on the instantaneous wetted contour to
// the one on the mean contour. In strip form, per station, Ψ = N2 = n_y (sway), N3 = n_z (heave) and
// N4 = y n_z − z n_y (roll about the waterline centre point), n the normal into the fluid, in station (body)
// coordinates, and the wetted contour is the part of the hull contour below the station's clip line
// n_c·p ≤ level (the same line as the station hydrostatics clip). The deck lid of the closed section
// carries no shape function and is not part of the contour.

#include <Eigen/Core>

#include <array>
#include <vector>

#include "seaway/engine/geometry/section_contour.hpp"

namespace seaway::engine::modal_detail {

/// ∫ N_l² dl over a part of a station contour, l = sway, heave, roll [m, m, m³].
using ShapeNorms = std::array<double, 3>;

/// One station's hull contour, prepared for the norms.
class StationShapeNorms {
 public:
  /// `contour`: the half contour keel → deck (port side, y ≥ 0), mirrored to starboard.
  explicit StationShapeNorms(const SectionContour& contour);
  /// The norms over the part of the hull contour where normal·(y, z) ≤ level (straight crossings); runs of
  /// wholly wet segments from prefix sums, so the cost is one distance per contour point.
  [[nodiscard]] ShapeNorms wetted(const Eigen::Vector2d& normal, double level) const;
  /// The norms on the mean wetted contour (upright, z ≤ 0): wetted((0, 1), 0).
  [[nodiscard]] const ShapeNorms& mean() const { return mean_; }
  /// β′_l / β_l = wetted_l / mean_l (seed 000 eq. 39e); 1 for a mode whose mean norm vanishes (roll of a
  /// circular section: N4 ≡ 0) or for a dry station.
  [[nodiscard]] std::array<double, 3> factors(const Eigen::Vector2d& normal, double level) const;
  /// The norms as wetted(), and their time derivative when the line moves at normal_rate, level_rate [1/s, m/s]:
  /// each crossing point c of a segment of unit direction e adds N_l²(c) (l̇ − ṅ·c) / |n·e| (the wet part
  /// grows by the crossing's speed along the segment). The value equals wetted() bit for bit.
  [[nodiscard]] ShapeNorms wetted(const Eigen::Vector2d& normal, double level, const Eigen::Vector2d& normal_rate,
                                  double level_rate, ShapeNorms& rate) const;
  /// 1 / mean_l, or 0 for a mode whose mean norm vanishes (factors() is then 1 and its rate 0).
  [[nodiscard]] const std::array<double, 3>& inverse_mean() const { return inverse_mean_; }

 private:
  std::vector<Eigen::Vector2d> points_;  // starboard deck → keel → port deck (counter-clockwise, open)
  std::vector<double> length_;           // per segment i → i + 1
  std::vector<Eigen::Vector2d> unit_;    // its unit direction (0 for a zero-length segment)
  std::vector<ShapeNorms> prefix_;       // the whole norms of segments 0..i−1 (segments + 1 entries)
  ShapeNorms mean_{};
  std::array<double, 3> inverse_mean_{};
};

}  // namespace seaway::engine::modal_detail
