// Memory kernels of a general N×M damping table (issue 4: "a full N×N matrix of modes (6×6, or 6 × m modal
// amplitudes)"), against the existing 6×6 HydroDatabase path on the WAMIT sphere and against closed forms.
//
// Closed-form pair, per entry (i, j): K̇_ij(t) = c_ij e^{−α_j t} cos β_j t, so (standard Laplace-transform
// integrals, Gradshteyn & Ryzhik 3.893, as in test_retardation_kernel.cpp)
//   b_ij(ω) = (c_ij/2) [α/(α² + (ω−β)²) + α/(α² + (ω+β)²)],
//   a_ij(ω) − A∞_ij = −(c_ij/2ω) [(ω+β)/(α² + (ω+β)²) + (ω−β)/(α² + (ω−β)²)].

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "seaway/engine/database/memory_kernel_set.hpp"
#include "seaway/engine/database/wamit_reader.hpp"
#include "seaway/kernels/error.hpp"

namespace seaway::engine {
namespace {

HydroDatabase sphere() {
  WamitOptions options;
  options.prefix = std::string(SEAWAY_DATA_DIR) + "/reference/wamit_sphere/sphere";
  options.g = 9.81;
  return WamitReader(options).read();
}

void expect_same_kernel(const kernels::RetardationKernel& x, const kernels::RetardationKernel& y,
                        const std::string& what) {
  EXPECT_EQ(x.t, y.t) << what;
  EXPECT_EQ(x.kdot, y.kdot) << what;
  EXPECT_EQ(x.k, y.k) << what;
  EXPECT_EQ(x.a_inf, y.a_inf) << what;
  EXPECT_EQ(x.a_inf_source, y.a_inf_source) << what;
  EXPECT_EQ(x.tail.exponent, y.tail.exponent) << what;
  EXPECT_EQ(x.check.t_trunc, y.check.t_trunc) << what;
  EXPECT_EQ(x.check.rms_rel_error_b, y.check.rms_rel_error_b) << what;
  EXPECT_EQ(x.check.max_rel_error_a, y.check.max_rel_error_a) << what;
  EXPECT_EQ(x.check.omega_cut, y.check.omega_cut) << what;
  EXPECT_EQ(x.check.accepted, y.check.accepted) << what;
}

// The sphere as a square 6×6 table gives bit for bit the kernels, A∞ and convolution kernels of the
// HydroDatabase path (same quadrature, tail, A∞, check, cut-off of the negative B33 top, negligible pairs).
TEST(MemoryKernelMatrix, SphereSquareTableEqualsDatabasePath) {
  const auto db = sphere();
  const auto reference = compute_memory_kernels(db);
  const auto general = compute_memory_kernels(damping_matrix_table(db));
  ASSERT_EQ(general.outputs, 6u);
  ASSERT_EQ(general.inputs, 6u);
  EXPECT_EQ(general.a_inf, reference.a_inf);
  std::size_t kernels_computed = 0;
  for (std::size_t i = 0; i < 6; ++i) {
    for (std::size_t j = 0; j < 6; ++j) {
      const std::string what = "(" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ")";
      ASSERT_EQ(general.entries[i][j].has_value(), reference.entries[i][j].has_value()) << what;
      if (!reference.entries[i][j]) continue;
      ++kernels_computed;
      expect_same_kernel(*general.entries[i][j], *reference.entries[i][j], what);
    }
  }
  EXPECT_GE(kernels_computed, 10u);  // 6 diagonals + surge-pitch, sway-roll (both ways) at least
  EXPECT_EQ(general.accepted(), reference.accepted());
  const auto a = general.convolution_kernels(), b = reference.convolution_kernels();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].output, b[k].output);
    EXPECT_EQ(a[k].input, b[k].input);
    EXPECT_EQ(a[k].taps, b[k].taps);
  }
  EXPECT_EQ(general.entries[2][2]->name, "B(3,3)");
}

// A rectangular 6 × 2 block (the surge and pitch columns, as a 6 × m table of m "modal" inputs would be):
// every computed kernel equals the 6×6 path's kernel of the same entry; the entries the 6×6 path finds
// negligible are left out through `present`, and a convolution kernel reads input column 0 or 1.
TEST(MemoryKernelMatrix, SphereRectangularBlockEqualsDatabaseColumns) {
  const auto db = sphere();
  const auto reference = compute_memory_kernels(db);
  const std::array<std::size_t, 2> columns{0, 4};
  DampingMatrixTable table;
  table.source = db.source;
  table.omega = db.omega;
  for (std::size_t k = 0; k < db.omega.size(); ++k) {
    Eigen::MatrixXd b(6, 2), a(6, 2);
    for (std::size_t c = 0; c < columns.size(); ++c) {
      b.col(static_cast<Eigen::Index>(c)) = db.damping[k].col(static_cast<Eigen::Index>(columns[c]));
      a.col(static_cast<Eigen::Index>(c)) = db.added_mass[k].col(static_cast<Eigen::Index>(columns[c]));
    }
    table.damping.push_back(b);
    table.added_mass.push_back(a);
  }
  Eigen::MatrixXd a_inf(6, 2);
  table.present.resize(6, 2);
  for (std::size_t c = 0; c < columns.size(); ++c) {
    a_inf.col(static_cast<Eigen::Index>(c)) = db.added_mass_infinite->col(static_cast<Eigen::Index>(columns[c]));
    for (std::size_t i = 0; i < 6; ++i) {
      table.present(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c)) =
          reference.entries[i][columns[c]].has_value();
    }
  }
  table.added_mass_infinite = a_inf;
  const auto set = compute_memory_kernels(table);
  ASSERT_EQ(set.outputs, 6u);
  ASSERT_EQ(set.inputs, 2u);
  std::size_t computed = 0;
  for (std::size_t i = 0; i < 6; ++i) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const auto& ref = reference.entries[i][columns[c]];
      ASSERT_EQ(set.entries[i][c].has_value(), ref.has_value());
      if (!ref) continue;
      ++computed;
      // B11 and B55 have no negative damping, so the diagonal flag (square tables only) changes nothing.
      expect_same_kernel(*set.entries[i][c], *ref, "row " + std::to_string(i) + " column " + std::to_string(c));
    }
  }
  EXPECT_GE(computed, 4u);  // B11, B51, B15, B55
  EXPECT_TRUE(set.accepted());
  for (const auto& kernel : set.convolution_kernels()) EXPECT_LT(kernel.input, 2u);
}

struct Pole {
  double alpha, beta;
};
constexpr std::array<Pole, 3> kPoles{{{1.0, 2.0}, {0.8, 1.5}, {1.2, 1.0}}};                    // per input column j
constexpr std::array<std::array<double, 3>, 2> kScale{{{1.0, -0.5, 2.0}, {0.25, 3.0, -1.5}}};  // c_ij
// A∞_ij = 3 c_ij, the ratio of test_retardation_kernel.cpp, so that max |a| is not dominated by A∞ ≈ 0.
constexpr std::array<std::array<double, 3>, 2> kAInf{{{3.0, -1.5, 6.0}, {0.75, 9.0, -4.5}}};

double b_exact(const Pole& p, double c, double w) {
  return 0.5 * c *
         (p.alpha / (p.alpha * p.alpha + (w - p.beta) * (w - p.beta)) +
          p.alpha / (p.alpha * p.alpha + (w + p.beta) * (w + p.beta)));
}
double a_exact(const Pole& p, double c, double a_inf, double w) {
  return a_inf - 0.5 * c / w *
                     ((w + p.beta) / (p.alpha * p.alpha + (w + p.beta) * (w + p.beta)) +
                      (w - p.beta) / (p.alpha * p.alpha + (w - p.beta) * (w - p.beta)));
}
double kdot_exact(const Pole& p, double c, double t) {
  return c * std::exp(-p.alpha * t) * std::cos(p.beta * t);
}

// 2 outputs × 3 inputs, no A∞ given (Ogilvie fit), on the non-uniform grid of test_retardation_kernel.cpp,
// ω_k = top (k/N)²; with 40 000 nodes to 300 rad/s its error budget gives 1e-6 of max |K̇| = |c_ij|.
DampingMatrixTable analytic_table(std::size_t nodes, double top) {
  DampingMatrixTable table;
  table.source = "modal.tbl";
  for (std::size_t k = 1; k <= nodes; ++k) {
    const double w = top * std::pow(static_cast<double>(k) / static_cast<double>(nodes), 2.0);
    Eigen::MatrixXd b(2, 3), a(2, 3);
    for (std::size_t i = 0; i < 2; ++i) {
      for (std::size_t j = 0; j < 3; ++j) {
        const auto r = static_cast<Eigen::Index>(i), c = static_cast<Eigen::Index>(j);
        b(r, c) = b_exact(kPoles[j], kScale[i][j], w);
        a(r, c) = a_exact(kPoles[j], kScale[i][j], kAInf[i][j], w);
      }
    }
    table.omega.push_back(w);
    table.damping.push_back(b);
    table.added_mass.push_back(a);
  }
  return table;
}

TEST(MemoryKernelMatrix, RectangularAnalyticTableReproducesClosedForms) {
  kernels::RetardationOptions options;
  options.dt = 0.05;
  options.tmax = 10.0;
  const auto table = analytic_table(40000, 300.0);
  const auto set = compute_memory_kernels(table, options);
  ASSERT_EQ(set.outputs, 2u);
  ASSERT_EQ(set.inputs, 3u);
  EXPECT_TRUE(set.accepted());
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      ASSERT_TRUE(set.entries[i][j]) << i << j;
      const auto& kernel = *set.entries[i][j];
      const double c = kScale[i][j];
      double worst = 0;
      for (std::size_t m = 0; m < kernel.t.size(); ++m) {
        worst = std::max(worst, std::abs(kernel.kdot[m] - kdot_exact(kPoles[j], c, kernel.t[m])));
      }
      EXPECT_LE(worst, 1e-6 * std::abs(c)) << i << j;
      EXPECT_EQ(kernel.a_inf_source, kernels::AddedMassSource::ogilvie_fit);
      EXPECT_NEAR(kernel.a_inf, kAInf[i][j], 1e-3 * std::abs(c)) << i << j;  // as the scalar check test
      EXPECT_NEAR(set.a_inf(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)), kernel.a_inf, 0.0);
      // The check rebuilds a from K̇ truncated at t_trunc (|K̇| < 1e-3 |c| after it): at ω → 0 the dropped
      // (1/ω)∫_T^∞ K̇ sin ωt dt ≈ ∫_T^∞ t K̇ dt ~ T e^{−αT}/α ≈ 5e-3 |c| (α = 1.2, T ≈ 5.8 s), against
      // max |a| ≈ 3 |c|: 2e-3, hence 3e-3.
      EXPECT_LT(kernel.check.max_rel_error_a, 3e-3) << i << j;
    }
  }
  // An entry through the scalar path is the same kernel.
  expect_same_kernel(*set.entries[1][2], kernels::compute_retardation_kernel(damping_table(table, 1, 2), options),
                     "B(2,3)");
  EXPECT_EQ(set.entries[1][2]->name, "B(2,3)");
  // Output i reads input j; the lag-0 tap is halved (trapezoidal rule), taps stop at t_trunc.
  const auto kernels = set.convolution_kernels();
  ASSERT_EQ(kernels.size(), 6u);
  for (const auto& kernel : kernels) {
    const auto& entry = *set.entries[kernel.output][kernel.input];
    EXPECT_DOUBLE_EQ(kernel.taps.front(), 0.5 * entry.kdot.front());
    EXPECT_DOUBLE_EQ(kernel.taps[1], entry.kdot[1]);
    EXPECT_NEAR(static_cast<double>(kernel.taps.size() - 1) * options.dt, entry.check.t_trunc, 1e-9);
  }
}

// The quality gate names the rectangular entry that failed, and bad tables are refused with the entry.
TEST(MemoryKernelMatrix, GateAndInputErrorsNameTheEntry) {
  auto table = analytic_table(4000, 100.0);
  kernels::RetardationOptions coarse;
  coarse.dt = 1.0;  // far too coarse for damping up to 100 rad/s: every entry misses its b(ω)
  coarse.tmax = 20.0;
  const auto set = compute_memory_kernels(table, coarse);
  EXPECT_FALSE(set.accepted());
  try {
    set.require_accepted();
    ADD_FAILURE() << "the gate let a coarse kernel through";
  } catch (const NumericalError& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind("memory kernel B(1,1) refused by the quality gate: rebuilt damping misses", 0), 0u)
        << e.what();
  }
  table.damping[7](1, 2) = std::nan("");
  try {
    (void)compute_memory_kernels(table);
    ADD_FAILURE() << "NaN accepted";
  } catch (const InputError& e) {
    const std::string expected = "modal.tbl: B(2,3) at omega = " + format_value(table.omega[7]) +
                                 " rad/s = nan: not a finite number; allowed: finite values";
    EXPECT_EQ(std::string(e.what()), expected);
  }
  table.damping[7](1, 2) = 0.0;
  table.added_mass[3] = Eigen::MatrixXd::Zero(3, 2);
  try {
    (void)compute_memory_kernels(table);
    ADD_FAILURE() << "wrong added-mass size accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "modal.tbl: added mass = 3x2: matrix size differs from the damping; allowed: 2x3");
  }
  table.added_mass[3] = Eigen::MatrixXd::Zero(2, 3);
  table.square_modes = true;
  EXPECT_THROW((void)compute_memory_kernels(table), InputError);  // square_modes on a 2×3 table
  table.square_modes = false;
  EXPECT_THROW((void)damping_table(table, 2, 0), InputError);  // no output 3
  table.present = Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(2, 3, true);
  table.present(0, 1) = false;
  EXPECT_THROW((void)damping_table(table, 0, 1), InputError);
  EXPECT_FALSE(significant(table, 0, 1));
}

}  // namespace
}  // namespace seaway::engine
