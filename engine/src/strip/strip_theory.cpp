#include "seaway/engine/strip/strip_theory.hpp"

#include <Eigen/Dense>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <limits>
#include <numbers>

#include "seaway/engine/vessel/hydrostatics.hpp"
#include "seaway/kernels/error.hpp"
#include "seaway/spectra/dispersion.hpp"

namespace seaway::engine {

namespace {

using Complex = std::complex<double>;
using Matrix6cd = Eigen::Matrix<Complex, 6, 6>;
constexpr int surge = 0, sway = 1, heave = 2, roll = 3, pitch = 4, yaw = 5;

template <typename T>
T trapezoid(const std::vector<double>& x, const std::vector<T>& f) {
  T sum{};
  for (std::size_t idx = 1; idx < x.size(); ++idx) sum += 0.5 * (x[idx] - x[idx - 1]) * (f[idx] + f[idx - 1]);
  return sum;
}

Matrix6d mass_matrix_of(const MassModel& m) {
  Matrix6d mass = Matrix6d::Zero();
  const double xg = m.lcg, zg = m.zg, w = m.mass;
  mass(surge, surge) = mass(sway, sway) = mass(heave, heave) = w;
  mass(surge, pitch) = mass(pitch, surge) = w * zg;   // x' = x + z η5
  mass(sway, roll) = mass(roll, sway) = -w * zg;      // y' = y − z η4
  mass(sway, yaw) = mass(yaw, sway) = w * xg;         // y' = y + x η6
  mass(heave, pitch) = mass(pitch, heave) = -w * xg;  // z' = z − x η5
  mass(roll, roll) = w * (m.kxx * m.kxx + zg * zg);
  mass(pitch, pitch) = w * (m.kyy * m.kyy + xg * xg + zg * zg);
  mass(yaw, yaw) = w * (m.kzz * m.kzz + xg * xg);
  mass(roll, yaw) = mass(yaw, roll) = -w * xg * zg;
  return mass;
}

Matrix6d restoring_of(const Hydrostatics& h, const MassModel& m, double rho, double g) {
  // Heave, pitch and roll restoring about the origin (waterline, midship): the waterplane moments plus
  // the buoyancy and weight moments, C44 = ρg(I_T + ∇ z_B) − m g z_G, C55 likewise with I_L about the origin.
  Matrix6d c = Matrix6d::Zero();
  const double first = h.awp * h.lcf;
  const double second = h.bml * h.volume + h.awp * h.lcf * h.lcf;  // I_L about LCF shifted to the origin
  c(heave, heave) = rho * g * h.awp;
  c(heave, pitch) = c(pitch, heave) = -rho * g * first;
  c(roll, roll) = rho * g * (h.bmt * h.volume + h.volume * h.vcb) - m.mass * g * m.zg;
  c(pitch, pitch) = rho * g * (second + h.volume * h.vcb) - m.mass * g * m.zg;
  return c;
}

}  // namespace

StripModel::StripModel(const Vessel& vessel, const StripOptions& options)
    : rho_(vessel.rho),
      g_(vessel.g),
      roll_linear_(vessel.roll_damping.linear),
      roll_quadratic_(vessel.roll_damping.quadratic),
      transom_terms_(options.transom_terms) {
  CloseFitOptions fit;
  fit.panels_per_side = options.panels_per_side;
  fit.rho = rho_;
  fit.g = g_;
  for (const auto& station : vessel.hull.stations) {
    x_.push_back(station.x);
    SectionContour wet;
    if (!station.contour.points.empty() && station.contour.points.front().z < 0.0)
      wet = wetted_contour(station.contour);
    const bool immersed = !wet.points.empty() && wetted_area(wet) > 1e-12 * vessel.hull.length * vessel.hull.length;
    solver_of_station_.push_back(immersed ? static_cast<int>(solvers_.size()) : -1);
    if (immersed) solvers_.emplace_back(wet, fit);
    wetted_.push_back(immersed ? wet : SectionContour{});
  }
  if (solvers_.size() < 2) throw InputError("strip theory needs at least two immersed stations");
  const auto hydro = compute_hydrostatics(vessel.hull, vessel.mass.kg);
  mass_ = mass_matrix_of(vessel.mass);
  restoring_ = restoring_of(hydro, vessel.mass, rho_, g_);
  if (vessel.roll_damping.model == RollDampingModel::ikeda) ikeda_ = std::make_shared<const IkedaRollDamping>(vessel);
  wave_amplitude_ = options.wave_amplitude;
  surge_added_mass_ = options.surge_added_mass_fraction * vessel.mass.mass;
}

std::vector<SectionSolution> StripModel::sections(double omega_e) const {
  // A real time response makes every transfer function Hermitian, H(−ω) = conj H(ω): for ω_e < 0 (waves
  // overtaking the ship) the sections are solved at |ω_e| and their potentials conjugated; a' and b' are even.
  std::vector<SectionSolution> out;
  out.reserve(solvers_.size());
  for (const auto& solver : solvers_) {
    out.push_back(solver.solve(std::abs(omega_e)));
    if (omega_e > 0.0) continue;
    for (auto& potential : out.back().potential) {
      for (auto& value : potential) value = std::conj(value);
    }
    for (auto& value : out.back().diffraction_potential) value = std::conj(value);
    for (auto* forces : {&out.back().froude_krylov, &out.back().diffraction}) {
      for (auto& value : *forces) value = std::conj(value);
    }
  }
  return out;
}

StripCoefficients StripModel::coefficients(const std::vector<SectionSolution>& sections, double omega_e,
                                           double speed) const {
  // Sectional integrals ∫ x^n c(x) dx of the 2D coefficients; dry stations contribute zero.
  const std::size_t n = x_.size();
  auto integral = [&](auto member, int power) {
    std::vector<double> f(n, 0.0);
    for (std::size_t idx = 0; idx < n; ++idx) {
      if (solver_of_station_[idx] < 0) continue;
      f[idx] =
          std::pow(x_[idx], power) * sections[static_cast<std::size_t>(solver_of_station_[idx])].coefficients.*member;
    }
    return trapezoid(x_, f);
  };
  using C = SectionCoefficients;
  const double u = speed, w2 = omega_e * omega_e;
  StripCoefficients out;
  out.omega_e = omega_e;
  out.speed = speed;
  auto& a = out.added_mass;
  auto& b = out.damping;
  a(surge, surge) = surge_added_mass_;
  // Vertical plane (STF Table 1): heave-pitch, pitch positive bow down.
  const double a33 = integral(&C::a33, 0), b33 = integral(&C::b33, 0);
  const double a33x = integral(&C::a33, 1), b33x = integral(&C::b33, 1);
  const double a33xx = integral(&C::a33, 2), b33xx = integral(&C::b33, 2);
  a(heave, heave) = a33;
  b(heave, heave) = b33;
  a(heave, pitch) = -a33x - u / w2 * b33;
  b(heave, pitch) = -b33x + u * a33;
  a(pitch, heave) = -a33x + u / w2 * b33;
  b(pitch, heave) = -b33x - u * a33;
  a(pitch, pitch) = a33xx + u * u / w2 * a33;
  b(pitch, pitch) = b33xx + u * u / w2 * b33;
  // Lateral plane: sway-roll-yaw, yaw positive bow to port.
  const double a22 = integral(&C::a22, 0), b22 = integral(&C::b22, 0);
  const double a22x = integral(&C::a22, 1), b22x = integral(&C::b22, 1);
  const double a22xx = integral(&C::a22, 2), b22xx = integral(&C::b22, 2);
  const double a24 = integral(&C::a24, 0), b24 = integral(&C::b24, 0);
  const double a24x = integral(&C::a24, 1), b24x = integral(&C::b24, 1);
  a(sway, sway) = a22;
  b(sway, sway) = b22;
  a(sway, roll) = a(roll, sway) = a24;
  b(sway, roll) = b(roll, sway) = b24;
  a(roll, roll) = integral(&C::a44, 0);
  b(roll, roll) = integral(&C::b44, 0);
  a(sway, yaw) = a22x + u / w2 * b22;
  b(sway, yaw) = b22x - u * a22;
  a(yaw, sway) = a22x - u / w2 * b22;
  b(yaw, sway) = b22x + u * a22;
  a(roll, yaw) = a24x + u / w2 * b24;
  b(roll, yaw) = b24x - u * a24;
  a(yaw, roll) = a24x - u / w2 * b24;
  b(yaw, roll) = b24x + u * a24;
  a(yaw, yaw) = a22xx + u * u / w2 * a22;
  b(yaw, yaw) = b22xx + u * u / w2 * b22;
  if (transom_terms_ && u != 0.0 && solver_of_station_.front() >= 0) add_transom_terms(out, sections);
  return out;
}

void StripModel::add_transom_terms(StripCoefficients& out, const std::vector<SectionSolution>& sections) const {
  // The sectional force is (iω − U∂x)[−t W] with t = a − i b/ω the complex sectional added mass and W the
  // section's velocity amplitude (the operator form behind STF Table 1). Integrating U∂x(tW) over the length
  // leaves −U t_A W_A at the transom x_A (the bow section vanishes), and in the moments −∫ x U ∂x(tW) dx leaves
  // U x_A t_A W_A (pitch, M5 = −∫ x f3) or −U x_A t_A V_A (yaw, M6 = ∫ x f2). These end terms are STF's transom
  // terms; a radiation force ΔT per unit motion adds ΔA = Re ΔT/ω², ΔB = −Im ΔT/ω (F = (ω²A − iωB) η).
  using Complex = std::complex<double>;
  const double w = out.omega_e, u = out.speed, xa = x_.front();
  const auto& c = sections[static_cast<std::size_t>(solver_of_station_.front())].coefficients;
  const auto t = [&](double a, double b) { return Complex(a, -b / w); };
  const Complex i(0.0, 1.0);
  Eigen::Matrix<Complex, 6, 6> delta = Eigen::Matrix<Complex, 6, 6>::Zero();
  // Vertical plane: W_A = iω η3 + (U − iω x_A) η5.
  const Complex w3 = i * w, w5 = u - i * w * xa;
  const Complex t33 = t(c.a33, c.b33);
  delta(heave, heave) = -u * t33 * w3;
  delta(heave, pitch) = -u * t33 * w5;
  delta(pitch, heave) = u * xa * t33 * w3;
  delta(pitch, pitch) = u * xa * t33 * w5;
  // Lateral plane: V_A = iω η2 + (iω x_A − U) η6, roll velocity iω η4.
  const Complex v2 = i * w, v6 = i * w * xa - u, v4 = i * w;
  const Complex t22 = t(c.a22, c.b22), t24 = t(c.a24, c.b24), t44 = t(c.a44, c.b44);
  const std::array<int, 3> lateral{sway, roll, yaw};
  const std::array<Complex, 3> velocity{v2, v4, v6};
  for (std::size_t col = 0; col < 3; ++col) {
    // Sectional sway and roll momenta per unit motion of mode `col`: sway/yaw motions act through V, roll
    // through iω η4.
    const Complex sway_momentum = col == 1 ? t24 * velocity[col] : t22 * velocity[col];
    const Complex roll_momentum = col == 1 ? t44 * velocity[col] : t24 * velocity[col];
    delta(sway, lateral[col]) = -u * sway_momentum;
    delta(roll, lateral[col]) = -u * roll_momentum;
    delta(yaw, lateral[col]) = -u * xa * sway_momentum;
  }
  out.added_mass += delta.real() / (w * w);
  out.damping += -delta.imag() / w;
}

StripCoefficients StripModel::coefficients(double omega_e, double speed) const {
  return coefficients(sections(omega_e), omega_e, speed);
}

SectionWaveIntegrals section_wave_integrals(const SectionContour& wetted, double k, double sin_beta) {
  const auto& pts = wetted.points;
  const double s = sin_beta;
  Complex area_integral{}, area_moment{};
  for (std::size_t q = 1; q < pts.size(); ++q) {
    auto strip = [&](const ContourPoint& pt) {
      const double width = std::abs(k * s) > 1e-12 ? 2.0 * std::sin(k * s * pt.y) / (k * s) : 2.0 * pt.y;
      return std::exp(k * pt.z) * width;
    };
    area_integral += 0.5 * (pts[q].z - pts[q - 1].z) * (strip(pts[q]) + strip(pts[q - 1]));
    area_moment += 0.5 * (pts[q].z - pts[q - 1].z) * (pts[q].z * strip(pts[q]) + pts[q - 1].z * strip(pts[q - 1]));
  }
  return {area_integral, area_moment};
}

double section_pressure_moment(const SectionContour& wetted, double k, double sin_beta) {
  // 4-point Gauss–Legendre on [−1, 1] (Abramowitz & Stegun 25.4.30).
  constexpr std::array<double, 4> node{-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                       0.8611363115940526};
  constexpr std::array<double, 4> weight{0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                         0.3478548451374538};
  const double a = k * sin_beta;
  const auto& pts = wetted.points;
  double sum = 0.0;
  for (std::size_t q = 1; q < pts.size(); ++q) {
    const double dz = pts[q].z - pts[q - 1].z;
    if (dz == 0.0) continue;  // horizontal piece: no area
    for (std::size_t g = 0; g < node.size(); ++g) {
      const double t = 0.5 * (1.0 + node[g]);
      const double y = pts[q - 1].y + t * (pts[q].y - pts[q - 1].y);
      const double z = pts[q - 1].z + t * dz;
      const double width = std::abs(a) > 1e-12 ? 2.0 * std::sin(a * y) / a : 2.0 * y;  // ∫ cos(a y) dy over ±y
      sum += 0.5 * weight[g] * dz * z * std::exp(k * z) * width;
    }
  }
  return sum;
}

StationExcitation StripModel::station_excitation(const std::vector<SectionSolution>& sections, double omega,
                                                 double beta, double speed) const {
  const double k = omega * omega / g_;
  const double omega_e = spectra::encounter_frequency(omega, k, speed, std::cos(beta));
  const double s = std::sin(beta), c = std::cos(beta);
  const std::size_t n = x_.size();
  // Per station: FK and diffraction (STF: Haskind form with the 2D radiation potentials at ω_e) for sway,
  // heave and roll, and the surge FK volume integral; all with the phase e^{−ikx cos β}.
  StationExcitation out;
  auto& fk = out.froude_krylov;
  auto& dif = out.diffraction;
  auto& surge_fk = out.surge;
  auto& surge_fk_moment = out.surge_moment;
  fk.resize(n);
  dif.resize(n);
  surge_fk.assign(n, 0.0);
  surge_fk_moment.assign(n, 0.0);
  out.cut_face_moment.assign(n, 0.0);
  for (std::size_t idx = 0; idx < n; ++idx) {
    fk[idx] = dif[idx] = {Complex{}, Complex{}, Complex{}};
    if (solver_of_station_[idx] < 0) continue;
    const auto& solver = solvers_[static_cast<std::size_t>(solver_of_station_[idx])];
    const auto& sol = sections[static_cast<std::size_t>(solver_of_station_[idx])];
    const Complex phase = std::exp(Complex(0.0, -k * x_[idx] * c));
    const auto& panels = solver.panels();
    for (std::size_t p = 0; p < panels.size(); ++p) {
      const auto& panel = panels[p];
      const auto normal = generalised_normal(panel);
      const Complex wave = std::exp(Complex(k * panel.middle.y(), -k * panel.middle.x() * s));
      const Complex normal_velocity =
          Complex(0.0, g_ / omega) * k * Complex(panel.normal.y(), -s * panel.normal.x()) * wave;
      for (std::size_t j = 0; j < 3; ++j) {
        fk[idx][j] -= rho_ * g_ * wave * normal[j] * panel.length * phase;
        dif[idx][j] -= rho_ * Complex(0.0, omega_e) * sol.potential[j][p] * normal_velocity * panel.length * phase;
      }
    }
    // Surge: F1 = −∫_V ∂p0/∂x dV = i k cos β ρ g ∫ e^{−ikx cos β} ∫∫ e^{kz} cos(k y sin β) dA dx.
    const auto [area_integral, area_moment] = section_wave_integrals(wetted_[idx], k, s);
    surge_fk[idx] = Complex(0.0, k * c) * rho_ * g_ * area_integral * phase;
    // The z n1 part of the pitch normal n5 = z n1 − x n3: −∮ p0 z n1 dS = i k cos β ∫_V z p0 dV. It balances
    // the surge-pitch inertia coupling m z_G in long waves.
    surge_fk_moment[idx] = Complex(0.0, k * c) * rho_ * g_ * area_moment * phase;
    out.cut_face_moment[idx] = rho_ * g_ * section_pressure_moment(wetted_[idx], k, s) * phase;
  }
  return out;
}

Vector6cd StripModel::excitation(const std::vector<SectionSolution>& sections, double omega, double beta,
                                 double speed) const {
  const double omega_e = spectra::encounter_frequency(omega, omega * omega / g_, speed, std::cos(beta));
  const std::size_t n = x_.size();
  const auto e = station_excitation(sections, omega, beta, speed);
  const auto& fk = e.froude_krylov;
  const auto& dif = e.diffraction;
  auto integrate = [&](auto value) {
    std::vector<Complex> f(n);
    for (std::size_t idx = 0; idx < n; ++idx) f[idx] = value(idx);
    return trapezoid(x_, f);
  };
  const Complex speed_term = speed / Complex(0.0, omega_e);
  Vector6cd f;
  f(surge) = integrate([&](std::size_t i) { return e.surge[i]; });
  f(sway) = integrate([&](std::size_t i) { return fk[i][0] + dif[i][0]; });
  f(heave) = integrate([&](std::size_t i) { return fk[i][1] + dif[i][1]; });
  f(roll) = integrate([&](std::size_t i) { return fk[i][2] + dif[i][2]; });
  f(pitch) = integrate(
      [&](std::size_t i) { return e.surge_moment[i] - x_[i] * (fk[i][1] + dif[i][1]) - speed_term * dif[i][1]; });
  f(yaw) = integrate([&](std::size_t i) { return x_[i] * (fk[i][0] + dif[i][0]) + speed_term * dif[i][0]; });
  return f;
}

double StripModel::viscous_roll_damping(const StripCoefficients& c, double roll_amplitude) const {
  const double inertia = mass_(roll, roll) + c.added_mass(roll, roll);
  const double c44 = restoring_(roll, roll);
  const double critical = c44 > 0.0 ? 2.0 * std::sqrt(inertia * c44) : 0.0;
  const double amplitude = wave_amplitude_ * roll_amplitude;
  const double fractions = roll_linear_ * critical +
                           8.0 / (3.0 * std::numbers::pi) * std::abs(c.omega_e) * amplitude * roll_quadratic_ * inertia;
  if (!ikeda_) return fractions;
  const double w = std::abs(c.omega_e);
  return fractions + ikeda_->components(w, amplitude, c.speed).total().equivalent(w, amplitude);
}

StripResponse StripModel::response(double omega, double beta, double speed) const {
  StripResponse out;
  out.omega = omega;
  out.beta = beta;
  out.speed = speed;
  const double k = omega * omega / g_;
  out.omega_e = spectra::encounter_frequency(omega, k, speed, std::cos(beta));
  if (out.omega_e == 0.0 || !std::isfinite(out.omega_e)) {
    out.rao.setConstant(Complex(std::numeric_limits<double>::quiet_NaN(), 0.0));
    return out;
  }
  const double we = out.omega_e;
  const auto secs = sections(we);
  out.coefficients = coefficients(secs, we, speed);
  out.excitation = excitation(secs, omega, beta, speed);
  const Matrix6d inertia = mass_ + out.coefficients.added_mass;
  double roll_amplitude = 0.0;
  if (ikeda_) {
    // |X4| per unit amplitude with the viscous damping linearised at roll RAO amplitude a [rad/m]; the
    // equivalent damping grows with a, so |X4(a)| − a falls from |X4(0)| > 0 and has one root in [0, |X4(0)|].
    auto solve = [&](double a) {
      Matrix6d damping = out.coefficients.damping;
      damping(roll, roll) += viscous_roll_damping(out.coefficients, a);
      const Matrix6cd system =
          (-we * we * inertia + restoring_).cast<Complex>() + Complex(0.0, we) * damping.cast<Complex>();
      out.rao = system.partialPivLu().solve(out.excitation);
      return std::abs(out.rao(roll));
    };
    const double free = solve(0.0);
    auto excess = [&](double a) { return solve(a) - a; };
    const double at_free = excess(free);
    if (free > 0.0 && std::isfinite(free) && at_free < 0.0) {
      std::uintmax_t iterations = 100;
      const auto root = boost::math::tools::toms748_solve(excess, 0.0, free, free, at_free,
                                                          boost::math::tools::eps_tolerance<double>(40), iterations);
      solve(0.5 * (root.first + root.second));
    } else {
      solve(free);
    }
    return out;
  }
  for (int iteration = 0; iteration < 50; ++iteration) {
    Matrix6d damping = out.coefficients.damping;
    damping(roll, roll) += viscous_roll_damping(out.coefficients, roll_amplitude);
    const Matrix6cd system =
        (-we * we * inertia + restoring_).cast<Complex>() + Complex(0.0, we) * damping.cast<Complex>();
    out.rao = system.partialPivLu().solve(out.excitation);
    const double next = std::abs(out.rao(roll));
    if (roll_quadratic_ == 0.0 || std::abs(next - roll_amplitude) <= 1e-8 * (next + 1e-30)) break;
    roll_amplitude = next;
  }
  return out;
}

}  // namespace seaway::engine
