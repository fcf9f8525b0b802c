#include "seaway/engine/database/memory_kernel_set.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "seaway/kernels/error.hpp"

namespace seaway::engine {

namespace {

using Index = Eigen::Index;

double max_abs(const std::vector<double>& values) {
  double out = 0;
  for (double v : values) out = std::max(out, std::abs(v));
  return out;
}

std::string entry_name(std::size_t i, std::size_t j) {
  return "B" + std::to_string(i + 1) + std::to_string(j + 1);
}

}  // namespace

kernels::DampingTable damping_table(const HydroDatabase& db, std::size_t i, std::size_t j) {
  if (i >= db.modes || j >= db.modes || !db.present(static_cast<Index>(i), static_cast<Index>(j))) {
    throw InputError(InputLocation{}, "--mode", std::to_string(i + 1) + "," + std::to_string(j + 1),
                     "mode pair not in " + db.source, "a pair listed in the database");
  }
  kernels::DampingTable table;
  table.name = entry_name(i, j);
  table.source = db.source;
  table.omega = db.omega;
  table.b = db.damping_entry(i, j);
  table.a = db.added_mass_entry(i, j);
  if (db.added_mass_infinite) table.a_inf = (*db.added_mass_infinite)(static_cast<Index>(i), static_cast<Index>(j));
  table.diagonal = i == j;
  return table;
}

bool significant(const HydroDatabase& db, std::size_t i, std::size_t j) {
  if (i == j) return true;
  const double scale = std::sqrt(max_abs(db.damping_entry(i, i)) * max_abs(db.damping_entry(j, j)));
  return max_abs(db.damping_entry(i, j)) > kNegligibleCoupling * scale;
}

MemoryKernelSet compute_memory_kernels(const HydroDatabase& db, const kernels::RetardationOptions& options) {
  MemoryKernelSet set;
  set.modes = db.modes;
  const auto n = static_cast<Index>(db.modes);
  set.a_inf = Eigen::MatrixXd::Zero(n, n);
  set.entries.assign(db.modes, std::vector<std::optional<kernels::RetardationKernel>>(db.modes));
  for (std::size_t i = 0; i < db.modes; ++i) {
    for (std::size_t j = 0; j < db.modes; ++j) {
      if (!db.present(static_cast<Index>(i), static_cast<Index>(j))) continue;
      if (db.added_mass_infinite)
        set.a_inf(static_cast<Index>(i), static_cast<Index>(j)) =
            (*db.added_mass_infinite)(static_cast<Index>(i), static_cast<Index>(j));
      if (!significant(db, i, j)) continue;
      auto kernel = kernels::compute_retardation_kernel(damping_table(db, i, j), options);
      set.a_inf(static_cast<Index>(i), static_cast<Index>(j)) = kernel.a_inf;
      set.entries[i][j] = std::move(kernel);
    }
  }
  return set;
}

namespace {

using KernelEntries = std::vector<std::vector<std::optional<kernels::RetardationKernel>>>;

bool all_accepted(const KernelEntries& entries) {
  for (const auto& row : entries) {
    for (const auto& entry : row) {
      if (entry && !entry->check.accepted) return false;
    }
  }
  return true;
}

void require_all_accepted(const KernelEntries& entries) {
  for (const auto& row : entries) {
    for (const auto& entry : row) {
      if (entry) kernels::require_accepted(*entry);
    }
  }
}

std::vector<kernels::ConvolutionKernel> convolution_kernels_of(const KernelEntries& entries) {
  std::vector<kernels::ConvolutionKernel> out;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    for (std::size_t j = 0; j < entries[i].size(); ++j) {
      const auto& entry = entries[i][j];
      if (!entry) continue;
      const auto last = std::upper_bound(entry->t.begin(), entry->t.end(), entry->check.t_trunc) - entry->t.begin();
      std::vector<double> taps(entry->kdot.begin(), entry->kdot.begin() + last);
      taps.front() *= 0.5;  // trapezoidal weights: the lag-0 sample carries half a step
      out.push_back({i, j, std::move(taps)});
    }
  }
  return out;
}

}  // namespace

bool MemoryKernelSet::accepted() const {
  return all_accepted(entries);
}

void MemoryKernelSet::require_accepted() const {
  require_all_accepted(entries);
}

std::vector<kernels::ConvolutionKernel> MemoryKernelSet::convolution_kernels() const {
  return convolution_kernels_of(entries);
}

// ---- general N×M tables ----

namespace {

std::string matrix_entry_name(const DampingMatrixTable& table, std::size_t i, std::size_t j) {
  return table.name + "(" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ")";
}

std::string dimensions(Index rows, Index cols) {
  return std::to_string(rows) + "x" + std::to_string(cols);
}

void validate_matrix_table(const DampingMatrixTable& table) {
  const InputLocation where{table.source, 0, 0};
  if (table.omega.empty() || table.damping.size() != table.omega.size()) {
    throw InputError(where, table.name, std::to_string(table.damping.size()) + " matrices",
                     "one damping matrix per frequency needed (" + std::to_string(table.omega.size()) + " frequencies)",
                     "as many N x M damping matrices as frequencies");
  }
  const Index rows = table.damping.front().rows(), cols = table.damping.front().cols();
  if (rows < 1 || cols < 1) {
    throw InputError(where, table.name, dimensions(rows, cols), "empty damping matrix", "N x M with N, M >= 1");
  }
  const auto same_shape = [&](const Eigen::MatrixXd& m, const std::string& what) {
    if (m.rows() != rows || m.cols() != cols) {
      throw InputError(where, what, dimensions(m.rows(), m.cols()), "matrix size differs from the damping",
                       dimensions(rows, cols));
    }
  };
  for (const auto& m : table.damping) same_shape(m, table.name);
  if (!table.added_mass.empty()) {
    if (table.added_mass.size() != table.omega.size()) {
      throw InputError(where, "added mass", std::to_string(table.added_mass.size()) + " matrices",
                       "one added-mass matrix per frequency needed", "none, or one per frequency");
    }
    for (const auto& m : table.added_mass) same_shape(m, "added mass");
  }
  if (table.added_mass_infinite) same_shape(*table.added_mass_infinite, "added mass at infinite frequency");
  if (table.present.size() != 0 && (table.present.rows() != rows || table.present.cols() != cols)) {
    throw InputError(where, "present", dimensions(table.present.rows(), table.present.cols()),
                     "mask size differs from the damping", dimensions(rows, cols));
  }
  if (table.square_modes && rows != cols) {
    throw InputError(where, table.name, dimensions(rows, cols), "square_modes needs a square table",
                     "N x N, or square_modes = false");
  }
}

bool given(const DampingMatrixTable& table, std::size_t i, std::size_t j) {
  return table.present.size() == 0 || table.present(static_cast<Index>(i), static_cast<Index>(j));
}

}  // namespace

std::size_t DampingMatrixTable::outputs() const {
  return damping.empty() ? 0 : static_cast<std::size_t>(damping.front().rows());
}

std::size_t DampingMatrixTable::inputs() const {
  return damping.empty() ? 0 : static_cast<std::size_t>(damping.front().cols());
}

std::vector<double> DampingMatrixTable::damping_entry(std::size_t i, std::size_t j) const {
  std::vector<double> out;
  out.reserve(damping.size());
  for (const auto& m : damping) out.push_back(m(static_cast<Index>(i), static_cast<Index>(j)));
  return out;
}

std::vector<double> DampingMatrixTable::added_mass_entry(std::size_t i, std::size_t j) const {
  std::vector<double> out;
  out.reserve(added_mass.size());
  for (const auto& m : added_mass) out.push_back(m(static_cast<Index>(i), static_cast<Index>(j)));
  return out;
}

DampingMatrixTable damping_matrix_table(const HydroDatabase& db) {
  DampingMatrixTable table;
  table.source = db.source;
  table.omega = db.omega;
  table.damping = db.damping;
  table.added_mass = db.added_mass;
  table.added_mass_infinite = db.added_mass_infinite;
  table.present = db.present;
  table.square_modes = true;
  return table;
}

kernels::DampingTable damping_table(const DampingMatrixTable& table, std::size_t i, std::size_t j) {
  if (i >= table.outputs() || j >= table.inputs() || !given(table, i, j)) {
    throw InputError(InputLocation{table.source, 0, 0}, "entry", matrix_entry_name(table, i, j), "not in the table",
                     "an entry given in the N x M table (1-based)");
  }
  kernels::DampingTable out;
  out.name = matrix_entry_name(table, i, j);
  out.source = table.source;
  out.omega = table.omega;
  out.b = table.damping_entry(i, j);
  out.a = table.added_mass_entry(i, j);
  if (table.added_mass_infinite) {
    out.a_inf = (*table.added_mass_infinite)(static_cast<Index>(i), static_cast<Index>(j));
  }
  out.diagonal = table.square_modes && i == j;
  return out;
}

bool significant(const DampingMatrixTable& table, std::size_t i, std::size_t j) {
  if (!given(table, i, j)) return false;
  if (!table.square_modes) return max_abs(table.damping_entry(i, j)) > 0;
  if (i == j) return true;
  const double scale = std::sqrt(max_abs(table.damping_entry(i, i)) * max_abs(table.damping_entry(j, j)));
  return max_abs(table.damping_entry(i, j)) > kNegligibleCoupling * scale;
}

MatrixKernelSet compute_memory_kernels(const DampingMatrixTable& table, const kernels::RetardationOptions& options) {
  validate_matrix_table(table);
  MatrixKernelSet set;
  set.outputs = table.outputs();
  set.inputs = table.inputs();
  set.a_inf = Eigen::MatrixXd::Zero(static_cast<Index>(set.outputs), static_cast<Index>(set.inputs));
  set.entries.assign(set.outputs, std::vector<std::optional<kernels::RetardationKernel>>(set.inputs));
  for (std::size_t i = 0; i < set.outputs; ++i) {
    for (std::size_t j = 0; j < set.inputs; ++j) {
      if (!given(table, i, j)) continue;
      if (table.added_mass_infinite) {
        set.a_inf(static_cast<Index>(i), static_cast<Index>(j)) =
            (*table.added_mass_infinite)(static_cast<Index>(i), static_cast<Index>(j));
      }
      if (!significant(table, i, j)) continue;
      auto kernel = kernels::compute_retardation_kernel(damping_table(table, i, j), options);
      set.a_inf(static_cast<Index>(i), static_cast<Index>(j)) = kernel.a_inf;
      set.entries[i][j] = std::move(kernel);
    }
  }
  return set;
}

bool MatrixKernelSet::accepted() const {
  return all_accepted(entries);
}

void MatrixKernelSet::require_accepted() const {
  require_all_accepted(entries);
}

std::vector<kernels::ConvolutionKernel> MatrixKernelSet::convolution_kernels() const {
  return convolution_kernels_of(entries);
}

}  // namespace seaway::engine
