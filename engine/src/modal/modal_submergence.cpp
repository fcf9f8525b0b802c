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
  prefix_.push_back({0.0, 0.0, 0.0});
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    const double length = (points_[i + 1] - points_[i]).norm();
    length_.push_back(length);
    const Eigen::Vector2d d =
        length == 0.0 ? Eigen::Vector2d::Zero() : Eigen::Vector2d((points_[i + 1] - points_[i]) / length);
    unit_.push_back(d);
    // The whole segment's norms (see wetted()).
    const double ny = d.y(), nz = -d.x();
    const double u = points_[i].x() * nz - points_[i].y() * ny, v = points_[i + 1].x() * nz - points_[i + 1].y() * ny;
    ShapeNorms next = prefix_.back();
    next[0] += length * ny * ny, next[1] += length * nz * nz, next[2] += length * (u * u + u * v + v * v) / 3.0;
    prefix_.push_back(next);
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
  // Runs of wholly wet segments are added from the prefix sums of the segments' whole norms; only the
  // segments crossed by the line cost arithmetic.
  const std::size_t segments = length_.size();
  std::size_t run = segments;  // first segment of the current wet run (segments: none)
  auto close_run = [&](std::size_t end) {
    if (run == segments) return;
    for (std::size_t l = 0; l < 3; ++l) out[l] += prefix_[end][l] - prefix_[run][l];
    run = segments;
  };
  double da = normal.dot(points_[0]) - level;
  for (std::size_t i = 0; i < segments; ++i) {
    const Eigen::Vector2d& pa = points_[i];
    const Eigen::Vector2d& pb = points_[i + 1];
    const double db = normal.dot(pb) - level;
    if (da <= 0.0 && db <= 0.0) {  // wet
      if (run == segments) run = i;
      da = db;
      continue;
    }
    close_run(i);
    const double d_a = da;
    da = db;
    if (d_a > 0.0 && db > 0.0) continue;  // dry
    if (length_[i] == 0.0) continue;
    // Crossed: the wet part is one sub-interval, since the distance is linear along the segment.
    Eigen::Vector2d a = pa, b = pb;
    const double cross = d_a / (d_a - db);
    if (d_a > 0.0) a = pa + (pb - pa) * cross;
    if (db > 0.0) b = pa + (pb - pa) * cross;
    const Eigen::Vector2d& d = unit_[i];
    const double ny = d.y(), nz = -d.x();  // outward (into the fluid) for the counter-clockwise order
    const double wet = (b - a).norm();
    // N4 = y n_z − z n_y is linear along the segment: ∫ N4² = L (u² + u v + v²)/3 with u, v its end values.
    const double u = a.x() * nz - a.y() * ny, v = b.x() * nz - b.y() * ny;
    out[0] += wet * ny * ny;
    out[1] += wet * nz * nz;
    out[2] += wet * (u * u + u * v + v * v) / 3.0;
    // The crossing c (end a entering the water, or end b leaving it) moves along the segment at
    // (l̇ − ṅ·c)/|n·e|.
    const Eigen::Vector2d& c = d_a > 0.0 ? a : b;
    const double along = std::abs(normal.dot(d));
    if (along == 0.0) continue;
    const double speed = (level_rate - normal_rate.dot(c)) / along;
    const double n4 = d_a > 0.0 ? u : v;
    rate[0] += speed * ny * ny;
    rate[1] += speed * nz * nz;
    rate[2] += speed * n4 * n4;
  }
  close_run(segments);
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
