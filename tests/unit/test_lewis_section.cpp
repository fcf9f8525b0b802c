// Lewis forms: the mapping reproduces breadth, draft and area (closed forms of the Lewis transformation,
// Journée & Adegeest 2003 §3.3), the circle is a1 = a3 = 0, and the close-fit result for the Lewis circle is
// the semicircle's.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "seaway/engine/hydro2d/frank_close_fit.hpp"
#include "seaway/engine/geometry/lewis_section.hpp"

namespace {

using namespace seaway::engine;

TEST(LewisSection, CircleHasZeroCoefficients) {
  const auto c = lewis_coefficients(10.0, 5.0, std::numbers::pi / 4.0);
  EXPECT_NEAR(c.a1, 0.0, 1e-14);
  EXPECT_NEAR(c.a3, 0.0, 1e-14);
  EXPECT_NEAR(c.scale, 5.0, 1e-13);
}

TEST(LewisSection, ReproducesBreadthDraftAndArea) {
  for (const auto& [b, t, sigma] : {std::tuple{20.0, 8.0, 0.95}, std::tuple{12.0, 9.0, 0.6}, std::tuple{30.0, 5.0, 0.8},
                                    std::tuple{6.0, 6.0, 0.5}}) {
    const auto c = lewis_coefficients(b, t, sigma);
    // Half-breadth M(1 + a1 + a3), draft M(1 − a1 + a3), area (π/2) M² (1 − a1² − 3 a3²).
    EXPECT_NEAR(c.scale * (1.0 + c.a1 + c.a3), b / 2.0, 1e-12);
    EXPECT_NEAR(c.scale * (1.0 - c.a1 + c.a3), t, 1e-12);
    const double area = std::numbers::pi / 2.0 * c.scale * c.scale * (1.0 - c.a1 * c.a1 - 3.0 * c.a3 * c.a3);
    EXPECT_NEAR(area / (b * t), sigma, 1e-12);
    // The polygon through 400 mapped points has the same area to O(1/N²).
    const auto contour = lewis_contour(c, 400);
    EXPECT_NEAR(wetted_area(contour) / (b * t), sigma, 1e-4);
    EXPECT_NEAR(contour.points.front().z, -t, 1e-12);
    EXPECT_NEAR(contour.points.back().y, b / 2.0, 1e-12);
  }
}

TEST(LewisSection, RejectsAreaOutsideValidity) {
  EXPECT_THROW((void)lewis_coefficients(10.0, 5.0, 0.25), seaway::InputError);
  EXPECT_THROW((void)lewis_coefficients(10.0, 5.0, 1.2), seaway::InputError);
  EXPECT_THROW((void)lewis_coefficients(-1.0, 5.0, 0.7), seaway::InputError);
}

TEST(LewisSection, LewisCircleMatchesSemicircle) {
  CloseFitOptions options;
  options.panels_per_side = 30;
  const FrankCloseFit lewis(wetted_contour(lewis_contour(lewis_coefficients(10.0, 5.0, std::numbers::pi / 4), 30)),
                            options);
  const FrankCloseFit circle(wetted_contour(semicircle_contour(5.0, 30)), options);
  const auto a = lewis.solve(1.1).coefficients, b = circle.solve(1.1).coefficients;
  EXPECT_NEAR(a.a33 / b.a33, 1.0, 1e-10);
  EXPECT_NEAR(a.b22 / b.b22, 1.0, 1e-10);
}

}  // namespace
