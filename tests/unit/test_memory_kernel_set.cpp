// The N×N kernel set: negligible couplings skipped, the gate names the refused entry, and the
// convolution kernels carry trapezoidal weights. Damping: the closed-form pair of
// test_retardation_kernel.cpp, b(ω) = ½[α/(α² + (ω−β)²) + α/(α² + (ω+β)²)] (α = 1, β = 2).

#include <gtest/gtest.h>

#include <cmath>

#include "seaway/engine/database/memory_kernel_set.hpp"
#include "seaway/kernels/error.hpp"

namespace seaway::engine {
namespace {

double b_pair(double w) {
  return 0.5 * (1.0 / (1.0 + (w - 2) * (w - 2)) + 1.0 / (1.0 + (w + 2) * (w + 2)));
}

HydroDatabase two_mode_database() {
  HydroDatabase db;
  db.source = "two_modes";
  db.modes = 2;
  db.present = Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(2, 2, true);
  for (std::size_t k = 1; k <= 2000; ++k) {
    const double w = 0.01 * static_cast<double>(k);
    db.omega.push_back(w);
    Eigen::MatrixXd b(2, 2), a = Eigen::MatrixXd::Zero(2, 2);
    b << b_pair(w), 1e-9, 1e-9, 2.0 * b_pair(w);  // the coupling is 5e-9 of the diagonal scale
    db.damping.push_back(b);
    db.added_mass.push_back(a);
  }
  db.added_mass_infinite = Eigen::MatrixXd::Zero(2, 2);
  return db;
}

TEST(MemoryKernelSet, SkipsNegligibleCouplings) {
  const auto db = two_mode_database();
  EXPECT_FALSE(significant(db, 0, 1));
  EXPECT_TRUE(significant(db, 1, 1));
  kernels::RetardationOptions options;
  options.tmax = 15.0;
  const auto set = compute_memory_kernels(db, options);
  EXPECT_TRUE(set.entries[0][0] && set.entries[1][1]);
  EXPECT_FALSE(set.entries[0][1] || set.entries[1][0]);
  EXPECT_TRUE(set.accepted());
  // K̇(0) = (2/π)∫b dω = 1 for the pair (truncated at 20 rad/s: the tail carries the rest), doubled for B22
  EXPECT_NEAR(set.entries[1][1]->kdot[0], 2.0 * set.entries[0][0]->kdot[0], 1e-12);
  EXPECT_NEAR(set.entries[0][0]->kdot[0], 1.0, 1e-3);
  const auto kernels = set.convolution_kernels();
  ASSERT_EQ(kernels.size(), 2u);
  EXPECT_EQ(kernels[0].taps[0], 0.5 * set.entries[0][0]->kdot[0]);  // trapezoidal lag-0 weight
  EXPECT_EQ(kernels[0].taps[1], set.entries[0][0]->kdot[1]);
  const double t_trunc = set.entries[0][0]->check.t_trunc;
  EXPECT_EQ(kernels[0].taps.size(), static_cast<std::size_t>(std::llround(t_trunc / options.dt)) + 1);
}

TEST(MemoryKernelSet, GateNamesTheRefusedEntry) {
  kernels::RetardationOptions options;
  options.dt = 0.5;  // far too coarse for damping up to 20 rad/s
  options.tmax = 2.0;
  const auto set = compute_memory_kernels(two_mode_database(), options);
  EXPECT_FALSE(set.accepted());
  try {
    set.require_accepted();
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind("memory kernel B11 refused by the quality gate: rebuilt damping misses the input by ", 0),
              0u)
        << message;
  }
}

TEST(MemoryKernelSet, AbsentPairIsAnInputError) {
  auto db = two_mode_database();
  db.present(0, 1) = false;
  try {
    (void)damping_table(db, 0, 1);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              "command line: --mode = 1,2: mode pair not in two_modes; allowed: a pair listed in the database");
  }
}

}  // namespace
}  // namespace seaway::engine
