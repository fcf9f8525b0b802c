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

#include "seaway/engine/geometry/polygon_clip.hpp"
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
  cut_face = 13,       // ∫∫ p z dA of the wave and hydrostatic pressure over the station's section (body axes):
                       // what a cut at the station takes back out of `pitch` (docs/strip_theory.md "Sectional loads")
  count = 14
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
// forces on its wetted hull, moments about the cut point on the waterline; the U terms of the integrated −U ∂x
// pressure. The z n1 pressure moments (density 8) are volume integrals, which count the cut face as wetted: its
// moment (density 13, interpolated to the cut; zero for a cut at or beyond an end) is added back.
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
    out[3] += w * (zg * v[0] - lever * v[2] - v[8] + lever * v[6] - u * v[10]) + a * v[13];
    out[4] += w * (lever * v[1] + v[4] - lever * v[5] + u * v[9]);
  }
  return out;
}

// The clipping of the stations is the geometry layer's one clipper, its fast path for repeated clips
// (geometry/polygon_clip.hpp).
using engine::ClipHint;
using engine::ClipMoments;
using engine::ClipPolygon;
using engine::clip_convex;
using engine::clip_convex_second_moments;
using engine::clip_convex_moments;
using engine::clip_scan;
using engine::clip_scan_moments;
using engine::find_pockets;
using engine::prepare_polygon;
using engine::section_of;

}  // namespace seaway::engine::modal_detail
