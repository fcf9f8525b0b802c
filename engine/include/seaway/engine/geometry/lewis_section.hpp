#pragma once
/// \file
/// Lewis-form sections: the conformal mapping y + i z' = M (ζ + a1/ζ + a3/ζ³) of the unit circle
/// (Lewis 1929; coefficients from breadth, draft and area as in Journée & Adegeest 2003, "Theoretical
/// manual of strip theory program SEAWAY", TU Delft report 1370, §3.3).

#include "seaway/engine/geometry/section_contour.hpp"

namespace seaway::engine {

/// Lewis mapping coefficients of one section.
struct LewisCoefficients {
  double a1 = 0.0;     ///< first mapping coefficient [-]
  double a3 = 0.0;     ///< second mapping coefficient [-]
  double scale = 0.0;  ///< M = (B/2)/(1 + a1 + a3) [m]
};

/// The sectional-area coefficient range σ_min < σ < σ_max over which a conventional Lewis form exists for
/// the half-breadth to draft ratio H0 = B/(2T) (Journée & Adegeest 2003, eq. 3.20):
/// σ_min = (3π/32)(2 − H0) for H0 ≤ 1 and (3π/32)(2 − 1/H0) for H0 ≥ 1; σ_max = (π/32)(10 + H0 + 1/H0).
struct SigmaRange {
  double min = 0.0;  ///< [-]
  double max = 0.0;  ///< [-]
};
[[nodiscard]] SigmaRange lewis_sigma_range(double h0);

/// a1, a3 and M for breadth B [m], draft T [m] and area coefficient σ = A/(B T) [-]:
/// c1 = 3 + 4σ/π + (1 − 4σ/π)((H0 − 1)/(H0 + 1))², a3 = (−c1 + 3 + √(9 − 2c1))/c1, a1 = (H0 − 1)(a3 + 1)/(H0 + 1).
/// Throws InputError (key `key`, e.g. "--lewis") if B, T ≤ 0 or σ is outside lewis_sigma_range(H0).
[[nodiscard]] LewisCoefficients lewis_coefficients(double breadth, double draft, double sigma,
                                                   const std::string& key = "lewis");

/// The wetted half contour of a Lewis form, keel to waterline, `segments` segments equally spaced in the
/// mapping angle θ: y = M((1 + a1) sin θ − a3 sin 3θ), z = −M((1 − a1) cos θ + a3 cos 3θ).
[[nodiscard]] SectionContour lewis_contour(const LewisCoefficients& coefficients, int segments);

}  // namespace seaway::engine
