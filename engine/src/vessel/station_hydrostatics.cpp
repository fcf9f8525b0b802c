// Buoyancy on the stations' instantaneous wetted sections (docs/time_domain.md "Station hydrostatics").

#include "seaway/engine/vessel/station_hydrostatics.hpp"

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <stdexcept>

#include "seaway/engine/vessel/hydrostatics.hpp"
#include "seaway/kernels/error.hpp"

namespace seaway::engine {

StationHydrostatics::StationHydrostatics(const Hull& hull, double rho, double g) : rho_(rho), g_(g) {
  if (hull.stations.size() < 2) throw std::invalid_argument("StationHydrostatics: needs two stations");
  for (const auto& station : hull.stations) {
    x_.push_back(station.x);
    sections_.push_back(section_polygon(station.contour));
  }
  for (std::size_t k = 0; k < x_.size(); ++k) {
    const double left = k == 0 ? 0.0 : 0.5 * (x_[k] - x_[k - 1]);
    const double right = k + 1 == x_.size() ? 0.0 : 0.5 * (x_[k + 1] - x_[k]);
    strip_.push_back(left + right);
  }
}

HydrostaticLoad StationHydrostatics::load(double heave, const EulerAngles& attitude,
                                          const std::function<double(double)>& elevation) const {
  const Eigen::Matrix3d r = rotation_matrix(attitude);
  const Eigen::Vector2d normal(r(2, 1), r(2, 2));  // earth z of a station point = r20 x + r21 y + r22 z + heave
  HydrostaticLoad out;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < x_.size(); ++k) {
    const double x_earth = r(0, 0) * x_[k];
    const double zeta = elevation ? elevation(x_earth) : 0.0;
    const auto cut = clip_section(sections_[k], normal, zeta - heave - r(2, 0) * x_[k]);
    const double left = k == 0 ? 0.0 : 0.5 * (x_[k] - x_[k - 1]);
    const double right = k + 1 == x_.size() ? 0.0 : 0.5 * (x_[k + 1] - x_[k]);
    const double volume = cut.area * (left + right);
    const Eigen::Vector3d centre =
        r * Eigen::Vector3d(x_[k], cut.centroid.x(), cut.centroid.y()) + Eigen::Vector3d(0, 0, heave);
    out.volume += volume;
    first_moment += volume * centre;
  }
  const double weight = rho_ * g_ * out.volume;
  out.force = Eigen::Vector3d(0, 0, weight);
  if (out.volume > 0) out.centre = first_moment / out.volume;
  out.moment = out.centre.cross(out.force);
  return out;
}

std::vector<StationLoad> StationHydrostatics::station_loads(double heave, const EulerAngles& attitude,
                                                            const std::function<double(double)>& elevation) const {
  const Eigen::Matrix3d r = rotation_matrix(attitude);
  const Eigen::Vector2d normal(r(2, 1), r(2, 2));
  std::vector<StationLoad> out(x_.size());
  for (std::size_t k = 0; k < x_.size(); ++k) {
    const double zeta = elevation ? elevation(r(0, 0) * x_[k]) : 0.0;
    const auto cut = clip_section(sections_[k], normal, zeta - heave - r(2, 0) * x_[k]);
    StationLoad& s = out[k];
    s.x = x_[k];
    s.strip = strip_[k];
    s.area = cut.area;
    s.force = Eigen::Vector3d(0, 0, rho_ * g_ * cut.area);
    s.moment = (r * Eigen::Vector3d(x_[k], cut.centroid.x(), cut.centroid.y())).cross(s.force);
  }
  return out;
}

namespace {

// The frozen incident wave of froude_krylov_loads: elevation, pressure head and its gradient at earth points.
class FrozenWave {
 public:
  explicit FrozenWave(const std::vector<WaveComponent>& wave) {
    comps_.reserve(wave.size());
    for (const auto& w : wave) {
      comps_.push_back({w.amplitude, w.wavenumber * std::cos(w.heading), w.wavenumber * std::sin(w.heading),
                        w.wavenumber, w.phase});
    }
  }
  [[nodiscard]] double elevation(const Eigen::Vector3d& p) const {
    double zeta = 0.0;
    for (const auto& c : comps_) zeta += c.a * std::cos(c.kx * p.x() + c.ky * p.y() + c.phase);
    return zeta;
  }
  /// p/(ρ g) [m]: the hydrostatic head −Z plus the waves' a e^{kZ} cos(…).
  [[nodiscard]] double head(const Eigen::Vector3d& p) const {
    double head = -p.z();
    for (const auto& c : comps_) head += c.a * std::exp(c.k * p.z()) * std::cos(c.kx * p.x() + c.ky * p.y() + c.phase);
    return head;
  }
  /// ∇p/(ρ g) [-].
  [[nodiscard]] Eigen::Vector3d gradient(const Eigen::Vector3d& p) const {
    Eigen::Vector3d grad(0.0, 0.0, -1.0);
    for (const auto& c : comps_) {
      const double amplitude = c.a * std::exp(c.k * p.z()), angle = c.kx * p.x() + c.ky * p.y() + c.phase;
      const double sin_a = std::sin(angle), cos_a = std::cos(angle);
      grad += amplitude * Eigen::Vector3d(-c.kx * sin_a, -c.ky * sin_a, c.k * cos_a);
    }
    return grad;
  }

 private:
  struct Component {
    double a, kx, ky, k, phase;
  };
  std::vector<Component> comps_;
};

// Radon's 7-point rule on a triangle (Stroud 1971, T2:5-1): barycentric (u, v) and weight (summing to 1).
const std::array<std::array<double, 3>, 7>& radon_rule() {
  static const std::array<std::array<double, 3>, 7> rule = [] {
    const double r15 = std::sqrt(15.0);
    const double a1 = (6.0 - r15) / 21.0, a2 = (6.0 + r15) / 21.0;
    const double w1 = (155.0 - r15) / 1200.0, w2 = (155.0 + r15) / 1200.0;
    return std::array<std::array<double, 3>, 7>{{{1.0 / 3.0, 1.0 / 3.0, 0.225},
                                                 {a1, a1, w1},
                                                 {1.0 - 2.0 * a1, a1, w1},
                                                 {a1, 1.0 - 2.0 * a1, w1},
                                                 {a2, a2, w2},
                                                 {1.0 - 2.0 * a2, a2, w2},
                                                 {a2, 1.0 - 2.0 * a2, w2}}};
  }();
  return rule;
}

// 4-point Gauss–Legendre on [0, 1] (Abramowitz & Stegun 25.4.30).
constexpr std::array<double, 4> kGaussNode{0.0694318442029737, 0.3300094782075719, 0.6699905217924281,
                                           0.9305681557970263};
constexpr std::array<double, 4> kGaussWeight{0.1739274225803094, 0.3260725774196906, 0.3260725774196906,
                                             0.1739274225803094};

// One station of froude_krylov_loads: its section in earth axes relative to the body origin.
struct StationFrame {
  const std::vector<Eigen::Vector2d>& polygon;
  double x;
  const Eigen::Matrix3d& r;
  const Eigen::Vector3d& position;
  double rho, g;
};

// The pressure on the wet pieces of the contour (below the incident surface), 4-point Gauss per piece, added to
// the station's force and moment; the wet pieces' end points, in contour order, go to `outline`.
void add_contour_pressure(const StationFrame& f, const FrozenWave& wave, StationLoad& s,
                          std::vector<Eigen::Vector2d>& outline) {
  const auto& polygon = f.polygon;
  thread_local std::vector<Eigen::Vector3d> body;  // earth positions relative to the body origin
  thread_local std::vector<double> wet;            // Z − ζ at each vertex
  body.resize(polygon.size());
  wet.resize(polygon.size());
  for (std::size_t v = 0; v < polygon.size(); ++v) {
    body[v] = f.r * Eigen::Vector3d(f.x, polygon[v].x(), polygon[v].y());
    const Eigen::Vector3d earth = body[v] + f.position;
    wet[v] = earth.z() - wave.elevation(earth);
  }
  outline.clear();
  for (std::size_t v = 0; v < polygon.size(); ++v) {
    const std::size_t w = (v + 1) % polygon.size();
    double t0 = 0.0, t1 = 1.0;
    if (wet[v] > 0.0 && wet[w] > 0.0) continue;
    if (wet[v] > 0.0) t0 = wet[v] / (wet[v] - wet[w]);
    if (wet[w] > 0.0) t1 = wet[v] / (wet[v] - wet[w]);
    if (!(t1 > t0)) continue;
    outline.push_back(polygon[v] + t0 * (polygon[w] - polygon[v]));
    outline.push_back(polygon[v] + t1 * (polygon[w] - polygon[v]));
    const Eigen::Vector2d edge = polygon[w] - polygon[v];
    // Outward normal times length of a counter-clockwise polygon's edge, rotated to earth axes.
    const Eigen::Vector3d normal_length = f.r * Eigen::Vector3d(0.0, edge.y(), -edge.x());
    for (std::size_t q = 0; q < kGaussNode.size(); ++q) {
      const double t = t0 + (t1 - t0) * kGaussNode[q];
      const Eigen::Vector3d p = body[v] + t * (body[w] - body[v]);
      const Eigen::Vector3d df = -(kGaussWeight[q] * (t1 - t0) * f.rho * f.g * wave.head(p + f.position)) * normal_length;
      s.force += df;
      s.moment += p.cross(df);
    }
  }
}

// The wet region (the wet pieces joined by chords): its area (shoelace) and the longitudinal pressure gradient over
// it, −∫∫ (∇p · e_x') dA along e_x' = R e_x (the part of the hull pressure that the 3D normal's x component
// carries; without it a trimmed hull would lose Archimedes' law), by fan triangles from the first outline point
// with Radon's 7-point degree-5 rule (signed areas).
void add_longitudinal_gradient(const StationFrame& f, const FrozenWave& wave, const std::vector<Eigen::Vector2d>& outline,
                               StationLoad& s) {
  double twice_area = 0.0;
  for (std::size_t q = 0; q < outline.size(); ++q) {
    const Eigen::Vector2d& a = outline[q];
    const Eigen::Vector2d& b = outline[(q + 1) % outline.size()];
    twice_area += a.x() * b.y() - b.x() * a.y();
  }
  s.area = 0.5 * twice_area;
  const Eigen::Vector3d axis = f.r.col(0);
  for (std::size_t q = 1; q + 1 < outline.size(); ++q) {
    const Eigen::Vector2d e1 = outline[q] - outline[0], e2 = outline[q + 1] - outline[0];
    const double triangle = 0.5 * (e1.x() * e2.y() - e1.y() * e2.x());
    if (triangle == 0.0) continue;
    for (const auto& [u, v, w] : radon_rule()) {
      const Eigen::Vector2d point = outline[0] + u * e1 + v * e2;
      const Eigen::Vector3d p = f.r * Eigen::Vector3d(f.x, point.x(), point.y());
      const Eigen::Vector3d df = -(w * triangle * f.rho * f.g * wave.gradient(p + f.position).dot(axis)) * axis;
      s.force += df;
      s.moment += p.cross(df);
    }
  }
}

}  // namespace

std::vector<StationLoad> StationHydrostatics::froude_krylov_loads(const Eigen::Vector3d& position,
                                                                  const EulerAngles& attitude,
                                                                  const std::vector<WaveComponent>& wave) const {
  const Eigen::Matrix3d r = rotation_matrix(attitude);
  const FrozenWave frozen(wave);
  std::vector<StationLoad> out(x_.size());
  std::vector<Eigen::Vector2d> outline;
  for (std::size_t k = 0; k < x_.size(); ++k) {
    const StationFrame frame{sections_[k], x_[k], r, position, rho_, g_};
    StationLoad& s = out[k];
    s.x = x_[k];
    s.strip = strip_[k];
    add_contour_pressure(frame, frozen, s, outline);
    add_longitudinal_gradient(frame, frozen, outline, s);
  }
  return out;
}

HydrostaticLoad StationHydrostatics::sum(const std::vector<StationLoad>& stations) {
  HydrostaticLoad out;
  for (const auto& s : stations) {
    out.volume += s.strip * s.area;
    out.force += s.strip * s.force;
    out.moment += s.strip * s.moment;
  }
  return out;
}

StaticEquilibrium static_equilibrium(const StationHydrostatics& model, double mass, const Eigen::Vector3d& g_body,
                                     double heel, bool free_trim, const std::function<double(double)>& elevation) {
  const double weight = mass * model.g();
  struct State {
    HydrostaticLoad load;
    Eigen::Vector3d moment;
    Eigen::Vector2d residual;  // (F_Z − m g)/(m g) [-], M_Y about G/(m g) [m]
  };
  const auto evaluate = [&](double heave, double pitch) {
    State st;
    const EulerAngles attitude(heel, pitch, 0.0);
    st.load = model.load(heave, attitude, elevation);
    const Eigen::Vector3d g_point = rotation_matrix(attitude) * g_body + Eigen::Vector3d(0, 0, heave);
    st.moment = (st.load.centre - g_point).cross(st.load.force);
    st.residual = Eigen::Vector2d((st.load.force.z() - weight) / weight, free_trim ? st.moment.y() / weight : 0.0);
    return st;
  };
  double heave = 0.0, pitch = 0.0;
  State st = evaluate(heave, pitch);
  constexpr double dh = 1e-6, dp = 1e-7;  // finite-difference steps [m], [rad]
  for (int iteration = 0; iteration < 100; ++iteration) {
    if (std::abs(st.residual.x()) <= 1e-10 && std::abs(st.residual.y()) <= 1e-10 * (1.0 + g_body.norm())) {
      StaticEquilibrium out;
      out.heave = heave;
      out.pitch = pitch;
      out.buoyancy = st.load;
      out.moment_about_g = st.moment;
      out.gz = -st.moment.x() / weight;
      return out;
    }
    Eigen::Matrix2d jacobian = Eigen::Matrix2d::Identity();
    const State sh = evaluate(heave + dh, pitch);
    jacobian.col(0) = (sh.residual - st.residual) / dh;
    if (free_trim) {
      const State sp = evaluate(heave, pitch + dp);
      jacobian.col(1) = (sp.residual - st.residual) / dp;
    }
    Eigen::Vector2d step = -jacobian.fullPivLu().solve(st.residual);
    if (!free_trim) step.y() = 0.0;
    // Backtracking: halve the step until the residual norm decreases.
    double scale = 1.0;
    State trial = evaluate(heave + step.x(), pitch + step.y());
    while (trial.residual.norm() >= st.residual.norm() && scale > 1e-6) {
      scale *= 0.5;
      trial = evaluate(heave + scale * step.x(), pitch + scale * step.y());
    }
    heave += scale * step.x();
    pitch += scale * step.y();
    st = trial;
  }
  throw NumericalError("static_equilibrium: no equilibrium found at heel " + format_value(heel) + " rad");
}

}  // namespace seaway::engine
