#pragma once
// Shared load bookkeeping of the modal model's frequency-domain twin and its time-domain model
// (docs/time_domain.md "Modal model"): one station density vector d_k and the two linear maps every force
// and load goes through, so that the two solve exactly the same linear system.

#include <algorithm>
#include <array>
#include <complex>
#include <cstddef>
#include <vector>

#include <Eigen/Dense>

#include "seaway/engine/modal/modal_model.hpp"
#include "seaway/engine/vessel/station_hydrostatics.hpp"

namespace seaway::engine::modal_detail {

// A synthesised wave series x at stage time j·dt/2 (ModalSimulator::Wave): with `midpoints`, x holds one sample
// per dt and the half steps are the 4-point Lagrange midpoint (−x_{n−1} + 9x_n + 9x_{n+1} − x_{n+2})/16 (3-point
// at the ends); without, one sample per half step. Zero past the end or for an empty (vanishing) series.
[[gnu::always_inline]] inline double sample(const std::vector<double>& x, std::size_t j, bool midpoints) {
  if (x.empty()) return 0.0;
  if (!midpoints) return j < x.size() ? x[j] : 0.0;
  const std::size_t n = j / 2;
  if (j % 2 == 0) return n < x.size() ? x[n] : 0.0;
  if (n + 2 >= x.size()) return n + 1 < x.size() ? 0.5 * (x[n] + x[n + 1]) : 0.0;
  if (n == 0) return (3.0 * x[0] + 6.0 * x[1] - x[2]) / 8.0;
  return (-x[n - 1] + 9.0 * (x[n] + x[n + 1]) - x[n + 2]) / 16.0;
}

// Per-station densities per unit length:
//  0..4  inertia: m a_x, m a_y, m a_z (at G), roll inertia moment, yaw inertia moment (about the station)
//  5..7  external sway, heave force and roll moment (hydrodynamic h, Froude-Krylov, hydrostatic, viscous)
//  8     external pitch moment about the station point from z levers (surge FK moment, pitch restoring)
//  9..11 P = −ρ∫φ_s n dl of sway, heave, roll (forward-speed terms)
//  12    external surge force
namespace density {
enum Slot : std::size_t {
  inertia_surge = 0,   // m a_x
  inertia_sway = 1,    // m a_y
  inertia_heave = 2,   // m a_z
  inertia_roll = 3,    // roll inertia moment
  inertia_yaw = 4,     // yaw inertia moment
  sway = 5,            // external sway force
  heave = 6,           // external heave force
  roll = 7,            // external roll moment
  pitch = 8,           // external pitch moment about the station point from z levers
  speed_sway = 9,      // P of sway (forward-speed terms)
  speed_heave = 10,    // P of heave
  speed_roll = 11,     // P of roll
  surge = 12,          // external surge force
  count = 13
};
}  // namespace density
inline constexpr std::size_t kDensity = density::count;
template <typename T>
using Density = std::array<T, kDensity>;

// Generalised forces F = Σ w (Jᵀ h + U Lᵀ P) plus the other external densities.
template <typename T>
std::array<T, 6> global_force(const std::vector<ModalStation>& st, const std::vector<Density<T>>& d, double u) {
  std::array<T, 6> f{};
  for (std::size_t k = 0; k < st.size(); ++k) {
    const double w = st[k].weight, x = st[k].x;
    const auto& v = d[k];
    f[0] += w * v[12];
    f[1] += w * v[5];
    f[2] += w * v[6];
    f[3] += w * v[7];
    f[4] += w * (-x * v[6] + v[8] + u * v[10]);
    f[5] += w * (x * v[5] - u * v[9]);
  }
  return f;
}

// The five loads (vsf, hsf, tm, vbm, hbm) at cut c: inertia of the part forward of the cut minus the external
// forces on it, moments about the cut point on the waterline; the U terms of the integrated −U ∂x pressure.
template <typename T>
std::array<T, 5> cut_loads(const ModalSections& s, std::size_t c, const std::vector<Density<T>>& d, double u) {
  const auto& st = s.stations();
  const auto& in = s.cut_integral()[c];
  const auto& at = s.cut_at()[c];
  const double xc = s.cuts()[c], zg = s.vessel().mass.zg;
  std::array<T, 5> out{};
  for (std::size_t k = 0; k < st.size(); ++k) {
    const auto& v = d[k];
    const double w = in[k], a = at[k], lever = st[k].x - xc;
    if (w == 0.0 && a == 0.0) continue;
    out[0] += w * (v[2] - v[6]) + a * u * v[10];
    out[1] += w * (v[1] - v[5]) + a * u * v[9];
    out[2] += w * (v[3] - v[7]) + a * u * v[11];
    out[3] += w * (zg * v[0] - lever * v[2] - v[8] + lever * v[6] - u * v[10]);
    out[4] += w * (lever * v[1] + v[4] - lever * v[5] + u * v[9]);
  }
  return out;
}

// A closed station section prepared for fast clipping (docs/time_domain.md "Modal simulator: benchmark"):
// its vertices as separate y and z arrays, each edge's shoelace terms and their cyclic prefix sums, and
// whether it is convex.
struct ClipPolygon {
  std::vector<Eigen::Vector2d> points;  // vertices (y, z)
  std::vector<double> y, z;             // the same, as separate arrays
  std::vector<double> cross, moment_y,
      moment_z;  // per edge p_i → p_{i+1}: p_i × p_{i+1}, × (y_i + y_{i+1}), × (z_i + z_{i+1})
  std::vector<double> sum_cross, sum_y, sum_z;  // prefix sums over edges 0..i−1 (n + 1 entries)
  std::size_t keel = 0;                         // the lowest vertex
  bool convex = false;                          // every turn has the same sense (collinear vertices allowed)
  [[nodiscard]] std::size_t size() const { return y.size(); }
  // Non-convex polygons: the vertices off the strict convex hull come in chains ("pockets") between two
  // consecutive hull vertices `before` → … → `after` (cyclic). `pockets_known` is false when the hull
  // vertices do not follow the polygon's order (not a simple polygon): then every vertex is checked.
  struct Pocket {
    std::size_t before = 0, after = 0;
    double y_min = 0, y_max = 0, z_min = 0, z_max = 0;  // bounding box of before … after
  };
  std::vector<Pocket> pockets;
  bool pockets_known = false;
};

// The pockets of a polygon (see ClipPolygon): the strict convex hull by Andrew's monotone chain, then the
// runs of polygon vertices between consecutive hull vertices.
inline void find_pockets(ClipPolygon& poly) {
  const std::size_t n = poly.size();
  poly.pockets.clear();
  poly.pockets_known = false;
  if (n < 4) return;
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return poly.y[a] < poly.y[b] || (poly.y[a] == poly.y[b] && poly.z[a] < poly.z[b]);
  });
  auto turn = [&](std::size_t o, std::size_t a, std::size_t b) {
    return (poly.y[a] - poly.y[o]) * (poly.z[b] - poly.z[o]) - (poly.z[a] - poly.z[o]) * (poly.y[b] - poly.y[o]);
  };
  std::vector<std::size_t> hull;  // counter-clockwise, collinear and repeated points left out
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t floor = hull.size();
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t v = pass == 0 ? order[i] : order[n - 1 - i];
      while (hull.size() >= floor + 2 && turn(hull[hull.size() - 2], hull.back(), v) <= 0) hull.pop_back();
      hull.push_back(v);
    }
    hull.pop_back();  // the last point of each chain starts the other one
  }
  const std::size_t m = hull.size();
  if (m < 3) return;
  std::vector<std::size_t> position(n, n);  // position of a vertex in `hull`, n if off the hull
  for (std::size_t i = 0; i < m; ++i) position[hull[i]] = i;
  std::vector<std::size_t> on;  // hull vertices in the polygon's order
  for (std::size_t k = 0; k < n; ++k) {
    if (position[k] != n) on.push_back(k);
  }
  if (on.size() != m) return;
  // Consecutive hull vertices along the polygon must be neighbours on the hull, all in one sense.
  const std::size_t step = (position[on[1]] + m - position[on[0]]) % m;
  if (step != 1 && step != m - 1) return;
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t a = on[i], b = on[(i + 1) % m];
    if ((position[b] + m - position[a]) % m != step) return;
    if ((b + n - a) % n > 1) {
      ClipPolygon::Pocket pocket{a, b, poly.y[a], poly.y[a], poly.z[a], poly.z[a]};
      for (std::size_t k = a; k != b; k = k + 1 == n ? 0 : k + 1) {
        const std::size_t v = k + 1 == n ? 0 : k + 1;
        pocket.y_min = std::min(pocket.y_min, poly.y[v]), pocket.y_max = std::max(pocket.y_max, poly.y[v]);
        pocket.z_min = std::min(pocket.z_min, poly.z[v]), pocket.z_max = std::max(pocket.z_max, poly.z[v]);
      }
      poly.pockets.push_back(pocket);
    }
  }
  poly.pockets_known = true;
}

inline ClipPolygon prepare_polygon(const std::vector<Eigen::Vector2d>& polygon) {
  ClipPolygon out;
  out.points = polygon;
  const std::size_t n = polygon.size();
  out.sum_cross.assign(n + 1, 0.0), out.sum_y.assign(n + 1, 0.0), out.sum_z.assign(n + 1, 0.0);
  double scale = 0, turn_min = 0, turn_max = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto& a = polygon[k];
    const auto& b = polygon[(k + 1) % n];
    const auto& c2 = polygon[(k + 2) % n];
    out.y.push_back(a.x()), out.z.push_back(a.y());
    const double c = a.x() * b.y() - b.x() * a.y();
    out.cross.push_back(c), out.moment_y.push_back(c * (a.x() + b.x())), out.moment_z.push_back(c * (a.y() + b.y()));
    out.sum_cross[k + 1] = out.sum_cross[k] + out.cross[k];
    out.sum_y[k + 1] = out.sum_y[k] + out.moment_y[k];
    out.sum_z[k + 1] = out.sum_z[k] + out.moment_z[k];
    if (a.y() < polygon[out.keel].y()) out.keel = k;
    const Eigen::Vector2d e1 = b - a, e2 = c2 - b;
    const double turn = e1.x() * e2.y() - e1.y() * e2.x();
    scale = std::max(scale, e1.norm() * e2.norm());
    turn_min = std::min(turn_min, turn), turn_max = std::max(turn_max, turn);
  }
  // Collinear vertices (turn ≈ 0) are allowed; a turn of the other sense beyond round-off is not.
  out.convex = n >= 3 && (turn_min >= -1e-12 * scale || turn_max <= 1e-12 * scale);
  if (!out.convex) find_pockets(out);
  return out;
}

// The shoelace sums of a clipped section, before the divisions of its area and centroid: twice the area
// 2A = Σ p_i × p_{i+1} and the first moments 6A·y_c = Σ (p_i × p_{i+1})(y_i + y_{i+1}), 6A·z_c likewise
// (the moments are what a sum over stations needs: no centroid division per station).
struct ClipMoments {
  double twice = 0;  // 2A [m²]
  double my = 0;     // 6 A y_c [m³]
  double mz = 0;     // 6 A z_c [m³]
};

// Area and centroid from the sums (zero centroid for an empty or degenerate part).
[[gnu::always_inline]] inline ClippedSection section_of(const ClipMoments& m) {
  ClippedSection out;
  out.area = 0.5 * m.twice;
  if (out.area > 0) out.centroid = Eigen::Vector2d(m.my, m.mz) / (3.0 * m.twice);
  return out;
}

// Area and centroid of the part where n·p ≤ level: the Sutherland–Hodgman clip of clip_section
// (station_hydrostatics.hpp) with the shoelace sums of the kept original edges precomputed, so only the
// crossing edges cost arithmetic. The walk starts at a kept vertex. Any polygon.
inline ClipMoments clip_scan_moments(const ClipPolygon& poly, const Eigen::Vector2d& normal, double level) {
  const std::size_t n = poly.size();
  const double ny = normal.x(), nz = normal.y();
  ClipMoments out;
  auto dist = [&](std::size_t k) { return ny * poly.y[k] + nz * poly.z[k] - level; };
  // Start at the keel vertex (kept unless the section is dry or beyond 90° of heel), else scan.
  std::size_t start = poly.keel;
  if (dist(start) > 0) {
    start = n;
    for (std::size_t k = 0; k < n && start == n; ++k) {
      if (dist(k) <= 0) start = k;
    }
    if (start == n) return out;
  }
  double twice = 0, my = 0, mz = 0;
  auto add = [&](double ay, double az, double by, double bz) {
    const double c = ay * bz - by * az;
    twice += c, my += c * (ay + by), mz += c * (az + bz);
  };
  double ly = poly.y[start], lz = poly.z[start];
  double da = dist(start);
  std::size_t k = start;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t kb = k + 1 == n ? 0 : k + 1;
    const double db = dist(kb);
    if (da <= 0 && db <= 0) {
      twice += poly.cross[k], my += poly.moment_y[k], mz += poly.moment_z[k];
    } else if (da <= 0) {
      if (da < 0) {
        const double f = da / (da - db);
        const double xy = poly.y[k] + (poly.y[kb] - poly.y[k]) * f, xz = poly.z[k] + (poly.z[kb] - poly.z[k]) * f;
        add(poly.y[k], poly.z[k], xy, xz);
        ly = xy, lz = xz;
      } else {
        ly = poly.y[k], lz = poly.z[k];
      }
    } else if (db <= 0) {
      if (db < 0) {
        const double f = da / (da - db);
        const double xy = poly.y[k] + (poly.y[kb] - poly.y[k]) * f, xz = poly.z[k] + (poly.z[kb] - poly.z[k]) * f;
        add(ly, lz, xy, xz);
        add(xy, xz, poly.y[kb], poly.z[kb]);
      } else {
        add(ly, lz, poly.y[kb], poly.z[kb]);
      }
    }
    da = db;
    k = kb;
  }
  return {twice, my, mz};
}

inline ClippedSection clip_scan(const ClipPolygon& poly, const Eigen::Vector2d& normal, double level) {
  return section_of(clip_scan_moments(poly, normal, level));
}

// The crossing vertices of the last clip of one polygon, where the next search starts.
struct ClipHint {
  std::size_t exit = 0;   // last kept vertex before the dry part
  std::size_t entry = 0;  // first kept vertex after it
};

// The same clip for a convex polygon, whose kept vertices (n·p ≤ level) form one cyclic run entry..exit:
// the two crossing edges are found by walking from the previous clip's (`hint`, updated; a few vertices
// per call when the section moves little between calls), the kept edges' shoelace sums come from the
// prefix sums. The result does not depend on the hint (the run is unique); it equals clip_scan up to the
// summation order of the kept edges (round-off). For a non-convex polygon the run found is checked against
// every vertex, and clip_scan is used when there are several.
[[gnu::always_inline]] inline ClipMoments clip_convex_moments(const ClipPolygon& poly, const Eigen::Vector2d& normal,
                                                              double level, ClipHint& hint) {
  const std::size_t n = poly.size();
  const double ny = normal.x(), nz = normal.y();
  auto dist = [&](std::size_t k) { return ny * poly.y[k] + nz * poly.z[k] - level; };
  auto next = [n](std::size_t k) { return k + 1 == n ? std::size_t{0} : k + 1; };
  auto prev = [n](std::size_t k) { return k == 0 ? n - 1 : k - 1; };
  ClipMoments out;
  std::size_t exit = hint.exit < n ? hint.exit : 0;
  double d_exit = dist(exit), d_after = 0;  // d_after: the distance of the first dry vertex after exit
  if (d_exit <= 0) {                        // kept: forward through kept vertices to the last one
    std::size_t steps = 0;
    for (d_after = dist(next(exit)); d_after <= 0; d_after = dist(next(exit))) {
      exit = next(exit), d_exit = d_after;
      if (++steps == n) return {poly.sum_cross[n], poly.sum_y[n], poly.sum_z[n]};  // all kept: the whole section
    }
  } else {  // dry: backward through dry vertices to the last kept one
    std::size_t steps = 0;
    d_after = d_exit;
    for (;;) {
      const std::size_t p = prev(exit);
      const double d = dist(p);
      exit = p;
      if (d <= 0) {
        d_exit = d;
        break;
      }
      d_after = d;
      if (++steps == n) return out;  // all dry
    }
  }
  std::size_t entry = hint.entry < n ? hint.entry : exit;
  double d_entry = dist(entry), d_before = 0;  // d_before: the distance of the last dry vertex before entry
  if (d_entry <= 0) {                          // kept: backward through kept vertices to the first one
    for (d_before = dist(prev(entry)); d_before <= 0; d_before = dist(prev(entry))) {
      entry = prev(entry), d_entry = d_before;
    }
  } else {  // dry: forward through dry vertices to the first kept one
    do {
      d_before = d_entry;
      entry = next(entry);
      d_entry = dist(entry);
    } while (d_entry > 0);
  }
  if (!poly.convex && poly.pockets_known) {
    // A non-convex section may have more than one kept run. Its hull vertices, a convex polygon in the
    // polygon's order, change between kept and dry at most twice; so there are more runs only if some
    // pocket before → … → after changes more often than the hull edge before → after it replaces.
    // A pocket whose bounding box lies on one side of the line has no change: the corner bounds use the
    // same floating-point expression as dist(), which is monotone in y and z (one sign each).
    for (const auto& pocket : poly.pockets) {
      const double far =
          ny * (ny >= 0 ? pocket.y_max : pocket.y_min) + nz * (nz >= 0 ? pocket.z_max : pocket.z_min) - level;
      if (far <= 0) continue;  // every vertex of before … after kept
      const double near =
          ny * (ny >= 0 ? pocket.y_min : pocket.y_max) + nz * (nz >= 0 ? pocket.z_min : pocket.z_max) - level;
      if (near > 0) continue;  // every vertex dry
      bool kept = dist(pocket.before) <= 0;
      const bool kept_after = dist(pocket.after) <= 0;
      std::size_t changes = 0;
      for (std::size_t i = next(pocket.before);; i = next(i)) {
        const bool now = dist(i) <= 0;
        changes += static_cast<std::size_t>(now != kept);
        kept = now;
        if (i == pocket.after) break;
      }
      if (changes != static_cast<std::size_t>(kept_after != (dist(pocket.before) <= 0))) {
        return clip_scan_moments(poly, normal, level);
      }
    }
  } else if (!poly.convex) {
    // Not a simple polygon: check that entry..exit is the only run against every vertex, range by range
    // (branch-free loops): kept vertices outside the run, dry ones inside it.
    std::size_t wrong = 0;
    auto count = [&](std::size_t from, std::size_t to, bool in_run) {
      for (std::size_t i = from; i < to; ++i) wrong += static_cast<std::size_t>((dist(i) <= 0) != in_run);
    };
    if (entry <= exit) {
      count(0, entry, false), count(entry, exit + 1, true), count(exit + 1, n, false);
    } else {
      count(0, exit + 1, true), count(exit + 1, entry, false), count(entry, n, true);
    }
    if (wrong != 0) return clip_scan_moments(poly, normal, level);
  }
  hint.exit = exit, hint.entry = entry;
  // The kept edges entry → … → exit.
  double twice, my, mz;
  if (entry <= exit) {
    twice = poly.sum_cross[exit] - poly.sum_cross[entry];
    my = poly.sum_y[exit] - poly.sum_y[entry];
    mz = poly.sum_z[exit] - poly.sum_z[entry];
  } else {
    twice = poly.sum_cross[n] - poly.sum_cross[entry] + poly.sum_cross[exit];
    my = poly.sum_y[n] - poly.sum_y[entry] + poly.sum_y[exit];
    mz = poly.sum_z[n] - poly.sum_z[entry] + poly.sum_z[exit];
  }
  auto add = [&](double ay, double az, double by, double bz) {
    const double c = ay * bz - by * az;
    twice += c, my += c * (ay + by), mz += c * (az + bz);
  };
  // Exit edge exit → exit + 1 (d ≤ 0 → d > 0), then the waterline, then the entry edge entry − 1 → entry.
  double ly = poly.y[exit], lz = poly.z[exit];
  if (d_exit < 0) {
    const std::size_t b = next(exit);
    const double f = d_exit / (d_exit - d_after);
    ly = poly.y[exit] + (poly.y[b] - poly.y[exit]) * f, lz = poly.z[exit] + (poly.z[b] - poly.z[exit]) * f;
    add(poly.y[exit], poly.z[exit], ly, lz);
  }
  if (d_entry < 0) {
    const std::size_t a = prev(entry);
    const double da = d_before;
    const double f = da / (da - d_entry);
    const double xy = poly.y[a] + (poly.y[entry] - poly.y[a]) * f, xz = poly.z[a] + (poly.z[entry] - poly.z[a]) * f;
    add(ly, lz, xy, xz);
    add(xy, xz, poly.y[entry], poly.z[entry]);
  } else {
    add(ly, lz, poly.y[entry], poly.z[entry]);
  }
  return {twice, my, mz};
}

inline ClippedSection clip_convex(const ClipPolygon& poly, const Eigen::Vector2d& normal, double level,
                                  ClipHint& hint) {
  return section_of(clip_convex_moments(poly, normal, level, hint));
}

}  // namespace seaway::engine::modal_detail
