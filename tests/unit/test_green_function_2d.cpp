// The 2D pulsating-source Green function against the conditions that define it (Wehausen & Laitone 1960
// §13): harmonic away from the source, ∂G/∂z = K G on z = 0, reciprocity, outgoing waves at infinity, the
// gradient against finite differences, and the panel integral against brute-force quadrature.

#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <numbers>

#include "seaway/engine/hydro2d/green_function_2d.hpp"

namespace {

using seaway::engine::FreeSurface;
using seaway::engine::green_function_2d;
using seaway::engine::green_gradient_2d;
using Complex = std::complex<double>;
using Vec = Eigen::Vector2d;

constexpr double k = 0.37;  // K = ω²/g [1/m], an arbitrary finite value

Complex g_at(const Vec& p, const Vec& q) {
  return green_function_2d(p, q, k, FreeSurface::finite_frequency);
}

TEST(GreenFunction2d, SatisfiesLaplace) {
  // Five-point Laplacian with h = 1e-3: truncation O(h² G'''') ~ 1e-6 relative to the terms (~1/h²·G).
  const Vec q(0.4, -1.3);
  const double h = 1e-3;
  for (const Vec& p : {Vec(2.0, -0.5), Vec(-3.0, -2.0), Vec(0.5, -4.0), Vec(7.0, -0.1)}) {
    const Complex lap = (g_at(p + Vec(h, 0), q) + g_at(p - Vec(h, 0), q) + g_at(p + Vec(0, h), q) +
                         g_at(p - Vec(0, h), q) - 4.0 * g_at(p, q)) /
                        (h * h);
    EXPECT_LT(std::abs(lap), 1e-4) << p.transpose();
  }
}

TEST(GreenFunction2d, FreeSurfaceCondition) {
  // ∂G/∂z − K G = 0 on z = 0 (linear free-surface condition with e^{iωt}), from the analytic gradient.
  const Vec q(0.0, -1.0);
  for (double y : {-6.0, -1.0, 0.3, 2.5, 11.0}) {
    const Vec p(y, 0.0);
    const Complex residual = green_gradient_2d(p, q, k, FreeSurface::finite_frequency)(1) - k * g_at(p, q);
    EXPECT_LT(std::abs(residual), 1e-12 * (1.0 + std::abs(g_at(p, q)))) << y;
  }
  // Infinite frequency: G = 0 on z = 0.
  EXPECT_LT(std::abs(green_function_2d(Vec(1.2, 0.0), q, k, FreeSurface::infinite_frequency)), 1e-15);
}

TEST(GreenFunction2d, Reciprocity) {
  const Vec p(1.7, -0.4), q(-0.8, -2.2);
  EXPECT_LT(std::abs(g_at(p, q) - g_at(q, p)), 1e-12 * std::abs(g_at(p, q)));
}

TEST(GreenFunction2d, OutgoingWavesFarAway) {
  // |y| → ∞: G → 2πi e^{K(z+η)} e^{−iK|y−η_y|} (outgoing with e^{iωt}); the local part decays like 1/(K r)².
  const Vec q(0.5, -1.0);
  for (double y : {400.0, -400.0}) {
    const Vec p(y, -0.7);
    const Complex expected = Complex(0.0, 2.0 * std::numbers::pi) * std::exp(k * (p.y() + q.y())) *
                             std::exp(Complex(0.0, -k * std::abs(p.x() - q.x())));
    EXPECT_LT(std::abs(g_at(p, q) - expected), 1e-4) << y;
  }
}

TEST(GreenFunction2d, GradientMatchesFiniteDifferences) {
  const Vec q(-0.3, -0.9);
  const double h = 1e-6;
  for (const Vec& p : {Vec(0.1, -0.2), Vec(-2.0, -1.5), Vec(3.0, -0.01), Vec(-0.3, -3.0)}) {
    const auto grad = green_gradient_2d(p, q, k, FreeSurface::finite_frequency);
    const Complex dy = (g_at(p + Vec(h, 0), q) - g_at(p - Vec(h, 0), q)) / (2 * h);
    const Complex dz = (g_at(p + Vec(0, h), q) - g_at(p - Vec(0, h), q)) / (2 * h);
    // Central differences with h = 1e-6: round-off ~1e-16/1e-6 = 1e-10 relative to |G| ~ 1.
    EXPECT_LT(std::abs(grad(0) - dy), 1e-7) << p.transpose();
    EXPECT_LT(std::abs(grad(1) - dz), 1e-7) << p.transpose();
  }
}

TEST(GreenFunction2d, PanelIntegralMatchesAdaptiveQuadrature) {
  // A panel near the surface and a field point near it: the closed-form Rankine parts plus Gauss-Legendre
  // against adaptive Gauss-Kronrod of the pointwise G.
  seaway::engine::Panel panel;
  panel.start = Vec(0.8, -0.6);
  panel.end = Vec(1.0, 0.0);
  panel.length = (panel.end - panel.start).norm();
  panel.middle = 0.5 * (panel.start + panel.end);
  const Vec e = (panel.end - panel.start) / panel.length;
  panel.normal = Vec(e.y(), -e.x());
  using GK = boost::math::quadrature::gauss_kronrod<double, 31>;
  for (const Vec& p : {Vec(0.95, -0.05), Vec(0.2, -0.9), Vec(-1.0, 0.0)}) {
    const auto influence =
        seaway::engine::panel_influence(panel, p, k, FreeSurface::finite_frequency, seaway::engine::OnPanel::no);
    auto point = [&](double t) { return g_at(p, panel.start + t * (panel.end - panel.start)) * panel.length; };
    const double re = GK::integrate([&](double t) { return point(t).real(); }, 0.0, 1.0, 15, 1e-13);
    const double im = GK::integrate([&](double t) { return point(t).imag(); }, 0.0, 1.0, 15, 1e-13);
    // The remainder after the closed-form logs behaves like K r' ln(K r') near the waterline end, so the
    // 8-point rule is algebraically, not spectrally, accurate there: 1e-7 against |∫G| ~ 0.5.
    EXPECT_LT(std::abs(influence.potential - Complex(re, im)), 1e-7) << p.transpose();
  }
}

}  // namespace
