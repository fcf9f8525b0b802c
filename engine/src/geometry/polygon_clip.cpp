// The one polygon clipper (geometry/polygon_clip.hpp).

#include "seaway/engine/geometry/polygon_clip.hpp"

namespace seaway::engine {

std::vector<Eigen::Vector2d> clip_polygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& normal,
                                          double level) {
  std::vector<Eigen::Vector2d> kept;
  kept.reserve(polygon.size() + 2);
  const std::size_t n = polygon.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d& a = polygon[k];
    const Eigen::Vector2d& b = polygon[(k + 1) % n];
    const double da = normal.dot(a) - level, db = normal.dot(b) - level;
    if (da <= 0.0) kept.push_back(a);
    if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) kept.push_back(a + (b - a) * (da / (da - db)));
  }
  return kept;
}

AreaProperties area_properties(const std::vector<Eigen::Vector2d>& polygon) {
  AreaProperties out;
  double twice_area = 0.0;
  Eigen::Vector2d moment = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Eigen::Vector2d& a = polygon[k];
    const Eigen::Vector2d& b = polygon[(k + 1) % polygon.size()];
    const double cross = a.x() * b.y() - b.x() * a.y();
    twice_area += cross;
    moment += cross * (a + b);
  }
  out.area = 0.5 * twice_area;
  if (out.area > 0.0) out.centroid = moment / (3.0 * twice_area);
  return out;
}

SecondMoments second_moments(const std::vector<Eigen::Vector2d>& polygon) {
  // Green's theorem on each edge a → b with c = a × b: A = Σ c/2, ∫∫ y = Σ c (y_a + y_b)/6,
  // ∫∫ y² = Σ c (y_a² + y_a y_b + y_b²)/12, ∫∫ y z = Σ c (2 y_a z_a + y_a z_b + y_b z_a + 2 y_b z_b)/24.
  SecondMoments m;
  const std::size_t n = polygon.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double ya = polygon[k].x(), za = polygon[k].y();
    const double yb = polygon[(k + 1) % n].x(), zb = polygon[(k + 1) % n].y();
    const double c = ya * zb - yb * za;
    m.area += c / 2.0;
    m.y += c * (ya + yb) / 6.0;
    m.z += c * (za + zb) / 6.0;
    m.yy += c * (ya * ya + ya * yb + yb * yb) / 12.0;
    m.zz += c * (za * za + za * zb + zb * zb) / 12.0;
    m.yz += c * (2.0 * ya * za + ya * zb + yb * za + 2.0 * yb * zb) / 24.0;
  }
  return m;
}

AreaProperties clipped_area(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& normal, double level) {
  return area_properties(clip_polygon(polygon, normal, level));
}

}  // namespace seaway::engine
