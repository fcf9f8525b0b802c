// Sections between the stations of an offsets table (engine::station_at, `seaway section2d --offsets F --station X`):
//  - at a station the station itself;
//  - between Wigley I stations the blended section's immersed area differs from the analytic sectional area
//    A(x) = B T [(2/3)(1 − ξ²)(1 + a1 ξ² + a2 ξ⁴) + α (8/33)(1 − ξ²)⁴] (Journée 1992 hull equation integrated over
//    the draft) by the linear-interpolation error ½ t (1 − t) h² (−A''), at two station spacings;
//  - two samplings of one semicircle blend onto that semicircle (girth matching of different point counts);
//  - `section2d --offsets --station X` between two box-barge stations prints the coefficients of the exact
//    intermediate rectangle (point-by-point blend of equal point counts).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>

#include "seaway/engine/hydro2d/frank_close_fit.hpp"
#include "seaway/engine/vessel/hull.hpp"
#include "seaway/engine/vessel/hydrostatics.hpp"
#include "seaway/engine/vessel/offsets_table.hpp"

namespace {

using namespace seaway::engine;

WigleyParameters wigley_one() {
  WigleyParameters p;
  p.a1 = 0.2, p.a2 = 0.0, p.alpha = 1.0;
  return p;
}

OffsetsTable table_of(const Hull& hull) {
  OffsetsTable table;
  table.file = "wigley";
  table.stations = hull.stations;
  return table;
}

double immersed_area(const Station& s) {
  return clipped_area(section_polygon(s.contour), Eigen::Vector2d(0.0, 1.0), 0.0).area;
}

double analytic_area(const WigleyParameters& p, double x) {
  const double xi = 2.0 * x / p.length, c = 1.0 - xi * xi;
  return p.breadth * p.draft *
         (2.0 / 3.0 * c * (1.0 + p.a1 * xi * xi + p.a2 * std::pow(xi, 4)) + p.alpha * 8.0 / 33.0 * std::pow(c, 4));
}

TEST(HullStationInterpolation, AtAStationIsTheStation) {
  const auto table = table_of(wigley_hull(wigley_one(), 11, 41));
  const auto s = station_at(table, 20.0, "--station");
  ASSERT_EQ(s.contour.points.size(), table.stations[7].contour.points.size());
  for (std::size_t i = 0; i < s.contour.points.size(); ++i) {
    EXPECT_EQ(s.contour.points[i].y, table.stations[7].contour.points[i].y);
    EXPECT_EQ(s.contour.points[i].z, table.stations[7].contour.points[i].z);
  }
}

TEST(HullStationInterpolation, AreaConvergesAtSecondOrder) {
  const auto p = wigley_one();
  // Midway between stations 10 m apart (x = 25) and 5 m apart (x = 22.5); 401 points per section leave a
  // polygon error ~1e-6 of the area, far below the interpolation error.
  const auto coarse = station_at(table_of(wigley_hull(p, 11, 401)), 25.0, "--station");
  const auto fine = station_at(table_of(wigley_hull(p, 21, 401)), 22.5, "--station");
  const double e_coarse = analytic_area(p, 25.0) - immersed_area(coarse);
  const double e_fine = analytic_area(p, 22.5) - immersed_area(fine);
  // Stations with the same ζ sampling blend point by point, so the section area is the linear interpolation of
  // the stations' areas, whose error is ½ t (1 − t) h² (−A'') + O(h⁴) (A'' by central differences here).
  const auto curvature = [&](double x) {
    const double d = 0.01;
    return (analytic_area(p, x + d) - 2.0 * analytic_area(p, x) + analytic_area(p, x - d)) / (d * d);
  };
  const double predicted_coarse = -0.125 * 100.0 * curvature(25.0), predicted_fine = -0.125 * 25.0 * curvature(22.5);
  std::printf("interpolated area error: %.4e (h = 10 m; predicted %.4e), %.4e (h = 5 m; predicted %.4e)\n", e_coarse,
              predicted_coarse, e_fine, predicted_fine);
  EXPECT_NEAR(e_fine / predicted_fine, 1.0, 0.02);  // measured 0.8 % (h = 5 m) and 4 % (h = 10 m): the O(h⁴) rest
  EXPECT_NEAR(e_coarse / predicted_coarse, 1.0, 0.1);
}

TEST(HullStationInterpolation, GirthBlendOfDifferentPointCounts) {
  // A semicircle (radius 5, 24 chords) and the same semicircle with 48 chords: the girth blend of two samplings of
  // one curve lies on that curve (to the chord sagitta), whatever t.
  OffsetsTable table;
  for (int k = 0; k < 2; ++k) {
    Station s;
    s.x = 10.0 * k;
    s.contour = semicircle_contour(5.0, k == 0 ? 24 : 48);
    s.contour.points.push_back({5.0, 2.0});
    table.stations.push_back(s);
  }
  const auto mid = station_at(table, 3.0, "--station");
  for (const auto& p : mid.contour.points) {
    if (p.z > 0.0) continue;
    EXPECT_NEAR(std::hypot(p.y, p.z), 5.0, 5.0 * (1.0 - std::cos(0.5 * std::numbers::pi / 48.0)) + 1e-12);
  }
}

TEST(HullStationInterpolation, Section2dBetweenStationsOfTheBoxBarge) {
  // Between the raked end (x = −50, draft 2 m) and x = −40 (draft 6 m) of examples/box_barge_offsets.csv, both of
  // three points, the section at x = −45 is the 20 m × 4 m rectangle: its close-fit coefficients with the same
  // panels (section2d's default 40) must be printed.
  const std::string file = std::string(SEAWAY_SOURCE_DIR) + "/examples/box_barge_offsets.csv";
  const std::string command =
      std::string(SEAWAY_EXE) + " section2d --offsets " + file + " --station -45 --omega 1:2:1 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string out;
  char buffer[4096];
  while (pipe && fgets(buffer, sizeof buffer, pipe.get()) != nullptr) out += buffer;
  std::istringstream in(out);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  double a22 = 0.0, a33 = 0.0;
  ASSERT_EQ(std::sscanf(row.c_str(), "1,%lg,%*g,%*g,%*g,%*g,%*g,%lg", &a22, &a33), 2) << out;
  SectionContour rectangle;
  rectangle.points = {{0.0, -4.0}, {10.0, -4.0}, {10.0, 6.0}};
  CloseFitOptions options;
  options.panels_per_side = 40;
  const auto c = FrankCloseFit(wetted_contour(rectangle), options).solve(1.0).coefficients;
  EXPECT_NEAR(a22, c.a22, 1e-12 * c.a22);
  EXPECT_NEAR(a33, c.a33, 1e-12 * c.a33);
}

}  // namespace
