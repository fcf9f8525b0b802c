// The modal model's sectional building blocks and its frequency-domain twin (docs/time_domain.md "Modal model").

#include <Eigen/Dense>
#include <Eigen/SVD>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include <tbb/parallel_for.h>

#include "modal_internal.hpp"
#include "seaway/engine/modal/modal_model.hpp"
#include "seaway/engine/vessel/hydrostatics.hpp"
#include "seaway/kernels/error.hpp"
#include "seaway/spectra/dispersion.hpp"

namespace seaway::engine {

namespace {

using Complex = std::complex<double>;
using modal_detail::Density;

Eigen::Matrix3d coefficient_matrix(const SectionCoefficients& c, bool damping) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  m(0, 0) = damping ? c.b22 : c.a22;
  m(0, 2) = damping ? c.b24 : c.a24;
  m(2, 0) = damping ? c.b42 : c.a42;
  m(2, 2) = damping ? c.b44 : c.a44;
  m(1, 1) = damping ? c.b33 : c.a33;
  return m;
}

// ∫_{cut}^{bow} f dx = Σ w_k f_k for f linear between the stations, and f(cut) = Σ a_k f_k.
void cut_weights(const std::vector<double>& x, double cut, std::vector<double>& integral, std::vector<double>& at) {
  const std::size_t n = x.size();
  integral.assign(n, 0.0);
  at.assign(n, 0.0);
  if (cut >= x.back()) return;
  if (cut <= x.front()) {
    for (std::size_t k = 1; k < n; ++k) {
      integral[k - 1] += 0.5 * (x[k] - x[k - 1]);
      integral[k] += 0.5 * (x[k] - x[k - 1]);
    }
    return;
  }
  std::size_t i = 1;
  while (x[i] < cut) ++i;
  const double t = (cut - x[i - 1]) / (x[i] - x[i - 1]);
  at[i - 1] = 1.0 - t;
  at[i] = t;
  const double first = 0.5 * (x[i] - cut);  // trapezoid on [cut, x_i]: first (f(cut) + f_i)
  integral[i] += first;
  integral[i - 1] += first * (1.0 - t);
  integral[i] += first * t;
  for (std::size_t k = i + 1; k < n; ++k) {
    integral[k - 1] += 0.5 * (x[k] - x[k - 1]);
    integral[k] += 0.5 * (x[k] - x[k - 1]);
  }
}

// P = −ρ∫φ_s n dl of the body part: Z/(iω) β with β = iω J X + U L X, less the memory part of the U L X
// term, (Z − iωμ) U L X/(iω), which the time-domain model leaves out (see modal_simulator.cpp): so
// P = Z J X + μ U L X.
Vector3cd speed_potential(const Matrix3cd& z, const Eigen::Matrix3d& mu, const Vector3cd& jx, const Vector3cd& lx,
                          Complex /*iw*/) {
  return z * jx + mu.cast<Complex>() * lx;
}

// The per-station inputs of the twin's response at one (ω, β, U): impedances and wave blocks at ω_e.
struct ResponseInputs {
  std::vector<Matrix3cd> z;
  std::vector<StationWave> waves;
  double we = 0, speed = 0;
  double b44_speed = 0;  // B1 at the speed [N·m·s]
  std::vector<double> face;  // ∫∫ z dA of each station's mean wetted section [m³] (cut-face moment)
};

// The station densities of a motion X (η̇ = iω X, η̈ = −ω² X) plus, with `with_wave`, the wave forces.
std::vector<Density<Complex>> station_densities(const ModalSections& sections, const ResponseInputs& in,
                                                const Vector6cd& xm, bool with_wave) {
  const auto& stations = sections.stations();
  const auto& m = sections.vessel().mass;
  const double g = sections.strip().g(), rho = sections.strip().rho();
  const double we = in.we, speed = in.speed;
  const Complex iw(0.0, we);
  std::vector<Density<Complex>> d(stations.size());
  for (std::size_t k = 0; k < stations.size(); ++k) {
    const auto& s = stations[k];
    auto& v = d[k];
    v.fill(Complex{});
    const Vector6cd acc = -we * we * xm;
    v[0] = s.mass * (acc(0) + m.zg * acc(4));
    v[1] = s.mass * (acc(1) - m.zg * acc(3) + s.x * acc(5));
    v[2] = s.mass * (acc(2) - s.x * acc(4));
    v[3] = s.mass * m.kxx * m.kxx * acc(3) - m.zg * v[1];
    v[4] = s.mass * (m.kzz * m.kzz - m.kyy * m.kyy) * acc(5);
    const Vector3cd jx = s.j.cast<Complex>() * xm, lx = speed * s.l.cast<Complex>() * xm;
    Vector3cd beta_k = iw * jx + lx;
    if (with_wave) beta_k += in.waves[k].beta;
    const Vector3cd h = -in.z[k] * beta_k;
    Vector3cd p = speed_potential(in.z[k], s.mu, jx, lx, iw);
    if (with_wave) p += in.z[k] * in.waves[k].beta / iw;
    const double b = s.half_breadth;
    v[5] = h(0);
    v[6] = h(1) - rho * g * 2.0 * b * (xm(2) - s.x * xm(4));
    v[7] = h(2) - (rho * g * (2.0 / 3.0 * b * b * b + s.area * s.zb) - s.mass * g * m.zg) * xm(3) -
           iw * in.b44_speed * s.mass / m.mass * xm(3);
    v[8] = -(rho * g * s.area * s.zb - s.mass * g * m.zg) * xm(4);
    v[9] = p(0), v[10] = p(1), v[11] = p(2);
    v[13] = -rho * g * in.face[k] * (xm(2) - s.x * xm(4));
    if (with_wave) {
      const auto& w = in.waves[k];
      v[5] += w.froude_krylov(0);
      v[6] += w.froude_krylov(1);
      v[7] += w.froude_krylov(2);
      v[8] += w.surge_moment;
      v[12] += w.surge;
      v[13] += w.cut_face;
    }
  }
  return d;
}

// The radiation force of a unit motion e (for A, B): the densities' hydrodynamic part without hydrostatics and
// viscous roll, summed as the generalised force.
Vector6cd radiation_force(const ModalSections& sections, const ResponseInputs& in, const Vector6cd& e) {
  const Complex iw(0.0, in.we);
  Vector6cd radiation = Vector6cd::Zero();
  for (std::size_t k = 0; k < sections.stations().size(); ++k) {
    const auto& s = sections.stations()[k];
    const Vector3cd jx = s.j.cast<Complex>() * e, lx = in.speed * s.l.cast<Complex>() * e;
    const Vector3cd beta_k = iw * jx + lx;
    radiation += s.weight * (s.j.transpose().cast<Complex>() * (-in.z[k] * beta_k) +
                             in.speed * s.l.transpose().cast<Complex>() * speed_potential(in.z[k], s.mu, jx, lx, iw));
  }
  return radiation;
}

}  // namespace

const std::array<const char*, 5>& load_names() {
  static const std::array<const char*, 5> names{"vsf", "hsf", "tm", "vbm", "hbm"};
  return names;
}

ModalSections::ModalSections(const Vessel& vessel, const ModalOptions& options)
    : vessel_(vessel),
      options_(options),
      strip_(vessel, StripOptions{options.panels_per_side, options.surge_added_mass_fraction}) {
  const double widest = build_stations();
  build_frequency_grid(widest);
  find_band_max();
  assemble_global_matrices();
  find_roll_frequency_and_damping();
  set_roll_damping_speed(vessel.speed.value_or(0.0));
  build_restraints();
  build_cut_weights();
}

// The station blocks: position, trapezoidal weight, mass of the weight distribution (the vessel's table, else the
// default), the kinematic maps J_k, L_k, μ_k, G_k⁻¹ and the station hydrostatics. Returns the widest waterline [m].
double ModalSections::build_stations() {
  const auto& x = strip_.x();
  const std::size_t n = x.size();
  const auto weights = weight_distribution(x, vessel_);
  const auto hydro = compute_hydrostatics(vessel_.hull, vessel_.mass.kg);
  double widest = 0;
  for (std::size_t k = 0; k < n; ++k) {
    ModalStation s;
    s.x = x[k];
    s.weight = 0.5 * ((k > 0 ? x[k] - x[k - 1] : 0.0) + (k + 1 < n ? x[k + 1] - x[k] : 0.0));
    s.mass = weights.mass[k];
    s.solver = strip_.solver_of_station()[k];
    s.mu.setZero();
    s.gram_inv.setZero();
    s.j.setZero();
    s.l.setZero();
    s.j(0, 1) = 1.0, s.j(0, 5) = s.x;   // sway mode: η̇2 + x η̇6
    s.j(1, 2) = 1.0, s.j(1, 4) = -s.x;  // heave mode: η̇3 − x η̇5
    s.j(2, 3) = 1.0;                    // roll mode: η̇4
    s.l(0, 5) = -1.0;                   // −U η6
    s.l(1, 4) = 1.0;                    // +U η5
    if (s.solver >= 0) {
      const auto& solver = strip_.solvers()[static_cast<std::size_t>(s.solver)];
      s.mu = coefficient_matrix(solver.solve_infinite().coefficients, false);
      Eigen::Matrix3d gram = Eigen::Matrix3d::Zero();
      for (const auto& panel : solver.panels()) {
        const auto nn = generalised_normal(panel);
        const Eigen::Vector3d v(nn[0], nn[1], nn[2]);
        gram += v * v.transpose() * panel.length;
      }
      s.gram_inv = gram.inverse();
      s.half_breadth = solver.half_breadth();
      widest = std::max(widest, 2.0 * s.half_breadth);
    }
    s.area = hydro.sectional_area[k];
    s.zb = hydro.section_vcb[k];
    if (s.solver < 0) s.area = 0.0, s.half_breadth = 0.0;
    stations_.push_back(s);
  }
  return widest;
}

// Frequency grid of a', b': uniform up to ω²B/(2g) = omega_max_nondim at the widest station [m].
void ModalSections::build_frequency_grid(double widest) {
  const std::size_t n = stations_.size();
  const double omega_max = std::sqrt(2.0 * strip_.g() * options_.omega_max_nondim / widest);
  const int count = std::max(options_.frequencies, 8);
  for (int i = 1; i <= count; ++i) grid_.push_back(omega_max * double(i) / double(count));
  a_grid_.assign(n, std::vector<Eigen::Matrix3d>(grid_.size(), Eigen::Matrix3d::Zero()));
  b_grid_ = a_grid_;
  potential_grid_.assign(n, std::vector<std::vector<Complex>>(grid_.size()));
  // The close-fit solves are independent: in parallel over (station, frequency), each result in its slot.
  tbb::parallel_for(std::size_t(0), n * grid_.size(), [&](std::size_t task) {
    const std::size_t k = task / grid_.size(), f = task % grid_.size();
    if (stations_[k].solver < 0) return;
    const auto solution = strip_.solvers()[static_cast<std::size_t>(stations_[k].solver)].solve(grid_[f]);
    a_grid_[k][f] = coefficient_matrix(solution.coefficients, false);
    b_grid_[k][f] = coefficient_matrix(solution.coefficients, true);
    auto& potentials = potential_grid_[k][f];
    for (const auto& mode : solution.potential) potentials.insert(potentials.end(), mode.begin(), mode.end());
  });
}

// The highest relevant frequency: 99 % of ∫ b'_jj dω of each diagonal entry of each station.
void ModalSections::find_band_max() {
  for (std::size_t k = 0; k < stations_.size(); ++k) {
    if (stations_[k].solver < 0) continue;
    for (int e : {0, 1, 2}) {
      std::vector<double> cumulative(grid_.size(), 0.0);
      for (std::size_t i = 1; i < grid_.size(); ++i) {
        cumulative[i] = cumulative[i - 1] + 0.5 * (std::abs(b_grid_[k][i](e, e)) + std::abs(b_grid_[k][i - 1](e, e))) *
                                                (grid_[i] - grid_[i - 1]);
      }
      for (std::size_t i = 0; i < grid_.size(); ++i) {
        if (cumulative[i] >= 0.99 * cumulative.back()) {
          band_max_ = std::max(band_max_, grid_[i]);
          break;
        }
      }
    }
  }
}

// Global matrices from the station sums: M (with the constant surge added mass), Σ w J μ J, the restoring.
void ModalSections::assemble_global_matrices() {
  const double rho = strip_.rho(), g = strip_.g();
  mass_ = strip_.mass_matrix();
  mass_(0, 0) += options_.surge_added_mass_fraction * vessel_.mass.mass;
  const double zg = vessel_.mass.zg;
  for (const auto& s : stations_) {
    mu_total_ += s.weight * s.j.transpose() * s.mu * s.j;
    const double b = s.half_breadth, w = s.weight, m = s.mass;
    restoring_(2, 2) += w * rho * g * 2.0 * b;
    restoring_(2, 4) -= w * rho * g * 2.0 * b * s.x;
    restoring_(4, 2) -= w * rho * g * 2.0 * b * s.x;
    restoring_(4, 4) += w * (rho * g * (2.0 * b * s.x * s.x + s.area * s.zb) - m * g * zg);
    restoring_(3, 3) += w * (rho * g * (2.0 / 3.0 * b * b * b + s.area * s.zb) - m * g * zg);
  }
}

// Roll natural frequency with a'44(ω) of the grid, then the viscous roll damping's fractions of critical there.
void ModalSections::find_roll_frequency_and_damping() {
  const double i44 = mass_(3, 3), c44 = restoring_(3, 3);
  if (!(c44 > 0.0)) return;
  double a44 = mu_total_(3, 3);
  for (int it = 0; it < 50; ++it) {
    const double w = std::sqrt(c44 / (i44 + a44));
    double next = 0;
    for (std::size_t k = 0; k < stations_.size(); ++k) {
      if (stations_[k].solver < 0) continue;
      next += stations_[k].weight * std::imag(impedance_interpolated(k, w)(2, 2)) / w;
    }
    if (std::abs(next - a44) <= 1e-10 * std::abs(next)) break;
    a44 = next;
  }
  roll_frequency_ = std::sqrt(c44 / (i44 + a44));
  b44_fraction_linear_ = vessel_.roll_damping.linear * 2.0 * std::sqrt((i44 + a44) * c44);
  b44_fraction_quadratic_ = vessel_.roll_damping.quadratic * (i44 + a44);
}

// Soft restraints: k = (M + A∞)(2π/T)², b = 2 ζ √(k (M + A∞)).
void ModalSections::build_restraints() {
  const Matrix6d inertia = mass_ + mu_total_;
  const std::array<std::pair<int, double>, 3> springs{
      {{0, options_.restraint_period_surge}, {1, options_.restraint_period_sway}, {5, options_.restraint_period_yaw}}};
  for (const auto& [i, period] : springs) {
    if (!(period > 0.0) || !std::isfinite(period)) continue;
    const double k = inertia(i, i) * std::pow(2.0 * std::numbers::pi / period, 2);
    restraint_k_(i, i) = k;
    restraint_b_(i, i) = 2.0 * options_.restraint_damping * std::sqrt(k * inertia(i, i));
  }
}

void ModalSections::build_cut_weights() {
  cuts_ = vessel_.cuts;
  for (double cut : cuts_) {
    cut_integral_.emplace_back();
    cut_at_.emplace_back();
    cut_weights(strip_.x(), cut, cut_integral_.back(), cut_at_.back());
  }
}

double ModalSections::cut_face_area_moment(std::size_t k) const {
  const auto& wetted = strip_.wetted()[k];
  return wetted.points.empty() ? 0.0 : section_pressure_moment(wetted, 0.0, 0.0);
}

Matrix6d ModalSections::restraint_stiffness(double speed) const {
  Matrix6d k = restraint_k_;
  if (restraint_k_(5, 5) > 0.0) {
    double munk = 0;
    for (const auto& s : stations_) munk += s.weight * s.mu(0, 0);
    k(5, 5) += speed * speed * munk;
  }
  return k;
}

RollDampingPart ModalSections::roll_damping(double speed) const {
  RollDampingPart out{b44_fraction_linear_, b44_fraction_quadratic_};
  if (const auto* ikeda = strip_.ikeda(); ikeda && roll_frequency_ > 0.0) {
    // Ikeda's components at the roll natural frequency, the reference amplitude and the speed U
    // (docs/strip_theory.md "Viscous roll damping": the time-domain B1 φ̇ + B2 |φ̇| φ̇).
    const auto t = ikeda->components(roll_frequency_, ikeda->parameters().reference_amplitude, speed).total();
    out.linear += t.linear;
    out.quadratic += t.quadratic;
  }
  return out;
}

void ModalSections::set_roll_damping_speed(double speed) {
  const auto part = roll_damping(speed);
  b44_linear_ = part.linear, b44_quadratic_ = part.quadratic;
}

Matrix3cd ModalSections::impedance(std::size_t k, double omega_e) const {
  const auto& s = stations_[k];
  if (s.solver < 0) return Matrix3cd::Zero();
  const auto c = strip_.solvers()[static_cast<std::size_t>(s.solver)].solve(std::abs(omega_e)).coefficients;
  return Complex(0.0, omega_e) * coefficient_matrix(c, false).cast<Complex>() +
         coefficient_matrix(c, true).cast<Complex>();
}

std::vector<Matrix3cd> ModalSections::impedances(double omega_e) const {
  std::vector<Matrix3cd> out;
  for (std::size_t k = 0; k < stations_.size(); ++k) out.push_back(impedance(k, omega_e));
  return out;
}

Matrix3cd ModalSections::impedance_interpolated(std::size_t k, double omega_e) const {
  const auto& s = stations_[k];
  if (s.solver < 0) return Matrix3cd::Zero();
  const double w = std::abs(omega_e);
  Eigen::Matrix3d a, b;
  if (w >= grid_.back()) {
    // Above the grid: a' → μ, b' from the last value with the ω⁻⁴ fall of 2D damping (negligible there).
    const double r = grid_.back() / w;
    a = s.mu + (a_grid_[k].back() - s.mu) * r * r;
    b = b_grid_[k].back() * r * r * r * r;
  } else if (w <= grid_.front()) {
    a = a_grid_[k].front();
    b = b_grid_[k].front() * (w / grid_.front());
  } else {
    const double step = grid_[1] - grid_[0];
    const auto i = static_cast<std::size_t>(std::floor((w - grid_.front()) / step));
    const std::size_t lo = std::min(i, grid_.size() - 2);
    const double t = (w - grid_[lo]) / (grid_[lo + 1] - grid_[lo]);
    a = (1 - t) * a_grid_[k][lo] + t * a_grid_[k][lo + 1];
    b = (1 - t) * b_grid_[k][lo] + t * b_grid_[k][lo + 1];
  }
  return Complex(0.0, omega_e) * a.cast<Complex>() + b.cast<Complex>();
}

std::vector<Complex> ModalSections::radiation_potentials(std::size_t k, double omega_e, bool interpolated) const {
  const double w = std::abs(omega_e);
  std::vector<Complex> out;
  const auto& grid = potential_grid_[k];
  if (interpolated && w <= grid_.front()) {
    out = grid.front();  // below the grid: its first point, as a' in impedance_interpolated()
  } else if (interpolated && w >= grid_.back()) {
    out = grid.back();  // above it: its last point (the diffraction of such short waves is small)
  } else if (interpolated) {
    // Cubic (4-point Lagrange) in ω on the uniform grid, the nodes shifted inwards at its ends.
    const double step = grid_[1] - grid_[0];
    const auto i = static_cast<std::size_t>(std::floor((w - grid_.front()) / step));
    const std::size_t first = std::min(i > 0 ? i - 1 : 0, grid_.size() - 4);
    const double t = (w - grid_[first]) / step;  // node offsets 0, 1, 2, 3
    const std::array<double, 4> c{-(t - 1) * (t - 2) * (t - 3) / 6.0, t * (t - 2) * (t - 3) / 2.0,
                                  -t * (t - 1) * (t - 3) / 2.0, t * (t - 1) * (t - 2) / 6.0};
    out.assign(grid[first].size(), Complex{});
    for (std::size_t m = 0; m < 4; ++m) {
      for (std::size_t p = 0; p < out.size(); ++p) out[p] += c[m] * grid[first + m][p];
    }
  } else {
    const auto solution = strip_.solvers()[static_cast<std::size_t>(stations_[k].solver)].solve(w);
    for (const auto& mode : solution.potential) out.insert(out.end(), mode.begin(), mode.end());
  }
  // ω_e < 0 (waves overtaking the ship): the Hermitian continuation, as StripModel::sections().
  if (omega_e < 0.0) {
    for (auto& v : out) v = std::conj(v);
  }
  return out;
}

StationWave ModalSections::wave(std::size_t k, double omega, double beta, double speed, bool interpolated) const {
  StationWave out;
  const auto& s = stations_[k];
  const double g = strip_.g(), rho = strip_.rho();
  const double kw = omega * omega / g;
  const double sb = std::sin(beta), cb = std::cos(beta);
  const Complex phase = std::exp(Complex(0.0, -kw * s.x * cb));
  out.elevation = phase;
  out.slope = Complex(0.0, -kw * sb) * phase;
  if (s.solver < 0) return out;
  const auto& solver = strip_.solvers()[static_cast<std::size_t>(s.solver)];
  const double we = spectra::encounter_frequency(omega, kw, speed, cb);
  const bool diffraction = we != 0.0 && std::isfinite(we);
  const auto psi = diffraction ? radiation_potentials(k, we, interpolated) : std::vector<Complex>{};
  const std::size_t panels = solver.panels().size();
  Vector3cd projection = Vector3cd::Zero(), haskind = Vector3cd::Zero();
  for (std::size_t q = 0; q < panels; ++q) {
    const auto& panel = solver.panels()[q];
    const auto nn = generalised_normal(panel);
    const double y = panel.middle.x(), z = panel.middle.y();
    const Complex across = std::exp(Complex(0.0, -kw * y * sb));
    const Complex wave = std::exp(kw * z) * across;
    // u_w·n of the incident potential φ0 = (i g/ω) ζa e^{kz} e^{i(ωt − kx cos β − ky sin β)}.
    const Complex normal_velocity =
        Complex(0.0, g / omega) * kw * Complex(panel.normal.y(), -sb * panel.normal.x()) * wave;
    const Complex level = Complex(1.0, -kw * y * sb);  // ζ0 + y ∂ζ/∂y at the station, per ζ0
    for (int j = 0; j < 3; ++j) {
      out.froude_krylov[j] -= rho * g * wave * nn[std::size_t(j)] * panel.length;
      out.hydrostatic[j] -= rho * g * level * nn[std::size_t(j)] * panel.length;
      projection[j] -= nn[std::size_t(j)] * normal_velocity * panel.length;
      if (diffraction) haskind[j] -= psi[std::size_t(j) * panels + q] * normal_velocity * panel.length;
    }
  }
  out.froude_krylov *= phase;
  out.hydrostatic *= phase;
  out.beta = s.gram_inv.cast<Complex>() * projection * phase;
  if (diffraction) {
    // Haskind's diffraction density h_D = −iω_e ρ ∫ ψ_j ∂φ0/∂n dl (STF), and β_w with −Z β_w = h_D: the
    // least-squares β plus the correction in the range of Z (pseudo-inverse; a mode that radiates nothing,
    // e.g. roll of a circle about its centre, keeps its least-squares amplitude).
    const Vector3cd h_d = Complex(0.0, we) * rho * haskind * phase;
    const Matrix3cd z = interpolated ? impedance_interpolated(k, we) : impedance(k, we);
    Eigen::JacobiSVD<Matrix3cd> svd(z, Eigen::ComputeFullU | Eigen::ComputeFullV);
    svd.setThreshold(1e-10);
    out.beta += svd.solve(Vector3cd(-h_d - z * out.beta));
  }
  // Surge: F1 = −∫_A ∂p0/∂x dA = i k cos β ρ g ∫∫ e^{kz} e^{−iky sin β} dA (the even part in y), and its z moment.
  const auto& pts = strip_.wetted()[k].points;
  Complex area_integral{}, area_moment{};
  auto strip = [&](const ContourPoint& pt) {
    const double width = std::abs(kw * sb) > 1e-12 ? 2.0 * std::sin(kw * sb * pt.y) / (kw * sb) : 2.0 * pt.y;
    return std::exp(kw * pt.z) * width;
  };
  for (std::size_t q = 1; q < pts.size(); ++q) {
    area_integral += 0.5 * (pts[q].z - pts[q - 1].z) * (strip(pts[q]) + strip(pts[q - 1]));
    area_moment += 0.5 * (pts[q].z - pts[q - 1].z) * (pts[q].z * strip(pts[q]) + pts[q - 1].z * strip(pts[q - 1]));
  }
  out.surge = Complex(0.0, kw * cb) * rho * g * area_integral * phase;
  out.surge_moment = Complex(0.0, kw * cb) * rho * g * area_moment * phase;
  out.cut_face = rho * g * section_pressure_moment(strip_.wetted()[k], kw, sb) * phase;
  return out;
}

namespace {

// Which --dt the refused entries would all pass with, for the gate's message.
std::string passing_dt_hint(const std::vector<kernels::DampingTable>& refused,
                            const kernels::RetardationOptions& options) {
  const auto dt = kernels::passing_dt(refused, options);
  if (dt) return " (the refused kernels pass with --dt <= " + format_value(*dt) + " s)";
  return " (a smaller --dt does not make the refused kernels pass)";
}

}  // namespace

std::vector<StationKernels> ModalSections::kernels(double dt) const {
  std::vector<StationKernels> out(stations_.size());
  const std::array<std::pair<int, int>, 4> pairs{{{0, 0}, {0, 2}, {2, 2}, {1, 1}}};
  const std::array<const char*, 4> names{"b22", "b24", "b44", "b33"};
  kernels::RetardationOptions options;
  options.dt = dt;
  options.tmax = options_.kernel_tmax * std::min(1.0, std::sqrt(vessel_.hull.length / 100.0));
  options.gate_rms = options_.kernel_gate_rms;
  // The station kernels are checked with what the modal convolution (trapezoidal taps) applies.
  options.rebuild = kernels::CheckRebuild::trapezoidal;
  // A coarser tail quadrature than the kernel code's default (ratio 1.005 down to 1e-10): the tail of 2D
  // damping is smooth, and the default costs ~0.1 s per entry; the check below still gates every kernel.
  options.tail_ratio = 1.02;
  options.tail_cutoff = 1e-7;
  std::vector<std::string> refused(stations_.size() * pairs.size());
  std::vector<kernels::DampingTable> tables(refused.size());  // the refused entries' tables
  tbb::parallel_for(std::size_t(0), stations_.size() * pairs.size(), [&](std::size_t task) {
    const std::size_t k = task / pairs.size(), e = task % pairs.size();
    if (stations_[k].solver < 0) return;
    {
      const auto [i, j] = pairs[e];
      kernels::DampingTable table;
      table.name = std::string(names[e]);
      table.source = "station " + std::to_string(k) + " (x = " + format_value(stations_[k].x) + " m)";
      table.omega = grid_;
      // b' only: the tail exponent then follows the top of the table (the added-mass search of the
      // kernel code costs ~0.2 s per entry). a'(ω) = μ − (1/ω)∫K̇ sin ωt dt follows from the kernel; the
      // linear-limit test (tests/analytic/test_modal_linear.cpp) checks it against the close-fit a'.
      for (std::size_t f = 0; f < grid_.size(); ++f) table.b.push_back(b_grid_[k][f](i, j));
      table.a_inf = stations_[k].mu(i, j);
      table.diagonal = i == j;
      if (table.diagonal) {
        // Round-off of the close-fit solve leaves tiny negative values where b' vanishes (roll of a
        // near-circular section, very low ω); they are set to zero, anything larger stays for the check.
        const double peak = *std::max_element(table.b.begin(), table.b.end());
        for (double& b : table.b) {
          if (b < 0.0 && -b <= 1e-4 * peak) b = 0.0;
        }
      }
      auto kernel = kernels::compute_retardation_kernel(table, options);
      if (!kernel.check.accepted) refused[task] = format_value(kernel.check.rms_rel_error_b), tables[task] = table;
      out[k].entries[e] = std::move(kernel);
    }
  });
  std::vector<kernels::DampingTable> refused_tables;
  for (std::size_t task = 0; task < refused.size(); ++task) {
    if (!refused[task].empty()) refused_tables.push_back(tables[task]);
  }
  for (std::size_t task = 0; task < refused.size(); ++task) {
    if (refused[task].empty()) continue;
    const std::size_t k = task / pairs.size(), e = task % pairs.size();
    throw InputError({}, "station " + std::to_string(k) + " (x = " + format_value(stations_[k].x) + " m) " + names[e],
                     refused[task], "memory kernel refused by the quality gate (RMS error of the rebuilt damping)",
                     "<= " + format_value(options.gate_rms) + passing_dt_hint(refused_tables, options));
  }
  return out;
}

ModalResponse ModalSections::response(double omega, double beta, double speed, bool interpolated) const {
  ModalResponse out;
  out.omega = omega, out.beta = beta, out.speed = speed;
  const double g = strip_.g();
  const double we = spectra::encounter_frequency(omega, omega * omega / g, speed, std::cos(beta));
  out.omega_e = we;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (we == 0.0 || !std::isfinite(we)) {
    out.rao.setConstant(Complex(nan, 0.0));
    out.loads.assign(cuts_.size(), CutLoads{nan, nan, nan, nan, nan});
    return out;
  }
  ResponseInputs in;
  in.we = we, in.speed = speed;
  for (std::size_t k = 0; k < stations_.size(); ++k) {
    in.z.push_back(interpolated ? impedance_interpolated(k, we) : impedance(k, we));
    in.waves.push_back(wave(k, omega, beta, speed, interpolated));
    in.face.push_back(cut_face_area_moment(k));
  }
  in.b44_speed = roll_damping(speed).linear;  // B1 at this speed (Ikeda's lift and speed factors)
  // System: −ω² M X − F_ext(X) + K_r X + iω B_r X = F_wave, column by column.
  Eigen::Matrix<Complex, 6, 6> system;
  for (int i = 0; i < 6; ++i) {
    Vector6cd e = Vector6cd::Zero();
    e(i) = 1.0;
    const auto f = modal_detail::global_force(stations_, station_densities(*this, in, e, false), speed);
    for (int r = 0; r < 6; ++r) system(r, i) = -f[std::size_t(r)];
    const Vector6cd radiation = radiation_force(*this, in, e);
    for (int r = 0; r < 6; ++r) {
      out.added_mass(r, i) = std::real(radiation(r)) / (we * we);
      out.damping(r, i) = -std::imag(radiation(r)) / we;
    }
  }
  out.added_mass(0, 0) += options_.surge_added_mass_fraction * vessel_.mass.mass;
  const Complex iw(0.0, we);
  system += (-we * we * mass_ + restraint_stiffness(speed)).cast<Complex>() + iw * restraint_b_.cast<Complex>();
  const auto wave_force =
      modal_detail::global_force(stations_, station_densities(*this, in, Vector6cd::Zero(), true), speed);
  for (int r = 0; r < 6; ++r) out.excitation(r) = wave_force[std::size_t(r)];
  out.rao = system.partialPivLu().solve(out.excitation);
  const auto d = station_densities(*this, in, out.rao, true);
  for (std::size_t c = 0; c < cuts_.size(); ++c) {
    const auto l = modal_detail::cut_loads(*this, c, d, speed);
    out.loads.push_back({l[0], l[1], l[2], l[3], l[4]});
  }
  return out;
}

ModalSections::ModalSections(const Vessel& vessel, const ModalOptions& options, Restore)
    : vessel_(vessel),
      options_(options),
      strip_(vessel, StripOptions{options.panels_per_side, options.surge_added_mass_fraction}) {}

}  // namespace seaway::engine
