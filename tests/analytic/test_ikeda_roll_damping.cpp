// Ikeda's viscous roll damping components (engine/include/seaway/engine/strip/ikeda_roll_damping.hpp; issue 3
// "Viscous roll damping", issue 5 "Other forces"). References, cited at each check:
// [H81]   Himeno 1981, "Prediction of ship roll damping — state of the art", Univ. Michigan NA&ME report 239.
// [IHT78] Ikeda, Himeno & Tanaka 1978, "A prediction method for ship roll damping", Univ. Osaka Pref. report 00405.
// [ITTC]  ITTC Recommended Procedure 7.5-02-07-04.5 (2011), "Numerical estimation of roll damping", §2.2.
// [KMI09] Kawahara, Maekawa & Ikeda 2009, "A simple prediction formula of roll damping of conventional cargo
//         ships on the basis of Ikeda's method and its limitation" (Proc. STAB 2009; J. Ship Technology Research),
//         the regression of Ikeda's method over a systematic series of cargo-ship forms.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "seaway/engine/vessel/vessel_file.hpp"
#include "seaway/engine/vessel/hydrostatics.hpp"
#include "seaway/engine/strip/ikeda_roll_damping.hpp"
#include "seaway/engine/modal/modal_model.hpp"
#include "seaway/engine/strip/strip_theory.hpp"
#include "test_modal_fixture.hpp"

namespace {

using namespace seaway;
constexpr double pi = std::numbers::pi;

engine::VesselSpec merchant_spec(int stations = 25) {
  auto spec = engine::read_vessel_file(std::string(SEAWAY_SOURCE_DIR) + "/examples/merchant_lewis.toml");
  spec.stations = stations;
  spec.roll_linear = 0.0;
  spec.roll_model = engine::RollDampingModel::ikeda;
  spec.ikeda.bilge_keel_breadth = 0.4;  // b_BK/B = 0.022
  spec.ikeda.bilge_keel_length = 36.0;  // l_BK/L = 0.3
  return spec;
}

// The roll natural frequency of the strip model at zero speed (a'44 at ω_n) and the critical damping there.
struct RollNatural {
  double omega = 0, inertia = 0, critical = 0;
};
RollNatural roll_natural(const engine::StripModel& strip) {
  const double i44 = strip.mass_matrix()(3, 3), c44 = strip.restoring()(3, 3);
  RollNatural r;
  r.omega = std::sqrt(c44 / i44);
  for (int it = 0; it < 30; ++it) r.omega = std::sqrt(c44 / (i44 + strip.coefficients(r.omega, 0.0).added_mass(3, 3)));
  r.inertia = i44 + strip.coefficients(r.omega, 0.0).added_mass(3, 3);
  r.critical = 2.0 * std::sqrt(r.inertia * c44);
  return r;
}

// [KMI09] eqs. for the eddy and bilge-keel parts, nondimensional B̂ = B/(ρ∇B²) √(B/2g) at ω̂ = ω √(B/2g), φa in
// degrees where the regression takes degrees; OG/d positive downward as in Ikeda's method.
struct Regression {
  double eddy = 0, bilge_keel = 0;
};
Regression kawahara(double cb, double cm, double bd, double ogd, double phi_deg, double lbkl, double bbkb,
                    double omega_hat) {
  Regression r;
  const double fe1 = (-0.0182 * cb + 0.0155) * std::pow(bd - 1.8, 3);
  const double fe2 = -79.414 * std::pow(cb, 4) + 215.695 * std::pow(cb, 3) - 215.883 * cb * cb + 93.894 * cb - 14.848;
  const double be1 = (3.98 * cb - 5.1525) * (-0.2 * bd + 1.6) * ogd *
                     ((0.9717 * cb * cb - 1.55 * cb + 0.723) * ogd + 0.04567 * cb + 0.9408);
  const double be2 = (0.25 * ogd + 0.95) * ogd - 219.2 * std::pow(cb, 3) + 443.7 * cb * cb - 283.3 * cb + 59.6;
  const double be3 = -15.0 * cb * bd + 46.5 * cb + 11.2 * bd - 28.6;
  const double cr = (fe1 + fe2) * std::exp(be1 + be2 * std::pow(cm, be3));
  r.eddy = 4.0 * omega_hat * phi_deg * pi / 180.0 / (3.0 * pi * cb * std::pow(bd, 3)) * cr;
  const double fbk1 = (-0.3651 * cb + 0.3907) * std::pow(bd - 2.83, 2) - 2.21 * cb + 2.632;
  const double fbk2 = 0.00255 * phi_deg * phi_deg + 0.122 * phi_deg + 0.4794;
  const double fbk3 =
      (-0.8913 * bbkb * bbkb - 0.0733 * bbkb) * lbkl * lbkl + (5.2857 * bbkb * bbkb - 0.01185 * bbkb + 0.00189) * lbkl;
  const double bbk1 =
      (5.0 * bbkb + 0.3 * bd - 0.2 * lbkl + 0.00125 * phi_deg * phi_deg - 0.0425 * phi_deg - 1.86) * ogd;
  const double bbk2 = -15.0 * bbkb + 1.2 * cb - 0.1 * bd - 0.0657 * ogd * ogd + 0.0586 * ogd + 1.6164;
  const double bbk3 = 2.5 * ogd + 15.75;
  r.bilge_keel = fbk1 * fbk2 * fbk3 * std::exp(bbk1 + bbk2 * std::pow(cm, bbk3)) * omega_hat;
  return r;
}

TEST(IkedaRollDamping, FrictionIsKatosFormulaWithTamiyasSpeedFactor) {
  const auto vessel = engine::build_vessel(merchant_spec());
  const engine::IkedaRollDamping ikeda(vessel);
  const auto h = engine::compute_hydrostatics(vessel.hull, vessel.mass.kg);
  // The wetted surface of the stations against the estimate S = L(1.7 d + C_B B) of [ITTC] §2.2.3 (6.3 % apart
  // for this Lewis hull).
  EXPECT_NEAR(ikeda.wetted_surface() / (h.length * (1.7 * h.draft + h.cb * h.breadth)), 1.0, 0.1);
  // Hand calculation in the skin-friction form of [H81] / [ITTC] §2.2.3: B_F0 = (4/3π) ρ S r_f³ φa ω C_f with
  // Kato's C_f = 1.328 Re^−½ + 0.014 Re^−0.114, Re = 0.512 (r_f φa)² ω/ν; the module uses Himeno's rearranged
  // 0.787 ρ S r_f² √(ων)[1 + 0.00814 (r_f² φa² ω/ν)^0.386], equal to it within the rounding of 0.787 and 0.00814.
  const double rho = 1025.0, nu = 1.19e-6, s = ikeda.wetted_surface(), rf = ikeda.friction_radius();
  for (double phi : {0.05, 0.17, 0.35}) {
    for (double w : {0.2, 0.5}) {
      const double re = 0.512 * rf * rf * phi * phi * w / nu;
      const double cf = 1.328 / std::sqrt(re) + 0.014 * std::pow(re, -0.114);
      const double hand = 4.0 / (3.0 * pi) * rho * s * rf * rf * rf * phi * w * cf;
      EXPECT_NEAR(ikeda.components(w, phi, 0.0).friction.equivalent(w, phi) / hand, 1.0, 2e-3) << phi << " " << w;
    }
  }
  // r_f = ((0.887 + 0.145 C_B) S/L − 2 OG)/π with OG = −z_G.
  EXPECT_NEAR(rf, ((0.887 + 0.145 * h.cb) * s / h.length + 2.0 * vessel.mass.zg) / pi, 1e-12 * rf);
  // The laminar part is linear (independent of φa), the turbulent part carried as quadratic.
  EXPECT_EQ(ikeda.components(0.3, 0.1, 0.0).friction.linear, ikeda.components(0.3, 0.3, 0.0).friction.linear);
  // Tamiya's factor 1 + 4.1 U/(ωL) ([H81]; seed 002 eq. 39).
  for (double u : {2.0, 7.716}) {
    const double w = 0.3, phi = 0.17;
    EXPECT_NEAR(ikeda.components(w, phi, u).friction.equivalent(w, phi) /
                    ikeda.components(w, phi, 0.0).friction.equivalent(w, phi),
                1.0 + 4.1 * u / (w * h.length), 1e-12);
  }
  // B_F ∝ S at U = 0: the same sections on twice the length (S/L, C_B, OG unchanged) give twice the damping.
  auto stretched = vessel;
  stretched.hull.length *= 2.0;
  for (auto& station : stretched.hull.stations) station.x *= 2.0;
  const engine::IkedaRollDamping longer(stretched);
  EXPECT_NEAR(longer.wetted_surface() / s, 2.0, 1e-9);
  EXPECT_NEAR(longer.components(0.3, 0.17, 0.0).friction.equivalent(0.3, 0.17) /
                  ikeda.components(0.3, 0.17, 0.0).friction.equivalent(0.3, 0.17),
              2.0, 1e-9);
}

TEST(IkedaRollDamping, FrictionRadiusSignFollowsTheGeometry) {
  // The sign of OG in r_f (the point of conflict between secondary sources, docs/strip_theory.md): r_f is the mean
  // distance from the roll axis to the hull surface, so lowering G into the hull must shrink it. Brute force: the
  // girth-mean distance from G to the midship contour for G at the waterline and 1 m lower.
  const auto vessel = engine::build_vessel(merchant_spec());
  const auto& mid = vessel.hull.stations[vessel.hull.stations.size() / 2].contour;
  const auto wet = engine::wetted_contour(mid);
  auto mean_distance = [&](double zg) {
    double sum = 0, length = 0;
    for (std::size_t i = 1; i < wet.points.size(); ++i) {
      const double dl = std::hypot(wet.points[i].y - wet.points[i - 1].y, wet.points[i].z - wet.points[i - 1].z);
      const double ym = 0.5 * (wet.points[i].y + wet.points[i - 1].y),
                   zm = 0.5 * (wet.points[i].z + wet.points[i - 1].z);
      sum += std::hypot(ym, zm - zg) * dl, length += dl;
    }
    return sum / length;
  };
  const double slope = mean_distance(-1.0) - mean_distance(0.0);  // per metre of OG increase (G lower)
  EXPECT_LT(slope, 0.0);
  // The formula's slope −2/π per metre has the same sign and size (the brute-force slope of this section).
  EXPECT_NEAR(slope / (-2.0 / pi), 1.0, 0.5) << slope;
}

TEST(IkedaRollDamping, EddyMakingLimitsAndRegression) {
  // A circular section rolling about its centre sheds no eddies: C_R ≈ 0 ([IHT78]: C_P → 0 at γ = 1).
  EXPECT_LT(engine::eddy_coefficient(1.0, pi / 4.0, 0.0, 1.0), 2e-3);
  // A full section with a small bilge radius makes far more eddies than a well-rounded one.
  EXPECT_GT(engine::eddy_coefficient(1.3, 0.99, 0.0, 0.1), 2.0 * engine::eddy_coefficient(1.3, 0.9, 0.0, 0.6));
  const auto vessel = engine::build_vessel(merchant_spec());
  const engine::IkedaRollDamping ikeda(vessel);
  const auto h = engine::compute_hydrostatics(vessel.hull, vessel.mass.kg);
  const double w = 0.285, phi = 10.0 * pi / 180.0;
  // Purely quadratic (B_E ∝ ω φa at zero speed).
  const auto zero = ikeda.components(w, phi, 0.0).eddy;
  EXPECT_EQ(zero.linear, 0.0);
  // The forward-speed reduction (0.04K)²/(1 + (0.04K)²), K = ωL/U ([IHT78]; seed 002 eq. 40): exact and
  // decreasing with speed.
  double previous = zero.quadratic;
  for (double u : {1.0, 4.0, 7.716, 12.0}) {
    const double k = 0.04 * w * h.length / u;
    const double e = ikeda.components(w, phi, u).eddy.quadratic;
    EXPECT_NEAR(e / zero.quadratic, k * k / (1.0 + k * k), 1e-12);
    EXPECT_LT(e, previous);
    previous = e;
  }
  // Against [KMI09]'s regression of Ikeda's method for this hull's C_B, C_M, B/d, OG/d: within a factor 2 (the
  // eddy component hinges on the section shapes at the ends, which the regression's series does not share; measured
  // ratio 0.54).
  const double nd = std::sqrt(h.breadth / (2.0 * 9.80665)) / (1025.0 * h.volume * h.breadth * h.breadth);
  const auto reg = kawahara(h.cb, h.cm, h.breadth / h.draft, ikeda.og() / h.draft, 10.0, 0.3, 0.4 / h.breadth,
                            w * std::sqrt(h.breadth / (2.0 * 9.80665)));
  const double ratio = zero.equivalent(w, phi) * nd / reg.eddy;
  EXPECT_GT(ratio, 0.5) << ratio;
  EXPECT_LT(ratio, 2.0) << ratio;
}

TEST(IkedaRollDamping, LiftVanishesAtRestAndFollowsIkedasFormula) {
  const auto vessel = engine::build_vessel(merchant_spec());
  const engine::IkedaRollDamping ikeda(vessel);
  const auto h = engine::compute_hydrostatics(vessel.hull, vessel.mass.kg);
  EXPECT_EQ(ikeda.components(0.3, 0.17, 0.0).lift.linear, 0.0);
  // Hand calculation of [IHT78] / [ITTC] §2.2.2 for this hull (C_M = 0.97: κ = 0.1), OG = −0.2 m: linear in U and
  // independent of ω and φa.
  const double u = 7.716, d = h.draft, og = ikeda.og();
  const double kn = 2.0 * pi * d / h.length + 0.1 * (4.1 * h.breadth / h.length - 0.045);
  const double hand = 0.5 * 1025.0 * h.length * d * u * kn * 0.3 * d * 0.5 * d *
                      (1.0 - 1.4 * og / (0.5 * d) + 0.7 * og * og / (0.15 * d * d));
  EXPECT_NEAR(ikeda.components(0.3, 0.17, u).lift.linear / hand, 1.0, 1e-12);
  EXPECT_EQ(ikeda.components(0.5, 0.05, u).lift.linear, ikeda.components(0.3, 0.17, u).lift.linear);
  EXPECT_EQ(ikeda.components(0.3, 0.17, u).lift.quadratic, 0.0);
}

TEST(IkedaRollDamping, HullPressureIntegralsMatchTheGirthIntegration) {
  // [IHT78]/[H81]'s closed forms A, B against a direct girth integration of their pressure model on a section with
  // a flat bottom, a round bilge of radius m1 d and a vertical side (lengths in units of d, G at depth m2): the
  // moment arm of the normal pressure about G, positive on the bottom side of the keel root (45° on the bilge) and
  // negated on the side; A: unit pressure over the girth S0 either side of the root; B: pressure growing linearly
  // from 0 at the centre line and at the waterline to 1 at the root. A is exact (0.414 = √2 − 1), B holds m5, m6,
  // Ikeda's fits of the bilge-arc parts (measured within 0.1 %).
  for (const auto& [h0, m1, m2, s0] : {std::tuple{1.3, 0.2, -0.1, 0.5}, std::tuple{1.5, 0.3, 0.0, 0.2},
                                       std::tuple{1.0, 0.1, 0.2, 0.04}, std::tuple{1.8, 0.4, -0.3, 0.9}}) {
    const double m3 = 1.0 - m1 - m2, m4 = h0 - m1;
    const double arc = 0.5 * pi * m1, total = m4 + arc + (1.0 - m1), root = m4 + 0.25 * pi * m1;
    auto cross = [&](double s) {  // (P − G) × n at girth s from the centre line
      if (s < m4) return s;
      if (s < m4 + arc) {
        const double t = (s - m4) / m1;
        return m4 * std::cos(t) - m3 * std::sin(t);
      }
      const double depth = 1.0 - m1 - (s - m4 - arc);
      return -(depth - m2);
    };
    const int n = 200000;
    double a = 0.0, b = 0.0;
    for (int i = 0; i < n; ++i) {
      const double s = (i + 0.5) * total / n, ds = total / n;
      const double arm = s < root ? cross(s) : -cross(s);
      if (std::abs(s - root) < s0) a += arm * ds;
      b += (s < root ? s / root : (total - s) / (total - root)) * arm * ds;
    }
    const auto ints = engine::hull_pressure_integrals(h0, m1, m2, s0);
    EXPECT_NEAR(ints.a / a, 1.0, 1e-3) << h0 << " " << m1 << " " << m2 << " " << s0;
    EXPECT_NEAR(ints.b / b, 1.0, 5e-3) << h0 << " " << m1 << " " << m2 << " " << s0;
  }
}

TEST(IkedaRollDamping, BilgeKeelsVanishWithoutBreadthAndMatchTheRegression) {
  auto spec = merchant_spec();
  spec.ikeda.bilge_keel_breadth = 0.0, spec.ikeda.bilge_keel_length = 0.0;
  const auto bare = engine::IkedaRollDamping(engine::build_vessel(spec)).components(0.3, 0.17, 0.0);
  EXPECT_EQ(bare.bilge_keel_normal.equivalent(0.3, 0.17), 0.0);
  EXPECT_EQ(bare.bilge_keel_pressure.equivalent(0.3, 0.17), 0.0);
  const auto vessel = engine::build_vessel(merchant_spec());
  const engine::IkedaRollDamping ikeda(vessel);
  const auto h = engine::compute_hydrostatics(vessel.hull, vessel.mass.kg);
  // Shrinking the keel breadth lets the normal-force part tend to zero (B_BKN ~ b at small b). The hull-pressure
  // part of [IHT78] does not: its C_p⁺ = 1.2 and the −1.2 of C_p⁻ leave (4/3π) ρ r² d² ω φa f² 1.2 (A + B) as
  // b → 0 (the fit is for keels of b/B ≈ 0.01-0.06); the component is zero only without keels, as above.
  spec.ikeda.bilge_keel_breadth = 1e-4, spec.ikeda.bilge_keel_length = 36.0;
  const auto tiny = engine::IkedaRollDamping(engine::build_vessel(spec)).components(0.3, 0.17, 0.0);
  const auto full = ikeda.components(0.3, 0.17, 0.0);
  EXPECT_LT(tiny.bilge_keel_normal.equivalent(0.3, 0.17), 1e-3 * full.bilge_keel_normal.equivalent(0.3, 0.17));
  EXPECT_LT(tiny.bilge_keel_pressure.equivalent(0.3, 0.17), full.bilge_keel_pressure.equivalent(0.3, 0.17));
  EXPECT_GT(tiny.bilge_keel_pressure.equivalent(0.3, 0.17), 0.3 * full.bilge_keel_pressure.equivalent(0.3, 0.17));
  // The keel root distance at midship against Ikeda's closed form for a round bilge, r_b = d √((H0 − 0.293 R/d)² +
  // (1 − OG/d − 0.293 R/d)²) ([H81]), with R the station's area-equivalent radius (the Lewis midship section is close
  // to a round-bilge rectangle: within 2 %).
  const auto& mid = ikeda.stations()[ikeda.stations().size() / 2];
  const double d = mid.draft, h0 = 0.5 * mid.breadth / d, rd = mid.bilge_radius / d;
  const double rb = d * std::hypot(h0 - 0.293 * rd, 1.0 - ikeda.og() / d - 0.293 * rd);
  EXPECT_NEAR(mid.keel_distance / rb, 1.0, 0.02) << mid.keel_distance << " " << rb;
  // Against [KMI09]'s regression of Ikeda's bilge-keel component (normal force + hull pressure) for l_BK/L = 0.3,
  // b_BK/B = 0.022, φa = 10°: within 25 % (measured ratio 0.89).
  const double w = 0.285, phi = 10.0 * pi / 180.0;
  const double nd = std::sqrt(h.breadth / (2.0 * 9.80665)) / (1025.0 * h.volume * h.breadth * h.breadth);
  const auto reg = kawahara(h.cb, h.cm, h.breadth / h.draft, ikeda.og() / h.draft, 10.0, 0.3, 0.4 / h.breadth,
                            w * std::sqrt(h.breadth / (2.0 * 9.80665)));
  const auto k = ikeda.components(w, phi, 0.0);
  const double ratio =
      (k.bilge_keel_normal.equivalent(w, phi) + k.bilge_keel_pressure.equivalent(w, phi)) * nd / reg.bilge_keel;
  EXPECT_NEAR(ratio, 1.0, 0.25) << ratio;
}

TEST(IkedaRollDamping, TotalForTheMerchantShipIsAFewPercentOfCritical) {
  // examples/merchant_lewis.toml with bilge keels 36 m × 0.4 m, φa = 10° at the roll natural frequency. At zero
  // speed the viscous total against [KMI09]'s regression of Ikeda's method (friction by the same Kato formula,
  // eddy and bilge keels by the regression): within 30 % (measured 0.83). The bounds on the equivalent fraction
  // (with the strip theory's wave damping) are the "a few % of critical" (1-6 % at rest, below 15 % at
  // speed); at the service speed (15 kn, Fn 0.22) the lift term makes it grow.
  const auto vessel = engine::build_vessel(merchant_spec());
  const engine::IkedaRollDamping ikeda(vessel);
  const engine::StripModel strip(vessel, {});
  const auto h = engine::compute_hydrostatics(vessel.hull, vessel.mass.kg);
  const auto n = roll_natural(strip);
  const double phi = 10.0 * pi / 180.0, w = n.omega;
  const auto rest = ikeda.components(w, phi, 0.0);
  const double nd = std::sqrt(h.breadth / (2.0 * 9.80665)) / (1025.0 * h.volume * h.breadth * h.breadth);
  const auto reg = kawahara(h.cb, h.cm, h.breadth / h.draft, ikeda.og() / h.draft, 10.0, 0.3, 0.4 / h.breadth,
                            w * std::sqrt(h.breadth / (2.0 * 9.80665)));
  const double viscous = rest.total().equivalent(w, phi);
  const double regression = rest.friction.equivalent(w, phi) + (reg.eddy + reg.bilge_keel) / nd;
  EXPECT_NEAR(viscous / regression, 1.0, 0.3) << viscous << " " << regression;
  const double u = 15.0 * 1852.0 / 3600.0;
  const auto service = ikeda.components(w, phi, u);
  const double wave = strip.coefficients(w, u).damping(3, 3);
  const double zeta0 = (viscous + strip.coefficients(w, 0.0).damping(3, 3)) / n.critical;
  const double zeta = (service.total().equivalent(w, phi) + wave) / n.critical;
  std::printf("merchant + bilge keels, omega_n = %.4f rad/s (T = %.2f s), phi_a = 10 deg, critical %.4g N m s\n", w,
              2 * pi / w, n.critical);
  for (const auto& [name, part] :
       {std::pair{"friction", service.friction}, std::pair{"eddy", service.eddy}, std::pair{"lift", service.lift},
        std::pair{"bk_normal", service.bilge_keel_normal}, std::pair{"bk_pressure", service.bilge_keel_pressure}}) {
    std::printf("  15 kn %-12s B1 %.4g  B2 %.4g  B_eq %.4g  zeta %.5f\n", name, part.linear, part.quadratic,
                part.equivalent(w, phi), part.equivalent(w, phi) / n.critical);
  }
  std::printf("  wave (strip) %.4g zeta %.5f; total zeta %.4f at 15 kn, %.4f at rest\n", wave, wave / n.critical, zeta,
              zeta0);
  EXPECT_GT(zeta0, 0.01);
  EXPECT_LT(zeta0, 0.06);
  EXPECT_GT(zeta, zeta0);
  EXPECT_LT(zeta, 0.15);
}

TEST(IkedaRollDamping, RollRaoAtResonanceIsFiniteAndFallsWithWaveAmplitude) {
  // Beam seas at zero speed through the roll resonance: with Ikeda's damping linearised at the roll amplitude
  // ζa |X4|, the peak is finite and a larger wave gives a larger equivalent damping, so a lower RAO peak.
  const auto vessel = engine::build_vessel(merchant_spec(21));
  std::vector<double> peaks;
  for (double amplitude : {0.25, 1.0, 2.0}) {
    engine::StripOptions options;
    options.wave_amplitude = amplitude;
    const engine::StripModel strip(vessel, options);
    double peak = 0.0, at = 0.0;
    for (double w = 0.24; w <= 0.33; w += 0.0025) {
      const auto r = strip.response(w, 0.5 * pi, 0.0);
      const double x4 = std::abs(r.rao(3));
      if (x4 > peak) peak = x4, at = w;
    }
    std::printf("wave amplitude %.2f m: roll RAO peak %.4f rad/m (%.2f deg at this amplitude) at %.4f rad/s\n",
                amplitude, peak, peak * amplitude * 180 / pi, at);
    EXPECT_TRUE(std::isfinite(peak));
    peaks.push_back(peak);
  }
  EXPECT_GT(peaks[0], peaks[1]);
  EXPECT_GT(peaks[1], peaks[2]);
}

TEST(IkedaRollDamping, TimeDomainDecayFollowsTheComponents) {
  // seaway's modal time-domain model released from 10° roll in calm water at U = 0, with Ikeda's damping as its
  // B1 φ̇ + B2 |φ̇| φ̇ (ModalSections at ω_n and the reference amplitude 10°). Energy balance per cycle gives the
  // amplitude decay dφa/dt = −(α + β φa) φa with α = (B_w + B1)/(2 I), β = (8/3π) ω B2/(2 I), solved as
  // 1/φa(t) = (1/φ0 + β/α) e^{αt} − β/α; the peaks must follow it (I = C44/ω² from the measured period, B_w the
  // twin's wave damping at ω).
  auto spec = merchant_spec(21);
  spec.speed = 0.0;
  const auto vessel = engine::build_vessel(spec);
  const engine::IkedaRollDamping ikeda(vessel);
  engine::ModalSimulatorOptions options;
  options.initial.assign(12, 0.0);
  const double phi0 = 10.0 * pi / 180.0;
  options.initial[3] = phi0;
  const engine::ModalSimulator sim(vessel, 0.0, options);
  const auto& sections = sim.sections();
  // The time-domain coefficients are Ikeda's at (ω_n, 10°).
  engine::RunSettings settings;
  settings.dt = 0.05;
  settings.duration = 160.0;
  settings.ramp = 1.0;
  auto ws = sim.make_workspace();
  const auto result = sim.run_regular(1e-12, 0.5, pi, settings, {{"roll"}}, *ws);
  ASSERT_EQ(result.status, engine::RunStatus::completed);
  const auto& x = result.series[0];
  std::vector<double> t, peaks;
  for (std::size_t j = 1; j + 1 < x.size(); ++j) {
    if (x[j] > x[j - 1] && x[j] >= x[j + 1] && x[j] > 0.0) {
      // parabolic peak
      const double a = 0.5 * (x[j + 1] + x[j - 1]) - x[j], b = 0.5 * (x[j + 1] - x[j - 1]);
      t.push_back((double(j) - b / (2.0 * a)) * settings.dt);
      peaks.push_back(x[j] - b * b / (4.0 * a));
    }
  }
  ASSERT_GE(peaks.size(), 5u);
  const double period = (t.back() - t.front()) / double(t.size() - 1), w = 2.0 * pi / period;
  const double inertia = sections.restoring()(3, 3) / (w * w);
  const double wave = sections.response(w, 0.5 * pi, 0.0).damping(3, 3);
  const auto parts = ikeda.components(w, phi0, 0.0).total();
  std::printf("decay: period %.3f s, B1 %.4g (ModalSections %.4g), B2 %.4g (%.4g), B_w %.4g\n", period, parts.linear,
              sections.roll_damping_linear(), parts.quadratic, sections.roll_damping_quadratic(), wave);
  // ModalSections carries Ikeda's split at its own ω_n (within 2 % of the decay's ω: a'44 and the nonlinear GZ).
  EXPECT_NEAR(sections.roll_damping_linear() / parts.linear, 1.0, 0.05);
  EXPECT_NEAR(sections.roll_damping_quadratic() / parts.quadratic, 1.0, 0.05);
  const double alpha = (wave + sections.roll_damping_linear()) / (2.0 * inertia);
  const double beta = 8.0 / (3.0 * pi) * w * sections.roll_damping_quadratic() / (2.0 * inertia);
  for (std::size_t i = 1; i < peaks.size(); ++i) {
    const double dt = t[i] - t[0];
    const double predicted = 1.0 / ((1.0 / peaks[0] + beta / alpha) * std::exp(alpha * dt) - beta / alpha);
    std::printf("  peak %zu at %.2f s: %.5f rad, predicted %.5f\n", i, t[i], peaks[i], predicted);
    EXPECT_NEAR(std::log(peaks[0] / peaks[i]) / std::log(peaks[0] / predicted), 1.0, 0.05) << i;
  }
}

}  // namespace
