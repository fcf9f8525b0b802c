// GDF meshes: a box barge meshed with quadrilaterals (written by the test), cut into stations, has the
// box's hydrostatics (∇ = LBT, KB = T/2, BM_T = B²/12T); header fields are parsed with their scale.

#include <gtest/gtest.h>

#include <fstream>

#include "seaway/engine/vessel/gdf_mesh.hpp"
#include "seaway/engine/vessel/hydrostatics.hpp"

namespace {

using namespace seaway::engine;

/// A box L × B × T below the waterline, ISY = 1 (port half), nx × nz panels per side.
std::string write_box_gdf(double l, double b, double t, int nx, int nz) {
  const std::string path = ::testing::TempDir() + "box.gdf";
  std::ofstream out(path);
  out << "box barge\n1.0 9.80665\n0 1\n" << (nx * nz + 2 * nx + 2 * nz) << "\n";
  auto quad = [&](double x1, double y1, double z1, double x2, double y2, double z2, double x3, double y3, double z3,
                  double x4, double y4, double z4) {
    out << x1 << " " << y1 << " " << z1 << " " << x2 << " " << y2 << " " << z2 << "\n"
        << x3 << " " << y3 << " " << z3 << " " << x4 << " " << y4 << " " << z4 << "\n";
  };
  const double hb = 0.5 * b;
  for (int i = 0; i < nx; ++i) {
    const double xa = -0.5 * l + l * i / nx, xb = -0.5 * l + l * (i + 1) / nx;
    for (int k = 0; k < nz; ++k) {  // side y = B/2
      const double za = -t + t * k / nz, zb = -t + t * (k + 1) / nz;
      quad(xa, hb, za, xb, hb, za, xb, hb, zb, xa, hb, zb);
    }
    quad(xa, 0.0, -t, xb, 0.0, -t, xb, 0.5 * hb, -t, xa, 0.5 * hb, -t);  // bottom in two strips
    quad(xa, 0.5 * hb, -t, xb, 0.5 * hb, -t, xb, hb, -t, xa, hb, -t);
  }
  for (double xe : {-0.5 * l, 0.5 * l}) {  // end walls
    for (int k = 0; k < nz; ++k) {
      const double za = -t + t * k / nz, zb = -t + t * (k + 1) / nz;
      quad(xe, 0.0, za, xe, hb, za, xe, hb, zb, xe, 0.0, zb);
    }
  }
  return path;
}

TEST(GdfMesh, BoxBargeHydrostatics) {
  const double l = 80, b = 16, t = 5;
  const auto mesh = read_gdf(write_box_gdf(l, b, t, 8, 4));
  EXPECT_TRUE(mesh.symmetric_y);
  EXPECT_FALSE(mesh.symmetric_x);
  const auto hull = gdf_hull(mesh, 40);
  ASSERT_EQ(hull.stations.size(), 40U);
  const auto h = compute_hydrostatics(hull, 6.0);
  // Stations at the cell middles of 40 equal cells: the trapezoid spans 39/40 of the length.
  EXPECT_NEAR(h.volume, 39.0 / 40.0 * l * b * t, 1e-6);
  EXPECT_NEAR(h.kb, t / 2, 1e-9);
  EXPECT_NEAR(h.bmt, b * b / (12 * t), 1e-9);
  EXPECT_NEAR(h.draft, t, 1e-12);
}

}  // namespace
