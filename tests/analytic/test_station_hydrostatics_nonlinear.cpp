// Nonlinear hydrostatics of the station model (engine/station_hydrostatics.hpp; issue 5 "Nonlinear
// hydrostatics"), against independent references:
//  - static roll moment of buoyancy plus gravity at the equilibrium heave and trim (2D Newton in
//    static_equilibrium) against the GZ curve of the hydrostatics module with free trim (its own clipping, nested
//    bracketed searches) for an asymmetric Lewis hull, and with fixed trim for Wigley I, heel up to 40°, within
//    1 % (issue 5);
//  - GZ in a stationary regular wave λ = L, H = L/20 with crest and trough amidships against a direct
//    adaptive-quadrature integration over the analytic Wigley surface (Journée 1992 hull equation) written here,
//    and the ordering crest < calm < trough (e.g. Grim 1961; IMO second-generation intact stability, pure loss of
//    stability: the crest-amidships GZ is the reduced one for fine-ended forms);
//  - per-station loads sum to the whole-hull load;
//  - Froude–Krylov pressure integration: exact in calm water (divergence theorem), the closed forms of a box
//    barge's bottom pressure force ρ g B (T + a e^{−kT} cos θ) in head seas and of its wall pressure forces in beam
//    seas (integrals of −ρ g Z + ρ g a e^{kZ} cos θ over the wetted walls), the surge part −∫∫ ∂p/∂X dA in head
//    seas, and the long-wave limit where the
//    dynamic pressure is a uniform raise of the hydrostatic level.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>

#include "seaway/engine/vessel/hull.hpp"
#include "seaway/engine/vessel/hydrostatics.hpp"
#include "seaway/engine/vessel/station_hydrostatics.hpp"

namespace seaway::engine {
namespace {

constexpr double rho = 1025.0, g = 9.80665;
constexpr double deg = std::numbers::pi / 180.0;

WigleyParameters wigley_one() {
  WigleyParameters p;  // L 100, B 10, T 6.25, D 10 m
  p.a1 = 0.2, p.a2 = 0.0, p.alpha = 1.0;
  return p;
}

TEST(StationHydrostaticsNonlinear, GzWithGravityAndFreeTrimMatchesHydrostaticsModule) {
  LewisHullParameters p;  // asymmetric: LCB 1.5 m forward, G at midship, so the hull trims by the stern
  p.length = 120, p.breadth = 18, p.draft = 7, p.depth = 11, p.cb = 0.68, p.cm = 0.97, p.cwp = 0.8, p.lcb = 1.5;
  const Hull hull = lewis_hull(p, 121, 60);
  const double kg = 6.0, lcg = 0.0;
  const StationHydrostatics model(hull, rho, g);
  const double mass = rho * model.load(0.0, EulerAngles::Zero()).volume;
  const Eigen::Vector3d g_body(lcg, 0.0, keel_height(hull) + kg);
  std::vector<double> heels;
  for (int d = 0; d <= 40; d += 5) heels.push_back(d * deg);
  const auto curve = gz_curve_free_trim(hull, kg, lcg, heels);
  for (std::size_t k = 0; k < heels.size(); ++k) {
    const auto eq = static_equilibrium(model, mass, g_body, heels[k], true);
    std::cout << "heel " << heels[k] / deg << " deg: station GZ " << eq.gz << " m trim " << eq.pitch / deg
              << " deg; hydrostatics GZ " << curve[k].gz << " m trim " << curve[k].trim / deg << " deg\n";
    // Weight carried and no pitch moment about G (the equilibrium itself).
    EXPECT_NEAR(eq.buoyancy.force.z() / (mass * g), 1.0, 1e-9);
    EXPECT_NEAR(eq.moment_about_g.y() / (mass * g), 0.0, 1e-8);
    // Issue 5: within 1 %; both integrate the same polygons exactly, so they agree to the root tolerances.
    EXPECT_NEAR(eq.gz, curve[k].gz, 1e-6 * p.breadth) << heels[k];
    EXPECT_NEAR(eq.pitch, curve[k].trim, 1e-7) << heels[k];
    if (k > 0) {
      EXPECT_NEAR(eq.gz, curve[k].gz, 0.01 * std::abs(curve[k].gz));
    }
  }
  // The stern trim is real (LCB forward of G): not a degenerate zero-trim case.
  EXPECT_LT(curve.front().trim, -1e-3);
}

TEST(StationHydrostaticsNonlinear, GzWithGravityFixedTrimMatchesGzCurve) {
  const Hull hull = wigley_hull(wigley_one(), 101, 61);
  const double kg = 4.0;
  const StationHydrostatics model(hull, rho, g);
  const double mass = rho * model.load(0.0, EulerAngles::Zero()).volume;
  std::vector<double> heels;
  for (int d = 5; d <= 40; d += 5) heels.push_back(d * deg);
  const auto curve = gz_curve(hull, kg, heels);
  for (std::size_t k = 0; k < heels.size(); ++k) {
    const auto eq = static_equilibrium(model, mass, {0.0, 0.0, keel_height(hull) + kg}, heels[k], false);
    EXPECT_EQ(eq.pitch, 0.0);
    EXPECT_NEAR(eq.gz, curve[k].gz, 0.01 * std::abs(curve[k].gz)) << heels[k];
    EXPECT_NEAR(eq.gz, curve[k].gz, 1e-6) << heels[k];
  }
}

// Direct integration over the analytic Wigley surface, body frame, zero pitch (the hull and the wave profile
// are fore-aft symmetric): at (x, z) the section spans |y| ≤ b(x, z) (vertical sides above the waterline up to
// the deck), and the immersed part is where y sin φ + z cos φ + heave ≤ ζ(x), i.e. y ≤ f(z) = (ζ(x) − heave −
// z cos φ)/sin φ. Over z the immersed width clamp(f, −b, b) + b is smooth between the crossings f = ±b (found
// by sampling and TOMS 748) and z = 0 (where b changes formula); each piece gets 20-point Gauss–Legendre. Over
// x, adaptive Gauss–Kronrod.
struct AnalyticWigley {
  WigleyParameters p;
  double phi = 0.0;
  std::function<double(double)> zeta;

  double half_breadth(double x, double z) const {
    return 0.5 * p.breadth * wigley_eta(p, 2.0 * x / p.length, std::min(z, 0.0) / p.draft);
  }
  // (area, ∫y dA, ∫z dA) of the immersed section at x.
  Eigen::Vector3d section(double x, double heave) const {
    const double level = zeta(x) - heave, bottom = -p.draft, top = p.depth - p.draft;
    const auto f = [&](double z) { return (level - z * std::cos(phi)) / std::sin(phi); };
    std::vector<double> breaks{bottom, top};
    if (bottom < 0.0 && top > 0.0) breaks.push_back(0.0);
    for (const double sign : {1.0, -1.0}) {
      const auto crossing = [&](double z) { return f(z) - sign * half_breadth(x, z); };
      constexpr int samples = 64;
      for (int i = 0; i < samples; ++i) {
        const double z0 = bottom + (top - bottom) * i / samples, z1 = bottom + (top - bottom) * (i + 1) / samples;
        if ((crossing(z0) > 0.0) == (crossing(z1) > 0.0)) continue;
        boost::math::tools::eps_tolerance<double> tol(50);
        std::uintmax_t iterations = 100;
        const auto [lo, hi] = boost::math::tools::toms748_solve(crossing, z0, z1, tol, iterations);
        breaks.push_back(0.5 * (lo + hi));
      }
    }
    std::sort(breaks.begin(), breaks.end());
    Eigen::Vector3d out = Eigen::Vector3d::Zero();
    using Gauss = boost::math::quadrature::gauss<double, 20>;
    for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
      const double z0 = breaks[i], z1 = breaks[i + 1];
      if (z1 <= z0) continue;
      const auto piece = [&](double z) {
        const double b = half_breadth(x, z), ymax = std::min(b, f(z));
        if (ymax <= -b) return Eigen::Vector3d(Eigen::Vector3d::Zero());
        return Eigen::Vector3d(ymax + b, 0.5 * (ymax * ymax - b * b), z * (ymax + b));
      };
      for (int which = 0; which < 3; ++which) {
        out[which] += Gauss::integrate([&](double z) { return piece(z)[which]; }, z0, z1);
      }
    }
    return out;
  }
  // Volume and first moments (∫y dV, ∫z dV) of the immersed hull.
  Eigen::Vector3d integrals(double heave) const {
    using boost::math::quadrature::gauss_kronrod;
    Eigen::Vector3d total;
    for (int which = 0; which < 3; ++which) {
      total[which] = gauss_kronrod<double, 31>::integrate([&](double x) { return section(x, heave)[which]; },
                                                          -0.5 * p.length, 0.5 * p.length, 6, 1e-9);
    }
    return total;
  }
};

// GZ about G at heel φ and the heave keeping the volume, bracketed around the station model's heave `guess`.
double analytic_wave_gz(const WigleyParameters& p, double kg, double phi, double volume,
                        const std::function<double(double)>& zeta, double guess) {
  const AnalyticWigley body{p, phi, zeta};
  const auto excess = [&](double heave) { return body.integrals(heave).x() - volume; };
  boost::math::tools::eps_tolerance<double> tol(30);
  std::uintmax_t iterations = 60;
  const auto [lo, hi] = boost::math::tools::toms748_solve(excess, guess - 0.1, guess + 0.1, tol, iterations);
  const Eigen::Vector3d m = body.integrals(0.5 * (lo + hi));
  const double y_b = (m.y() * std::cos(phi) - m.z() * std::sin(phi)) / m.x();
  const double y_g = -(kg - p.draft) * std::sin(phi);
  return y_g - y_b;
}

TEST(StationHydrostaticsNonlinear, GzInRegularWaveMatchesDirectIntegration) {
  // Wigley I sections (a1 = 0.2, a2 = 0, α = 1) on L/B = 6.25, B/T = 2.67 with 3 m freeboard: a beamier form
  // where, as for merchant ships, the crest amidships loses stability (narrow emerged ends, deck edge immersed
  // amidships) and the trough gains it. At small heel this wall-sided form gains GZ on the crest instead: the
  // centre of buoyancy rises with the volume moved into the midship topside (KB effect), which the direct
  // integration shows too (see docs/hull_and_hydrostatics.md); the ordering is asserted from 20° heel.
  WigleyParameters p = wigley_one();
  p.breadth = 16.0, p.draft = 6.0, p.depth = 9.0;
  const double kg = 5.0, length = p.length, height = length / 20.0, k = 2.0 * std::numbers::pi / length;
  const Hull hull = wigley_hull(p, 201, 101);
  const StationHydrostatics model(hull, rho, g);
  const double mass = rho * model.load(0.0, EulerAngles::Zero()).volume;
  const Eigen::Vector3d g_body(0.0, 0.0, kg - p.draft);
  // Calm-water volume of the analytic hull (heel-independent, so taken at a small heel).
  const AnalyticWigley upright{p, 1e-3, [](double) { return 0.0; }};
  const double volume = upright.integrals(0.0).x();
  const auto calm_sea = [](double) { return 0.0; };
  const auto crest = [&](double x) { return 0.5 * height * std::cos(k * x); };
  const auto trough = [&](double x) { return -0.5 * height * std::cos(k * x); };
  for (int d : {10, 20, 30, 40}) {
    const double phi = d * deg;
    const auto calm = static_equilibrium(model, mass, g_body, phi, true);
    const auto on_crest = static_equilibrium(model, mass, g_body, phi, true, crest);
    const auto in_trough = static_equilibrium(model, mass, g_body, phi, true, trough);
    const double ref_calm = analytic_wave_gz(p, kg, phi, volume, calm_sea, calm.heave);
    const double ref_crest = analytic_wave_gz(p, kg, phi, volume, crest, on_crest.heave);
    const double ref_trough = analytic_wave_gz(p, kg, phi, volume, trough, in_trough.heave);
    std::cout << "heel " << d << " deg: GZ calm " << calm.gz << " (direct " << ref_calm << "), crest " << on_crest.gz
              << " (" << ref_crest << "), trough " << in_trough.gz << " (" << ref_trough << ") m\n";
    if (d >= 20) {
      EXPECT_LT(on_crest.gz, calm.gz) << d;
      EXPECT_LT(ref_crest, ref_calm) << d;
    }
    EXPECT_GT(in_trough.gz, calm.gz) << d;
    EXPECT_GT(ref_trough, ref_calm) << d;
    EXPECT_NEAR(on_crest.pitch, 0.0, 1e-6);  // symmetric hull and wave
    // 201 stations × 101 points against the exact surface: O(h²) geometry error (measured below 4e-4 m); the
    // issue's 1 % of the calm GZ is asserted.
    for (const auto& [station, reference] :
         {std::pair{calm.gz, ref_calm}, std::pair{on_crest.gz, ref_crest}, std::pair{in_trough.gz, ref_trough}}) {
      EXPECT_NEAR(station, reference, 0.01 * std::abs(ref_calm)) << d;
    }
  }
}

TEST(StationHydrostaticsNonlinear, StationLoadsSumToTheHullLoad) {
  const StationHydrostatics model(wigley_hull(wigley_one(), 81, 41), rho, g);
  const EulerAngles attitude(0.6, 0.03, 0.0);
  const auto zeta = [](double x) { return 1.5 * std::cos(0.07 * x + 0.3); };
  for (const auto& elevation : {std::function<double(double)>{}, std::function<double(double)>{zeta}}) {
    const auto whole = model.load(0.4, attitude, elevation);
    const auto sum = StationHydrostatics::sum(model.station_loads(0.4, attitude, elevation));
    EXPECT_NEAR(sum.volume, whole.volume, 1e-12 * whole.volume);
    EXPECT_NEAR((sum.force - whole.force).norm(), 0.0, 1e-10 * whole.force.norm());
    EXPECT_NEAR((sum.moment - whole.moment).norm(), 0.0, 1e-9 * whole.force.norm());
  }
}

TEST(StationHydrostaticsNonlinear, FroudeKrylovInCalmWaterIsTheBuoyancy) {
  const StationHydrostatics model(wigley_hull(wigley_one(), 41, 41), rho, g);
  const EulerAngles attitude(0.7, -0.04, 0.0);  // deck edge immersed
  const auto clipped = model.station_loads(0.3, attitude);
  const auto pressure = model.froude_krylov_loads({0.0, 0.0, 0.3}, attitude, {});
  for (std::size_t k = 0; k < clipped.size(); ++k) {
    const double scale = rho * g * 62.5 + 1.0;
    EXPECT_NEAR((pressure[k].force - clipped[k].force).norm(), 0.0, 1e-9 * scale) << k;
    EXPECT_NEAR((pressure[k].moment - clipped[k].moment).norm(), 0.0, 1e-9 * scale * 50.0) << k;
    EXPECT_NEAR(pressure[k].area, clipped[k].area, 1e-12 * 62.5) << k;
  }
}

Hull box_barge(double length, double breadth, double depth, double draft, int stations) {
  Hull hull;
  hull.length = length;
  for (int idx = 0; idx < stations; ++idx) {
    Station s;
    s.x = length * (static_cast<double>(idx) / (stations - 1) - 0.5);
    s.contour.points = {{0.0, -draft}, {0.5 * breadth, -draft}, {0.5 * breadth, depth - draft}};
    hull.stations.push_back(s);
  }
  return hull;
}

TEST(StationHydrostaticsNonlinear, FroudeKrylovOnBoxBargeClosedForms) {
  const double l = 100, b = 20, d = 14, t = 6;
  const StationHydrostatics model(box_barge(l, b, d, t, 11), rho, g);
  const double k = 2.0 * std::numbers::pi / 100.0, phase = 0.4;
  for (double a : {0.01, 2.0}) {  // the box forces are exact at any amplitude (vertical walls, flat bottom)
    // Head seas: pressure varies along x only; the bottom carries ρ g B (T + a e^{−kT} cos θ), θ = −k x + phase.
    const auto head = model.froude_krylov_loads({0, 0, 0}, EulerAngles::Zero(), {{a, k, std::numbers::pi, phase}});
    for (const auto& s : head) {
      const double theta = -k * s.x + phase;
      EXPECT_NEAR(s.force.z(), rho * g * b * (t + a * std::exp(-k * t) * std::cos(theta)), 1e-9 * rho * g * b * t);
      EXPECT_NEAR(s.force.y(), 0.0, 1e-9 * rho * g * b * t);
      EXPECT_NEAR(s.area, b * (t + a * std::cos(theta)), 1e-9 * b * t);
      // The longitudinal part: F_x = −∫∫ ∂p/∂X dA over the wet rectangle, ∂p/∂X = ρ g a e^{kZ} k sin θ (k_x = −k),
      // so F_x = −ρ g a k sin θ B (e^{kζ} − e^{−kT})/k with ζ = a cos θ.
      const double zeta = a * std::cos(theta);
      const double fx = -rho * g * a * std::sin(theta) * b * (std::exp(k * zeta) - std::exp(-k * t));
      EXPECT_NEAR(s.force.x(), fx, 1e-6 * rho * g * b * std::max(a, 0.1));
    }
    // Beam seas from starboard (propagating to +y): θ(Y) = k Y + phase. Port wall (Y = B/2, outward +y) and
    // starboard wall, each wet from −T to ζ(Y): ∫(−Z + a e^{kZ} cos θ) dZ = (T² − ζ²)/2 + a cos θ (e^{kζ} −
    // e^{−kT})/k; the bottom: ∫_{−B/2}^{B/2} (T + a e^{−kT} cos θ) dY.
    const auto beam =
        model.froude_krylov_loads({0, 0, 0}, EulerAngles::Zero(), {{a, k, 0.5 * std::numbers::pi, phase}});
    const auto wall = [&](double y) {
      const double theta = k * y + phase, zeta = a * std::cos(theta);
      return rho * g *
             (0.5 * (t * t - zeta * zeta) + a * std::cos(theta) * (std::exp(k * zeta) - std::exp(-k * t)) / k);
    };
    const double fy = -wall(0.5 * b) + wall(-0.5 * b);
    const double fz =
        rho * g * (t * b + a * std::exp(-k * t) * (std::sin(k * 0.5 * b + phase) - std::sin(-k * 0.5 * b + phase)) / k);
    for (const auto& s : beam) {
      // 4-point Gauss on each half bottom (k B/2 = 0.63) leaves ~1e-9 relative.
      EXPECT_NEAR(s.force.y(), fy, 1e-7 * rho * g * b * t);
      EXPECT_NEAR(s.force.z(), fz, 1e-7 * rho * g * b * t);
    }
  }
}

TEST(StationHydrostaticsNonlinear, FroudeKrylovLongWaveIsRaisedHydrostatics) {
  // k → 0: e^{kZ} → 1 and the pressure is ρ g (ζ − Z) with ζ ≈ a cos(phase) uniform over the hull, so the loads
  // are the clipped buoyancy under a uniform raise; the difference is O(k a L, k T) = O(1e-6) here.
  const StationHydrostatics model(wigley_hull(wigley_one(), 41, 41), rho, g);
  const EulerAngles attitude(0.5, 0.02, 0.0);
  const double a = 1.2, k = 1e-8, phase = 0.0;
  const auto fk = StationHydrostatics::sum(model.froude_krylov_loads({0, 0, -0.2}, attitude, {{a, k, 2.0, phase}}));
  const auto raised = model.load(-0.2, attitude, [&](double) { return a; });
  EXPECT_NEAR(fk.force.z() / raised.force.z(), 1.0, 1e-6);
  EXPECT_NEAR(fk.volume / raised.volume, 1.0, 1e-6);
  EXPECT_NEAR(fk.moment.x() / raised.moment.x(), 1.0, 1e-5);
  EXPECT_NEAR(fk.moment.y() / raised.moment.y(), 1.0, 1e-5);
}

}  // namespace
}  // namespace seaway::engine
