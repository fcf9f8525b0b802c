#pragma once
/// \file
/// The one polygon clipper: the part of a closed plane polygon on one side of a line, n·p ≤ level
/// (Sutherland–Hodgman against one half-plane), and its area, centroid and second moments (shoelace
/// formulas, exact for polygons). `clip_scan_moments` and `clip_convex_moments` are the same clip
/// specialised for a polygon clipped many times (the modal time-domain model's stations, every Runge–Kutta
/// stage): the polygon prepared once (`ClipPolygon`, the kept edges' shoelace sums as prefix sums), and for a
/// convex polygon the two crossing edges found by walking from the previous call's. They equal
/// `clip_polygon` + `area_properties` up to the summation order of the kept edges (round-off).

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace seaway::engine {

/// Area and centroid of a plane region.
struct AreaProperties {
  double area = 0.0;                                   ///< [m²]
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  ///< (y, z) [m]
};

/// Area integrals of a plane region about the origin: ∫∫ dA, ∫∫ y dA, ∫∫ z dA, ∫∫ y² dA, ∫∫ y z dA, ∫∫ z² dA.
struct SecondMoments {
  double area = 0.0;         ///< [m²]
  double y = 0.0, z = 0.0;   ///< first moments [m³]
  double yy = 0.0, yz = 0.0, zz = 0.0;  ///< second moments [m⁴]
};

/// The part of the closed polygon `polygon` (vertices in order, closed implicitly) where normal·p ≤ level, as a
/// polygon (Sutherland–Hodgman: the kept vertices and the crossing points, in order). `normal` need not be unit.
[[nodiscard]] std::vector<Eigen::Vector2d> clip_polygon(const std::vector<Eigen::Vector2d>& polygon,
                                                        const Eigen::Vector2d& normal, double level);

/// Area and centroid of a closed polygon (counter-clockwise: positive area); zero centroid unless the area is
/// positive.
[[nodiscard]] AreaProperties area_properties(const std::vector<Eigen::Vector2d>& polygon);

/// Area, first and second moments of a closed polygon about the origin (signed: positive counter-clockwise).
[[nodiscard]] SecondMoments second_moments(const std::vector<Eigen::Vector2d>& polygon);

/// second_moments(clip_polygon(polygon, normal, level)) without building the clipped polygon (the same vertices,
/// streamed).
[[nodiscard]] SecondMoments clipped_second_moments(const std::vector<Eigen::Vector2d>& polygon,
                                                   const Eigen::Vector2d& normal, double level);

/// Area and centroid of the part of `polygon` where normal·p ≤ level (exact for polygons).
[[nodiscard]] AreaProperties clipped_area(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& normal,
                                          double level);

// A closed section prepared for fast repeated clipping (docs/time_domain.md "Modal simulator: benchmark"):
// its vertices as separate y and z arrays, each edge's shoelace terms and their cyclic prefix sums, and
// whether it is convex.
struct ClipPolygon {
  std::vector<Eigen::Vector2d> points;  // vertices (y, z)
  std::vector<double> y, z;             // the same, as separate arrays
  std::vector<double> cross, moment_y,
      moment_z;  // per edge p_i → p_{i+1}: p_i × p_{i+1}, × (y_i + y_{i+1}), × (z_i + z_{i+1})
  std::vector<double> sum_cross, sum_y, sum_z;  // prefix sums over edges 0..i−1 (n + 1 entries)
  // The second-moment edge terms' prefix sums (clip_convex_second_moments): c (y_a² + y_a y_b + y_b²),
  // c (2 y_a z_a + y_a z_b + y_b z_a + 2 y_b z_b), c (z_a² + z_a z_b + z_b²).
  std::vector<double> sum_yy, sum_yz, sum_zz;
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
    out.sum_yy.push_back((k == 0 ? 0.0 : out.sum_yy.back()) + c * (a.x() * a.x() + a.x() * b.x() + b.x() * b.x()));
    out.sum_yz.push_back((k == 0 ? 0.0 : out.sum_yz.back()) +
                         c * (2.0 * a.x() * a.y() + a.x() * b.y() + b.x() * a.y() + 2.0 * b.x() * b.y()));
    out.sum_zz.push_back((k == 0 ? 0.0 : out.sum_zz.back()) + c * (a.y() * a.y() + a.y() * b.y() + b.y() * b.y()));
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
[[gnu::always_inline]] inline AreaProperties section_of(const ClipMoments& m) {
  AreaProperties out;
  out.area = 0.5 * m.twice;
  if (out.area > 0) out.centroid = Eigen::Vector2d(m.my, m.mz) / (3.0 * m.twice);
  return out;
}

// Area and centroid of the part where n·p ≤ level: the Sutherland–Hodgman clip of clip_polygon with the
// shoelace sums of the kept original edges precomputed, so only the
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

inline AreaProperties clip_scan(const ClipPolygon& poly, const Eigen::Vector2d& normal, double level) {
  return section_of(clip_scan_moments(poly, normal, level));
}

// The crossing vertices of the last clip of one polygon, where the next search starts.
struct ClipHint {
  std::size_t exit = 0;   // last kept vertex before the dry part
  std::size_t entry = 0;  // first kept vertex after it
};

// The steps of clip_convex_moments (below). The signed distance of vertex k to the line, > 0 dry.
struct ClipLine {
  double ny, nz, level;
  [[gnu::always_inline]] double dist(const ClipPolygon& poly, std::size_t k) const {
    return ny * poly.y[k] + nz * poly.z[k] - level;
  }
};

// One end of the kept run: the vertex and its distance, and the distance of its dry neighbour outside the run.
struct RunEnd {
  std::size_t vertex = 0;
  double d = 0, d_outside = 0;
};

enum class RunSearch { found, all_kept, all_dry };

// The last kept vertex before the dry part (the exit), walking from `start`: forward through kept vertices, or
// backward through dry ones.
[[gnu::always_inline]] inline RunSearch find_exit(const ClipPolygon& poly, const ClipLine& line, std::size_t start,
                                                  RunEnd& exit) {
  const std::size_t n = poly.size();
  auto next = [n](std::size_t k) { return k + 1 == n ? std::size_t{0} : k + 1; };
  auto prev = [n](std::size_t k) { return k == 0 ? n - 1 : k - 1; };
  exit.vertex = start;
  exit.d = line.dist(poly, start);
  std::size_t steps = 0;
  if (exit.d <= 0) {  // kept: forward through kept vertices to the last one
    for (exit.d_outside = line.dist(poly, next(exit.vertex)); exit.d_outside <= 0;
         exit.d_outside = line.dist(poly, next(exit.vertex))) {
      exit.vertex = next(exit.vertex), exit.d = exit.d_outside;
      if (++steps == n) return RunSearch::all_kept;
    }
    return RunSearch::found;
  }
  exit.d_outside = exit.d;  // dry: backward through dry vertices to the last kept one
  for (;;) {
    const std::size_t p = prev(exit.vertex);
    const double d = line.dist(poly, p);
    exit.vertex = p;
    if (d <= 0) {
      exit.d = d;
      return RunSearch::found;
    }
    exit.d_outside = d;
    if (++steps == n) return RunSearch::all_dry;
  }
}

// The first kept vertex after the dry part (the entry), walking from `start`: backward through kept vertices, or
// forward through dry ones (some vertex is kept).
[[gnu::always_inline]] inline RunEnd find_entry(const ClipPolygon& poly, const ClipLine& line, std::size_t start) {
  const std::size_t n = poly.size();
  auto next = [n](std::size_t k) { return k + 1 == n ? std::size_t{0} : k + 1; };
  auto prev = [n](std::size_t k) { return k == 0 ? n - 1 : k - 1; };
  RunEnd entry{start, line.dist(poly, start), 0};
  if (entry.d <= 0) {  // kept: backward through kept vertices to the first one
    for (entry.d_outside = line.dist(poly, prev(entry.vertex)); entry.d_outside <= 0;
         entry.d_outside = line.dist(poly, prev(entry.vertex))) {
      entry.vertex = prev(entry.vertex), entry.d = entry.d_outside;
    }
  } else {  // dry: forward through dry vertices to the first kept one
    do {
      entry.d_outside = entry.d;
      entry.vertex = next(entry.vertex);
      entry.d = line.dist(poly, entry.vertex);
    } while (entry.d > 0);
  }
  return entry;
}

// Whether entry..exit is the only kept run of a non-convex polygon. With known pockets: the hull vertices, a convex
// polygon in the polygon's order, change between kept and dry at most twice, so there are more runs only if some
// pocket before → … → after changes more often than the hull edge before → after it replaces; a pocket whose
// bounding box lies on one side of the line has no change (the corner bounds use the same floating-point
// expression as dist(), which is monotone in y and z, one sign each). Otherwise (not a simple polygon) every vertex
// is checked, range by range (branch-free loops): kept vertices outside the run, dry ones inside it.
[[gnu::always_inline]] inline bool single_run(const ClipPolygon& poly, const ClipLine& line, std::size_t entry,
                                              std::size_t exit) {
  const std::size_t n = poly.size();
  auto next = [n](std::size_t k) { return k + 1 == n ? std::size_t{0} : k + 1; };
  const double ny = line.ny, nz = line.nz, level = line.level;
  if (poly.pockets_known) {
    for (const auto& pocket : poly.pockets) {
      const double far =
          ny * (ny >= 0 ? pocket.y_max : pocket.y_min) + nz * (nz >= 0 ? pocket.z_max : pocket.z_min) - level;
      if (far <= 0) continue;  // every vertex of before … after kept
      const double near =
          ny * (ny >= 0 ? pocket.y_min : pocket.y_max) + nz * (nz >= 0 ? pocket.z_min : pocket.z_max) - level;
      if (near > 0) continue;  // every vertex dry
      bool kept = line.dist(poly, pocket.before) <= 0;
      const bool kept_after = line.dist(poly, pocket.after) <= 0;
      std::size_t changes = 0;
      for (std::size_t i = next(pocket.before);; i = next(i)) {
        const bool now = line.dist(poly, i) <= 0;
        changes += static_cast<std::size_t>(now != kept);
        kept = now;
        if (i == pocket.after) break;
      }
      if (changes != static_cast<std::size_t>(kept_after != (line.dist(poly, pocket.before) <= 0))) return false;
    }
    return true;
  }
  std::size_t wrong = 0;
  auto count = [&](std::size_t from, std::size_t to, bool in_run) {
    for (std::size_t i = from; i < to; ++i) wrong += static_cast<std::size_t>((line.dist(poly, i) <= 0) != in_run);
  };
  if (entry <= exit) {
    count(0, entry, false), count(entry, exit + 1, true), count(exit + 1, n, false);
  } else {
    count(0, exit + 1, true), count(exit + 1, entry, false), count(entry, n, true);
  }
  return wrong == 0;
}

// The crossing edges of the kept run, each passed to add(y_a, z_a, y_b, z_b): the exit edge exit → exit + 1
// (d ≤ 0 → d > 0) to its crossing, the waterline chord, and the entry edge entry − 1 → entry from its crossing.
template <typename Add>
[[gnu::always_inline]] inline void add_crossings(const ClipPolygon& poly, const RunEnd& entry, const RunEnd& exit,
                                                 Add&& add) {
  const std::size_t n = poly.size();
  const std::size_t in = entry.vertex, out = exit.vertex;
  double ly = poly.y[out], lz = poly.z[out];
  if (exit.d < 0) {
    const std::size_t b = out + 1 == n ? std::size_t{0} : out + 1;
    const double f = exit.d / (exit.d - exit.d_outside);
    ly = poly.y[out] + (poly.y[b] - poly.y[out]) * f, lz = poly.z[out] + (poly.z[b] - poly.z[out]) * f;
    add(poly.y[out], poly.z[out], ly, lz);
  }
  if (entry.d < 0) {
    const std::size_t a = in == 0 ? n - 1 : in - 1;
    const double da = entry.d_outside;
    const double f = da / (da - entry.d);
    const double xy = poly.y[a] + (poly.y[in] - poly.y[a]) * f, xz = poly.z[a] + (poly.z[in] - poly.z[a]) * f;
    add(ly, lz, xy, xz);
    add(xy, xz, poly.y[in], poly.z[in]);
  } else {
    add(ly, lz, poly.y[in], poly.z[in]);
  }
}

// A prefix sum S over the kept edges entry → … → exit (S[i] the sum over edges 0..i−1, S[n] the whole).
template <typename Prefix>
[[gnu::always_inline]] inline double kept_range(std::size_t n, const RunEnd& entry, const RunEnd& exit,
                                                Prefix&& prefix) {
  const std::size_t in = entry.vertex, out = exit.vertex;
  return in <= out ? prefix(out) - prefix(in) : prefix(n) - prefix(in) + prefix(out);
}

// The shoelace sums of the kept run: the kept edges from the prefix sums, then the crossings.
[[gnu::always_inline]] inline ClipMoments kept_run_moments(const ClipPolygon& poly, const RunEnd& entry,
                                                           const RunEnd& exit) {
  const std::size_t n = poly.size();
  double twice = kept_range(n, entry, exit, [&](std::size_t i) { return poly.sum_cross[i]; });
  double my = kept_range(n, entry, exit, [&](std::size_t i) { return poly.sum_y[i]; });
  double mz = kept_range(n, entry, exit, [&](std::size_t i) { return poly.sum_z[i]; });
  add_crossings(poly, entry, exit, [&](double ay, double az, double by, double bz) {
    const double c = ay * bz - by * az;
    twice += c, my += c * (ay + by), mz += c * (az + bz);
  });
  return {twice, my, mz};
}

// The kept run of a clip: both ends, or that the section is all kept, all dry, or kept in several runs.
enum class RunFound { one, all_kept, all_dry, several };
[[gnu::always_inline]] inline RunFound find_run(const ClipPolygon& poly, const ClipLine& line, ClipHint& hint,
                                                RunEnd& entry, RunEnd& exit) {
  const std::size_t n = poly.size();
  switch (find_exit(poly, line, hint.exit < n ? hint.exit : 0, exit)) {
    case RunSearch::all_kept:
      return RunFound::all_kept;
    case RunSearch::all_dry:
      return RunFound::all_dry;
    case RunSearch::found:
      break;
  }
  entry = find_entry(poly, line, hint.entry < n ? hint.entry : exit.vertex);
  if (!poly.convex && !single_run(poly, line, entry.vertex, exit.vertex)) return RunFound::several;
  hint.exit = exit.vertex, hint.entry = entry.vertex;
  return RunFound::one;
}

// The same clip for a convex polygon, whose kept vertices (n·p ≤ level) form one cyclic run entry..exit:
// the two crossing edges are found by walking from the previous clip's (`hint`, updated; a few vertices
// per call when the section moves little between calls), the kept edges' shoelace sums come from the
// prefix sums. The result does not depend on the hint (the run is unique); it equals clip_scan up to the
// summation order of the kept edges (round-off). For a non-convex polygon the run found is checked against
// every vertex, and clip_scan is used when there are several.
[[gnu::always_inline]] inline ClipMoments clip_convex_moments(const ClipPolygon& poly, const Eigen::Vector2d& normal,
                                                              double level, ClipHint& hint) {
  const std::size_t n = poly.size();
  RunEnd entry, exit;
  switch (find_run(poly, ClipLine{normal.x(), normal.y(), level}, hint, entry, exit)) {
    case RunFound::all_kept:
      return {poly.sum_cross[n], poly.sum_y[n], poly.sum_z[n]};  // the whole section
    case RunFound::all_dry:
      return {};
    case RunFound::several:
      return clip_scan_moments(poly, normal, level);
    case RunFound::one:
      break;
  }
  return kept_run_moments(poly, entry, exit);
}

// clip_convex_moments with the second moments (area, first and second moments about the origin): the same run,
// the kept edges' terms from the prefix sums. clipped_second_moments when the section has several kept runs.
inline SecondMoments clip_convex_second_moments(const ClipPolygon& poly, const Eigen::Vector2d& normal, double level,
                                                ClipHint& hint) {
  const std::size_t n = poly.size();
  // sum_yy … hold S[i + 1] at index i.
  auto shifted = [](const std::vector<double>& v) {
    return [&v](std::size_t i) { return i == 0 ? 0.0 : v[i - 1]; };
  };
  RunEnd entry, exit;
  switch (find_run(poly, ClipLine{normal.x(), normal.y(), level}, hint, entry, exit)) {
    case RunFound::all_kept:
      return {poly.sum_cross[n] / 2.0, poly.sum_y[n] / 6.0,          poly.sum_z[n] / 6.0,
              poly.sum_yy[n - 1] / 12.0, poly.sum_yz[n - 1] / 24.0, poly.sum_zz[n - 1] / 12.0};
    case RunFound::all_dry:
      return {};
    case RunFound::several:
      return clipped_second_moments(poly.points, normal, level);
    case RunFound::one:
      break;
  }
  const ClipMoments first = kept_run_moments(poly, entry, exit);
  double yy = kept_range(n, entry, exit, shifted(poly.sum_yy));
  double yz = kept_range(n, entry, exit, shifted(poly.sum_yz));
  double zz = kept_range(n, entry, exit, shifted(poly.sum_zz));
  add_crossings(poly, entry, exit, [&](double ay, double az, double by, double bz) {
    const double c = ay * bz - by * az;
    yy += c * (ay * ay + ay * by + by * by);
    yz += c * (2.0 * ay * az + ay * bz + by * az + 2.0 * by * bz);
    zz += c * (az * az + az * bz + bz * bz);
  });
  return {first.twice / 2.0, first.my / 6.0, first.mz / 6.0, yy / 12.0, yz / 24.0, zz / 12.0};
}

inline AreaProperties clip_convex(const ClipPolygon& poly, const Eigen::Vector2d& normal, double level,
                                  ClipHint& hint) {
  return section_of(clip_convex_moments(poly, normal, level, hint));
}

}  // namespace seaway::engine
