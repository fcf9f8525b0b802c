// Sectional-load RAOs (Papanikolaou & Schellin 1992, seed 002; STF 1970 §7): they vanish at both ends of
// the hull (the loads at the aft end are the residual of the global equations of motion), tend to zero in
// long waves (the ship follows the wave and the forces balance locally), and a symmetric hull in head seas
// carries no horizontal or torsional loads. The default weight distribution reproduces M, LCG and kyy.

#include <gtest/gtest.h>

#include "wigley_fixture.hpp"

#include <cmath>
#include <numbers>

#include "seaway/engine/strip/sectional_loads.hpp"

namespace {

using namespace seaway::engine;
constexpr double pi = std::numbers::pi;

Vessel wigley_vessel() {
  return seaway::test::wigley_vessel(0.05);
}

class SectionalLoads : public ::testing::Test {
 protected:
  Vessel vessel = wigley_vessel();
  StripModel model{vessel, [] {
                     StripOptions o;
                     o.panels_per_side = 10;
                     return o;
                   }()};
  WeightDistribution weights = default_weight_distribution(model.x(), vessel.mass);
};

TEST_F(SectionalLoads, WeightDistributionReproducesTotals) {
  double mass = 0, first = 0, second = 0;
  const auto& x = weights.x;
  for (std::size_t i = 1; i < x.size(); ++i) {
    const double h = 0.5 * (x[i] - x[i - 1]);
    mass += h * (weights.mass[i] + weights.mass[i - 1]);
    first += h * (x[i] * weights.mass[i] + x[i - 1] * weights.mass[i - 1]);
    second += h * (x[i] * x[i] * weights.mass[i] + x[i - 1] * x[i - 1] * weights.mass[i - 1]);
  }
  EXPECT_NEAR(mass / vessel.mass.mass, 1.0, 1e-12);
  EXPECT_NEAR(first / vessel.mass.mass, vessel.mass.lcg, 1e-12);
  EXPECT_NEAR(std::sqrt(second / mass - std::pow(first / mass, 2)), vessel.mass.kyy, 1e-12);
}

TEST_F(SectionalLoads, VanishAtBothEnds) {
  const double half = 0.5 * vessel.hull.length;
  for (const auto& [omega, beta, speed] : {std::tuple{4.0, pi, 0.0}, std::tuple{5.0, 2.0 * pi / 3.0, 0.8},
                                           std::tuple{6.0, pi / 2.0, 0.0}, std::tuple{4.5, pi / 4.0, 0.3}}) {
    const auto r = sectional_loads(model, vessel, weights, {-half, 0.0, half}, omega, beta, speed);
    const auto& aft = r.loads[0];
    const auto& mid = r.loads[1];
    const auto& fwd = r.loads[2];
    // Scales: the wave forces and moments on the whole ship.
    const auto& f = r.response.excitation;
    const double shear = std::max(std::abs(f(1)), std::abs(f(2)));
    const double moment = std::max({std::abs(f(3)), std::abs(f(4)), std::abs(f(5))});
    for (const auto* load : {&aft, &fwd}) {
      EXPECT_LT(std::abs(load->vertical_shear) / shear, 1e-9) << omega;
      EXPECT_LT(std::abs(load->horizontal_shear) / shear, 1e-9) << omega;
      EXPECT_LT(std::abs(load->vertical_bending) / moment, 1e-9) << omega;
      EXPECT_LT(std::abs(load->horizontal_bending) / moment, 1e-9) << omega;
      EXPECT_LT(std::abs(load->torsion) / moment, 1e-9) << omega;
    }
    EXPECT_GT(std::abs(mid.vertical_bending) + std::abs(mid.horizontal_bending), 0.0);
  }
}

TEST_F(SectionalLoads, LongWavesGiveNoLoads) {
  // Midship VBM relative to the quasi-static scale ρ g ζa B L² (Wigley, head seas): decreasing to 0 as kL → 0.
  const double scale = vessel.rho * vessel.g * 0.3 * 9.0;
  const double at_05 = std::abs(sectional_loads(model, vessel, weights, {0.0}, 0.5, pi, 0.0).loads[0].vertical_bending);
  const double at_02 = std::abs(sectional_loads(model, vessel, weights, {0.0}, 0.2, pi, 0.0).loads[0].vertical_bending);
  const double peak = std::abs(sectional_loads(model, vessel, weights, {0.0}, 4.5, pi, 0.0).loads[0].vertical_bending);
  EXPECT_LT(at_02, at_05);
  EXPECT_LT(at_02 / scale, 1e-3);
  EXPECT_LT(at_02, 1e-2 * peak);
}

TEST_F(SectionalLoads, HeadSeasHaveNoLateralLoads) {
  const auto r = sectional_loads(model, vessel, weights, {-0.75, 0.0, 0.75}, 4.5, pi, 0.5);
  for (const auto& load : r.loads) {
    EXPECT_LT(std::abs(load.horizontal_shear), 1e-9 * std::abs(load.vertical_shear));
    EXPECT_LT(std::abs(load.horizontal_bending), 1e-9 * std::abs(r.loads[1].vertical_bending));
    EXPECT_LT(std::abs(load.torsion), 1e-9 * std::abs(r.loads[1].vertical_bending));
  }
}

}  // namespace
