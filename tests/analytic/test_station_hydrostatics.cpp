// Buoyancy on the instantaneous wetted stations (engine/station_hydrostatics.hpp) against the hydrostatics
// module (engine/hydrostatics.hpp, docs/hull_and_hydrostatics.md), which computes the GZ curve of the same
// hull independently (its own clipping, its own constant-displacement waterline search):
//  - upright: the volume and centre of buoyancy of compute_hydrostatics;
//  - heeled to 40° at constant displacement (heave found by root finding here): GZ = −M_x/(ρg∇) about G
//    equals gz_curve within 1 % (issue 5 "Nonlinear hydrostatics");
//  - a uniform surface elevation c is the same as a heave of −c (an exact identity of the clip).

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <boost/math/tools/roots.hpp>

#include <cmath>
#include <iostream>
#include <numbers>

#include "seaway/engine/vessel/hull.hpp"
#include "seaway/engine/vessel/hydrostatics.hpp"
#include "seaway/engine/vessel/station_hydrostatics.hpp"

namespace seaway::engine {
namespace {

constexpr double rho = 1025.0, g = 9.80665;

Hull wigley() {
  WigleyParameters p;  // L 100, B 10, T 6.25, D 10 m
  return wigley_hull(p, 201, 101);
}

TEST(StationHydrostatics, ClipOfUnitSquare) {
  const std::vector<Eigen::Vector2d> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const auto half = clip_section(square, {0, 1}, 0.5);
  EXPECT_NEAR(half.area, 0.5, 1e-15);
  EXPECT_NEAR(half.centroid.y(), 0.25, 1e-15);
  const auto corner = clip_section(square, Eigen::Vector2d(1, 1) / std::sqrt(2.0), 0.5 / std::sqrt(2.0));
  EXPECT_NEAR(corner.area, 0.125, 1e-15);  // the triangle x + y ≤ 0.5
  EXPECT_NEAR(corner.centroid.x(), 0.5 / 3.0, 1e-15);
}

TEST(StationHydrostatics, UprightMatchesHydrostaticsModule) {
  const Hull hull = wigley();
  const auto reference = compute_hydrostatics(hull, 5.0);
  const auto load = StationHydrostatics(hull, rho, g).load(0.0, EulerAngles::Zero());
  EXPECT_NEAR(load.volume / reference.volume, 1.0, 1e-6);
  EXPECT_NEAR(load.centre.z(), reference.vcb, 1e-6 * 6.25);
  EXPECT_NEAR(load.force.z(), rho * g * load.volume, 1e-9 * load.force.z());
}

TEST(StationHydrostatics, GzToFortyDegreesMatchesHydrostaticsModule) {
  const Hull hull = wigley();
  const double kg = 4.0, draft = 6.25;
  const StationHydrostatics model(hull, rho, g);
  const double volume = model.load(0.0, EulerAngles::Zero()).volume;
  std::vector<double> heels;
  for (int deg = 5; deg <= 40; deg += 5) heels.push_back(deg * std::numbers::pi / 180.0);
  const auto curve = gz_curve(hull, kg, heels);
  for (std::size_t k = 0; k < heels.size(); ++k) {
    const EulerAngles attitude(heels[k], 0.0, 0.0);
    const auto excess = [&](double heave) { return model.load(heave, attitude).volume - volume; };
    boost::math::tools::eps_tolerance<double> tol(40);
    std::uintmax_t iterations = 100;
    const auto [lo, hi] = boost::math::tools::toms748_solve(excess, -3.0, 3.0, tol, iterations);
    const double heave = 0.5 * (lo + hi);
    const auto load = model.load(heave, attitude);
    const Eigen::Vector3d g_point =
        rotation_matrix(attitude) * Eigen::Vector3d(0, 0, kg - draft) + Eigen::Vector3d(0, 0, heave);
    const double moment_x = ((load.centre - g_point).cross(load.force)).x();
    const double gz = -moment_x / (rho * g * load.volume);
    std::cout << "heel " << heels[k] * 180 / std::numbers::pi << " deg: GZ " << gz << " m, hydrostatics module "
              << curve[k].gz << " m\n";
    // Both sides integrate the same closed polygons exactly (different clipping code, different searches for
    // the displacement-keeping position), so they agree to the root-finding tolerance, far inside the 1 %
    // of issue 5: 1e-6 relative.
    EXPECT_NEAR(gz, curve[k].gz, 1e-6 * std::abs(curve[k].gz)) << "heel " << heels[k];
  }
}

TEST(StationHydrostatics, UniformElevationEqualsNegativeHeave) {
  const StationHydrostatics model(wigley(), rho, g);
  const EulerAngles attitude(0.5, 0.02, 0.0);
  const auto raised = model.load(0.0, attitude, [](double) { return 0.7; });
  const auto sunk = model.load(-0.7, attitude);
  EXPECT_NEAR(raised.volume, sunk.volume, 1e-9 * sunk.volume);
  EXPECT_NEAR(raised.moment.x(), sunk.moment.x() - (Eigen::Vector3d(0, 0, 0.7).cross(sunk.force)).x(),
              1e-6 * std::abs(sunk.moment.x()));
}

}  // namespace
}  // namespace seaway::engine
