// The modal model's sections carry the vessel's [mass] weights table (issue 14, defect 1): the sectional-load RAOs of
// the modal model's frequency-domain twin (`seaway hydro --model modal`) and of STF strip theory
// (engine/src/strip/sectional_loads.cpp, `--model stf`, an independent force summation with
// weight_distribution(x, vessel)) agree at U = 0 in head seas as closely with a weight table as without one.
//
// Without a table the two agree closely: the twin's radiation coefficients and exciting forces equal STF's
// (test_modal_twin.cpp), its weight distribution is the one STF's loads use. A table that moves mass towards the
// ends changes the midship VBM by several per cent; a twin on the default parabola then misses STF by as much.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "seaway/engine/modal/modal_model.hpp"
#include "seaway/engine/strip/sectional_loads.hpp"
#include "seaway/engine/vessel/mass_model.hpp"
#include "seaway/engine/vessel/vessel_file.hpp"

namespace {

using namespace seaway::engine;
constexpr double pi = std::numbers::pi;

VesselSpec merchant_spec() {
  auto spec = read_vessel_file(std::string(SEAWAY_SOURCE_DIR) + "/examples/merchant_lewis.toml");
  spec.stations = 21;
  return spec;
}

// examples/merchant_lewis.toml (L = 120 m, stations from −60 to 60 m) with a three-block table: 22 % of the mass aft
// of −20 m, 50 % amidships, 28 % forward of 20 m (LCG 2.4 m, kyy ≈ 30.5 m; the file's kyy is dropped so the reader
// takes the table's).
Vessel merchant_with_table() {
  auto spec = merchant_spec();
  const double mass = build_vessel(spec).mass.mass;
  spec.kyy.reset();
  spec.weights = {{-60.0, -20.0, 0.22 * mass, 0}, {-20.0, 20.0, 0.50 * mass, 0}, {20.0, 60.0, 0.28 * mass, 0}};
  return build_vessel(spec);
}

// The largest difference |modal − stf| of the vertical shear and bending at the three cuts (−30, 0, 30 m), relative
// to the largest |stf| of that load over the cuts (the midship shear is a near node in head seas), over head-sea
// frequencies around the VBM peak.
double largest_load_difference(const Vessel& vessel) {
  const ModalSections modal(vessel, {});
  const auto weights = weight_distribution(modal.strip().x(), vessel);
  double worst = 0.0;
  for (double omega : {0.4, 0.55, 0.7}) {
    const auto m = modal.response(omega, pi, 0.0);
    const auto s = sectional_loads(modal.strip(), vessel, weights, vessel.cuts, omega, pi, 0.0);
    double shear = 0.0, bending = 0.0;
    for (const auto& load : s.loads) {
      shear = std::max(shear, std::abs(load.vertical_shear));
      bending = std::max(bending, std::abs(load.vertical_bending));
    }
    for (std::size_t c = 0; c < vessel.cuts.size(); ++c) {
      // Modal loads are stored vsf, hsf, tm, vbm, hbm (load_names()).
      worst = std::max(worst, std::abs(m.loads[c][0] - s.loads[c].vertical_shear) / shear);
      worst = std::max(worst, std::abs(m.loads[c][3] - s.loads[c].vertical_bending) / bending);
    }
  }
  return worst;
}

TEST(ModalWeightTable, StationMassesAreTheTables) {
  // The sections' m(x_k) is the table lumped on the stations (table_weight_distribution, its own tests in
  // test_hull_weight_table.cpp), not the default parabola.
  const auto vessel = merchant_with_table();
  const ModalSections modal(vessel, {});
  const auto table = table_weight_distribution(modal.strip().x(), vessel.weights, vessel.mass.mass);
  const auto parabola = default_weight_distribution(modal.strip().x(), vessel.mass);
  double differs = 0.0;
  for (std::size_t k = 0; k < modal.stations().size(); ++k) {
    EXPECT_NEAR(modal.stations()[k].mass, table.mass[k], 1e-9 * table.mass[k]) << k;
    differs = std::max(differs, std::abs(parabola.mass[k] - table.mass[k]) / table.mass[k]);
  }
  EXPECT_GT(differs, 0.1);  // the table is not the parabola: the check above can fail
}

TEST(ModalWeightTable, SectionalLoadsAgreeWithStfAsCloselyAsWithoutATable) {
  const double without = largest_load_difference(build_vessel(merchant_spec()));
  const double with = largest_load_difference(merchant_with_table());
  // Reference: STF's loads with the same table. Measured (largest over cuts, loads and frequencies): 0.20 % without a
  // table, 0.20 % with it (0.68 % both with the least-squares diffraction of test_modal_diffraction.cpp); the sections
  // on the default parabola instead of the table gave 7.7 %.
  EXPECT_LT(without, 0.01);
  EXPECT_LT(with, without + 0.005) << "without a table " << without;
}

}  // namespace
