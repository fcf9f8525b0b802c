// Hydrostatics from stations against closed forms: Journée's Wigley forms (CB, CWP, CM integrated from
// the hull equation, Journée 1992) in the fine limit, a box barge's KB, BM and its GZ curve by the
// wall-sided formula GZ = sin φ (GM + ½ BM tan²φ) (e.g. Rawson & Tupper, Basic Ship Theory, §4), valid
// until the deck edge immerses or the bilge emerges.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "seaway/engine/vessel/hydrostatics.hpp"

namespace {

using namespace seaway::engine;

struct Closed {
  double cb, cwp, cm;
};

// ∫_{-1}^{1}(1−ξ²)(1 + a1ξ² + a2ξ⁴)dξ = 4/3 + 4a1/15 + 4a2/35; ∫_{-1}^{0}(1−ζ²)dζ = 2/3;
// ∫_{-1}^{0}ζ²(1−ζ⁸)dζ = 8/33; ∫_{-1}^{1}(1−ξ²)⁴dξ = 256/315.
Closed wigley_closed_form(const WigleyParameters& p) {
  const double longitudinal = 4.0 / 3.0 + 4.0 * p.a1 / 15.0 + 4.0 * p.a2 / 35.0;
  return {0.5 * (2.0 / 3.0 * longitudinal + p.alpha * 8.0 / 33.0 * 256.0 / 315.0), 0.5 * longitudinal,
          2.0 / 3.0 + p.alpha * 8.0 / 33.0};
}

TEST(Hydrostatics, WigleyFormCoefficientsConverge) {
  for (const auto& [a1, a2, alpha] :
       {std::tuple{0.0, 0.0, 0.0}, std::tuple{0.2, 0.0, 1.0}, std::tuple{0.6, 1.0, 1.0}}) {
    WigleyParameters p;
    p.a1 = a1, p.a2 = a2, p.alpha = alpha;
    const auto exact = wigley_closed_form(p);
    // Trapezoidal rule in x and polygonal sections in z: second order. The error at 2001×2001 is below 1e-6,
    // and quarters with each doubling (checked between 101 and 201).
    const auto fine = compute_hydrostatics(wigley_hull(p, 2001, 2001), 3.0);
    EXPECT_NEAR(fine.cb, exact.cb, 1e-6);
    EXPECT_NEAR(fine.cwp, exact.cwp, 1e-6);
    EXPECT_NEAR(fine.cm, exact.cm, 1e-6);
    const double e101 = std::abs(compute_hydrostatics(wigley_hull(p, 101, 101), 3.0).cb - exact.cb);
    const double e201 = std::abs(compute_hydrostatics(wigley_hull(p, 201, 201), 3.0).cb - exact.cb);
    EXPECT_NEAR(e101 / e201, 4.0, 0.4);
    EXPECT_NEAR(fine.lcb, 0.0, 1e-9);  // fore-aft symmetric
  }
}

TEST(Hydrostatics, WigleyOneMatchesJourneeTable) {
  // Journée (1992) Table 1, Wigley I: CB = 0.561, CWP = 0.693, CM = 0.909 (three decimals).
  WigleyParameters p;
  p.a1 = 0.2, p.a2 = 0.0, p.alpha = 1.0;
  const auto h = compute_hydrostatics(wigley_hull(p, 401, 401), 3.0);
  EXPECT_NEAR(h.cb, 0.561, 5e-4);
  EXPECT_NEAR(h.cwp, 0.693, 5e-4);
  EXPECT_NEAR(h.cm, 0.909, 5e-4);
}

TEST(Hydrostatics, JourneeWigleyVariantsMatchTheReportedDisplacements) {
  // Journée (1992), TU Delft report 909, Table 1: displacement volumes 0.0946, 0.1892, 0.0780, 0.1560 m³ of
  // Wigley I–IV (L = 3 m, T = 0.1875 m; B = 0.3 m for I and III, 0.6 m for II and IV), given to 3–4 digits.
  const double volume[] = {0.0946, 0.1892, 0.0780, 0.1560};
  for (int model = 1; model <= 4; ++model) {
    const auto p = journee_wigley(model);
    const auto h = compute_hydrostatics(wigley_hull(p, 401, 401), p.draft);
    EXPECT_NEAR(h.volume, volume[model - 1], 6e-4 * volume[model - 1]) << "Wigley " << model;
    const auto exact = wigley_closed_form(p);
    EXPECT_NEAR(h.cb, exact.cb, 1e-5) << "Wigley " << model;
    EXPECT_NEAR(h.cm, exact.cm, 1e-5) << "Wigley " << model;
    // Geometric scaling: the coefficients do not depend on the length.
    const auto ship = compute_hydrostatics(wigley_hull(journee_wigley(model, 100.0), 401, 401), 6.25);
    EXPECT_NEAR(ship.cb, h.cb, 1e-12);
    EXPECT_NEAR(ship.volume, h.volume * std::pow(100.0 / 3.0, 3), 1e-9 * ship.volume);
  }
  // Model 0: the classic parabolic hull, CB = 4/9 (the closed form above with a1 = a2 = α = 0).
  const auto parabolic = journee_wigley(0);
  EXPECT_NEAR(compute_hydrostatics(wigley_hull(parabolic, 2001, 2001), parabolic.draft).cb, 4.0 / 9.0, 1e-6);
}

Hull box_barge(double length, double breadth, double depth, double draft) {
  Hull hull;
  hull.length = length;
  for (int idx = 0; idx <= 200; ++idx) {
    Station s;
    s.x = length * (idx / 200.0 - 0.5);
    s.contour.points = {{0.0, -draft}, {0.5 * breadth, -draft}, {0.5 * breadth, depth - draft}};
    hull.stations.push_back(s);
  }
  return hull;
}

TEST(Hydrostatics, BoxBargeClosedForms) {
  const double l = 100, b = 20, d = 12, t = 6, kg = 7;
  const auto h = compute_hydrostatics(box_barge(l, b, d, t), kg);
  EXPECT_NEAR(h.volume, l * b * t, 1e-9);
  EXPECT_NEAR(h.kb, t / 2, 1e-12);
  EXPECT_NEAR(h.bmt, b * b / (12 * t), 1e-12);  // I_T/∇ = (L B³/12)/(L B T)
  // ∫x² b dx by the trapezoidal rule over 201 stations: relative error 2 (h/L)² = 5e-5.
  EXPECT_NEAR(h.bml / (l * l / (12 * t)), 1.0, 1e-4);
  EXPECT_NEAR(h.awp, l * b, 1e-9);
  EXPECT_NEAR(h.gmt, t / 2 + b * b / (12 * t) - kg, 1e-12);
  EXPECT_NEAR(h.cb, 1.0, 1e-12);
}

TEST(Hydrostatics, GzMatchesWallSidedFormula) {
  const double l = 100, b = 20, d = 12, t = 6, kg = 7;
  const double bm = b * b / (12 * t), gm = t / 2 + bm - kg;
  // Wall-sided while tan φ < min(D − T, T)/(B/2) = 0.6, i.e. φ < 30.96°.
  std::vector<double> heel;
  for (double deg : {0.05, 5.0, 15.0, 25.0, 30.0}) heel.push_back(deg * std::numbers::pi / 180.0);
  const auto curve = gz_curve(box_barge(l, b, d, t), kg, heel);
  for (const auto& point : curve) {
    const double exact = std::sin(point.heel) * (gm + 0.5 * bm * std::pow(std::tan(point.heel), 2));
    EXPECT_NEAR(point.gz, exact, 1e-9) << point.heel;
  }
}

TEST(Hydrostatics, GzSmallAngleIsGmForWigley) {
  // Small heel: GZ / sin φ → GM_T of the upright hydrostatics (two independent routes: clipped heeled
  // sections against the waterplane inertia). 1e-3 rad leaves an O(φ²) difference ~1e-6 GM.
  WigleyParameters p;
  p.a1 = 0.2, p.alpha = 1.0;
  const auto hull = wigley_hull(p, 201, 201);
  const auto h = compute_hydrostatics(hull, 3.0);
  const auto curve = gz_curve(hull, 3.0, {1e-3});
  EXPECT_NEAR(curve[0].gz / std::sin(1e-3), h.gmt, 1e-4 * std::abs(h.gmt));
}

}  // namespace

namespace {

TEST(Hydrostatics, ParametricLewisHullReproducesItsParticulars) {
  // The form is built to have CM exactly (midship Lewis section of area CM·B·T), CWP from the waterline
  // ∫(1 − |ξ|^p) = p/(p + 1), CB from the area curve and the LCB from the fore/aft exponents; the stations'
  // trapezoidal rule and polygonal sections leave O(h²) errors (401 stations, 200 segments: < 2e-4).
  seaway::engine::LewisHullParameters p;
  p.length = 120, p.breadth = 18, p.draft = 7, p.depth = 11, p.cb = 0.68, p.cm = 0.97, p.cwp = 0.8, p.lcb = 1.5;
  const auto h = seaway::engine::compute_hydrostatics(seaway::engine::lewis_hull(p, 401, 200), 6.0);
  EXPECT_NEAR(h.breadth, p.breadth, 1e-9);
  EXPECT_NEAR(h.draft, p.draft, 1e-9);
  EXPECT_NEAR(h.cm, p.cm, 2e-4);
  EXPECT_NEAR(h.cwp, p.cwp, 2e-4);
  EXPECT_NEAR(h.cb, p.cb, 2e-4);
  EXPECT_NEAR(h.lcb, p.lcb, 2e-4 * p.length);
}

}  // namespace
