#include "seaway/engine/strip/ikeda_roll_damping.hpp"

#include <algorithm>
#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <numbers>

#include "seaway/engine/vessel/hydrostatics.hpp"
#include "seaway/engine/geometry/lewis_section.hpp"
#include "seaway/kernels/error.hpp"

// Sources (docs/strip_theory.md "Viscous roll damping" lists them with what each formula is):
// [H81]  Himeno 1981, "Prediction of ship roll damping — state of the art", Univ. Michigan NA&ME report 239.
// [IHT78] Ikeda, Himeno & Tanaka 1978, "A prediction method for ship roll damping", Univ. Osaka Pref. report 00405
//        (and "Components of roll damping of ship at forward speed", J. SNAJ 143, 1978).
// [ITTC] ITTC Recommended Procedure 7.5-02-07-04.5 (2011), "Numerical estimation of roll damping", §2.2.
// [PS92] Papanikolaou & Schellin 1992 (seed 002), §3 eqs. (38)-(42): the same components, with the speed factors.

namespace seaway::engine {

namespace {

constexpr double pi = std::numbers::pi;

/// ∫_a^b f dx of the piecewise-linear interpolant of (x, f) (zero outside the stations).
double integrate_between(const std::vector<double>& x, const std::vector<double>& f, double a, double b) {
  double sum = 0.0;
  for (std::size_t i = 1; i < x.size(); ++i) {
    const double lo = std::max(a, x[i - 1]), hi = std::min(b, x[i]);
    if (!(hi > lo)) continue;
    auto at = [&](double s) { return f[i - 1] + (f[i] - f[i - 1]) * (s - x[i - 1]) / (x[i] - x[i - 1]); };
    sum += 0.5 * (hi - lo) * (at(lo) + at(hi));
  }
  return sum;
}

/// The bilge keel root on the wetted half contour (keel to waterline): the point where the outward normal points
/// `angle` [rad] below the horizontal, interpolated between panel middles in the normal's angle.
ContourPoint keel_root(const SectionContour& wet, double angle) {
  const auto& p = wet.points;
  std::vector<double> slope;  // normal angle below horizontal per panel: atan2(dy, dz), 90° on a flat bottom
  std::vector<ContourPoint> middle;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double dy = p[i].y - p[i - 1].y, dz = p[i].z - p[i - 1].z;
    if (dy * dy + dz * dz <= 0.0) continue;
    slope.push_back(std::atan2(dy, dz));
    middle.push_back({0.5 * (p[i].y + p[i - 1].y), 0.5 * (p[i].z + p[i - 1].z)});
  }
  for (std::size_t i = 0; i < slope.size(); ++i) {
    if (slope[i] > angle) continue;
    if (i == 0) return middle[0];
    const double t = (slope[i - 1] - angle) / (slope[i - 1] - slope[i]);
    return {middle[i - 1].y + t * (middle[i].y - middle[i - 1].y),
            middle[i - 1].z + t * (middle[i].z - middle[i - 1].z)};
  }
  return middle.back();
}

}  // namespace

double RollDampingPart::equivalent(double omega, double amplitude) const {
  return linear + 8.0 / (3.0 * pi) * omega * amplitude * quadratic;
}

RollDampingPart IkedaComponents::total() const {
  RollDampingPart t;
  for (const auto* p : {&friction, &eddy, &lift, &bilge_keel_normal, &bilge_keel_pressure}) {
    t.linear += p->linear;
    t.quadratic += p->quadratic;
  }
  return t;
}

double eddy_coefficient(double h0, double sigma, double og_over_d, double bilge_radius_over_d) {
  // [IHT78], [H81]: the Lewis form of the section below the roll axis, H0' = H0/(1 − OG/d),
  // σ' = (σ − OG/d)/(1 − OG/d), mapped y = M((1 + a1) sin ψ − a3 sin 3ψ), depth M((1 − a1) cos ψ + a3 cos 3ψ) from G.
  const double q = std::max(1.0 - og_over_d, 1e-3);  // d'/d, the depth of the keel below G
  const double h0p = h0 / q;
  const auto range = lewis_sigma_range(h0p);
  const double margin = 1e-6 * (range.max - range.min);
  const double sp = std::clamp((sigma - og_over_d) / q, range.min + margin, range.max - margin);
  const auto lewis = lewis_coefficients(2.0 * h0p, 1.0, sp, "roll_damping");  // lengths in units of d'
  const double a1 = lewis.a1, a3 = lewis.a3, m = lewis.scale;
  auto radius = [&](double psi) {
    const double y = (1.0 + a1) * std::sin(psi) - a3 * std::sin(3.0 * psi);
    const double z = (1.0 - a1) * std::cos(psi) + a3 * std::cos(3.0 * psi);
    return m * std::sqrt(y * y + z * z);
  };
  // r_max, the largest distance from G to the contour: the closed-form stationary points ψ = 0 and
  // ψ = ½ arccos(a1(1 + a3)/(4 a3)) of [H81] are the maxima of r(ψ); they are found here by a scan and a Brent
  // refinement, which also covers the end ψ = π/2.
  double best = 0.0, best_r = radius(0.0);
  constexpr int scan = 200;
  for (int i = 1; i <= scan; ++i) {
    const double psi = 0.5 * pi * i / scan;
    if (radius(psi) > best_r) best = psi, best_r = radius(psi);
  }
  const double lo = std::max(0.0, best - 0.5 * pi / scan), hi = std::min(0.5 * pi, best + 0.5 * pi / scan);
  const auto refined = boost::math::tools::brent_find_minima([&](double psi) { return -radius(psi); }, lo, hi, 50);
  const double psi = -refined.second > best_r ? refined.first : best;
  const double r_max = radius(psi);
  // The velocity terms of γ [H81]: H = |dz/dζ|²/M², A and B of the maximum relative velocity on the contour.
  const double c = std::cos(psi), s = std::sin(psi);
  const double h = 1.0 + a1 * a1 + 9.0 * a3 * a3 + 2.0 * a1 * (1.0 - 3.0 * a3) * std::cos(2.0 * psi) -
                   6.0 * a3 * std::cos(4.0 * psi);
  const double aa = -2.0 * a3 * std::cos(5.0 * psi) + a1 * (1.0 - a3) * std::cos(3.0 * psi) +
                    ((6.0 - 3.0 * a1) * a3 * a3 + (a1 * a1 - 3.0 * a1) * a3 + a1 * a1) * c;
  const double bb = -2.0 * a3 * std::sin(5.0 * psi) + a1 * (1.0 - a3) * std::sin(3.0 * psi) +
                    ((6.0 + 3.0 * a1) * a3 * a3 + (3.0 * a1 + a1 * a1) * a3 + a1 * a1) * s;
  const double f3 = 1.0 + 4.0 * std::exp(-1.65e5 * (1.0 - sigma) * (1.0 - sigma));
  // γ = √π f3 (r_max + 2M/H √(A² + B²)) / (2 d (1 − OG/d) √(H0' σ')); here d(1 − OG/d) = 1.
  const double gamma = std::sqrt(pi) * f3 * (r_max + 2.0 * m / h * std::hypot(aa, bb)) / (2.0 * std::sqrt(h0p * sp));
  const double cp = 0.5 * (0.87 * std::exp(-gamma) - 4.0 * std::exp(-0.187 * gamma) + 3.0);
  const double f1 = 0.5 * (1.0 + std::tanh(20.0 * (sigma - 0.7)));
  const double f2 = 0.5 * (1.0 - std::cos(pi * sigma)) -
                    1.5 * (1.0 - std::exp(-5.0 * (1.0 - sigma))) * std::pow(std::sin(pi * sigma), 2);
  const double rd = bilge_radius_over_d, r_max_d = r_max * q;  // r_max over the local draft d
  const double cr =
      r_max_d * r_max_d * cp * ((1.0 - f1 * rd) * (1.0 - og_over_d - f1 * rd) + f2 * std::pow(h0 - f1 * rd, 2));
  return std::max(cr, 0.0);
}

HullPressureIntegrals hull_pressure_integrals(double h0, double m1, double m2, double s0) {
  // [IHT78], [H81] (Ikeda, Komatsu, Himeno & Tanaka 1976 for the pressure model): a section of half breadth H0 d
  // with a round bilge of radius m1 d, the keel root on the bilge at 45°; C_p⁻ constant over the girth S0 either
  // side of the root (A), C_p⁺ growing linearly with the girth from the waterline and from the centre line to the
  // root (B). tests/analytic/test_ikeda_roll_damping.cpp integrates both over the girth directly.
  const double m3 = 1.0 - m1 - m2, m4 = h0 - m1;
  const double den = (h0 - 0.215 * m1) * (1.0 - 0.215 * m1);
  const double m5 = (0.414 * h0 + 0.0651 * m1 * m1 - (0.382 * h0 + 0.0106) * m1) / den;
  const double m6 = (0.414 * h0 + 0.0651 * m1 * m1 - (0.382 + 0.0106 * h0) * m1) / den;
  double m7 = 0.0, m8 = 0.0;
  if (s0 > 0.25 * pi * m1) {
    m7 = s0 - 0.25 * pi * m1;
    m8 = m7 + 0.414 * m1;
  } else if (m1 > 0.0) {
    m8 = 1.414 * m1 * (1.0 - std::cos(s0 / m1));
  }
  HullPressureIntegrals out;
  out.a = (m3 + m4) * m8 - m7 * m7;
  out.b = m4 * m4 * m4 / (3.0 * (h0 - 0.215 * m1)) +
          (1.0 - m1) * (1.0 - m1) * (2.0 * m3 - m2) / (6.0 * (1.0 - 0.215 * m1)) + m1 * (m3 * m5 + m4 * m6);
  return out;
}

IkedaRollDamping::IkedaRollDamping(const Vessel& vessel)
    : parameters_(vessel.roll_damping.ikeda), rho_(vessel.rho), og_(-vessel.mass.zg) {
  const auto hydro = compute_hydrostatics(vessel.hull, vessel.mass.kg);
  length_ = hydro.length, breadth_ = hydro.breadth, draft_ = hydro.draft, cm_ = hydro.cm;
  const double zg = vessel.mass.zg;
  std::vector<double> x, girth;
  for (const auto& station : vessel.hull.stations) {
    if (station.contour.points.empty() || !(station.contour.points.front().z < 0.0)) continue;
    const auto wet = wetted_contour(station.contour);
    if (wet.points.size() < 2) continue;
    IkedaStation s;
    s.x = station.x;
    s.breadth = 2.0 * wet.points.back().y;
    s.draft = -wet.points.front().z;
    const double area = wetted_area(wet);
    if (!(s.breadth > 0.0) || !(s.draft > 0.0) || !(area > 0.0)) continue;
    s.sigma = area / (s.breadth * s.draft);
    for (std::size_t i = 1; i < wet.points.size(); ++i) {
      s.girth += 2.0 * std::hypot(wet.points[i].y - wet.points[i - 1].y, wet.points[i].z - wet.points[i - 1].z);
    }
    // The area-equivalent bilge radius of a rectangle with two round bilges: σBd = Bd − 2(1 − π/4)R² (the
    // estimate of [ITTC] §2.2.4), unless the input gives R; at most the draft and the half breadth.
    const double h0 = 0.5 * s.breadth / s.draft;
    const double r = parameters_.bilge_radius
                         ? *parameters_.bilge_radius
                         : 2.0 * s.draft * std::sqrt(std::max(0.0, h0 * (1.0 - s.sigma) / (4.0 - pi)));
    s.bilge_radius = std::min({r, s.draft, 0.5 * s.breadth});
    const auto root = keel_root(wet, parameters_.bilge_keel_angle * pi / 180.0);
    s.keel_distance = std::hypot(root.y, root.z - zg);
    stations_.push_back(s);
    x.push_back(s.x);
    girth.push_back(s.girth);
  }
  if (stations_.size() < 2) throw InputError("Ikeda roll damping needs at least two immersed stations");
  wetted_surface_ = integrate_between(x, girth, x.front(), x.back());
  // Kato's mean friction radius [H81], [ITTC] §2.2.3, with the wetted surface of the stations.
  friction_radius_ = ((0.887 + 0.145 * hydro.cb) * wetted_surface_ / length_ - 2.0 * og_) / pi;
}

IkedaComponents IkedaRollDamping::components(double omega, double amplitude, double speed) const {
  IkedaComponents out;
  const double w = std::abs(omega), u = std::abs(speed), nu = parameters_.viscosity;
  if (!(w > 0.0)) return out;
  // Friction [H81], [ITTC] §2.2.3: Kato's B_F0 = 0.787 ρ S r_f² √(ων) [1 + 0.00814 (r_f² φa² ω/ν)^0.386] (the
  // laminar C_f = 1.328 Re^−½ and the turbulent 0.014 Re^−0.114, Re = 0.512 r_f² φa² ω/ν), times Tamiya's speed
  // factor 1 + 4.1 U/(ωL) ([PS92] eq. 39). The laminar part is independent of φa (linear); the turbulent part,
  // ∝ φa^0.772, is carried as its quadratic equivalent at this amplitude.
  const double rf = friction_radius_;
  const double speed_factor = 1.0 + 4.1 * u / (w * length_);
  const double laminar = 0.787 * rho_ * wetted_surface_ * rf * rf * std::sqrt(w * nu) * speed_factor;
  out.friction.linear = laminar;
  if (amplitude > 0.0) {
    const double turbulent = laminar * 0.00814 * std::pow(rf * rf * amplitude * amplitude * w / nu, 0.386);
    out.friction.quadratic = turbulent / (8.0 / (3.0 * pi) * w * amplitude);
  }
  // Eddy making [IHT78], [H81], [ITTC] §2.2.4: B'_E0 = (4/3π) ρ d⁴ ω φa C_R per unit length (so B2' = ρ d⁴ C_R/2),
  // integrated over the stations, times (0.04K)²/(1 + (0.04K)²), K = ωL/U ([PS92] eq. 40).
  std::vector<double> x, eddy, bkn1, bkn2, bkh1, bkh2;
  const double b = parameters_.bilge_keel_breadth;
  for (const auto& s : stations_) {
    const double d = s.draft, h0 = 0.5 * s.breadth / d, sigma = std::min(s.sigma, 1.0);
    x.push_back(s.x);
    eddy.push_back(0.5 * rho_ * std::pow(d, 4) * eddy_coefficient(h0, sigma, og_ / d, s.bilge_radius / d));
    // Bilge keels [IHT78], [H81], [ITTC] §2.2.5.1, per unit length of the pair, f = 1 + 0.3 e^{−160(1 − σ)} the
    // velocity increase at the bilge, r = r_b the distance from G to the keel.
    // Normal force: (8/3π) ρ r³ b ω φa f² C_D, C_D = 22.5 b/(π r φa f) + 2.4: B1' = (8·22.5/3π²) ρ r² b² ω f,
    // B2' = 2.4 ρ r³ b f².
    // Hull pressure: (4/3π) ρ r² d² ω φa f² I, I = −A C_p⁻ + B C_p⁺, C_p⁺ = 1.2, C_p⁻ = −22.5 b/(π r φa f) − 1.2,
    // S0 = 0.3 π f r φa + 1.95 b: B1' = (4·22.5/3π²) ρ r d² ω f b A, B2' = 0.6 ρ r² d² f² (A + B), with A, B at φa.
    const double f = 1.0 + 0.3 * std::exp(-160.0 * (1.0 - sigma)), r = s.keel_distance;
    bkn1.push_back(8.0 * 22.5 / (3.0 * pi * pi) * rho_ * r * r * b * b * w * f);
    bkn2.push_back(2.4 * rho_ * r * r * r * b * f * f);
    const double s0 = 0.3 * pi * f * r * amplitude + 1.95 * b;
    const auto ints = hull_pressure_integrals(h0, s.bilge_radius / d, og_ / d, s0 / d);
    bkh1.push_back(b > 0.0 ? 4.0 * 22.5 / (3.0 * pi * pi) * rho_ * r * d * d * w * f * b * ints.a : 0.0);
    bkh2.push_back(b > 0.0 ? 0.6 * rho_ * r * r * d * d * f * f * (ints.a + ints.b) : 0.0);
  }
  const double reduction =
      u > 0.0 ? std::pow(0.04 * w * length_ / u, 2) / (1.0 + std::pow(0.04 * w * length_ / u, 2)) : 1.0;
  out.eddy.quadratic = integrate_between(x, eddy, x.front(), x.back()) * reduction;
  // Lift [IHT78], [H81], [ITTC] §2.2.2: B_L = (ρ/2) L d U k_N l0 lR (1 − 1.4 OG/lR + 0.7 OG²/(l0 lR)),
  // k_N = 2π d/L + κ(4.1 B/L − 0.045), κ = 0 (C_M ≤ 0.92), 0.1 (≤ 0.97), 0.3 (above), l0 = 0.3 d, lR = 0.5 d.
  const double kappa = cm_ <= 0.92 ? 0.0 : cm_ <= 0.97 ? 0.1 : 0.3;
  const double kn = 2.0 * pi * draft_ / length_ + kappa * (4.1 * breadth_ / length_ - 0.045);
  const double l0 = 0.3 * draft_, lr = 0.5 * draft_;
  out.lift.linear =
      0.5 * rho_ * length_ * draft_ * u * kn * l0 * lr * (1.0 - 1.4 * og_ / lr + 0.7 * og_ * og_ / (l0 * lr));
  // The bilge keels over their extent (Ikeda's components are independent of speed).
  if (b > 0.0) {
    const double a = parameters_.bilge_keel_centre - 0.5 * parameters_.bilge_keel_length;
    const double e = parameters_.bilge_keel_centre + 0.5 * parameters_.bilge_keel_length;
    out.bilge_keel_normal.linear = integrate_between(x, bkn1, a, e);
    out.bilge_keel_normal.quadratic = integrate_between(x, bkn2, a, e);
    out.bilge_keel_pressure.linear = integrate_between(x, bkh1, a, e);
    out.bilge_keel_pressure.quadratic = integrate_between(x, bkh2, a, e);
  }
  return out;
}

}  // namespace seaway::engine
