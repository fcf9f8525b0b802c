// The submergence correction β′ in the time-domain modal model (modal_submergence_force.hpp).

#include "modal_submergence_force.hpp"

#include <cmath>
#include <numbers>

#include "seaway/engine/timedomain/integrator.hpp"
#include "seaway/engine/geometry/rigid_body.hpp"

namespace seaway::engine::modal_detail {

std::vector<StationShapeNorms> station_shape_norms(const Vessel& vessel) {
  std::vector<StationShapeNorms> out;
  for (const auto& station : vessel.hull.stations) out.emplace_back(station.contour);
  return out;
}

namespace {

// Central difference at sample i of spacing h: 5 points inside, 3 near the ends, one-sided at them.
double rate_on_grid(const std::vector<double>& x, std::size_t i, double h) {
  const std::size_t m = x.size();
  if (m < 2 || i >= m) return 0.0;
  if (i >= 2 && i + 2 < m) return (x[i - 2] - 8.0 * x[i - 1] + 8.0 * x[i + 1] - x[i + 2]) / (12.0 * h);
  if (i >= 1 && i + 1 < m) return (x[i + 1] - x[i - 1]) / (2.0 * h);
  return i == 0 ? (x[1] - x[0]) / h : (x[m - 1] - x[m - 2]) / h;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d out;
  out << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return out;
}

}  // namespace

double sample_rate(const std::vector<double>& x, std::size_t j, bool midpoints, double half_step) {
  if (x.empty()) return 0.0;
  if (!midpoints) return rate_on_grid(x, j, half_step);
  const std::size_t n = j / 2;
  const double h = 2.0 * half_step;
  if (j % 2 == 0) return rate_on_grid(x, n, h);
  // Midpoint of x_n and x_{n+1}: (x_{n−1} − 27 x_n + 27 x_{n+1} − x_{n+2}) / (24 h), O(h⁴).
  if (n >= 1 && n + 2 < x.size()) return (x[n - 1] - 27.0 * x[n] + 27.0 * x[n + 1] - x[n + 2]) / (24.0 * h);
  if (n + 1 < x.size()) return (x[n + 1] - x[n]) / h;
  return 0.0;
}

SubmergenceForce::SubmergenceForce(const ModalSections& s, const std::vector<StationShapeNorms>& norms, double speed,
                                   const std::vector<std::vector<double>>& beta,
                                   const std::vector<std::vector<double>>& zeta,
                                   const std::vector<std::vector<double>>& slope, double half_step, bool midpoints,
                                   double ramp, bool unit_factors)
    : s_(s),
      norms_(norms),
      speed_(speed),
      beta_(beta),
      zeta_(zeta),
      slope_(slope),
      half_step_(half_step),
      midpoints_(midpoints),
      ramp_(ramp),
      unit_(unit_factors),
      n_(s.stations().size()),
      f_(n_, {1.0, 1.0, 1.0}),
      fdot_(n_, {0.0, 0.0, 0.0}),
      beta_now_(n_, {0.0, 0.0, 0.0}),
      delta_(n_, {0.0, 0.0, 0.0}),
      delta_dot_(n_, {0.0, 0.0, 0.0}),
      d_(n_) {}

std::vector<kernels::ConvolutionKernel> SubmergenceForce::kernels(const std::vector<StationKernels>& station,
                                                                  std::size_t input_offset,
                                                                  std::size_t output_offset) const {
  std::vector<kernels::ConvolutionKernel> out;
  const auto& st = s_.stations();
  // K̇_k entries (a, b) of the sway/heave/roll matrix: 22, 24 = 42, 44, 33 (StationKernels order).
  const std::array<std::array<int, 3>, 5> entries{{{0, 0, 0}, {0, 2, 1}, {2, 0, 1}, {2, 2, 2}, {1, 1, 3}}};
  for (std::size_t k = 0; k < n_; ++k) {
    if (st[k].solver < 0) continue;
    // 0: h = −K̇*δ; 1: P = (K − K(T))*δ, K(t) = ∫₀^t K̇ (the kernel module's K) and T its last
    // time (only at speed: P enters through U).
    for (int part = 0; part < 2; ++part) {
      if (part == 1 && speed_ == 0.0) continue;
      for (const auto& [a, b, e] : entries) {
        const auto& r = station[k].entries[std::size_t(e)];
        const auto& kdot = r.kdot;
        std::vector<double> taps(kdot.size());
        if (part == 0) {
          for (std::size_t m = 0; m < kdot.size(); ++m) taps[m] = -kdot[m];
        } else {
          // K from the kernel module (its own transform of b'), or the trapezoidal integral of K̇.
          double integral = 0;
          for (std::size_t m = 0; m < kdot.size(); ++m) {
            if (m > 0) integral += 0.5 * (r.t[m] - r.t[m - 1]) * (kdot[m - 1] + kdot[m]);
            taps[m] = r.k.size() == kdot.size() ? r.k[m] : integral;
          }
          const double end = taps.empty() ? 0.0 : taps.back();
          for (auto& v : taps) v -= end;
        }
        double peak = 0;
        for (std::size_t m = 0; m < taps.size(); ++m) {
          if (m == 0) taps[m] *= 0.5;  // trapezoidal rule at lag 0
          peak = std::max(peak, std::abs(taps[m]));
        }
        if (peak == 0.0) continue;
        out.push_back({output_offset + std::size_t(part) * 3 * n_ + 3 * k + std::size_t(a),
                       input_offset + 3 * k + std::size_t(b), std::move(taps)});
      }
    }
  }
  return out;
}

void SubmergenceForce::stage(std::span<const double> state, std::span<const double> extra) const {
  std::array<double, 13> key{};
  key[0] = extra[0];
  for (std::size_t i = 0; i < 12; ++i) key[1 + i] = state[i];
  if (have_ && key == key_) return;
  key_ = key, have_ = true;
  const auto& st = s_.stations();
  const double t = extra[0], u = speed_;
  const auto j = static_cast<std::size_t>(std::llround(std::max(t, 0.0) / half_step_));
  const double r = ramp_factor(t, ramp_), rdot = ramp_rate(t, ramp_);
  const Eigen::Map<const Eigen::Matrix<double, 6, 1>> eta(state.data()), vel(state.data() + 6);
  const EulerAngles angles(eta(3), eta(4), eta(5));
  const Eigen::Matrix3d rot = rotation_matrix(angles);
  const Eigen::Matrix3d rot_dot = skew(euler_rate_to_earth_rate(angles) * vel.tail<3>()) * rot;
  added_.setZero();
  any_added_ = false;
  for (std::size_t k = 0; k < n_; ++k) {
    const auto& sk = st[k];
    auto& f = f_[k];
    auto& fd = fdot_[k];
    f = {1.0, 1.0, 1.0}, fd = {0.0, 0.0, 0.0};
    if (sk.solver < 0) {
      beta_now_[k] = delta_[k] = delta_dot_[k] = {0.0, 0.0, 0.0};
      continue;
    }
    if (!unit_) {
      // The station's clip line n·p ≤ level in station coordinates (ModalDynamics::hydrostatic) and its rate.
      const double zw = modal_detail::sample(zeta_[k], j, midpoints_),
                   sw = modal_detail::sample(slope_[k], j, midpoints_);
      const double zeta = r * zw, slope = r * sw;
      const double zeta_dot = rdot * zw + r * sample_rate(zeta_[k], j, midpoints_, half_step_);
      const double slope_dot = rdot * sw + r * sample_rate(slope_[k], j, midpoints_, half_step_);
      const double x = sk.x;
      const Eigen::Vector2d normal(rot(2, 1) - slope * rot(1, 1), rot(2, 2) - slope * rot(1, 2));
      const double level = zeta + slope * (eta(1) + rot(1, 0) * x) - eta(2) - rot(2, 0) * x;
      const Eigen::Vector2d normal_dot(rot_dot(2, 1) - slope_dot * rot(1, 1) - slope * rot_dot(1, 1),
                                       rot_dot(2, 2) - slope_dot * rot(1, 2) - slope * rot_dot(1, 2));
      const double level_dot = zeta_dot + slope_dot * (eta(1) + rot(1, 0) * x) + slope * (vel(1) + rot_dot(1, 0) * x) -
                               vel(2) - rot_dot(2, 0) * x;
      ShapeNorms rate{};
      const ShapeNorms now = norms_[k].wetted(normal, level, normal_dot, level_dot, rate);
      const auto& inv = norms_[k].inverse_mean();
      for (std::size_t l = 0; l < 3; ++l) {
        if (inv[l] == 0.0) continue;
        f[l] = now[l] * inv[l], fd[l] = rate[l] * inv[l];
      }
    }
    const Eigen::Vector3d body = sk.j * vel + u * (sk.l * eta);
    const Eigen::Vector3d body_dot = u * (sk.l * vel);  // without the J η̈ part
    Eigen::Matrix3d scale = Eigen::Matrix3d::Zero();
    for (std::size_t l = 0; l < 3; ++l) {
      const auto& series = beta_[3 * k + l];
      const double bw = modal_detail::sample(series, j, midpoints_);
      const double bw_dot = rdot * bw + r * sample_rate(series, j, midpoints_, half_step_);
      const double b = body(Eigen::Index(l)) + r * bw;
      beta_now_[k][l] = b;
      delta_[k][l] = (f[l] - 1.0) * b;
      delta_dot_[k][l] = fd[l] * b + (f[l] - 1.0) * (body_dot(Eigen::Index(l)) + bw_dot);
      scale(Eigen::Index(l), Eigen::Index(l)) = f[l] - 1.0;
      if (f[l] != 1.0) any_added_ = true;
    }
    if (any_added_) added_ += sk.weight * sk.j.transpose() * (sk.mu * scale) * sk.j;
  }
}

void SubmergenceForce::memory_input(std::span<const double> state, std::span<const double> extra,
                                    std::span<double> input) const {
  stage(state, extra);
  for (std::size_t k = 0; k < n_; ++k) {
    for (std::size_t l = 0; l < 3; ++l) input[3 * k + l] = delta_[k][l];
  }
}

void SubmergenceForce::rates(std::span<const double> state, std::span<const double> extra,
                             std::span<double> out) const {
  (void)state, (void)extra;
  out[0] = 1.0;
}

void SubmergenceForce::add_force(std::span<const double> state, std::span<const double> extra,
                                 std::span<const double> memory, Eigen::Matrix<double, 6, 1>& force) const {
  stage(state, extra);
  const auto& st = s_.stations();
  for (std::size_t k = 0; k < n_; ++k) {
    auto& v = d_[k];
    v.fill(0.0);
    if (st[k].solver < 0) continue;
    const Eigen::Vector3d delta(delta_[k][0], delta_[k][1], delta_[k][2]);
    const Eigen::Vector3d delta_dot(delta_dot_[k][0], delta_dot_[k][1], delta_dot_[k][2]);
    const Eigen::Vector3d h = -st[k].mu * delta_dot, p = st[k].mu * delta;
    for (std::size_t l = 0; l < 3; ++l) {
      v[5 + l] = h(Eigen::Index(l)) + (memory.empty() ? 0.0 : memory[3 * k + l]);
      v[9 + l] = p(Eigen::Index(l)) + (memory.empty() ? 0.0 : memory[3 * n_ + 3 * k + l]);
    }
  }
  const auto f = global_force(st, d_, speed_);
  for (std::size_t i = 0; i < 6; ++i) force(Eigen::Index(i)) += f[i];
}

void SubmergenceForce::correct_acceleration(const Eigen::Matrix<double, 6, 6>& mass,
                                            Eigen::Matrix<double, 6, 1>& acc) const {
  if (!any_added_) return;
  const Eigen::Matrix<double, 6, 6> total = mass + added_;
  acc -= total.partialPivLu().solve(added_ * acc);
}

void SubmergenceForce::add_densities(std::span<const double> state, std::span<const double> extra,
                                     std::span<const double> memory, const Eigen::Matrix<double, 6, 1>& acc,
                                     std::vector<Density<double>>& d) const {
  Eigen::Matrix<double, 6, 1> unused = Eigen::Matrix<double, 6, 1>::Zero();
  add_force(state, extra, memory, unused);  // fills d_ for this state
  const auto& st = s_.stations();
  for (std::size_t k = 0; k < n_; ++k) {
    if (st[k].solver < 0) continue;
    const Eigen::Vector3d ja = st[k].j * acc;
    Eigen::Vector3d scaled;
    for (std::size_t l = 0; l < 3; ++l) scaled(Eigen::Index(l)) = (f_[k][l] - 1.0) * ja(Eigen::Index(l));
    const Eigen::Vector3d h = -st[k].mu * scaled;
    for (std::size_t l = 0; l < 3; ++l) {
      d[k][5 + l] += d_[k][5 + l] + h(Eigen::Index(l));
      d[k][9 + l] += d_[k][9 + l];
    }
  }
}

}  // namespace seaway::engine::modal_detail
