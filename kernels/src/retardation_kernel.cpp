#include "seaway/kernels/retardation_kernel.hpp"

#include <boost/math/special_functions/sinc.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "seaway/kernels/error.hpp"

namespace seaway::kernels {

namespace {

// q(y) = (sin y − y cos y) / y³, by its Taylor series near 0 (terms to y⁶; next term y⁸/3991680).
double filon_q(double y) {
  if (std::abs(y) < 0.1) {
    const double y2 = y * y;
    return 1.0 / 3.0 - y2 / 30.0 + y2 * y2 / 840.0 - y2 * y2 * y2 / 45360.0;
  }
  return (std::sin(y) - y * std::cos(y)) / (y * y * y);
}

std::string percent(double fraction) {
  return format_value(std::round(fraction * 1e4) / 1e2) + " %";
}

void check_finite(const DampingTable& table, const std::vector<double>& values, const std::string& what) {
  for (std::size_t idx = 0; idx < values.size(); ++idx) {
    if (std::isfinite(values[idx])) continue;
    throw InputError({table.source, 0, 0}, what + " at omega = " + format_value(table.omega[idx]) + " rad/s",
                     format_value(values[idx]), "not a finite number", "finite values");
  }
}

void validate_table(const DampingTable& table) {
  const InputLocation where{table.source, 0, 0};
  if (table.omega.size() < 3 || table.b.size() != table.omega.size() ||
      (!table.a.empty() && table.a.size() != table.omega.size())) {
    throw InputError(where, table.name, "", "needs at least 3 frequencies with one damping (and added mass) value each",
                     "omega, b (and a) of equal length >= 3");
  }
  for (std::size_t idx = 0; idx < table.omega.size(); ++idx) {
    const double w = table.omega[idx];
    if (!std::isfinite(w) || w <= 0 || (idx > 0 && w <= table.omega[idx - 1])) {
      throw InputError(where, table.name + " omega", format_value(w), "frequencies not ascending and positive",
                       "0 < omega_1 < omega_2 < ... rad/s");
    }
  }
  check_finite(table, table.b, table.name);
  check_finite(table, table.a, table.name.empty() ? "A" : "A of " + table.name);
  if (table.a_inf && !std::isfinite(*table.a_inf)) {
    throw InputError(where, table.name + " A(inf)", format_value(*table.a_inf), "not a finite number", "finite values");
  }
}

// Cumulative ∫₀^ω |b| dω by trapezoids, with b(0) = 0.
std::vector<double> cumulative_damping(const std::vector<double>& omega, const std::vector<double>& b, std::size_t n) {
  std::vector<double> cum(n);
  double sum = 0.5 * omega[0] * std::abs(b[0]);
  cum[0] = sum;
  for (std::size_t idx = 1; idx < n; ++idx) {
    sum += 0.5 * (omega[idx] - omega[idx - 1]) * (std::abs(b[idx]) + std::abs(b[idx - 1]));
    cum[idx] = sum;
  }
  return cum;
}

// Number of table nodes used: all, or (diagonal) the nodes below a run of negative damping at the top
// of the table that carries less than half the excluded fraction. Negative damping elsewhere is refused.
std::size_t used_nodes(const DampingTable& table, double band_fraction) {
  const std::size_t n = table.omega.size();
  if (!table.diagonal) return n;
  const auto first = std::find_if(table.b.begin(), table.b.end(), [](double v) { return v < 0; });
  if (first == table.b.end()) return n;
  const auto idx = static_cast<std::size_t>(first - table.b.begin());
  const auto cum = cumulative_damping(table.omega, table.b, n);
  const double above = cum.back() - (idx > 0 ? cum[idx - 1] : 0.0);
  if (idx >= 3 && above <= 0.5 * (1.0 - band_fraction) * cum.back()) return idx;
  throw InputError({table.source, 0, 0}, table.name + " at omega = " + format_value(table.omega[idx]) + " rad/s",
                   format_value(table.b[idx]), "negative diagonal damping at zero speed", ">= 0");
}

HighFrequencyTail fit_tail(const std::vector<double>& omega, const std::vector<double>& b, std::size_t n) {
  HighFrequencyTail tail{omega[n - 1], b[n - 1], 2.0};
  const std::size_t points = std::max<std::size_t>(3, n / 10);
  const std::size_t first = n - std::min(points, n);
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t idx = first; idx < n; ++idx) {
    if (b[idx] == 0 || (b[idx] > 0) != (b[n - 1] > 0)) return {tail.omega, tail.b, 10.0};
    const double x = std::log(omega[idx]), y = std::log(std::abs(b[idx]));
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double count = static_cast<double>(n - first);
  const double slope = (count * sxy - sx * sy) / (count * sxx - sx * sx);
  tail.exponent = std::clamp(-slope, 2.0, 10.0);
  return tail;
}

// Nodes and values for the two Filon integrals. K̇: b piecewise linear on [0, ω_N] ∪ tail, with b(0)
// extrapolated linearly from the first two nodes and clamped between 0 and b(ω_1). K: the part
// b(0) e^{−ω/ω_c} is integrated in closed form, ∫₀^∞ e^{−ω/ω_c} sin(ωt)/ω dω = atan(ω_c t), so the
// piecewise-linear remainder g = (b − b(0) e^{−ω/ω_c})/ω stays bounded and smooth at ω → 0; ω_c is
// the median frequency of the damping (half of ∫|b| dω below it), the scale on which b varies.
struct KernelNodes {
  std::vector<double> x, b, g;
  double b_zero = 0, omega_c = 1;
};

double damping_at_zero(const DampingTable& table) {
  const double slope = (table.b[1] - table.b[0]) / (table.omega[1] - table.omega[0]);
  const double linear = table.b[0] - slope * table.omega[0];
  return table.b[0] >= 0 ? std::clamp(linear, 0.0, table.b[0]) : std::clamp(linear, table.b[0], 0.0);
}

void add_node(KernelNodes& nodes, double w, double b) {
  nodes.x.push_back(w);
  nodes.b.push_back(b);
  nodes.g.push_back((b - nodes.b_zero * std::exp(-w / nodes.omega_c)) / w);
}

KernelNodes table_nodes(const DampingTable& table, std::size_t n) {
  KernelNodes nodes;
  nodes.b_zero = damping_at_zero(table);
  const auto cum = cumulative_damping(table.omega, table.b, n);
  const auto median = std::lower_bound(cum.begin(), cum.end(), 0.5 * cum.back());
  nodes.omega_c = table.omega[std::min<std::size_t>(n - 1, static_cast<std::size_t>(median - cum.begin()))];
  nodes.x.push_back(0.0);
  nodes.b.push_back(nodes.b_zero);
  nodes.g.push_back((table.b[0] - nodes.b_zero) / table.omega[0] + nodes.b_zero / nodes.omega_c);
  for (std::size_t idx = 0; idx < n; ++idx) add_node(nodes, table.omega[idx], table.b[idx]);
  return nodes;
}

// The tail's nodes from ω_N (shared with the table) on a geometric grid until b_tail/b_N < tail_cutoff.
KernelNodes tail_nodes(const KernelNodes& table, const HighFrequencyTail& tail, const RetardationOptions& options) {
  KernelNodes nodes;
  nodes.b_zero = table.b_zero;
  nodes.omega_c = table.omega_c;
  if (tail.b == 0 || !std::isfinite(tail.exponent)) return nodes;
  add_node(nodes, tail.omega, tail.b);
  const double end = tail.omega * std::pow(options.tail_cutoff, -1.0 / tail.exponent);
  for (double w = tail.omega * options.tail_ratio; w <= end; w *= options.tail_ratio) {
    add_node(nodes, w, tail.b * std::pow(tail.omega / w, tail.exponent));
  }
  return nodes;
}

// Index after which |K̇| stays below decay_tolerance · max |K̇|.
std::size_t truncation_index(const std::vector<double>& kdot, double tolerance) {
  double peak = 0;
  for (double v : kdot) peak = std::max(peak, std::abs(v));
  std::size_t last = kdot.size() - 1;
  while (last > 1 && std::abs(kdot[last]) <= tolerance * peak) --last;
  return std::min(kdot.size() - 1, last + 1);
}

struct Band {
  std::vector<std::size_t> nodes;
  double min = 0, max = 0;
};

Band damping_band(const DampingTable& table, std::size_t n, double fraction) {
  const auto cum = cumulative_damping(table.omega, table.b, n);
  const double low = 0.5 * (1.0 - fraction) * cum.back(), high = cum.back() - low;
  Band band;
  for (std::size_t idx = 0; idx < n; ++idx) {
    const double before = idx > 0 ? cum[idx - 1] : 0.0;
    if (cum[idx] >= low && before <= high) band.nodes.push_back(idx);
  }
  band.min = table.omega[band.nodes.front()];
  band.max = table.omega[band.nodes.back()];
  return band;
}

std::vector<double> pick(const std::vector<double>& values, const std::vector<std::size_t>& nodes) {
  std::vector<double> out;
  for (std::size_t idx : nodes) out.push_back(values[idx]);
  return out;
}

// {rms relative, max relative} error of `rebuilt` against `reference`.
std::pair<double, double> relative_errors(const std::vector<double>& rebuilt, const std::vector<double>& reference) {
  double sum_error = 0, sum_reference = 0, max_error = 0, max_reference = 0;
  for (std::size_t idx = 0; idx < reference.size(); ++idx) {
    const double error = rebuilt[idx] - reference[idx];
    sum_error += error * error;
    sum_reference += reference[idx] * reference[idx];
    max_error = std::max(max_error, std::abs(error));
    max_reference = std::max(max_reference, std::abs(reference[idx]));
  }
  if (max_reference == 0) return {max_error == 0 ? 0.0 : INFINITY, max_error == 0 ? 0.0 : INFINITY};
  return {std::sqrt(sum_error / sum_reference), max_error / max_reference};
}

double max_difference(const std::vector<double>& x, const std::vector<double>& y) {
  double out = 0;
  for (std::size_t idx = 0; idx < x.size(); ++idx) out = std::max(out, std::abs(x[idx] - y[idx]));
  return out;
}

// A∞ by least squares over the band: a(ω) + (1/ω)∫K̇ sin ωt dt is constant (Ogilvie 1964).
double ogilvie_a_inf(const std::vector<double>& a_band, const std::vector<double>& a_rebuilt_zero_inf) {
  double sum = 0;
  for (std::size_t idx = 0; idx < a_band.size(); ++idx) sum += a_band[idx] - a_rebuilt_zero_inf[idx];
  return sum / static_cast<double>(a_band.size());
}

// Adds the kernel of `nodes` to kernel.kdot and kernel.k on t = 0, dt, …, tmax (created on first use).
void add_kernel(RetardationKernel& kernel, const KernelNodes& nodes, const RetardationOptions& options,
                bool with_zero_part) {
  const auto steps = static_cast<std::size_t>(std::llround(options.tmax / options.dt));
  if (kernel.t.empty()) {
    for (std::size_t m = 0; m <= steps; ++m) kernel.t.push_back(static_cast<double>(m) * options.dt);
    kernel.kdot.assign(kernel.t.size(), 0.0);
    kernel.k.assign(kernel.t.size(), 0.0);
  }
  if (nodes.x.size() < 2) return;
  for (std::size_t m = 0; m <= steps; ++m) {
    const double t = kernel.t[m];
    const double zero_part = with_zero_part ? nodes.b_zero * std::atan(nodes.omega_c * t) : 0.0;
    kernel.kdot[m] += 2.0 / std::numbers::pi * filon_integrals(nodes.x, nodes.b, t).cos_integral;
    kernel.k[m] += 2.0 / std::numbers::pi * (zero_part + filon_integrals(nodes.x, nodes.g, t).sin_integral);
  }
}

// The tail's share of a(ω) − A∞ by Kramers–Kronig, (2/π) ∫_{ω_N}^∞ b_tail(ν) / (ν² − ω²) dν for ω < ω_N,
// by trapezoids on the tail's geometric nodes.
std::vector<double> tail_added_mass(const KernelNodes& tail, const std::vector<double>& omega) {
  std::vector<double> out(omega.size(), 0.0);
  for (std::size_t k = 0; k < omega.size(); ++k) {
    const double w2 = omega[k] * omega[k];
    double sum = 0;
    for (std::size_t idx = 0; idx + 1 < tail.x.size(); ++idx) {
      const double f0 = tail.b[idx] / (tail.x[idx] * tail.x[idx] - w2);
      const double f1 = tail.b[idx + 1] / (tail.x[idx + 1] * tail.x[idx + 1] - w2);
      sum += 0.5 * (tail.x[idx + 1] - tail.x[idx]) * (f0 + f1);
    }
    out[k] = 2.0 / std::numbers::pi * sum;
  }
  return out;
}

struct TailChoice {
  HighFrequencyTail tail;
  double cost = INFINITY;
};

// With an added-mass table and a given A∞, the tail exponent p ∈ {2, 2.5, …, 12, none} is the one whose
// Kramers–Kronig share makes A∞ + a_table(ω) + a_tail(ω) fit a(ω) best (least squares over the band
// below 0.95 ω_N). `a_table` is rebuilt from the table-only kernel.
HighFrequencyTail fit_tail_to_added_mass(const DampingTable& table, std::size_t n, const KernelNodes& nodes,
                                         const RetardationKernel& table_kernel, const RetardationOptions& options) {
  const Band band = damping_band(table, n, options.band_fraction);
  std::vector<std::size_t> fit_nodes;
  for (std::size_t idx : band.nodes) {
    if (table.omega[idx] <= 0.95 * table.omega[n - 1]) fit_nodes.push_back(idx);
  }
  const auto omega = pick(table.omega, fit_nodes);
  const auto a = pick(table.a, fit_nodes);
  const auto a_table = rebuild_coefficients(table_kernel.t, table_kernel.kdot, 0.0, omega).a;
  TailChoice best;
  for (double p = 2.0; p <= 12.51; p += 0.5) {
    const bool none = p > 12.01;
    const HighFrequencyTail tail{table.omega[n - 1], none ? 0.0 : table.b[n - 1], none ? INFINITY : p};
    const auto a_tail = tail_added_mass(tail_nodes(nodes, tail, options), omega);
    const double a_inf = *table.a_inf;
    double cost = 0;
    for (std::size_t k = 0; k < omega.size(); ++k) cost += std::pow(a[k] - a_inf - a_table[k] - a_tail[k], 2);
    if (cost < best.cost) best = {tail, cost};
  }
  return best.tail;
}

void run_check(RetardationKernel& kernel, const DampingTable& table, std::size_t n, const RetardationOptions& options) {
  KernelCheck& check = kernel.check;
  const Band band = damping_band(table, n, options.band_fraction);
  check.band_min = band.min;
  check.band_max = band.max;
  check.omega_cut = table.omega[n - 1];
  const auto omega = pick(table.omega, band.nodes);
  const auto b = pick(table.b, band.nodes);
  const std::size_t cut = truncation_index(kernel.kdot, options.decay_tolerance);
  check.t_trunc = kernel.t[cut];
  const std::span<const double> t_all(kernel.t), kdot_all(kernel.kdot);
  auto rebuild = [&](std::span<const double> t, std::span<const double> kdot) {
    return options.rebuild == CheckRebuild::trapezoidal ? discrete_coefficients(options.dt, kdot, 0.0, omega)
                                                        : rebuild_coefficients(t, kdot, 0.0, omega);
  };
  const auto full = rebuild(t_all, kdot_all);
  const auto truncated = rebuild(t_all.first(cut + 1), kdot_all.first(cut + 1));
  if (table.a_inf && options.a_inf == AddedMassChoice::given_or_fit) {
    kernel.a_inf = *table.a_inf;
    kernel.a_inf_source = AddedMassSource::given;
  } else if (!table.a.empty()) {
    kernel.a_inf = ogilvie_a_inf(pick(table.a, band.nodes), truncated.a);
    kernel.a_inf_source = AddedMassSource::ogilvie_fit;
  }
  const auto [rms_b, max_b] = relative_errors(truncated.b, b);
  check.rms_rel_error_b = rms_b;
  check.max_rel_error_b = max_b;
  double max_b_abs = 0;
  for (double v : b) max_b_abs = std::max(max_b_abs, std::abs(v));
  check.truncation_error = max_b_abs > 0 ? max_difference(truncated.b, full.b) / max_b_abs : 0.0;
  check.rms_rel_error_a = check.max_rel_error_a = NAN;
  if (!table.a.empty() && kernel.a_inf_source != AddedMassSource::unknown) {
    std::vector<double> a_rebuilt = truncated.a;
    for (double& v : a_rebuilt) v += kernel.a_inf;
    const auto [rms_a, max_a] = relative_errors(a_rebuilt, pick(table.a, band.nodes));
    check.rms_rel_error_a = rms_a;
    check.max_rel_error_a = max_a;
  }
  check.accepted = check.rms_rel_error_b <= options.gate_rms;
  if (!check.accepted) {
    check.reason = "rebuilt damping misses the input by " + percent(check.rms_rel_error_b) + " RMS over omega " +
                   format_value(band.min) + " to " + format_value(band.max) + " rad/s (tolerance " +
                   percent(options.gate_rms) + "; t_trunc " + format_value(check.t_trunc) + " s, dt " +
                   format_value(options.dt) + " s)";
  }
}

}  // namespace

FilonIntegrals filon_integrals(std::span<const double> x, std::span<const double> f, double t) {
  FilonIntegrals out;
  for (std::size_t idx = 0; idx + 1 < x.size(); ++idx) {
    const double h = x[idx + 1] - x[idx];
    const double mid = 0.5 * (x[idx] + x[idx + 1]);
    const double mean = 0.5 * (f[idx] + f[idx + 1]);
    const double slope = (f[idx + 1] - f[idx]) / h;
    const double y = 0.5 * h * t;
    const double even = mean * h * boost::math::sinc_pi(y);
    const double odd = slope * h * h * h * t / 4.0 * filon_q(y);
    const double c = std::cos(mid * t), s = std::sin(mid * t);
    out.cos_integral += even * c - odd * s;
    out.sin_integral += even * s + odd * c;
  }
  return out;
}

RebuiltCoefficients rebuild_coefficients(std::span<const double> t, std::span<const double> kdot, double a_inf,
                                         std::span<const double> omega) {
  RebuiltCoefficients out;
  for (double w : omega) {
    const auto integrals = filon_integrals(t, kdot, w);
    out.b.push_back(integrals.cos_integral);
    out.a.push_back(a_inf - integrals.sin_integral / w);
  }
  return out;
}

RebuiltCoefficients discrete_coefficients(double dt, std::span<const double> kdot, double a_inf,
                                          std::span<const double> omega) {
  RebuiltCoefficients out;
  for (double w : omega) {
    // dt Σ_m w_m K̇_m e^{−iω m dt}, trapezoidal weights w_0 = ½, w_m = 1 (the taps of the convolution).
    double c = kdot.empty() ? 0.0 : 0.5 * kdot[0], s = 0.0;
    for (std::size_t m = 1; m < kdot.size(); ++m) {
      const double wt = w * dt * static_cast<double>(m);
      c += kdot[m] * std::cos(wt);
      s += kdot[m] * std::sin(wt);
    }
    out.b.push_back(dt * c);
    out.a.push_back(a_inf - dt * s / w);
  }
  return out;
}

RetardationKernel compute_retardation_kernel(const DampingTable& table, const RetardationOptions& options) {
  validate_table(table);
  if (!(options.dt > 0) || !(options.tmax > options.dt)) {
    throw InputError(InputLocation{}, "--dt", format_value(options.dt), "time step not below tmax", "0 < dt < tmax s");
  }
  const std::size_t n = used_nodes(table, options.band_fraction);
  RetardationKernel kernel;
  kernel.name = table.name;
  const KernelNodes nodes = table_nodes(table, n);
  add_kernel(kernel, nodes, options, true);
  const bool fit_a_inf = options.a_inf == AddedMassChoice::ogilvie_fit;
  // With A∞ fitted too, the tail's near-constant share of a(ω) below ω_N is absorbed by A∞: then the
  // added mass cannot choose the tail, and the log-log fit of b is used.
  if (table.a.empty() || !table.a_inf || fit_a_inf || table.b[n - 1] == 0) {
    kernel.tail = fit_tail(table.omega, table.b, n);
  } else {
    kernel.tail = fit_tail_to_added_mass(table, n, nodes, kernel, options);
  }
  add_kernel(kernel, tail_nodes(nodes, kernel.tail, options), options, false);
  run_check(kernel, table, n, options);
  return kernel;
}

std::optional<double> passing_dt(std::span<const DampingTable> tables, const RetardationOptions& options) {
  RetardationOptions trial = options;
  for (int step = 1; step <= 6; ++step) {
    // Steps of 0.8 from the refused dt, rounded down to three significant digits.
    const double raw = options.dt * std::pow(0.8, step);
    const double scale = std::pow(10.0, std::floor(std::log10(raw)) - 2.0);
    trial.dt = std::floor(raw / scale) * scale;
    if (!(trial.tmax > trial.dt)) break;
    const bool all = std::all_of(tables.begin(), tables.end(), [&](const DampingTable& table) {
      return compute_retardation_kernel(table, trial).check.accepted;
    });
    if (all) return trial.dt;
  }
  return std::nullopt;
}

void require_accepted(const RetardationKernel& kernel) {
  if (kernel.check.accepted) return;
  throw NumericalError("memory kernel " + kernel.name + " refused by the quality gate: " + kernel.check.reason);
}

}  // namespace seaway::kernels
