#include "seaway/engine/hydro2d/green_function_2d.hpp"

#include <array>
#include <boost/math/quadrature/gauss.hpp>
#include <cmath>
#include <numbers>

#include "seaway/kernels/exponential_integral.hpp"

namespace seaway::engine {

namespace {

using Complex = std::complex<double>;
constexpr double two_pi = 2.0 * std::numbers::pi;
constexpr std::size_t max_order = 8;

struct GaussRule {
  std::size_t size = 0;
  std::array<double, max_order> nodes{};    // on [0, 1]
  std::array<double, max_order> weights{};  // summing to 1
};

template <std::size_t Order>
GaussRule make_rule() {
  using Gauss = boost::math::quadrature::gauss<double, Order>;
  GaussRule r;
  r.size = Order;
  const auto& x = Gauss::abscissa();
  const auto& w = Gauss::weights();
  for (std::size_t idx = 0; idx < x.size(); ++idx) {
    r.nodes[2 * idx] = 0.5 * (1.0 - x[idx]);
    r.nodes[2 * idx + 1] = 0.5 * (1.0 + x[idx]);
    r.weights[2 * idx] = 0.5 * w[idx];
    r.weights[2 * idx + 1] = 0.5 * w[idx];
  }
  return r;
}

/// Gauss-Legendre rules of order 2, 4 and 8, chosen by the field point's distance from the panel in panel
/// lengths: the smooth remainder varies on the scale of that distance (and of 1/K), so far panels need few
/// points. Orders are even, so no node sits at the panel middle.
const GaussRule& gauss_rule(double distance_in_lengths) {
  static const GaussRule rule2 = make_rule<2>(), rule4 = make_rule<4>(), rule8 = make_rule<8>();
  if (distance_in_lengths > 6.0) return rule2;
  if (distance_in_lengths > 2.5) return rule4;
  return rule8;
}

/// ∫_0^L ln|P − (A + t e)| dt and its gradient, in closed form. `side` is the unit normal m used for the
/// local coordinate v = (P − A)·m; with `on_panel`, v = +0 (the field point on the panel, m side).
struct LogIntegral {
  double value = 0.0;
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();
};

double log_primitive(double t, double v) {
  // F(t) = ½ t ln(t² + v²) − t + v atan(t/v), the primitive of ½ ln(t² + v²).
  const double r2 = t * t + v * v;
  const double log_term = r2 > 0.0 ? 0.5 * t * std::log(r2) : 0.0;
  const double angle_term = v != 0.0 ? v * std::atan(t / v) : 0.0;
  return log_term - t + angle_term;
}

LogIntegral log_integral(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& side,
                         const Eigen::Vector2d& field, OnPanel on_panel) {
  const double length = (b - a).norm();
  const Eigen::Vector2d e = (b - a) / length;
  const double u = (field - a).dot(e);
  const bool on = on_panel != OnPanel::no;
  const double v = on ? 0.0 : (field - a).dot(side);
  LogIntegral out;
  out.value = log_primitive(length - u, v) - log_primitive(-u, v);
  const double du = on ? 0.0 : std::log((field - a).norm() / (field - b).norm());
  const double dv = on_panel == OnPanel::normal_side ? std::numbers::pi
                    : on_panel == OnPanel::back_side ? -std::numbers::pi
                                                     : std::atan2(length * v, v * v + u * (u - length));
  out.gradient = du * e + dv * side;
  return out;
}

/// The smooth part of the finite-frequency G, W = −2 Re[e^u E1(u) + ln u] + 2π e^{Ka} sin(K|Δy|)
/// + 2πi e^{Ka} cos(KΔy), and its gradient; G = ln r + ln r' + 2 ln K + W. `log_r2` = ln(a² + Δy²).
struct Smooth {
  Complex value;
  Eigen::Vector2cd gradient;
};

Smooth smooth_part(double dy, double a, double log_r2, double k, double log_k) {
  const Complex u = k * Complex(a, dy);
  const Complex p = kernels::scaled_exponential_integral_e1(u);
  const double decay = two_pi * std::exp(k * a);
  const double sin_ky = std::sin(k * dy), cos_ky = std::cos(k * dy);
  const double sign = dy < 0.0 ? -1.0 : 1.0;
  const double sin_abs = sign * sin_ky;  // sin(K|Δy|)
  Smooth out;
  // Re ln u = ½ ln|u|² = ln K + ½ ln(a² + Δy²).
  const double real_part = -2.0 * p.real() - (2.0 * log_k + log_r2) + decay * sin_abs;
  const double imag_part = decay * cos_ky;
  out.value = Complex(real_part, imag_part);
  // d/du [e^u E1(u) + ln u] = e^u E1(u); ∂u/∂z = K, ∂u/∂y = iK.
  const Complex dz(-2.0 * k * p.real() + k * decay * sin_abs, k * imag_part);
  const Complex dydir(2.0 * k * p.imag() + k * decay * cos_ky * sign, -k * decay * sin_ky);
  out.gradient = Eigen::Vector2cd(dydir, dz);
  return out;
}

Smooth smooth_part(const Eigen::Vector2d& field, const Eigen::Vector2d& source, double k) {
  const double dy = field.x() - source.x();
  const double a = field.y() + source.y();
  return smooth_part(dy, a, std::log(a * a + dy * dy), k, std::log(k));
}

Eigen::Vector2d reflect(const Eigen::Vector2d& p) {
  return {p.x(), -p.y()};
}

}  // namespace

Complex green_function_2d(const Eigen::Vector2d& field, const Eigen::Vector2d& source, double k, FreeSurface surface) {
  const double r = (field - source).norm();
  const double r_image = (field - reflect(source)).norm();
  if (surface == FreeSurface::infinite_frequency) return std::log(r) - std::log(r_image);
  return std::log(r) + std::log(r_image) + 2.0 * std::log(k) + smooth_part(field, source, k).value;
}

Eigen::Vector2cd green_gradient_2d(const Eigen::Vector2d& field, const Eigen::Vector2d& source, double k,
                                   FreeSurface surface) {
  const Eigen::Vector2d d = field - source;
  const Eigen::Vector2d d_image = field - reflect(source);
  const Eigen::Vector2d rankine = d / d.squaredNorm();
  const Eigen::Vector2d image = d_image / d_image.squaredNorm();
  if (surface == FreeSurface::infinite_frequency) return (rankine - image).cast<Complex>();
  return (rankine + image).cast<Complex>() + smooth_part(field, source, k).gradient;
}

PanelInfluence rankine_influence(const Panel& panel, const Eigen::Vector2d& field, FreeSurface surface,
                                 OnPanel on_panel) {
  const auto direct = log_integral(panel.start, panel.end, panel.normal, field, on_panel);
  // ∫ ln|P − Q̄| ds = ∫ ln|P̄ − Q| ds: the closed form at the reflected field point, gradient reflected back.
  const auto image = log_integral(panel.start, panel.end, panel.normal, reflect(field), OnPanel::no);
  const Eigen::Vector2d image_gradient = reflect(image.gradient);
  PanelInfluence out;
  const double sign = surface == FreeSurface::infinite_frequency ? -1.0 : 1.0;
  out.potential = direct.value + sign * image.value;
  out.gradient = (direct.gradient + sign * image_gradient).cast<Complex>();
  return out;
}

std::vector<SmoothNode> smooth_nodes(const Panel& panel, const Eigen::Vector2d& field) {
  const auto& rule = gauss_rule((field - panel.middle).norm() / panel.length);
  std::vector<SmoothNode> nodes(rule.size);
  for (std::size_t idx = 0; idx < rule.size; ++idx) {
    const Eigen::Vector2d q = panel.start + rule.nodes[idx] * (panel.end - panel.start);
    SmoothNode& node = nodes[idx];
    node.dy = field.x() - q.x();
    node.a = field.y() + q.y();
    node.log_r2 = std::log(node.a * node.a + node.dy * node.dy);
    node.weight = rule.weights[idx] * panel.length;
  }
  return nodes;
}

PanelInfluence smooth_influence(std::span<const SmoothNode> nodes, double panel_length, double k) {
  PanelInfluence out;
  const double log_k = std::log(k);
  out.potential = 2.0 * log_k * panel_length;
  out.gradient = Eigen::Vector2cd::Zero();
  for (const auto& node : nodes) {
    const auto smooth = smooth_part(node.dy, node.a, node.log_r2, k, log_k);
    out.potential += node.weight * smooth.value;
    out.gradient += node.weight * smooth.gradient;
  }
  return out;
}

PanelInfluence panel_influence(const Panel& panel, const Eigen::Vector2d& field, double k, FreeSurface surface,
                               OnPanel on_panel) {
  PanelInfluence out = rankine_influence(panel, field, surface, on_panel);
  if (surface == FreeSurface::infinite_frequency) return out;
  const auto smooth = smooth_influence(smooth_nodes(panel, field), panel.length, k);
  out.potential += smooth.potential;
  out.gradient += smooth.gradient;
  return out;
}

}  // namespace seaway::engine
