#include "seaway/engine/geometry/section_contour.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace seaway::engine {

namespace {

InputLocation location_of(const std::string& file, const std::vector<int>& row_lines, std::size_t index) {
  InputLocation where;
  where.file = file.empty() ? "contour" : file;
  if (index < row_lines.size()) where.line = row_lines[index];
  return where;
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// True if the closed segments [p1, p2] and [q1, q2] share a point.
bool segments_meet(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2, const Eigen::Vector2d& q1,
                   const Eigen::Vector2d& q2) {
  const double scale = std::max({(p2 - p1).norm(), (q2 - q1).norm(), 1e-300});
  const double tol = 1e-12 * scale * scale;
  const double d1 = cross(p2 - p1, q1 - p1), d2 = cross(p2 - p1, q2 - p1);
  const double d3 = cross(q2 - q1, p1 - q1), d4 = cross(q2 - q1, p2 - q1);
  const auto on_segment = [tol](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                                double d) { return std::abs(d) <= tol && (c - a).dot(c - b) <= tol; };
  if (((d1 > tol && d2 < -tol) || (d1 < -tol && d2 > tol)) && ((d3 > tol && d4 < -tol) || (d3 < -tol && d4 > tol))) {
    return true;
  }
  return on_segment(p1, p2, q1, d1) || on_segment(p1, p2, q2, d2) || on_segment(q1, q2, p1, d3) ||
         on_segment(q1, q2, p2, d4);
}

Eigen::Vector2d as_vector(const ContourPoint& p) {
  return {p.y, p.z};
}

}  // namespace

void validate_contour(const SectionContour& contour, const std::string& file, const std::vector<int>& row_lines) {
  const auto& pts = contour.points;
  if (pts.size() < 2) {
    throw InputError(location_of(file, row_lines, 0), "points", std::to_string(pts.size()), "too few contour points",
                     "at least 2 points from keel to deck");
  }
  for (std::size_t idx = 0; idx < pts.size(); ++idx) {
    const auto where = location_of(file, row_lines, idx);
    if (pts[idx].y < 0.0) {
      throw InputError(where, "y", format_value(pts[idx].y), "contour self-intersects (crosses the centre plane)",
                       "y >= 0 m, a simple contour from keel to deck");
    }
    if (idx > 0 && pts[idx].z < pts[idx - 1].z) {
      throw InputError(where, "z", format_value(pts[idx].z), "contour is not monotonic from keel to deck",
                       "z non-decreasing from keel to deck");
    }
  }
  for (std::size_t first = 0; first + 1 < pts.size(); ++first) {
    for (std::size_t second = first + 2; second + 1 < pts.size(); ++second) {
      if (segments_meet(as_vector(pts[first]), as_vector(pts[first + 1]), as_vector(pts[second]),
                        as_vector(pts[second + 1]))) {
        throw InputError(location_of(file, row_lines, second + 1), "y", format_value(pts[second + 1].y),
                         "contour self-intersects", "y >= 0 m, a simple contour from keel to deck");
      }
    }
  }
}

SectionContour wetted_contour(const SectionContour& contour) {
  const auto& pts = contour.points;
  if (pts.empty() || pts.front().z >= 0.0) {
    throw InputError("section does not reach below the waterline (keel at z >= 0)");
  }
  SectionContour wet;
  if (pts.front().y > 0.0) wet.points.push_back({0.0, pts.front().z});
  for (std::size_t idx = 0; idx < pts.size(); ++idx) {
    const auto& p = pts[idx];
    if (p.z < 0.0) {
      if (wet.points.empty() || p.y != wet.points.back().y || p.z != wet.points.back().z) wet.points.push_back(p);
      continue;
    }
    const auto& q = pts[idx - 1];
    const double t = (0.0 - q.z) / (p.z - q.z);
    wet.points.push_back({q.y + t * (p.y - q.y), 0.0});
    return wet;
  }
  throw InputError("section does not reach the waterline (deck at z < 0)");
}

SectionContour semicircle_contour(double radius, int segments, const std::string& key) {
  if (!(radius > 0.0) || !std::isfinite(radius)) {
    throw InputError({}, key, format_value(radius), "radius must be positive", "0 < R m");
  }
  SectionContour contour;
  for (int idx = 0; idx <= segments; ++idx) {
    const double theta = 0.5 * std::numbers::pi * idx / segments;
    contour.points.push_back({radius * std::sin(theta), idx == segments ? 0.0 : -radius * std::cos(theta)});
  }
  return contour;
}

double wetted_area(const SectionContour& wetted) {
  // Trapezoids in z of the half-breadth, both sides: A = 2 ∫ y dz.
  double area = 0.0;
  const auto& pts = wetted.points;
  for (std::size_t idx = 1; idx < pts.size(); ++idx) {
    area += (pts[idx].z - pts[idx - 1].z) * (pts[idx].y + pts[idx - 1].y);
  }
  return area;
}

std::vector<Panel> panelize(const SectionContour& wetted, int panels_per_side) {
  const auto& pts = wetted.points;
  double perimeter = 0.0;
  for (std::size_t idx = 1; idx < pts.size(); ++idx)
    perimeter += (as_vector(pts[idx]) - as_vector(pts[idx - 1])).norm();
  std::vector<Eigen::Vector2d> nodes{as_vector(pts.front())};  // port half, keel to waterline
  for (std::size_t idx = 1; idx < pts.size(); ++idx) {
    const Eigen::Vector2d a = as_vector(pts[idx - 1]), b = as_vector(pts[idx]);
    const double length = (b - a).norm();
    if (length == 0.0) continue;
    const int count = std::max(1, static_cast<int>(std::lround(length / perimeter * panels_per_side)));
    for (int k = 1; k <= count; ++k) nodes.push_back(a + (b - a) * (static_cast<double>(k) / count));
  }
  // Full contour: starboard waterline → keel → port waterline (counter-clockwise round the body).
  std::vector<Eigen::Vector2d> full;
  for (auto it = nodes.rbegin(); it != nodes.rend(); ++it) full.emplace_back(-it->x(), it->y());
  const bool keel_on_centre = nodes.front().x() == 0.0;
  for (std::size_t idx = keel_on_centre ? 1 : 0; idx < nodes.size(); ++idx) full.push_back(nodes[idx]);
  std::vector<Panel> panels;
  for (std::size_t idx = 1; idx < full.size(); ++idx) {
    Panel panel;
    panel.start = full[idx - 1];
    panel.end = full[idx];
    panel.length = (panel.end - panel.start).norm();
    if (panel.length == 0.0) continue;
    const Eigen::Vector2d e = (panel.end - panel.start) / panel.length;
    panel.middle = 0.5 * (panel.start + panel.end);
    panel.normal = Eigen::Vector2d(e.y(), -e.x());  // right of the direction of travel: into the fluid
    panels.push_back(panel);
  }
  return panels;
}

std::vector<Panel> lid_panels(double half_breadth, int count) {
  std::vector<Panel> panels;
  if (half_breadth <= 0.0 || count <= 0) return panels;
  for (int k = 0; k < count; ++k) {
    Panel panel;
    panel.start = {-half_breadth + 2.0 * half_breadth * k / count, 0.0};
    panel.end = {-half_breadth + 2.0 * half_breadth * (k + 1) / count, 0.0};
    panel.middle = 0.5 * (panel.start + panel.end);
    panel.length = (panel.end - panel.start).norm();
    panel.normal = {0.0, 1.0};
    panels.push_back(panel);
  }
  return panels;
}

}  // namespace seaway::engine
