// The submergence correction β′ of the modal amplitudes (modal_submergence.hpp; seed 000 eq. 39e).

#include "modal_submergence.hpp"

#include <cmath>

namespace seaway::engine::modal_detail {

StationShapeNorms::StationShapeNorms(const SectionContour& contour) {
  const auto& pts = contour.points;
  for (auto it = pts.rbegin(); it != pts.rend(); ++it) points_.emplace_back(-it->y, it->z);
  for (const auto& p : pts) {
    if (p.y == 0.0 && &p == &pts.front()) continue;  // the keel point on the centre plane, once
    points_.emplace_back(p.y, p.z);
  }
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    const double length = (points_[i + 1] - points_[i]).norm();
    length_.push_back(length);
    unit_.push_back(length == 0.0 ? Eigen::Vector2d::Zero() : Eigen::Vector2d((points_[i + 1] - points_[i]) / length));
  }
  mean_ = wetted(Eigen::Vector2d(0.0, 1.0), 0.0);
  const double scale = mean_[0] + mean_[1];
  const double floor[3] = {1e-12 * scale, 1e-12 * scale, 1e-12 * scale * scale * scale};
  for (int l = 0; l < 3; ++l) inverse_mean_[l] = mean_[l] > floor[l] ? 1.0 / mean_[l] : 0.0;
}

ShapeNorms StationShapeNorms::wetted(const Eigen::Vector2d& normal, double level) const {
  ShapeNorms rate{};
  return wetted(normal, level, Eigen::Vector2d::Zero(), 0.0, rate);
}

ShapeNorms StationShapeNorms::wetted(const Eigen::Vector2d& normal, double level, const Eigen::Vector2d& normal_rate,
                                     double level_rate, ShapeNorms& rate) const {
  ShapeNorms out{0.0, 0.0, 0.0};
  rate = {0.0, 0.0, 0.0};
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    const Eigen::Vector2d& pa = points_[i];
    const Eigen::Vector2d& pb = points_[i + 1];
    if (length_[i] == 0.0) continue;
    const double da = normal.dot(pa) - level, db = normal.dot(pb) - level;
    if (da > 0.0 && db > 0.0) continue;  // dry
    // The wet part of the segment is one sub-interval, since the distance is linear along it.
    Eigen::Vector2d a = pa, b = pb;
    if (da > 0.0) a = pa + (pb - pa) * (da / (da - db));
    if (db > 0.0) b = pa + (pb - pa) * (da / (da - db));
    const Eigen::Vector2d& d = unit_[i];
    const double ny = d.y(), nz = -d.x();  // outward (into the fluid) for the counter-clockwise order
    const double wet = (b - a).norm();
    // N4 = y n_z − z n_y is linear along the segment: ∫ N4² = L (u² + u v + v²)/3 with u, v its end values.
    const double u = a.x() * nz - a.y() * ny, v = b.x() * nz - b.y() * ny;
    out[0] += wet * ny * ny;
    out[1] += wet * nz * nz;
    out[2] += wet * (u * u + u * v + v * v) / 3.0;
    if (da > 0.0 || db > 0.0) {  // one crossing c: the end a (entering) or b (leaving the water)
      const Eigen::Vector2d& c = da > 0.0 ? a : b;
      const double along = std::abs(normal.dot(d));
      if (along == 0.0) continue;
      const double speed = (level_rate - normal_rate.dot(c)) / along;
      const double n4 = da > 0.0 ? u : v;
      rate[0] += speed * ny * ny;
      rate[1] += speed * nz * nz;
      rate[2] += speed * n4 * n4;
    }
  }
  return out;
}

std::array<double, 3> StationShapeNorms::factors(const Eigen::Vector2d& normal, double level) const {
  const ShapeNorms now = wetted(normal, level);
  std::array<double, 3> out{1.0, 1.0, 1.0};
  // A mode without a mean norm (beyond round-off of the contour's size) has no amplitude to correct.
  const double scale = mean_[0] + mean_[1];
  const double floor[3] = {1e-12 * scale, 1e-12 * scale, 1e-12 * scale * scale * scale};
  for (int l = 0; l < 3; ++l) {
    if (mean_[l] > floor[l]) out[l] = now[l] / mean_[l];
  }
  return out;
}

}  // namespace seaway::engine::modal_detail
