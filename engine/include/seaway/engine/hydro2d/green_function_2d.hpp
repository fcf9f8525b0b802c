#pragma once
/// \file
/// The 2D pulsating-source Green function in deep water and its integrals over straight source panels
/// (Frank 1967; Wehausen & Laitone 1960 §13). Coordinates (y, z) of DESIGN §3, fluid in z < 0, harmonic
/// time factor e^{iωt}, free-surface condition ∂G/∂z = K G on z = 0 with K = ω²/g, outgoing waves.
///
/// For a field point P = (y, z) and a source Q = (η_y, η_z), with r = |P − Q|, r' = |P − Q̄| (Q̄ the image
/// above the surface), a = z + η_z ≤ 0, Δy = y − η_y and u = K (a + iΔy):
///
///     G = ln r − ln r' − 2 Re[e^u E1(u)] + 2π e^{Ka} sin(K|Δy|) + 2πi e^{Ka} cos(KΔy).
///
/// The limits are G = ln r − ln r' (K → ∞, φ = 0 on z = 0) and G = ln r + ln r' + const (K → 0).

#include <Eigen/Core>
#include <complex>
#include <span>
#include <vector>

#include "seaway/engine/geometry/section_contour.hpp"

namespace seaway::engine {

/// Which free-surface condition the Green function satisfies.
enum class FreeSurface {
  finite_frequency,    ///< ∂G/∂z = K G with outgoing waves, 0 < K < ∞
  infinite_frequency,  ///< G = 0 on z = 0 (K → ∞)
};

/// Where the field point lies relative to the source panel.
enum class OnPanel {
  no,           ///< off the panel (or on its line outside it)
  normal_side,  ///< the panel's middle, approached from the side its normal points to
  back_side,    ///< the panel's middle, approached from the other side
};

/// The integral of G over a panel (per unit source strength) and its gradient at the field point.
struct PanelInfluence {
  std::complex<double> potential;  ///< ∫ G ds [m]
  Eigen::Vector2cd gradient;       ///< ∇_P ∫ G ds, (∂/∂y, ∂/∂z) [-]
};

/// G at a point, for tests and far-field checks. `k` is K = ω²/g [1/m], ignored for infinite frequency.
[[nodiscard]] std::complex<double> green_function_2d(const Eigen::Vector2d& field, const Eigen::Vector2d& source,
                                                     double k, FreeSurface surface);

/// ∇_P G at a point (∂/∂y, ∂/∂z) [1/m].
[[nodiscard]] Eigen::Vector2cd green_gradient_2d(const Eigen::Vector2d& field, const Eigen::Vector2d& source, double k,
                                                 FreeSurface surface);

/// ∫ G ds over `panel` and its gradient at `field`. The Rankine parts ln r and ln r' are integrated in closed
/// form; the smooth remainder by Gauss-Legendre with 8 points near the panel, 4 or 2 beyond 2.5 or 6 panel
/// lengths. On the panel, the normal derivative of ∫ ln r ds
/// is +π from the normal side and −π from the back side.
[[nodiscard]] PanelInfluence panel_influence(const Panel& panel, const Eigen::Vector2d& field, double k,
                                             FreeSurface surface, OnPanel on_panel);

/// The frequency-independent part of panel_influence(): the closed-form Rankine integrals, ∫ (ln r + ln r') ds
/// for finite frequency and ∫ (ln r − ln r') ds for infinite frequency, and their gradients.
[[nodiscard]] PanelInfluence rankine_influence(const Panel& panel, const Eigen::Vector2d& field, FreeSurface surface,
                                               OnPanel on_panel);

/// One Gauss node of panel_influence()'s smooth-part quadrature, with its frequency-independent geometry.
struct SmoothNode {
  double dy = 0.0;      ///< Δy = y − η_y [m]
  double a = 0.0;       ///< z + η_z ≤ 0 [m]
  double log_r2 = 0.0;  ///< ln(a² + Δy²) [-] (ln|u|² = 2 ln K + log_r2)
  double weight = 0.0;  ///< Gauss weight times the panel length [m]
};

/// The Gauss nodes panel_influence() uses for the smooth part of ∫ G ds over `panel` at `field`.
[[nodiscard]] std::vector<SmoothNode> smooth_nodes(const Panel& panel, const Eigen::Vector2d& field);

/// The frequency-dependent part of panel_influence() for finite frequency: ∫ (2 ln K + W) ds over `nodes` (of one
/// panel of length `panel_length` [m]) and its gradient, at K = `k` [1/m]. rankine_influence() plus this is
/// panel_influence() (to rounding), so a caller may keep the nodes and the Rankine part across frequencies.
[[nodiscard]] PanelInfluence smooth_influence(std::span<const SmoothNode> nodes, double panel_length, double k);

}  // namespace seaway::engine
