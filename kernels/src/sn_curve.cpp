#include "seaway/kernels/sn_curve.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "seaway/kernels/csv.hpp"
#include "seaway/kernels/error.hpp"

namespace seaway::kernels {

namespace {

// DNV-RP-C203, Fatigue design of offshore steel structures, edition April 2016: Table 2-1 (in air),
// Table 2-2 (seawater with cathodic protection), Table 2-4 (free corrosion). Same values and order as
// tests/data/reference/dnv_rp_c203_sn_curves.csv (checked by tests/unit/test_sn_curve.cpp).
constexpr std::array<DnvSnRow, 42> kDnvTable = {{
    {"in_air", "B1", 4.0, 15.117, 5.0, 17.146, 1e7, 106.97}, {"in_air", "B2", 4.0, 14.885, 5.0, 16.856, 1e7, 93.59},
    {"in_air", "C", 3.0, 12.592, 5.0, 16.320, 1e7, 73.10},   {"in_air", "C1", 3.0, 12.449, 5.0, 16.081, 1e7, 65.50},
    {"in_air", "C2", 3.0, 12.301, 5.0, 15.835, 1e7, 58.48},  {"in_air", "D", 3.0, 12.164, 5.0, 15.606, 1e7, 52.63},
    {"in_air", "E", 3.0, 12.010, 5.0, 15.350, 1e7, 46.78},   {"in_air", "F", 3.0, 11.855, 5.0, 15.091, 1e7, 41.52},
    {"in_air", "F1", 3.0, 11.699, 5.0, 14.832, 1e7, 36.84},  {"in_air", "F3", 3.0, 11.546, 5.0, 14.576, 1e7, 32.75},
    {"in_air", "G", 3.0, 11.398, 5.0, 14.330, 1e7, 29.24},   {"in_air", "W1", 3.0, 11.261, 5.0, 14.101, 1e7, 26.32},
    {"in_air", "W2", 3.0, 11.107, 5.0, 13.845, 1e7, 23.39},  {"in_air", "W3", 3.0, 10.970, 5.0, 13.617, 1e7, 21.05},
    {"seawater_cp", "B1", 4.0, 14.917, 5.0, 17.146, 1e6, 0}, {"seawater_cp", "B2", 4.0, 14.685, 5.0, 16.856, 1e6, 0},
    {"seawater_cp", "C", 3.0, 12.192, 5.0, 16.320, 1e6, 0},  {"seawater_cp", "C1", 3.0, 12.049, 5.0, 16.081, 1e6, 0},
    {"seawater_cp", "C2", 3.0, 11.901, 5.0, 15.835, 1e6, 0}, {"seawater_cp", "D", 3.0, 11.764, 5.0, 15.606, 1e6, 0},
    {"seawater_cp", "E", 3.0, 11.610, 5.0, 15.350, 1e6, 0},  {"seawater_cp", "F", 3.0, 11.455, 5.0, 15.091, 1e6, 0},
    {"seawater_cp", "F1", 3.0, 11.299, 5.0, 14.832, 1e6, 0}, {"seawater_cp", "F3", 3.0, 11.146, 5.0, 14.576, 1e6, 0},
    {"seawater_cp", "G", 3.0, 10.998, 5.0, 14.330, 1e6, 0},  {"seawater_cp", "W1", 3.0, 10.861, 5.0, 14.101, 1e6, 0},
    {"seawater_cp", "W2", 3.0, 10.707, 5.0, 13.845, 1e6, 0}, {"seawater_cp", "W3", 3.0, 10.570, 5.0, 13.617, 1e6, 0},
    {"free_corrosion", "B1", 3.0, 12.436, 0, 0, 0, 0},       {"free_corrosion", "B2", 3.0, 12.262, 0, 0, 0, 0},
    {"free_corrosion", "C", 3.0, 12.115, 0, 0, 0, 0},        {"free_corrosion", "C1", 3.0, 11.972, 0, 0, 0, 0},
    {"free_corrosion", "C2", 3.0, 11.824, 0, 0, 0, 0},       {"free_corrosion", "D", 3.0, 11.687, 0, 0, 0, 0},
    {"free_corrosion", "E", 3.0, 11.533, 0, 0, 0, 0},        {"free_corrosion", "F", 3.0, 11.378, 0, 0, 0, 0},
    {"free_corrosion", "F1", 3.0, 11.222, 0, 0, 0, 0},       {"free_corrosion", "F3", 3.0, 11.068, 0, 0, 0, 0},
    {"free_corrosion", "G", 3.0, 10.921, 0, 0, 0, 0},        {"free_corrosion", "W1", 3.0, 10.784, 0, 0, 0, 0},
    {"free_corrosion", "W2", 3.0, 10.630, 0, 0, 0, 0},       {"free_corrosion", "W3", 3.0, 10.493, 0, 0, 0, 0},
}};

constexpr const char* kEnvironments = "in_air, seawater_cp, free_corrosion";
constexpr const char* kCurves = "B1, B2, C, C1, C2, D, E, F, F1, F3, G, W1, W2, W3";
constexpr const char* kSnSyntax =
    "dnv:ENV:CURVE (ENV: in_air, seawater_cp, free_corrosion; CURVE: B1, B2, C, C1, "
    "C2, D, E, F, F1, F3, G, W1, W2, W3) or custom:m1,loga1[,m2,loga2,knee_cycles]";

void check_corrections(const SnCorrections& c) {
  if (!(c.load_to_stress > 0)) {
    throw InputError({}, "--scale", format_value(c.load_to_stress), "scale factor must be positive",
                     "> 0 MPa per load unit");
  }
  if (!(c.scf > 0)) throw InputError({}, "--scf", format_value(c.scf), "must be positive", "> 0");
  if (c.thickness < 0) {
    throw InputError({}, "--thickness", format_value(c.thickness), "must not be negative", ">= 0 mm");
  }
  if (!(c.t_ref > 0)) throw InputError({}, "--tref", format_value(c.t_ref), "must be positive", "> 0 mm");
  if (!(c.k >= 0 && c.k <= 1)) throw InputError({}, "--k", format_value(c.k), "out of range", "0 <= k <= 1");
}

double correction_factor(const SnCorrections& c) {
  const double thickness = c.thickness > c.t_ref ? std::pow(c.thickness / c.t_ref, c.k) : 1.0;
  return c.load_to_stress * c.scf * thickness;
}

std::vector<SnSegment> segments_of(const DnvSnRow& row) {
  if (row.knee_cycles <= 0) return {{row.m1, row.log_a1, 0}};
  return {{row.m1, row.log_a1, row.knee_cycles}, {row.m2, row.log_a2, 0}};
}

std::vector<double> split_numbers(const std::string& text, const std::string& key, const std::string& spec) {
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto comma = text.find(',', start);
    const std::string cell = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    double value = 0;
    if (!parse_double(cell, value)) throw InputError({}, key, spec, "not a number: '" + cell + "'", kSnSyntax);
    values.push_back(value);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return values;
}

SnCurve parse_custom(const std::string& spec, const SnCorrections& corrections, const std::string& key) {
  const auto values = split_numbers(spec.substr(7), key, spec);
  if (values.size() < 2 || (values.size() - 2) % 3 != 0) {
    throw InputError({}, key, spec, "wrong number of custom S-N values", kSnSyntax);
  }
  // values: m1, loga1, then per extra branch j >= 1 the triple (m_{j+1}, loga_{j+1}, knee between j and j+1).
  std::vector<SnSegment> segments{{values[0], values[1], 0}};
  for (std::size_t idx = 2; idx < values.size(); idx += 3) {
    segments.back().n_max = values[idx + 2];
    segments.push_back({values[idx], values[idx + 1], 0});
  }
  return SnCurve(std::move(segments), corrections, spec);
}

}  // namespace

std::span<const DnvSnRow> dnv_rp_c203_table() {
  return kDnvTable;
}

SnCurve::SnCurve(std::vector<SnSegment> segments, SnCorrections corrections, std::string name)
    : segments_(std::move(segments)), name_(std::move(name)) {
  check_corrections(corrections);
  factor_ = correction_factor(corrections);
  mean_factor_ = corrections.load_to_stress * corrections.scf;
  if (segments_.empty()) throw InputError({}, "--sn", name_, "an S-N curve needs at least one slope", kSnSyntax);
  double previous_knee = 0;
  for (std::size_t idx = 0; idx < segments_.size(); ++idx) {
    const auto& seg = segments_[idx];
    const bool last = idx + 1 == segments_.size();
    if (!(seg.m > 0) || !std::isfinite(seg.log_a) || (!last && !(seg.n_max > previous_knee))) {
      throw InputError({}, "--sn", name_, "slopes must be positive and knee cycle counts increasing", kSnSyntax);
    }
    if (!last) {
      knee_stress_.push_back(std::pow(10.0, (seg.log_a - std::log10(seg.n_max)) / seg.m));
      previous_knee = seg.n_max;
    }
  }
}

SnCurve SnCurve::dnv(const std::string& environment, const std::string& curve, SnCorrections corrections) {
  bool environment_known = false;
  for (const auto& row : kDnvTable) {
    if (environment != row.environment) continue;
    environment_known = true;
    if (curve == row.curve) return SnCurve(segments_of(row), corrections, "dnv:" + environment + ":" + curve);
  }
  if (!environment_known) {
    throw InputError({}, "--sn", "dnv:" + environment + ":" + curve, "unknown S-N environment", kEnvironments);
  }
  throw InputError({}, "--sn", "dnv:" + environment + ":" + curve, "unknown S-N curve", kCurves);
}

SnCurve SnCurve::parse(const std::string& spec, SnCorrections corrections, const std::string& key) {
  if (spec.rfind("custom:", 0) == 0) return parse_custom(spec, corrections, key);
  if (spec.rfind("dnv:", 0) != 0) throw InputError({}, key, spec, "unknown S-N curve", kSnSyntax);
  const auto colon = spec.find(':', 4);
  if (colon == std::string::npos) throw InputError({}, key, spec, "unknown S-N curve", kSnSyntax);
  return dnv(spec.substr(4, colon - 4), spec.substr(colon + 1), corrections);
}

double SnCurve::cycles_at_stress(double stress_range) const {
  if (!(stress_range > 0)) return std::numeric_limits<double>::infinity();
  std::size_t idx = 0;
  while (idx < knee_stress_.size() && stress_range < knee_stress_[idx]) ++idx;
  const auto& seg = segments_[idx];
  return std::pow(10.0, seg.log_a - seg.m * std::log10(stress_range));
}

double SnCurve::stress_at_cycles(double cycles) const {
  std::size_t idx = 0;
  while (idx + 1 < segments_.size() && cycles > segments_[idx].n_max) ++idx;
  const auto& seg = segments_[idx];
  return std::pow(10.0, (seg.log_a - std::log10(cycles)) / seg.m);
}

}  // namespace seaway::kernels
