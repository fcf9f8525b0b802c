// The structural bending moment at a cut counts the pressure on the wetted hull forward of the cut only, not on
// the cut face (a surface inside the ship): docs/strip_theory.md "Sectional loads".
//
// Reference, worked by hand (the derivation is in the doc): a wall-sided box barge, length L, beam B, draft T,
// mass ρ B T per unit length, G on the waterline (z_G = 0), free, at zero speed in head waves of wave number
// k → 0. To first order in k the barge follows the wave (X3 = 1, X5 = −ik; the radiation and diffraction
// forces cancel on the relative motion, which vanishes), so the pressure at a body point differs from the
// hydrostatic pressure of the displaced waterline by ρ g (e^{kz} − 1) ζ ≈ ρ g k z ζ. On the bottom that is
// −ρ g k T ζ per unit area, exactly the vertical inertia −ω² ρ B T ζ = −ρ g k B T ζ of each strip: no net
// vertical load anywhere. What remains is the pressure on the vertical bow face, −ρ g k z ζ in x on the
// body, whose moment about the cut point on the waterline, ∫∫ z (−ρ g k z) dA = −ρ g k B T³/3, the aft part
// balances: VBM(x_c) = ρ g k ζ B T³/3 at every cut inside the hull (the eccentric end pressure, as in a
// beam under an eccentric axial load). Without the fix the moment of the same pressure over the cut face is
// counted as well and cancels it: the midship VBM is O(k²) instead.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "seaway/engine/modal/modal_model.hpp"
#include "seaway/engine/strip/sectional_loads.hpp"
#include "wigley_fixture.hpp"

namespace {

using namespace seaway::engine;
using Complex = std::complex<double>;
constexpr double pi = std::numbers::pi;

struct Barge {
  double length = 40.0, beam = 10.0, draft = 4.0, depth = 8.0;  // L/T = 10: the barge pitches with the wave
};

// The box barge as stations of a rectangular half contour (keel on the centre plane, bottom, wall side).
Vessel box_barge(const Barge& b, int stations) {
  Vessel v;
  v.hull.description = "box barge";
  v.hull.length = b.length;
  for (int k = 0; k < stations; ++k) {
    Station st;
    st.x = -0.5 * b.length + b.length * k / (stations - 1);
    st.contour.points = {{0.0, -b.draft}, {0.5 * b.beam, -b.draft}, {0.5 * b.beam, b.depth - b.draft}};
    v.hull.stations.push_back(st);
  }
  v.draft = b.draft;
  v.mass.mass = v.rho * b.length * b.beam * b.draft;
  v.mass.kg = b.draft;  // G on the waterline
  v.mass.zg = 0.0;
  v.mass.kxx = 0.35 * b.beam;
  // kyy of the uniform mass by the loads' trapezoidal rule over the stations (L/√12 up to O(1/n²)), so that
  // the mass matrix and the mass per length agree exactly.
  double second = 0.0;
  for (int k = 1; k < stations; ++k) {
    const double a = v.hull.stations[k - 1].x, c = v.hull.stations[k].x;
    second += 0.5 * (c - a) * (a * a + c * c) / b.length;
  }
  v.mass.kyy = std::sqrt(second);
  v.mass.kzz = v.mass.kyy;
  return v;
}

class BoxBargeInLongWaves : public ::testing::Test {
 protected:
  Barge barge;
  Vessel vessel = box_barge(barge, 41);
  StripModel model{vessel, StripOptions{}};
  // Uniform mass per unit length ρ B T (the free barge's own displacement).
  WeightDistribution weights{model.x(), std::vector<double>(model.x().size(), vessel.rho * barge.beam * barge.draft)};

  Complex vbm(double k, double cut) const {
    const double omega = std::sqrt(k * vessel.g);
    return sectional_loads(model, vessel, weights, {cut}, omega, pi, 0.0).loads[0].vertical_bending;
  }
};

TEST_F(BoxBargeInLongWaves, BendingMomentIsTheEndPressureMoment) {
  // Closed form (header): VBM / (k ζa) → ρ g B T³ / 3 as k → 0, the same at every cut inside the hull. The O(k)
  // coefficient from two wave numbers (Richardson: V(k)/k = a + b k) removes the wave-curvature term.
  const double reference = vessel.rho * vessel.g * barge.beam * std::pow(barge.draft, 3) / 3.0;
  const double k = 0.002 / barge.length;  // kL = 0.002 and 0.004
  for (const double cut : {-0.3 * barge.length, 0.0, 0.1 * barge.length, 0.35 * barge.length}) {
    const Complex a = 2.0 * vbm(k, cut) / k - vbm(2.0 * k, cut) / (2.0 * k);
    EXPECT_NEAR(a.real() / reference, 1.0, 0.005) << "cut " << cut;
    EXPECT_LT(std::abs(a.imag()) / reference, 0.005) << "cut " << cut;
  }
}

TEST_F(BoxBargeInLongWaves, NoLoadsAtTheEnds) {
  // At the end stations the section is the wetted end face, not a cut: the whole barge is in equilibrium.
  const double k = 0.002;
  const double omega = std::sqrt(k * vessel.g);
  const double half = 0.5 * barge.length;
  const auto r = sectional_loads(model, vessel, weights, {-half, half}, omega, pi, 0.0);
  const double scale = vessel.rho * vessel.g * barge.beam * std::pow(barge.draft, 3) / 3.0 * k;
  EXPECT_LT(std::abs(r.loads[0].vertical_bending) / scale, 1e-8);
  EXPECT_LT(std::abs(r.loads[1].vertical_bending) / scale, 1e-8);
}

TEST_F(BoxBargeInLongWaves, ModalTwinHasTheSameEndPressureMoment) {
  // The modal model's frequency-domain twin forms its cut loads from its own station densities (the default
  // weight distribution, uniform here: kyy is the uniform mass's by the trapezoidal rule).
  Vessel v = vessel;
  v.cuts = {-0.3 * barge.length, 0.0, 0.35 * barge.length};
  const ModalSections modal(v, {});
  const double reference = vessel.rho * vessel.g * barge.beam * std::pow(barge.draft, 3) / 3.0;
  const double k = 0.002 / barge.length;
  auto at = [&](double kk, std::size_t c) {
    return modal.response(std::sqrt(kk * vessel.g), pi, 0.0).loads[c][3];
  };
  for (std::size_t c = 0; c < v.cuts.size(); ++c) {
    const Complex a = 2.0 * at(k, c) / k - at(2.0 * k, c) / (2.0 * k);
    EXPECT_NEAR(a.real() / reference, 1.0, 0.005) << "cut " << v.cuts[c];
    EXPECT_LT(std::abs(a.imag()) / reference, 0.005) << "cut " << v.cuts[c];
  }
}

TEST(CutFaceMoment, StfAndModalTwinAgreeOnWigleyThree) {
  // Same stations, mass and definition: in head seas at U = 0 the twin's VBM is STF's to the projection of its
  // diffraction (1.7 % of the peak at most here; the cut-face moment itself is 3.5 % of it).
  auto spec = seaway::test::wigley_spec(0.05);
  spec.wigley = journee_wigley(3);  // examples/wigley3.toml
  Vessel v = build_vessel(spec);
  v.cuts = {-0.75, 0.0, 0.75};
  const StripModel model(v, StripOptions{});
  const auto weights = default_weight_distribution(model.x(), v.mass);
  const ModalSections modal(v, {});
  for (const double beta : {pi}) {
    for (const double omega : {4.5, 5.0, 5.5}) {
      const auto stf = sectional_loads(model, v, weights, v.cuts, omega, beta, 0.0);
      const auto twin = modal.response(omega, beta, 0.0);
      const double peak = std::abs(stf.loads[1].vertical_bending);
      for (std::size_t c = 0; c < v.cuts.size(); ++c) {
        EXPECT_LT(std::abs(twin.loads[c][3] - stf.loads[c].vertical_bending) / peak, 0.02)
            << "beta " << beta << " omega " << omega << " cut " << v.cuts[c];
      }
    }
  }
}

}  // namespace
