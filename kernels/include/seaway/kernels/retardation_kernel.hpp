#pragma once
/// \file
/// Memory (retardation) kernels from a damping table, and their check (DESIGN §7, docs/memory_kernels.md):
///
///   K̇(t) = (2/π) ∫₀^∞ b(ω) cos ωt dω,        K(t) = (2/π) ∫₀^∞ b(ω) sin(ωt)/ω dω = ∫₀^t K̇ dτ,
///   b(ω) = ∫₀^∞ K̇(t) cos ωt dt,              a(ω) = A∞ − (1/ω) ∫₀^∞ K̇(t) sin ωt dt   (Ogilvie 1964).
///
/// Quadrature: Filon-type, exact for the oscillatory factor, with the smooth factor piecewise linear
/// between the table's (non-uniform) nodes: b for K̇, b/ω for K. Above the last frequency an analytic
/// tail b(ω) = b_N (ω_N/ω)^p is integrated on a geometric grid. p is fitted: with an added-mass table
/// and a given A∞, to make the Kramers–Kronig rebuilt a(ω) fit the table best (p ∈ {2, 2.5, …, 12} or
/// no tail); otherwise to the log-log slope of the top 10 % of the table (clamped to [2, 10]).

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace seaway::kernels {

/// ∫ f(x) cos(xt) dx and ∫ f(x) sin(xt) dx over the nodes x (ascending), f linear between nodes.
struct FilonIntegrals {
  double cos_integral = 0;  ///< ∫ f cos(xt) dx
  double sin_integral = 0;  ///< ∫ f sin(xt) dx
};

/// Filon integrals of the piecewise-linear f(x) at frequency t; exact for every t (stable at t → 0).
[[nodiscard]] FilonIntegrals filon_integrals(std::span<const double> x, std::span<const double> f, double t);

/// One damping entry b_ij(ω) with its added mass, as read from a database or a 2D solver.
struct DampingTable {
  std::string name;             ///< entry name for messages, e.g. "B33" or "B(3,5)"
  std::string source;           ///< where the table came from (file), for messages; may be empty
  std::vector<double> omega;    ///< finite frequencies, strictly ascending, > 0 [rad/s]
  std::vector<double> b;        ///< damping at each ω [N·s/m, N·s, N·m·s/rad, … by mode pair]
  std::vector<double> a;        ///< added mass at each ω [kg, kg·m, kg·m²]; may be empty
  std::optional<double> a_inf;  ///< A(ω = ∞) where the source gives it
  bool diagonal = false;        ///< a diagonal entry at zero speed: b ≥ 0 is required
};

/// How A∞ is chosen.
enum class AddedMassChoice {
  given_or_fit,  ///< the table's A(∞) where given, else the least-squares Ogilvie fit
  ogilvie_fit,   ///< always the least-squares Ogilvie fit over the band (needs a(ω))
};

/// How the check rebuilds a(ω), b(ω) from the samples.
enum class CheckRebuild {
  filon,        ///< Filon in t with K̇ piecewise linear between samples (rebuild_coefficients)
  trapezoidal,  ///< what the trapezoidal convolution of the samples applies (discrete_coefficients)
};

/// Settings of the kernel computation and of its check.
struct RetardationOptions {
  CheckRebuild rebuild = CheckRebuild::filon;              ///< how the check rebuilds a, b
  AddedMassChoice a_inf = AddedMassChoice::given_or_fit;  ///< where A∞ comes from
  double dt = 0.05;                                       ///< kernel sampling step [s]
  double tmax = 40.0;                                     ///< last kernel time [s]
  double decay_tolerance = 1e-3;  ///< t_trunc: |K̇| stays below this fraction of max |K̇| afterwards
  double tail_cutoff = 1e-10;     ///< the tail is integrated until b_tail / b(ω_N) falls below this
  double tail_ratio = 1.005;      ///< ratio of consecutive tail nodes
  double band_fraction = 0.99;    ///< the check's band carries this fraction of ∫|b| dω
  double gate_rms = 0.02;         ///< largest accepted RMS relative error of the rebuilt damping
};

/// b(ω) = b_N (ω_N / ω)^p for ω > ω_N.
struct HighFrequencyTail {
  double omega = 0;     ///< ω_N, the last frequency used [rad/s]
  double b = 0;         ///< b(ω_N) [damping unit]
  double exponent = 0;  ///< p (infinite: no tail); see the file comment for how it is fitted
};

/// a(ω) and b(ω) rebuilt from a sampled kernel.
struct RebuiltCoefficients {
  std::vector<double> a;  ///< added mass [table unit]
  std::vector<double> b;  ///< damping [table unit]
};

/// The check attached to every kernel (DESIGN §7).
struct KernelCheck {
  double band_min = 0;          ///< lower end of the band carrying `band_fraction` of the damping [rad/s]
  double band_max = 0;          ///< upper end [rad/s]
  double rms_rel_error_b = 0;   ///< √(Σ(b_rebuilt − b)² / Σ b²) over the table nodes in the band (rebuild:
                                ///< RetardationOptions::rebuild)
  double max_rel_error_b = 0;   ///< max |b_rebuilt − b| / max |b| in the band
  double rms_rel_error_a = 0;   ///< √(Σ(a_rebuilt − a)² / Σ a²) in the band (NaN without a)
  double max_rel_error_a = 0;   ///< max |a_rebuilt − a| / max |a| in the band (NaN without a)
  double t_trunc = 0;           ///< truncation time from the decay criterion [s]
  double truncation_error = 0;  ///< max |b(truncated) − b(to tmax)| / max |b| in the band
  double omega_cut = 0;         ///< highest table frequency used [rad/s]
  bool accepted = false;        ///< rms_rel_error_b ≤ gate_rms
  std::string reason;           ///< why refused (empty when accepted)
};

/// Where A∞ came from.
enum class AddedMassSource { given, ogilvie_fit, unknown };

/// K̇(t), K(t) on t = 0, dt, …, tmax with A∞ and the check.
struct RetardationKernel {
  std::string name;          ///< the table's name
  std::vector<double> t;     ///< times [s]
  std::vector<double> kdot;  ///< K̇(t) [damping unit / s]
  std::vector<double> k;     ///< K(t) [damping unit]
  double a_inf = 0;          ///< A∞ [added-mass unit]
  AddedMassSource a_inf_source = AddedMassSource::unknown;
  HighFrequencyTail tail;  ///< the tail used above omega_cut
  KernelCheck check;       ///< the check of this kernel
};

/// Computes the kernel of `table` and its check. Throws InputError for a table that is refused
/// outright: sizes differ, ω not ascending and positive, a NaN/∞ value, or (diagonal) negative
/// damping inside the band; negative diagonal damping confined to the top of the table, outside
/// the band, is cut off instead and reported in check.omega_cut. The quality gate is only recorded
/// here (check.accepted); enforce it with require_accepted().
[[nodiscard]] RetardationKernel compute_retardation_kernel(const DampingTable& table,
                                                           const RetardationOptions& options = {});

/// a(ω), b(ω) at `omega` [rad/s] from K̇ sampled at `t` (piecewise-linear Filon in t, truncated at t.back()).
[[nodiscard]] RebuiltCoefficients rebuild_coefficients(std::span<const double> t, std::span<const double> kdot,
                                                       double a_inf, std::span<const double> omega);

/// a(ω), b(ω) that the discrete convolution of the samples K̇_m = K̇(m dt) applies to a harmonic velocity, the
/// trapezoidal sum dt Σ w_m K̇_m e^{−iω m dt} (w_0 = ½, else 1, as the simulators' taps): b = its real part,
/// a = a_inf + its imaginary part / ω. This is what the check compares with the table (aliasing of the damping
/// above the Nyquist frequency π/dt and the truncation at t_trunc included).
[[nodiscard]] RebuiltCoefficients discrete_coefficients(double dt, std::span<const double> kdot, double a_inf,
                                                        std::span<const double> omega);

/// The largest of dt·0.8^k (k = 1 … 6, three significant digits; dt that of `options`) at which the kernels of all
/// `tables` pass the gate of `options`, for a message that says which time step would pass; none when no such
/// step does (then the frequency band, the tail or the tolerance, not the sampling, is what fails).
[[nodiscard]] std::optional<double> passing_dt(std::span<const DampingTable> tables,
                                               const RetardationOptions& options);

/// The quality gate: throws NumericalError naming the entry and why when the check refused it.
void require_accepted(const RetardationKernel& kernel);

}  // namespace seaway::kernels
