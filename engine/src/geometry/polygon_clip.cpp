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

namespace {

// Green's theorem on one edge a → b with c = a × b: A = Σ c/2, ∫∫ y = Σ c (y_a + y_b)/6,
// ∫∫ y² = Σ c (y_a² + y_a y_b + y_b²)/12, ∫∫ y z = Σ c (2 y_a z_a + y_a z_b + y_b z_a + 2 y_b z_b)/24.
void add_edge(const Eigen::Vector2d& a, const Eigen::Vector2d& b, SecondMoments& m) {
  const double ya = a.x(), za = a.y(), yb = b.x(), zb = b.y();
  const double c = ya * zb - yb * za;
  m.area += c / 2.0;
  m.y += c * (ya + yb) / 6.0;
  m.z += c * (za + zb) / 6.0;
  m.yy += c * (ya * ya + ya * yb + yb * yb) / 12.0;
  m.zz += c * (za * za + za * zb + zb * zb) / 12.0;
  m.yz += c * (2.0 * ya * za + ya * zb + yb * za + 2.0 * yb * zb) / 24.0;
}

}  // namespace

SecondMoments second_moments(const std::vector<Eigen::Vector2d>& polygon) {
  SecondMoments m;
  const std::size_t n = polygon.size();
  for (std::size_t k = 0; k < n; ++k) add_edge(polygon[k], polygon[(k + 1) % n], m);
  return m;
}

SecondMoments clipped_second_moments(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& normal,
                                     double level) {
  // The vertices clip_polygon would keep, in the same order, each joined to the previous one as it comes.
  SecondMoments m;
  const std::size_t n = polygon.size();
  bool any = false;
  Eigen::Vector2d first, last;
  auto emit = [&](const Eigen::Vector2d& p) {
    if (any) {
      add_edge(last, p, m);
    } else {
      first = p, any = true;
    }
    last = p;
  };
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d& a = polygon[k];
    const Eigen::Vector2d& b = polygon[(k + 1) % n];
    const double da = normal.dot(a) - level, db = normal.dot(b) - level;
    if (da <= 0.0) emit(a);
    if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) emit(a + (b - a) * (da / (da - db)));
  }
  if (any) add_edge(last, first, m);
  return m;
}

AreaProperties clipped_area(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& normal, double level) {
  return area_properties(clip_polygon(polygon, normal, level));
}

}  // namespace seaway::engine
