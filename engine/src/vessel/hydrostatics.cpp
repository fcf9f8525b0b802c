#include "seaway/engine/vessel/hydrostatics.hpp"

#include <algorithm>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <numbers>

#include "seaway/kernels/error.hpp"

namespace seaway::engine {

namespace {

/// Trapezoidal ∫ f dx over the station positions.
double integrate(const std::vector<double>& x, const std::vector<double>& f) {
  double sum = 0.0;
  for (std::size_t idx = 1; idx < x.size(); ++idx) sum += 0.5 * (x[idx] - x[idx - 1]) * (f[idx] + f[idx - 1]);
  return sum;
}

std::vector<double> times(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> out(a.size());
  for (std::size_t idx = 0; idx < a.size(); ++idx) out[idx] = a[idx] * b[idx];
  return out;
}

double waterline_half_breadth(const SectionContour& contour) {
  const auto& pts = contour.points;
  for (std::size_t idx = 1; idx < pts.size(); ++idx) {
    if (pts[idx].z >= 0.0 && pts[idx - 1].z <= 0.0) {
      if (pts[idx].z == pts[idx - 1].z) return std::max(pts[idx].y, pts[idx - 1].y);
      const double t = -pts[idx - 1].z / (pts[idx].z - pts[idx - 1].z);
      return pts[idx - 1].y + t * (pts[idx].y - pts[idx - 1].y);
    }
  }
  return 0.0;
}

}  // namespace

std::vector<Eigen::Vector2d> section_polygon(const SectionContour& contour) {
  std::vector<Eigen::Vector2d> polygon;
  const auto& pts = contour.points;
  for (auto it = pts.rbegin(); it != pts.rend(); ++it) polygon.emplace_back(-it->y, it->z);  // starboard, deck→keel
  for (const auto& p : pts) polygon.emplace_back(p.y, p.z);                                  // port, keel→deck
  return polygon;  // closed implicitly by the deck line
}

Hydrostatics compute_hydrostatics(const Hull& hull, double kg) {
  Hydrostatics h;
  const Eigen::Vector2d up(0.0, 1.0);
  std::vector<double> half_breadth_cubed;
  for (const auto& station : hull.stations) {
    const auto section = clipped_area(section_polygon(station.contour), up, 0.0);
    const double half = waterline_half_breadth(station.contour);
    h.x.push_back(station.x);
    h.sectional_area.push_back(section.area);
    h.section_vcb.push_back(section.area > 0.0 ? section.centroid.y() : 0.0);
    h.waterline_breadth.push_back(2.0 * half);
    half_breadth_cubed.push_back(half * half * half);
  }
  h.volume = integrate(h.x, h.sectional_area);
  if (!(h.volume > 0.0)) throw InputError("hull has no displaced volume at this loading");
  h.lcb = integrate(h.x, times(h.x, h.sectional_area)) / h.volume;
  h.vcb = integrate(h.x, times(h.section_vcb, h.sectional_area)) / h.volume;
  const double keel = keel_height(hull);
  h.kb = h.vcb - keel;
  h.awp = integrate(h.x, h.waterline_breadth);
  h.lcf = integrate(h.x, times(h.x, h.waterline_breadth)) / h.awp;
  h.bmt = 2.0 / 3.0 * integrate(h.x, half_breadth_cubed) / h.volume;
  std::vector<double> arm2(h.x.size());
  for (std::size_t idx = 0; idx < h.x.size(); ++idx) arm2[idx] = (h.x[idx] - h.lcf) * (h.x[idx] - h.lcf);
  h.bml = integrate(h.x, times(arm2, h.waterline_breadth)) / h.volume;
  h.kg = kg;
  h.gmt = h.kb + h.bmt - kg;
  h.gml = h.kb + h.bml - kg;
  h.length = hull.length;
  h.breadth = *std::max_element(h.waterline_breadth.begin(), h.waterline_breadth.end());
  h.draft = -keel;
  h.cb = h.volume / (h.length * h.breadth * h.draft);
  h.cwp = h.awp / (h.length * h.breadth);
  // Midship area by linear interpolation between the stations either side of x = 0.
  const auto it = std::lower_bound(h.x.begin(), h.x.end(), 0.0);
  const auto hi = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(it - h.x.begin(), 1, h.x.size() - 1));
  const double t = (0.0 - h.x[hi - 1]) / (h.x[hi] - h.x[hi - 1]);
  const double midship = h.sectional_area[hi - 1] + t * (h.sectional_area[hi] - h.sectional_area[hi - 1]);
  h.cm = midship / (h.breadth * h.draft);
  return h;
}

std::vector<GzPoint> gz_curve(const Hull& hull, double kg, const std::vector<double>& heel) {
  std::vector<std::vector<Eigen::Vector2d>> polygons;
  std::vector<double> x;
  for (const auto& station : hull.stations) {
    polygons.push_back(section_polygon(station.contour));
    x.push_back(station.x);
  }
  struct Immersed {
    double volume = 0.0, y = 0.0, z = 0.0;  // volume and its centroid (body frame)
  };
  auto immersed = [&](const Eigen::Vector2d& normal, double level) {
    std::vector<double> a, ay, az;
    for (const auto& polygon : polygons) {
      const auto part = clipped_area(polygon, normal, level);
      a.push_back(part.area);
      ay.push_back(part.area * part.centroid.x());
      az.push_back(part.area * part.centroid.y());
    }
    Immersed out;
    out.volume = integrate(x, a);
    if (out.volume > 0.0) {
      out.y = integrate(x, ay) / out.volume;
      out.z = integrate(x, az) / out.volume;
    }
    return out;
  };
  const double target = immersed({0.0, 1.0}, 0.0).volume;
  const double z_g = keel_height(hull) + kg;
  double reach = 0.0;  // largest |point| bounds the level search
  for (const auto& polygon : polygons) {
    for (const auto& p : polygon) reach = std::max(reach, p.norm());
  }
  std::vector<GzPoint> curve;
  for (double phi : heel) {
    // Earth vertical Z = y sin φ + z cos φ (positive roll: starboard down, DESIGN §3).
    const Eigen::Vector2d normal(std::sin(phi), std::cos(phi));
    auto excess = [&](double level) { return immersed(normal, level).volume - target; };
    if (excess(-reach) > 0.0 || excess(reach) < 0.0) {
      throw NumericalError("gz_curve: displacement cannot be kept at heel " + format_value(phi) + " rad");
    }
    std::uintmax_t iterations = 200;
    const auto bracket = boost::math::tools::toms748_solve(excess, -reach, reach,
                                                           boost::math::tools::eps_tolerance<double>(50), iterations);
    const double level = 0.5 * (bracket.first + bracket.second);
    const auto b = immersed(normal, level);
    // Horizontal (earth Y) positions of B and G: Y = y cos φ − z sin φ.
    const double y_b = b.y * std::cos(phi) - b.z * std::sin(phi);
    const double y_g = -z_g * std::sin(phi);
    curve.push_back({phi, y_g - y_b, level});
  }
  return curve;
}

std::vector<GzTrimPoint> gz_curve_free_trim(const Hull& hull, double kg, double lcg, const std::vector<double>& heel) {
  std::vector<std::vector<Eigen::Vector2d>> polygons;
  std::vector<double> x;
  double reach = 0.0;
  for (const auto& station : hull.stations) {
    polygons.push_back(section_polygon(station.contour));
    x.push_back(station.x);
    for (const auto& p : polygons.back()) reach = std::max(reach, std::hypot(station.x, p.norm()));
  }
  struct Immersed {
    double volume = 0.0;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // body axes
  };
  // Body point p is below the waterplane where its earth height −sin θ x + cos θ (sin φ y + cos φ z) ≤ level.
  auto immersed = [&](double phi, double theta, double level) {
    const Eigen::Vector2d normal(std::cos(theta) * std::sin(phi), std::cos(theta) * std::cos(phi));
    std::vector<double> a(x.size()), ax(x.size()), ay(x.size()), az(x.size());
    for (std::size_t idx = 0; idx < x.size(); ++idx) {
      const auto part = clipped_area(polygons[idx], normal, level + std::sin(theta) * x[idx]);
      a[idx] = part.area;
      ax[idx] = part.area * x[idx];
      ay[idx] = part.area * part.centroid.x();
      az[idx] = part.area * part.centroid.y();
    }
    Immersed out;
    out.volume = integrate(x, a);
    if (out.volume > 0.0)
      out.centre = Eigen::Vector3d(integrate(x, ax), integrate(x, ay), integrate(x, az)) / out.volume;
    return out;
  };
  const double target = immersed(0.0, 0.0, 0.0).volume;
  const Eigen::Vector3d g_body(lcg, 0.0, keel_height(hull) + kg);
  std::uintmax_t iterations = 200;
  const auto tolerance = boost::math::tools::eps_tolerance<double>(48);
  // Waterplane level keeping the displacement at (φ, θ).
  auto level_for = [&](double phi, double theta) {
    auto excess = [&](double level) { return immersed(phi, theta, level).volume - target; };
    if (excess(-reach) > 0.0 || excess(reach) < 0.0) {
      throw NumericalError("gz_curve_free_trim: displacement cannot be kept at heel " + format_value(phi) + " rad");
    }
    std::uintmax_t it = iterations;
    const auto bracket = boost::math::tools::toms748_solve(excess, -reach, reach, tolerance, it);
    return 0.5 * (bracket.first + bracket.second);
  };
  // Earth X of body point p (yaw 0): cos θ x + sin θ (sin φ y + cos φ z); earth Y: cos φ y − sin φ z.
  auto earth_x = [](double phi, double theta, const Eigen::Vector3d& p) {
    return std::cos(theta) * p.x() + std::sin(theta) * (std::sin(phi) * p.y() + std::cos(phi) * p.z());
  };
  std::vector<GzTrimPoint> curve;
  for (double phi : heel) {
    auto lever = [&](double theta) {
      const auto b = immersed(phi, theta, level_for(phi, theta));
      return earth_x(phi, theta, b.centre) - earth_x(phi, theta, g_body);
    };
    const double limit = 30.0 * std::numbers::pi / 180.0;
    // Bow down (θ > 0) immerses the bow and moves B forward: the lever increases with θ. Bracket outward.
    double lo = -0.02, hi = 0.02;
    while (lever(lo) > 0.0 && lo > -limit) lo *= 2.0;
    while (lever(hi) < 0.0 && hi < limit) hi *= 2.0;
    if (lever(lo) > 0.0 || lever(hi) < 0.0) {
      throw NumericalError("gz_curve_free_trim: no trim equilibrium within 30 deg at heel " + format_value(phi) +
                           " rad");
    }
    std::uintmax_t it = iterations;
    const auto bracket = boost::math::tools::toms748_solve(lever, lo, hi, tolerance, it);
    const double theta = 0.5 * (bracket.first + bracket.second);
    const double level = level_for(phi, theta);
    const auto b = immersed(phi, theta, level);
    const double y_b = std::cos(phi) * b.centre.y() - std::sin(phi) * b.centre.z();
    const double y_g = std::cos(phi) * g_body.y() - std::sin(phi) * g_body.z();
    curve.push_back({phi, y_g - y_b, theta, level});
  }
  return curve;
}

}  // namespace seaway::engine
