#include "seaway/engine/strip/sectional_loads.hpp"

#include <cmath>
#include <limits>

#include "seaway/engine/vessel/hydrostatics.hpp"

namespace seaway::engine {

namespace {

using Complex = std::complex<double>;
using Density = std::vector<Complex>;

/// ∫ from x_cut to the bow of a function sampled at the stations, linear between them.
struct ForwardIntegral {
  const std::vector<double>& x;
  double cut;

  [[nodiscard]] Complex at_cut(const Density& f) const {
    if (cut < x.front()) return 0.0;
    for (std::size_t idx = 1; idx < x.size(); ++idx) {
      if (cut <= x[idx]) {
        const double t = (cut - x[idx - 1]) / (x[idx] - x[idx - 1]);
        return f[idx - 1] + t * (f[idx] - f[idx - 1]);
      }
    }
    return 0.0;
  }
  /// f at the cut when the cut lies strictly inside the hull, else 0 (at an end station the section is the
  /// wetted end face itself, not a cut).
  [[nodiscard]] Complex on_cut_face(const Density& f) const {
    return cut > x.front() && cut < x.back() ? at_cut(f) : Complex{};
  }
  /// I[f] = ∫_{cut} f dx (trapezoidal, the cut a node).
  [[nodiscard]] Complex integral(const Density& f) const {
    Complex sum{};
    if (cut >= x.back()) return sum;
    const bool whole = cut <= x.front();
    double x_prev = whole ? x.front() : cut;
    Complex f_prev = whole ? f.front() : at_cut(f);
    for (std::size_t idx = 0; idx < x.size(); ++idx) {
      if (x[idx] <= x_prev) continue;
      sum += 0.5 * (x[idx] - x_prev) * (f[idx] + f_prev);
      x_prev = x[idx];
      f_prev = f[idx];
    }
    return sum;
  }
  /// J[f] = ∫_{cut} (x − cut) f dx (trapezoidal on the product).
  [[nodiscard]] Complex lever(const Density& f) const {
    Density product(f.size());
    for (std::size_t idx = 0; idx < f.size(); ++idx) product[idx] = (x[idx] - cut) * f[idx];
    return integral(product);
  }
};

/// The densities per unit length that the loads integrate.
struct Densities {
  std::array<Density, 3> inertia;  // x, y, z forces
  Density roll_inertia, yaw_inertia, surge_inertia_moment;
  std::array<Density, 3> radiation_bracket;  // R2, R3, R4
  Density surge_radiation, viscous_roll, heave_restoring, roll_restoring, pitch_restoring;
  std::array<Density, 3> froude_krylov, diffraction, diffraction_g;  // sway, heave, roll
  Density surge_fk_moment;
  Density cut_face;  // ∫∫ p z dA of the wave and hydrostatic pressure over the section area
};

Densities densities(const StripModel& model, const Vessel& vessel, const WeightDistribution& weights,
                    const LoadResponse& r, const std::vector<SectionSolution>& sections) {
  const auto& x = model.x();
  const std::size_t n = x.size();
  const auto& X = r.response.rao;
  const double w = r.response.omega_e, u = r.response.speed, w2 = w * w;
  const Complex iw(0.0, w);
  const auto& m = vessel.mass;
  const auto hydro = compute_hydrostatics(vessel.hull, m.kg);
  const auto exc = model.station_excitation(sections, r.response.omega, r.response.beta, u);
  const double a11 = r.response.coefficients.added_mass(0, 0);
  const double b44v = model.viscous_roll_damping(r.response.coefficients, std::abs(X(3)));
  const double rho_g = model.rho() * model.g();
  Densities d;
  auto sized = [n](Density& v) { v.assign(n, Complex{}); };
  for (auto* v : {&d.roll_inertia, &d.yaw_inertia, &d.surge_inertia_moment, &d.surge_radiation, &d.viscous_roll,
                  &d.heave_restoring, &d.roll_restoring, &d.pitch_restoring, &d.surge_fk_moment, &d.cut_face}) {
    sized(*v);
  }
  for (int j = 0; j < 3; ++j) {
    for (auto* v :
         {&d.inertia[j], &d.radiation_bracket[j], &d.froude_krylov[j], &d.diffraction[j], &d.diffraction_g[j]}) {
      sized(*v);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double mi = weights.mass[i], xi = x[i];
    d.inertia[0][i] = -w2 * mi * (X(0) + m.zg * X(4));
    d.inertia[1][i] = -w2 * mi * (X(1) - m.zg * X(3) + xi * X(5));
    d.inertia[2][i] = -w2 * mi * (X(2) - xi * X(4));
    d.roll_inertia[i] = -w2 * mi * m.kxx * m.kxx * X(3) - m.zg * d.inertia[1][i];
    d.yaw_inertia[i] = -w2 * mi * (m.kzz * m.kzz - m.kyy * m.kyy) * X(5);
    d.surge_inertia_moment[i] = m.zg * d.inertia[0][i];
    d.surge_radiation[i] = w2 * a11 * mi / m.mass * X(0);
    d.viscous_roll[i] = -iw * b44v * mi / m.mass * X(3);
    const double half = 0.5 * hydro.waterline_breadth[i];
    const double area_moment = hydro.sectional_area[i] * hydro.section_vcb[i];
    d.heave_restoring[i] = -rho_g * 2.0 * half * (X(2) - xi * X(4));
    d.roll_restoring[i] = -(rho_g * (2.0 / 3.0 * half * half * half + area_moment) - mi * model.g() * m.zg) * X(3);
    d.pitch_restoring[i] = -(rho_g * area_moment - mi * model.g() * m.zg) * X(4);
    d.surge_fk_moment[i] = exc.surge_moment[i];
    // The pressure a cut face at the station would see: the wave's ρ g e^{kz} and the hydrostatic change
    // −ρ g (X3 − x X5) (the roll part ∫∫ y z dA vanishes on a symmetric section), with the same quadrature.
    if (!model.wetted()[i].points.empty()) {
      const double static_moment = section_pressure_moment(model.wetted()[i], 0.0, 0.0);
      d.cut_face[i] = exc.cut_face_moment[i] - rho_g * static_moment * (X(2) - xi * X(4));
    }
    for (int j = 0; j < 3; ++j) {
      d.froude_krylov[j][i] = exc.froude_krylov[i][static_cast<std::size_t>(j)];
      d.diffraction[j][i] = exc.diffraction[i][static_cast<std::size_t>(j)];
      d.diffraction_g[j][i] = d.diffraction[j][i] / iw;
    }
    const int s = model.solver_of_station()[i];
    if (s < 0) continue;
    const auto& c = sections[static_cast<std::size_t>(s)].coefficients;
    const Complex v2 = iw * (X(1) + xi * X(5)) - u * X(5);
    const Complex v3 = iw * (X(2) - xi * X(4)) + u * X(4);
    const Complex v4 = iw * X(3);
    auto cc = [w](double a, double b) { return Complex(a, -b / w); };
    d.radiation_bracket[0][i] = cc(c.a22, c.b22) * v2 + cc(c.a24, c.b24) * v4;
    d.radiation_bracket[1][i] = cc(c.a33, c.b33) * v3;
    d.radiation_bracket[2][i] = cc(c.a42, c.b42) * v2 + cc(c.a44, c.b44) * v4;
  }
  return d;
}

SectionalLoad load_at(const Densities& d, const std::vector<double>& x, double cut, double w, double u) {
  const ForwardIntegral f{x, cut};
  const Complex iw(0.0, w);
  // Forward-part totals of the hydrodynamic force densities f = −(iω_e − U d/dx) R and
  // f_D = (iω_e − U d/dx) G, integrated by parts (no bow end terms: no transom at the bow).
  std::array<Complex, 3> force{}, moment{};  // ∫ f and ∫ (x − cut) f of radiation + waves, j = sway, heave, roll
  for (std::size_t j = 0; j < 3; ++j) {
    const auto& r = d.radiation_bracket[j];
    const auto& g = d.diffraction_g[j];
    force[j] = -iw * f.integral(r) - u * f.at_cut(r) + f.integral(d.froude_krylov[j]) + f.integral(d.diffraction[j]) +
               u * f.at_cut(g);
    moment[j] = -iw * f.lever(r) - u * f.integral(r) + f.lever(d.froude_krylov[j]) + f.lever(d.diffraction[j]) +
                u * f.integral(g);
  }
  SectionalLoad load;
  load.x = cut;
  load.vertical_shear = f.integral(d.inertia[2]) - (force[1] + f.integral(d.heave_restoring));
  load.horizontal_shear = f.integral(d.inertia[1]) - force[0];
  load.torsion = f.integral(d.roll_inertia) - (force[2] + f.integral(d.viscous_roll) + f.integral(d.roll_restoring));
  // M_y = z F_x − (x − cut) F_z; M_z = (x − cut) F_y.
  const Complex inertia_y = f.integral(d.surge_inertia_moment) - f.lever(d.inertia[2]);
  const Complex external_y =
      f.integral(d.surge_fk_moment) + f.integral(d.pitch_restoring) - (moment[1] + f.lever(d.heave_restoring));
  // The hull forward of the cut is wetted, the cut face is not: the z n1 pressure terms above are volume
  // integrals of the pressure gradient (the global equations' form), which count the pressure on the cut face
  // as if it were wetted; its moment ∫∫ p z dA is taken back out (docs/strip_theory.md "Sectional loads").
  load.vertical_bending = inertia_y - external_y + f.on_cut_face(d.cut_face);
  load.horizontal_bending = f.lever(d.inertia[1]) + f.integral(d.yaw_inertia) - moment[0];
  return load;
}

}  // namespace

LoadResponse sectional_loads(const StripModel& model, const Vessel& vessel, const WeightDistribution& weights,
                             const std::vector<double>& cuts, double omega, double beta, double speed) {
  LoadResponse out;
  out.response = model.response(omega, beta, speed);
  if (out.response.omega_e == 0.0 || !std::isfinite(out.response.omega_e)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (double cut : cuts) out.loads.push_back({cut, nan, nan, nan, nan, nan});
    return out;
  }
  const auto sections = model.sections(out.response.omega_e);
  const auto d = densities(model, vessel, weights, out, sections);
  for (double cut : cuts) out.loads.push_back(load_at(d, model.x(), cut, out.response.omega_e, speed));
  return out;
}

}  // namespace seaway::engine
