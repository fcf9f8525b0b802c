// The [mass] weight table (VesselSpec::weights, table_weight_distribution, docs/hull_and_hydrostatics.md):
//  - the hat-function lumping of a block against brute-force midpoint quadrature of q φ_i (independent of the
//    closed-form hat integrals), and exact trapezoidal mass and first moment;
//  - the LCG and kyy build_vessel() takes from the table against the continuous blocks' closed forms
//    (∫x q dx = m (a + b)/2, ∫x² q dx = m (a² + ab + b²)/3), to the O(h²) of the station grid;
//  - the sectional-load RAOs with the table still vanish at both ends (Papanikolaou & Schellin 1992, seed 002:
//    the loads at the ends are the residual of the global equations, so the distribution must carry exactly
//    the mass, LCG and kyy of the rigid-body model);
//  - a table read from a vessel file.

#include <gtest/gtest.h>

#include "../support/run_cli.hpp"
#include "wigley_fixture.hpp"

#include <cmath>
#include <numbers>

#include "seaway/engine/vessel/vessel_file.hpp"
#include "seaway/engine/vessel/mass_model.hpp"
#include "seaway/engine/strip/sectional_loads.hpp"

namespace {

using namespace seaway::engine;

std::vector<WeightItem> table() {
  // Three blocks on the 3 m Wigley model (x from −1.5 to 1.5 m), total 85 kg.
  return {{-1.4, -0.3, 30.0, 0}, {-0.3, 0.55, 40.0, 0}, {0.55, 1.37, 15.0, 0}};
}

TEST(HullWeightTable, LumpingMatchesBruteForceAndKeepsMoments) {
  std::vector<double> x;
  for (int i = 0; i <= 30; ++i) x.push_back(-1.5 + 0.1 * i);
  const auto items = table();
  const auto d = table_weight_distribution(x, items, 85.0);
  const double h = 0.1;
  for (std::size_t i = 0; i < x.size(); ++i) {
    // Brute force: ∫ q(x) φ_i(x) dx by the midpoint rule on 2e5 cells over the hat's support.
    double lumped = 0.0;
    const int cells = 200000;
    for (int c = 0; c < cells; ++c) {
      const double s = x[i] - h + 2.0 * h * (c + 0.5) / cells;
      const double hat = std::max(0.0, 1.0 - std::abs(s - x[i]) / h);
      double q = 0.0;
      for (const auto& item : items) {
        if (s >= item.x_from && s < item.x_to) q += item.mass / (item.x_to - item.x_from);
      }
      lumped += q * hat * 2.0 * h / cells;
    }
    const double w = (i == 0 || i + 1 == x.size()) ? 0.5 * h : h;
    EXPECT_NEAR(d.mass[i] * w, lumped, 1e-6 * 85.0) << i;
  }
  double mass = 0.0, first = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double w = (i == 0 || i + 1 == x.size()) ? 0.5 * h : h;
    mass += w * d.mass[i];
    first += w * x[i] * d.mass[i];
  }
  double exact_first = 0.0;
  for (const auto& item : items) exact_first += item.mass * 0.5 * (item.x_from + item.x_to);
  EXPECT_NEAR(mass, 85.0, 1e-12 * 85.0);
  EXPECT_NEAR(first, exact_first, 1e-12 * 85.0);
}

Vessel vessel_with_table() {
  Vessel plain = seaway::test::wigley_vessel(0.05);
  VesselSpec spec = seaway::test::wigley_spec(0.05);
  auto items = table();
  // Scale the blocks to the ship mass (the displacement), keeping their shape.
  for (auto& item : items) item.mass *= plain.mass.mass / 85.0;
  spec.weights = items;
  spec.kyy.reset();
  spec.lcg.reset();
  return build_vessel(spec);
}

TEST(HullWeightTable, LcgAndKyyFromTheTable) {
  const Vessel vessel = vessel_with_table();
  double m = 0.0, first = 0.0, second = 0.0;
  for (const auto& item : vessel.weights) {
    const double a = item.x_from, b = item.x_to;
    m += item.mass;
    first += item.mass * 0.5 * (a + b);
    second += item.mass * (a * a + a * b + b * b) / 3.0;
  }
  const double lcg = first / m, kyy = std::sqrt(second / m - lcg * lcg);
  EXPECT_NEAR(vessel.mass.lcg, lcg, 1e-12);  // the first moment is exact
  // 21 stations (h = 0.15 m): the hat lumping adds O(h²) variance to the second moment.
  EXPECT_NEAR(vessel.mass.kyy / kyy, 1.0, 2e-2);
  EXPECT_NE(vessel.mass.kyy, seaway::test::wigley_vessel().mass.kyy);
}

TEST(HullWeightTable, SectionalLoadsStillVanishAtBothEnds) {
  const Vessel vessel = vessel_with_table();
  StripOptions options;
  options.panels_per_side = 10;
  const StripModel model(vessel, options);
  const auto weights = weight_distribution(model.x(), vessel);
  const double half = 0.5 * vessel.hull.length, pi = std::numbers::pi;
  for (const auto& [omega, beta, speed] : {std::tuple{4.0, pi, 0.0}, std::tuple{5.0, 2.0 * pi / 3.0, 0.8}}) {
    const auto r = sectional_loads(model, vessel, weights, {-half, 0.0, half}, omega, beta, speed);
    const auto& f = r.response.excitation;
    const double shear = std::max(std::abs(f(1)), std::abs(f(2)));
    const double moment = std::max({std::abs(f(3)), std::abs(f(4)), std::abs(f(5))});
    for (const auto* load : {&r.loads[0], &r.loads[2]}) {
      EXPECT_LT(std::abs(load->vertical_shear) / shear, 1e-9) << omega;
      EXPECT_LT(std::abs(load->vertical_bending) / moment, 1e-9) << omega;
      EXPECT_LT(std::abs(load->horizontal_shear) / shear, 1e-9) << omega;
      EXPECT_LT(std::abs(load->horizontal_bending) / moment, 1e-9) << omega;
      EXPECT_LT(std::abs(load->torsion) / moment, 1e-9) << omega;
    }
    EXPECT_GT(std::abs(r.loads[1].vertical_bending) / moment, 1e-4);  // midship: a real load
  }
}

TEST(HullWeightTable, ReadFromTheVesselFile) {
  const auto path = seaway::test::write_temp_file(
      "weights.toml",
      "[hull]\ntype = \"wigley\"\nlength = 100.0\n[mass]\nkg = 5.0\nweights = [\n"
      "  { x_from = -50.0, x_to = 0.0, mass = 1.0 },\n  { x_from = 0.0, x_to = 50.0, mass = 3.0 },\n]\n");
  const auto spec = read_vessel_file(path);
  ASSERT_EQ(spec.weights.size(), 2U);
  EXPECT_EQ(spec.weights[1].x_from, 0.0);
  EXPECT_EQ(spec.weights[1].mass, 3.0);
  EXPECT_EQ(spec.weights[1].line, 8);
}

}  // namespace
