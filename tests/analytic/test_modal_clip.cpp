// The modal simulator's fast station clip (engine/src/modal/modal_internal.hpp, docs/time_domain.md "Modal
// simulator: benchmark") against the generic Sutherland–Hodgman clip of station_hydrostatics.hpp
// (clip_section, itself tested against the hydrostatics module in test_station_hydrostatics): area and
// centroid of the part of each closed section of the example merchant hull and of a non-convex section
// below a line n·p = level, for random normals and levels (dry, cut and fully submerged) visited in a
// random order and along a smooth motion (the hint walk both far and near), to round-off.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "../../engine/src/modal/modal_internal.hpp"
#include "seaway/engine/vessel/hydrostatics.hpp"
#include "seaway/engine/vessel/station_hydrostatics.hpp"
#include "test_modal_fixture.hpp"

namespace seaway::engine {
namespace {

void expect_same(const ClippedSection& fast, const ClippedSection& ref, double area_scale, double length_scale) {
  EXPECT_NEAR(fast.area, ref.area, 1e-12 * area_scale);
  if (ref.area > 1e-6 * area_scale) {
    EXPECT_NEAR(fast.centroid.x(), ref.centroid.x(), 1e-9 * length_scale);
    EXPECT_NEAR(fast.centroid.y(), ref.centroid.y(), 1e-9 * length_scale);
  }
}

// Random lines through the section's bounding box and beyond, in random order (hint far from the answer),
// then a slow rolling and heaving motion (hint one or two vertices away).
void compare(const std::vector<Eigen::Vector2d>& polygon, bool expect_convex) {
  const auto poly = modal_detail::prepare_polygon(polygon);
  EXPECT_EQ(poly.convex, expect_convex);
  double zmin = 1e300, zmax = -1e300, ymax = 0;
  for (const auto& p : polygon)
    zmin = std::min(zmin, p.y()), zmax = std::max(zmax, p.y()), ymax = std::max(ymax, std::abs(p.x()));
  const double size = std::max(zmax - zmin, 2 * ymax), area_scale = size * size;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi), unit(0.0, 1.0);
  modal_detail::ClipHint hint;
  int dry = 0, full = 0, cut = 0;
  for (int i = 0; i < 4000; ++i) {
    const double a = i < 2000 ? angle(rng) : 0.6 * std::sin(0.01 * i);
    const Eigen::Vector2d normal(-std::sin(a), std::cos(a));
    const double centre = 0.5 * (zmin + zmax);
    const double level = i < 2000 ? centre + 2.0 * size * (unit(rng) - 0.5) : centre + 0.3 * size * std::sin(0.003 * i);
    const auto ref = clip_section(polygon, normal, level);
    const auto fast = modal_detail::clip_convex(poly, normal, level, hint);
    const auto scan = modal_detail::clip_scan(poly, normal, level);
    expect_same(fast, ref, area_scale, size);
    expect_same(scan, ref, area_scale, size);
    const double total = 0.5 * poly.sum_cross.back();
    if (ref.area <= 0)
      ++dry;
    else if (ref.area >= total * (1 - 1e-12))
      ++full;
    else
      ++cut;
  }
  if (0.5 * poly.sum_cross.back() <= 1e-9 * area_scale) return;  // a degenerate end station: nothing to cut
  EXPECT_GT(dry, 100);
  EXPECT_GT(full, 100);
  EXPECT_GT(cut, 1000);
}

TEST(ModalClip, EqualsSutherlandHodgmanOnEveryStationOfTheMerchantHull) {
  const auto vessel = test::merchant_vessel(20);
  int convex = 0, sections = 0;
  for (const auto& station : vessel.hull.stations) {
    const auto polygon = section_polygon(station.contour);
    const auto poly = modal_detail::prepare_polygon(polygon);
    if (poly.sum_cross.back() > 0) ++sections, convex += poly.convex ? 1 : 0;
    compare(polygon, poly.convex);
  }
  // Most Lewis sections closed by the deck are convex (16 of 18 here); the others take the checked run.
  EXPECT_GE(sections, 18);
  EXPECT_GE(convex, sections / 2);
}

TEST(ModalClip, NonConvexSectionFallsBackToTheScan) {
  // A section with a re-entrant notch (a line can cross it four times).
  const std::vector<Eigen::Vector2d> notch{{0, -5},  {6, -5}, {6, 3},  {1, 3},  {1, -1},
                                           {-1, -1}, {-1, 3}, {-6, 3}, {-6, -5}};
  compare(notch, false);
}

}  // namespace
}  // namespace seaway::engine
