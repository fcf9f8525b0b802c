#pragma once
/// \file
/// S-N curves log10 N = log10 a_j − m_j log10 S, S the stress range [MPa], with one or more slopes.
/// The DNV-RP-C203 (April 2016) curves of Tables 2-1 (in air), 2-2 (seawater with cathodic protection) and
/// 2-4 (free corrosion) are embedded (the values of tests/data/reference/dnv_rp_c203_sn_curves.csv).
///
/// Knee anchoring: the published log a values of the two branches are rounded, so the branches miss each other
/// at the knee by up to 0.006 in log10 N. Every branch keeps its published intercept; the switch between branch j
/// and j+1 is the stress at which branch j reaches the knee cycle count (anchored on the upper, high-stress
/// branch): S_knee = 10^((log a_j − log10 N_knee)/m_j). Thus N(S_knee) = N_knee exactly, and N on each side is
/// the published formula of that side.
///
/// Corrections (DNV-RP-C203 eq. 2.4.3 and §2.3): the stress range used is
/// S = load_to_stress · SCF · max(1, t/t_ref)^k · range.

#include <span>
#include <string>
#include <vector>

namespace seaway::kernels {

/// One branch of an S-N curve, valid for N up to `n_max` (the knee), or to infinity for the last branch.
struct SnSegment {
  double m = 3;       ///< negative inverse slope [-]
  double log_a = 12;  ///< log10 of the intercept a [log10(MPa^m)]
  double n_max = 0;   ///< knee cycle count ending this branch; 0 for the last branch
};

/// One row of the embedded DNV-RP-C203 table.
struct DnvSnRow {
  const char* environment;   ///< in_air, seawater_cp, free_corrosion
  const char* curve;         ///< B1 … W3
  double m1, log_a1;         ///< first branch (N <= knee)
  double m2, log_a2;         ///< second branch, 0 when single slope
  double knee_cycles;        ///< 0 when single slope
  double fatigue_limit_mpa;  ///< stress range at 1e7 cycles for in_air, 0 otherwise
};

/// The embedded DNV-RP-C203 table (42 rows, in the order of the reference CSV).
[[nodiscard]] std::span<const DnvSnRow> dnv_rp_c203_table();

/// Corrections turning a load range into the stress range entering the curve.
struct SnCorrections {
  double load_to_stress = 1.0;  ///< linear factor from the load unit to MPa [MPa/unit]
  double scf = 1.0;             ///< stress concentration factor [-]
  double thickness = 0.0;       ///< plate thickness t [mm]; 0 = no thickness correction
  double t_ref = 25.0;          ///< reference thickness [mm]
  double k = 0.2;               ///< thickness exponent [-]
};

/// A multi-slope S-N curve with corrections.
class SnCurve {
 public:
  /// A curve from branches ordered from high to low stress; all but the last have n_max > 0 increasing.
  /// Throws InputError if the branches are inconsistent.
  explicit SnCurve(std::vector<SnSegment> segments, SnCorrections corrections = {}, std::string name = "custom");

  /// The DNV-RP-C203 curve `curve` in `environment`; throws InputError naming the known names.
  [[nodiscard]] static SnCurve dnv(const std::string& environment, const std::string& curve,
                                   SnCorrections corrections = {});
  /// Parses "dnv:ENV:CURVE" or "custom:m1,loga1[,m2,loga2,knee_cycles]" (the CLI --sn syntax; further
  /// ",m,loga,knee" triples add slopes before the last). Throws InputError naming `key`.
  [[nodiscard]] static SnCurve parse(const std::string& spec, SnCorrections corrections = {},
                                     const std::string& key = "--sn");

  /// Cycles to failure at a stress range [MPa] (after corrections are applied by the caller: see stress()).
  [[nodiscard]] double cycles_at_stress(double stress_range) const;
  /// Cycles to failure for a load range [load unit] (corrections applied); +inf for a zero range.
  [[nodiscard]] double cycles_to_failure(double load_range) const { return cycles_at_stress(stress(load_range)); }
  /// The corrected stress range [MPa] of a load range [load unit].
  [[nodiscard]] double stress(double load_range) const { return factor_ * load_range; }
  /// The stress [MPa] of a mean load [load unit]: load_to_stress · SCF (no thickness correction).
  [[nodiscard]] double mean_stress(double load_mean) const { return mean_factor_ * load_mean; }
  /// The stress range [MPa] at which the curve gives `cycles` (inverse of cycles_at_stress).
  [[nodiscard]] double stress_at_cycles(double cycles) const;

  [[nodiscard]] const std::vector<SnSegment>& segments() const { return segments_; }
  /// Stress ranges [MPa] where branch j ends and j+1 begins (size segments − 1), decreasing.
  [[nodiscard]] const std::vector<double>& knee_stresses() const { return knee_stress_; }
  [[nodiscard]] double factor() const { return factor_; }  ///< load range → stress range [MPa/unit]
  [[nodiscard]] const std::string& name() const { return name_; }

 private:
  std::vector<SnSegment> segments_;
  std::vector<double> knee_stress_;
  double factor_ = 1.0;
  double mean_factor_ = 1.0;
  std::string name_;
};

}  // namespace seaway::kernels
