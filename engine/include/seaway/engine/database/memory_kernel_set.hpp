#pragma once
/// \file
/// The N×N memory kernels of a hydrodynamic database, each with its check (DESIGN §7, §8 "Global
/// Cummins model"): K̇_ij(t), K_ij(t) from B_ij(ω), A∞ from the ω = ∞ data or an Ogilvie fit; and the same for
/// any rectangular N×M damping table (DampingMatrixTable, e.g. 6 × m modal amplitudes).

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

#include "seaway/engine/database/hydro_database.hpp"
#include "seaway/kernels/partitioned_convolution.hpp"
#include "seaway/kernels/retardation_kernel.hpp"

namespace seaway::engine {

/// Entries with max |B_ij| below this fraction of √(max|B_ii| · max|B_jj|) are negligible: no kernel.
inline constexpr double kNegligibleCoupling = 1e-4;

/// The kernels of every significant mode pair.
struct MemoryKernelSet {
  std::size_t modes = 0;                                                        ///< N
  Eigen::MatrixXd a_inf;                                                        ///< A∞, N×N [kg, kg·m, kg·m²]
  std::vector<std::vector<std::optional<kernels::RetardationKernel>>> entries;  ///< [i][j], empty if negligible

  /// True when every computed entry passed its check.
  [[nodiscard]] bool accepted() const;
  /// The quality gate: throws NumericalError naming the first refused entry and why.
  void require_accepted() const;
  /// The K̇ kernels as convolution kernels for the radiation force Σ_j ∫₀^t K̇_ij(t − τ) ẋ_j(τ) dτ: output i
  /// reads input j, taps K̇_ij(m·dt) up to t_trunc with the lag-0 tap halved (trapezoidal rule, error
  /// O(dt²) instead of the rectangle rule's O(dt)); use with the same dt in the convolution engine.
  [[nodiscard]] std::vector<kernels::ConvolutionKernel> convolution_kernels() const;
};

/// The damping table of entry (i, j), 0-based, ready for compute_retardation_kernel. Throws
/// InputError if the pair is not in the database.
[[nodiscard]] kernels::DampingTable damping_table(const HydroDatabase& db, std::size_t i, std::size_t j);

/// True when entry (i, j) carries damping above kNegligibleCoupling of its diagonal scale.
[[nodiscard]] bool significant(const HydroDatabase& db, std::size_t i, std::size_t j);

/// Kernels of all present, significant pairs. Throws InputError for a NaN or negative diagonal damping.
[[nodiscard]] MemoryKernelSet compute_memory_kernels(const HydroDatabase& db,
                                                     const kernels::RetardationOptions& options = {});

// ---------------------------------------------------------------------------------------------------------------
// General matrix-valued tables: N outputs × M inputs (a 6×6 rigid body, 6 × m modal amplitudes, …). The same
// quadrature, tail, A∞ (given or Ogilvie fit), check and quality gate as above, entry by entry.

/// A matrix-valued damping table b_ij(ω) with its added mass: output i (a force or moment, or a generalised
/// force) per unit velocity of input j (a rigid-body velocity or a modal amplitude rate), 0-based.
struct DampingMatrixTable {
  std::string source;                                  ///< where the table came from, for messages
  std::vector<double> omega;                           ///< finite frequencies, strictly ascending, > 0 [rad/s]
  std::vector<Eigen::MatrixXd> damping;                ///< b(ω), N×M per frequency [output unit per input rate]
  std::vector<Eigen::MatrixXd> added_mass;             ///< a(ω), N×M per frequency [output unit per input
                                                       ///< acceleration]; empty when not known
  std::optional<Eigen::MatrixXd> added_mass_infinite;  ///< a(∞), N×M, where the source gives it
  /// Entries given by the source (N×M); empty: every entry is given. Entries not given get no kernel.
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> present;
  /// True when outputs and inputs are the same N coordinates at zero speed (N = M): then the diagonal entries
  /// must have b ≥ 0 (refused otherwise) and off-diagonal entries below kNegligibleCoupling of
  /// √(max|b_ii| · max|b_jj|) get no kernel, exactly as for a HydroDatabase. False (rectangular tables): every
  /// given entry whose b is not identically zero gets a kernel; leave noise entries out through `present`.
  bool square_modes = false;
  std::string name = "B";  ///< entry names for messages: name(i,j), 1-based, e.g. "B(3,5)"

  [[nodiscard]] std::size_t outputs() const;  ///< N
  [[nodiscard]] std::size_t inputs() const;   ///< M
  /// b_ij(ω) over all frequencies [output unit per input rate].
  [[nodiscard]] std::vector<double> damping_entry(std::size_t i, std::size_t j) const;
  /// a_ij(ω) over all frequencies (empty without added mass) [output unit per input acceleration].
  [[nodiscard]] std::vector<double> added_mass_entry(std::size_t i, std::size_t j) const;
};

/// The kernels of a DampingMatrixTable: entries[i][j] for output i reading input j, empty where no kernel.
struct MatrixKernelSet {
  std::size_t outputs = 0;                                                      ///< N
  std::size_t inputs = 0;                                                       ///< M
  Eigen::MatrixXd a_inf;                                                        ///< a(∞), N×M (0 where not given)
  std::vector<std::vector<std::optional<kernels::RetardationKernel>>> entries;  ///< [i][j]

  /// True when every computed entry passed its check.
  [[nodiscard]] bool accepted() const;
  /// The quality gate: throws NumericalError naming the first refused entry and why.
  void require_accepted() const;
  /// The K̇ kernels as convolution kernels, output i reading input j (trapezoidal lag-0 tap, as in
  /// MemoryKernelSet::convolution_kernels); use with the same dt in the convolution engine.
  [[nodiscard]] std::vector<kernels::ConvolutionKernel> convolution_kernels() const;
};

/// The 6×6 table of a hydrodynamic database (square_modes, its present pairs and A∞).
[[nodiscard]] DampingMatrixTable damping_matrix_table(const HydroDatabase& db);

/// The damping table of entry (i, j), 0-based, ready for compute_retardation_kernel. Throws InputError if the
/// entry is out of range or not given.
[[nodiscard]] kernels::DampingTable damping_table(const DampingMatrixTable& table, std::size_t i, std::size_t j);

/// True when entry (i, j) gets a kernel (see DampingMatrixTable::square_modes).
[[nodiscard]] bool significant(const DampingMatrixTable& table, std::size_t i, std::size_t j);

/// Kernels of all given, significant entries. Throws InputError for inconsistent sizes, a NaN, or (square_modes)
/// negative diagonal damping.
[[nodiscard]] MatrixKernelSet compute_memory_kernels(const DampingMatrixTable& table,
                                                     const kernels::RetardationOptions& options = {});

}  // namespace seaway::engine
