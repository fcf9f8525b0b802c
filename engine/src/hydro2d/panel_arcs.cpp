#include "seaway/engine/hydro2d/panel_arcs.hpp"

#include <algorithm>
#include <array>
#include <boost/math/quadrature/gauss.hpp>
#include <cmath>
#include <numbers>

#include "seaway/engine/hydro2d/green_function_2d.hpp"

namespace seaway::engine {

namespace {

Eigen::Vector2d reflect(const Eigen::Vector2d& p) {
  return {p.x(), -p.y()};
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// Signed curvature of the circle through a, b, c (> 0 for a left turn at b), or 0 at a corner.
double node_curvature(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d in = b - a, out = c - b;
  const double span = (c - a).norm();
  if (in.norm() == 0.0 || out.norm() == 0.0 || span == 0.0) return 0.0;
  const double turn = std::atan2(cross(in, out), in.dot(out));
  if (std::abs(turn) > kCornerTurn) return 0.0;
  return 2.0 * cross(in, out) / (in.norm() * out.norm() * span);
}

/// Arc geometry: radius, half-angle and the sign of the bulge; flat when the curvature is negligible.
struct ArcShape {
  bool flat = true;
  double radius = 0.0, half_angle = 0.0, sign = 1.0, chord = 0.0;
};

ArcShape shape_of(const PanelArc& arc) {
  ArcShape s;
  s.chord = (arc.end - arc.start).norm();
  if (std::abs(arc.curvature) * s.chord < 1e-9) return s;
  s.flat = false;
  s.radius = 1.0 / std::abs(arc.curvature);
  s.half_angle = std::asin(std::min(1.0, 0.5 * s.chord * std::abs(arc.curvature)));
  s.sign = arc.curvature > 0.0 ? 1.0 : -1.0;
  return s;
}

Panel chord_panel(const PanelArc& arc) {
  Panel p;
  p.start = arc.start;
  p.end = arc.end;
  p.length = (arc.end - arc.start).norm();
  p.middle = 0.5 * (arc.start + arc.end);
  p.normal = arc.normal;
  return p;
}

}  // namespace

std::vector<PanelArc> panel_arcs(const std::vector<Panel>& body) {
  const std::size_t nb = body.size();
  std::vector<PanelArc> arcs(nb);
  if (nb == 0) return arcs;
  // Nodes x_0 … x_nb, and beyond each waterline end the mirror image in z = 0 of the node next to it.
  std::vector<Eigen::Vector2d> nodes;
  nodes.push_back(reflect(body.front().end));
  for (const auto& p : body) nodes.push_back(p.start);
  nodes.push_back(body.back().end);
  nodes.push_back(reflect(body.back().start));
  std::vector<double> curvature(nb + 1);
  for (std::size_t v = 0; v <= nb; ++v) curvature[v] = node_curvature(nodes[v], nodes[v + 1], nodes[v + 2]);
  for (std::size_t idx = 0; idx < nb; ++idx) {
    arcs[idx] = {body[idx].start, body[idx].end, body[idx].normal, 0.5 * (curvature[idx] + curvature[idx + 1])};
  }
  return arcs;
}

Eigen::Vector2d arc_point(const PanelArc& arc, double s) {
  const ArcShape shape = shape_of(arc);
  if (shape.flat) return arc.start + s * (arc.end - arc.start);
  const Eigen::Vector2d e = (arc.end - arc.start) / shape.chord;
  const double phi = (2.0 * s - 1.0) * shape.half_angle;
  return 0.5 * (arc.start + arc.end) +
         shape.sign * shape.radius * (std::cos(phi) - std::cos(shape.half_angle)) * arc.normal +
         shape.radius * std::sin(phi) * e;
}

double arc_length(const PanelArc& arc) {
  const ArcShape shape = shape_of(arc);
  return shape.flat ? shape.chord : 2.0 * shape.half_angle * shape.radius;
}

double arc_normal_derivative(const PanelArc& arc, const Eigen::Vector2d& field, const Eigen::Vector2d& n, bool image,
                             bool self) {
  const ArcShape shape = shape_of(arc);
  if (self && !image) return std::numbers::pi + 0.5 * arc.curvature * arc_length(arc);
  // The chord's closed form: direct = (finite + infinite)/2, image = (finite − infinite)/2 of rankine_influence().
  const Panel chord = chord_panel(arc);
  const auto finite = rankine_influence(chord, field, FreeSurface::finite_frequency, OnPanel::no);
  const auto infinite = rankine_influence(chord, field, FreeSurface::infinite_frequency, OnPanel::no);
  const Eigen::Vector2cd g = image ? Eigen::Vector2cd(0.5 * (finite.gradient - infinite.gradient))
                                   : Eigen::Vector2cd(0.5 * (finite.gradient + infinite.gradient));
  double value = g(0).real() * n.x() + g(1).real() * n.y();
  if (shape.flat) return value;
  // Arc minus chord on the same parameter s, by composite 8-point Gauss–Legendre, pieces refined near P.
  const Eigen::Vector2d p = image ? reflect(field) : field;
  const Eigen::Vector2d np = image ? reflect(n) : n;  // ∇_P ln|P − Q̄| · n = ∇_P̄ ln|P̄ − Q| · n̄
  double nearest = INFINITY;
  for (double s : {0.0, 0.25, 0.5, 0.75, 1.0}) nearest = std::min(nearest, (p - arc_point(arc, s)).norm());
  const int pieces = std::clamp(static_cast<int>(std::ceil(4.0 * shape.chord / nearest)), 2, 64);
  const double arc_len = arc_length(arc);
  using Gauss = boost::math::quadrature::gauss<double, 8>;
  auto difference = [&](double s) {
    const Eigen::Vector2d qa = arc_point(arc, s);
    const Eigen::Vector2d qc = arc.start + s * (arc.end - arc.start);
    const Eigen::Vector2d ra = p - qa, rc = p - qc;
    return ra.dot(np) / ra.squaredNorm() * arc_len - rc.dot(np) / rc.squaredNorm() * shape.chord;
  };
  for (int k = 0; k < pieces; ++k) {
    value += Gauss::integrate(difference, static_cast<double>(k) / pieces, static_cast<double>(k + 1) / pieces);
  }
  return value;
}

}  // namespace seaway::engine
