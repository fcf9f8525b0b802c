// The one polygon clipper (geometry/polygon_clip.hpp) against closed forms: the unit square and a right
// triangle cut by horizontal and oblique lines, area, centroid and second moments integrated by hand.

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "seaway/engine/geometry/polygon_clip.hpp"

namespace {

using namespace seaway::engine;
using Eigen::Vector2d;

const std::vector<Vector2d> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};  // counter-clockwise

TEST(PolygonClip, HalfSquareBelowALevel) {
  // z ≤ 1/2 of the unit square: A = 1/2, centroid (1/2, 1/4); ∫∫ y² = 1/6, ∫∫ y z = 1/16, ∫∫ z² = 1/24.
  const auto part = clip_polygon(square, {0, 1}, 0.5);
  const auto a = area_properties(part);
  EXPECT_NEAR(a.area, 0.5, 1e-15);
  EXPECT_NEAR(a.centroid.x(), 0.5, 1e-15);
  EXPECT_NEAR(a.centroid.y(), 0.25, 1e-15);
  const auto m = second_moments(part);
  EXPECT_NEAR(m.area, 0.5, 1e-15);
  EXPECT_NEAR(m.y, 0.25, 1e-15);
  EXPECT_NEAR(m.z, 0.125, 1e-15);
  EXPECT_NEAR(m.yy, 1.0 / 6.0, 1e-15);
  EXPECT_NEAR(m.yz, 1.0 / 16.0, 1e-15);
  EXPECT_NEAR(m.zz, 1.0 / 24.0, 1e-15);
}

TEST(PolygonClip, CornerTriangleByAnObliqueLine) {
  // y + z ≤ 1/2 keeps the triangle (0,0), (1/2,0), (0,1/2): A = 1/8, centroid (1/6, 1/6);
  // ∫∫ z² = ∫_0^a z² (a − z) dz = a⁴/12 = 1/192, ∫∫ y z = ∫_0^a z (a − z)²/2 dz = a⁴/24 = 1/384 (a = 1/2). The normal need not
  // be unit: (2, 2)·p ≤ 1 is the same line.
  for (const auto& [normal, level] : {std::pair{Vector2d(1, 1), 0.5}, std::pair{Vector2d(2, 2), 1.0}}) {
    const auto m = second_moments(clip_polygon(square, normal, level));
    EXPECT_NEAR(m.area, 0.125, 1e-15);
    EXPECT_NEAR(m.y / m.area, 1.0 / 6.0, 1e-15);
    EXPECT_NEAR(m.z / m.area, 1.0 / 6.0, 1e-15);
    EXPECT_NEAR(m.zz, 1.0 / 192.0, 1e-16);
    EXPECT_NEAR(m.yy, 1.0 / 192.0, 1e-16);
    EXPECT_NEAR(m.yz, 1.0 / 384.0, 1e-16);
  }
}

TEST(PolygonClip, DryAndWholePolygons) {
  EXPECT_TRUE(clip_polygon(square, {0, 1}, -0.1).empty());
  EXPECT_EQ(clipped_area(square, {0, 1}, -0.1).area, 0.0);
  EXPECT_NEAR(clipped_area(square, {0, 1}, 2.0).area, 1.0, 1e-15);
}

TEST(PolygonClip, FastPathsAgreeWithTheClipper) {
  // The prepared polygon's scan and convex walks give the same area and centroid as clip_polygon (round-off).
  const auto prepared = prepare_polygon(square);
  ClipHint hint;
  for (double level : {-0.2, 0.1, 0.5, 0.9, 1.3}) {
    for (const Vector2d& normal : {Vector2d(0, 1), Vector2d(0.3, 1), Vector2d(-0.5, 1)}) {
      const auto ref = clipped_area(square, normal, level);
      for (const auto& fast : {clip_scan(prepared, normal, level), clip_convex(prepared, normal, level, hint)}) {
        EXPECT_NEAR(fast.area, ref.area, 1e-14);
        EXPECT_NEAR((fast.centroid - ref.centroid).norm(), 0.0, 1e-14);
      }
    }
  }
}

TEST(PolygonClip, PreparedSecondMomentsAgreeWithTheClipper) {
  // A convex octagon-like section (a box with chamfered bilges) clipped by inclined lines: the prefix-sum form
  // equals the streamed Sutherland–Hodgman moments to round-off.
  const std::vector<Vector2d> section{{-1.0, -1.0}, {-0.5, -1.5}, {0.5, -1.5}, {1.0, -1.0},
                                      {1.0, 1.0},   {0.5, 1.2},   {-0.5, 1.2}, {-1.0, 1.0}};
  const auto prepared = prepare_polygon(section);
  ClipHint hint;
  for (double level : {-2.0, -1.2, 0.0, 0.7, 3.0}) {
    for (const Vector2d& normal : {Vector2d(0, 1), Vector2d(0.4, 1), Vector2d(-0.7, 0.9)}) {
      const auto ref = clipped_second_moments(section, normal, level);
      const auto ref2 = second_moments(clip_polygon(section, normal, level));
      const auto fast = clip_convex_second_moments(prepared, normal, level, hint);
      for (const auto& [a, b, c] : {std::tuple{ref.area, fast.area, ref2.area}, std::tuple{ref.z, fast.z, ref2.z},
                                    std::tuple{ref.yz, fast.yz, ref2.yz}, std::tuple{ref.zz, fast.zz, ref2.zz},
                                    std::tuple{ref.yy, fast.yy, ref2.yy}, std::tuple{ref.y, fast.y, ref2.y}}) {
        EXPECT_NEAR(b, a, 1e-13) << level;
        EXPECT_EQ(c, a) << level;  // streamed = clip_polygon + second_moments, bitwise
      }
    }
  }
}

}  // namespace
