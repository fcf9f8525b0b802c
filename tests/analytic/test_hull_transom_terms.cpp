// STF transom terms (Salvesen, Tuck & Faltinsen 1970, the end terms with the aft section's a^A, b^A; StripOptions::
// transom_terms):
//  - a hull with a pointed stern (dry aft station) gets none;
//  - for a hull cut square at x_A = −0.35 L (elliptic sections vanishing at the bow), STF Table 1 plus the transom
//  terms equals the
//    sectional force operator (iω − U ∂/∂x)[−t W] integrated over the length with ∂/∂x taken numerically
//    along the stations, i.e. without the integration by parts that produces Table 1 and its end terms;
//  - without the transom terms the same cut hull misses exactly that end contribution, and the Timman–Newman
//    reversal A_jk(U) = A_kj(−U) of Table 1 no longer holds once they are added (STF: the end terms are not
//    speed-reversal symmetric; the relation is exact only for a hull closed at the stern).

#include <gtest/gtest.h>

#include "wigley_fixture.hpp"

#include <cmath>
#include <complex>
#include <iostream>
#include <numbers>

#include "seaway/engine/vessel/vessel_file.hpp"
#include "seaway/engine/strip/strip_theory.hpp"

namespace {

using namespace seaway::engine;
using Complex = std::complex<double>;

/// Half-elliptic sections b = (B/2) s, T s with s = √(1 − ξ²): every sectional coefficient ∝ s² vanishes
/// smoothly at the bow (a Wigley stem keeps a'22 → ρπT²/2, an end term STF drop). Cut square at ξ_A.
Vessel cut_elliptic(double cut_xi, int stations) {
  VesselSpec spec;
  spec.wigley = {100.0, 10.0, 6.25, 10.0, 0.2, 0.0, 1.0};
  spec.stations = 21;
  spec.points = 21;
  spec.kg = 4.0;
  Vessel vessel = build_vessel(spec);  // mass model unused here; the hull is replaced
  vessel.hull.stations.clear();
  for (int k = 0; k < stations; ++k) {
    const double xi = cut_xi + (1.0 - cut_xi) * k / (stations - 1);
    const double scale = std::sqrt(std::max(0.0, 1.0 - xi * xi));
    Station st;
    st.x = 50.0 * xi;
    if (scale > 0.0) {
      for (int j = 0; j <= 24; ++j) {
        const double angle = 0.5 * std::numbers::pi * j / 24;  // keel → waterline
        st.contour.points.push_back({5.0 * scale * std::sin(angle), -6.25 * scale * std::cos(angle)});
      }
      st.contour.points.push_back({5.0 * scale, 3.75});
    } else {
      st.contour.points = {{0.0, 0.0}, {0.0, 3.75}};
    }
    vessel.hull.stations.push_back(st);
  }
  return vessel;
}

Vessel cut_wigley(double cut_fraction, int stations) {
  VesselSpec spec;
  spec.wigley = {100.0, 10.0, 6.25, 10.0, 0.2, 0.0, 1.0};
  spec.stations = stations;
  spec.points = 21;
  spec.kg = 4.0;
  Vessel vessel = build_vessel(spec);
  if (cut_fraction > -0.5) {
    std::vector<Station> kept;
    for (const auto& s : vessel.hull.stations) {
      if (s.x >= cut_fraction * vessel.hull.length - 1e-9) kept.push_back(s);
    }
    vessel.hull.stations = kept;
  }
  return vessel;
}

StripModel model_of(const Vessel& vessel, bool transom) {
  StripOptions options;
  options.panels_per_side = 8;
  options.transom_terms = transom;
  return StripModel(vessel, options);
}

TEST(HullTransomTerms, PointedSternHasNone) {
  const Vessel vessel = cut_wigley(-1.0, 41);
  const auto with = model_of(vessel, true), without = model_of(vessel, false);
  const auto sections = with.sections(0.8);
  const auto a = with.coefficients(sections, 0.8, 5.0), b = without.coefficients(sections, 0.8, 5.0);
  EXPECT_EQ((a.added_mass - b.added_mass).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((a.damping - b.damping).cwiseAbs().maxCoeff(), 0.0);
}

// The operator form, integrated directly: modes sway, heave, roll, pitch, yaw (indices 1..5).
struct Direct {
  Matrix6d a = Matrix6d::Zero(), b = Matrix6d::Zero();
};

Direct direct_operator(const StripModel& model, const std::vector<SectionSolution>& sections, double w, double u) {
  const auto& x = model.x();
  const std::size_t n = x.size();
  const Complex i(0.0, 1.0);
  const auto t = [&](double a, double b) { return Complex(a, -b / w); };
  Direct out;
  for (int mode = 1; mode < 6; ++mode) {
    // Sectional momenta p = −T·velocity (sway, heave, roll) for a unit amplitude of `mode`.
    std::vector<std::array<Complex, 3>> p(n, {Complex{}, Complex{}, Complex{}});
    for (std::size_t k = 0; k < n; ++k) {
      const int s = model.solver_of_station()[k];
      if (s < 0) continue;
      const auto& c = sections[static_cast<std::size_t>(s)].coefficients;
      Complex sway_v{}, heave_v{}, roll_v{};
      if (mode == 1) sway_v = i * w;
      if (mode == 2) heave_v = i * w;
      if (mode == 3) roll_v = i * w;
      if (mode == 4) heave_v = u - i * w * x[k];
      if (mode == 5) sway_v = i * w * x[k] - u;
      p[k] = {-(t(c.a22, c.b22) * sway_v + t(c.a24, c.b24) * roll_v), -t(c.a33, c.b33) * heave_v,
              -(t(c.a24, c.b24) * sway_v + t(c.a44, c.b44) * roll_v)};
    }
    // f = iω p − U ∂p/∂x, ∂/∂x by second-order differences (uniform stations).
    const double h = x[1] - x[0];
    std::array<Complex, 5> force{};  // F2, F3, F4, F5, F6
    for (std::size_t k = 0; k < n; ++k) {
      std::array<Complex, 3> dp{};
      for (int j = 0; j < 3; ++j) {
        if (k == 0) {
          dp[j] = (-3.0 * p[0][j] + 4.0 * p[1][j] - p[2][j]) / (2.0 * h);
        } else if (k + 1 == n) {
          dp[j] = (3.0 * p[n - 1][j] - 4.0 * p[n - 2][j] + p[n - 3][j]) / (2.0 * h);
        } else {
          dp[j] = (p[k + 1][j] - p[k - 1][j]) / (2.0 * h);
        }
      }
      const double weight = (k == 0 || k + 1 == n) ? 0.5 * h : h;
      std::array<Complex, 3> f{};
      for (int j = 0; j < 3; ++j) f[j] = i * w * p[k][j] - u * dp[j];
      force[0] += weight * f[0];
      force[1] += weight * f[1];
      force[2] += weight * f[2];
      force[3] += -weight * x[k] * f[1];  // M5 = −∫ x f3 (pitch bow down)
      force[4] += weight * x[k] * f[0];   // M6 = ∫ x f2 (yaw bow to port)
    }
    for (int row = 1; row < 6; ++row) {
      const Complex value = force[static_cast<std::size_t>(row - 1)];
      out.a(row, mode) = value.real() / (w * w);  // F = (ω² A − iω B) η
      out.b(row, mode) = -value.imag() / w;
    }
  }
  return out;
}

TEST(HullTransomTerms, EqualTheUnintegratedOperatorOnACutHull) {
  const Vessel vessel = cut_elliptic(-0.7, 681);  // stations every 0.25 m, transom at x = −35 m
  const auto with = model_of(vessel, true), without = model_of(vessel, false);
  ASSERT_GE(with.solver_of_station().front(), 0);  // the aft station is immersed: a real transom
  const double w = 0.8, u = 5.0;
  const auto sections = with.sections(w);
  const auto stf = with.coefficients(sections, w, u);
  const auto plain = without.coefficients(sections, w, u);
  const auto direct = direct_operator(with, sections, w, u);
  double worst = 0.0, worst_plain = 0.0;
  for (int r = 1; r < 6; ++r) {
    for (int c = 1; c < 6; ++c) {
      // Scale per entry: the entry's magnitude in the operator form, floored by the diagonal sizes (lever arms
      // of 1 m), so structurally zero couplings are checked against rounding only.
      const double scale =
          std::max({std::abs(direct.a(r, c)), 1e-3 * std::sqrt(std::abs(direct.a(r, r) * direct.a(c, c)))});
      const double scale_b =
          std::max({std::abs(direct.b(r, c)), 1e-3 * std::sqrt(std::abs(direct.b(r, r) * direct.b(c, c)))});
      // Discretisation of the numerical derivative and the trapezoidal rule near the bow (s = √(1 − ξ²)): the
      // worst A error is 1.4e-3 at 341 stations and 5.8e-4 at 681 (h = 0.125 m), asserted at 2e-3.
      EXPECT_NEAR(stf.added_mass(r, c), direct.a(r, c), 2e-3 * scale) << r << c;
      EXPECT_NEAR(stf.damping(r, c), direct.b(r, c), 2e-3 * scale_b) << r << c;
      worst = std::max(worst, std::abs(stf.added_mass(r, c) - direct.a(r, c)) / scale);
      worst_plain = std::max(worst_plain, std::abs(plain.added_mass(r, c) - direct.a(r, c)) / scale);
    }
  }
  std::cout << "cut hull: worst relative A error with transom terms " << worst << ", without " << worst_plain << "\n";
  // Without them the cut hull is wrong by far more than the discretisation error.
  EXPECT_GT(worst_plain, 50.0 * worst);
  // Timman–Newman reversal no longer holds with the end terms (it does for Table 1 alone).
  const auto reverse = with.coefficients(sections, w, -u);
  EXPECT_GT(std::abs(stf.added_mass(2, 4) - reverse.added_mass(4, 2)), 1e-3 * std::abs(stf.added_mass(2, 4)));
  const auto reverse_plain = without.coefficients(sections, w, -u);
  EXPECT_NEAR(plain.added_mass(2, 4), reverse_plain.added_mass(4, 2), 1e-12 * std::abs(plain.added_mass(2, 4)));
}

}  // namespace
