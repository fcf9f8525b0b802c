// The sphere's heave memory kernel through the convolution engine reproduces the frequency-domain
// radiation force (DESIGN §8 "Global Cummins model"): for a heave velocity u(t) = cos ωt, in steady state
//   ∫₀^∞ K̇(τ) u(t − τ) dτ = b(ω) cos ωt + ω (A∞ − a(ω)) sin ωt
// (insert u and expand cos ω(t − τ); b and a from the Ogilvie relations), with b, a, A∞ from sphere.1.

#include <gtest/gtest.h>

#include <cmath>

#include "seaway/engine/database/memory_kernel_set.hpp"
#include "seaway/engine/database/wamit_reader.hpp"

namespace seaway::engine {
namespace {

TEST(CumminsConvolution, SteadyHarmonicHeaveForceMatchesDatabase) {
  WamitOptions options;
  options.prefix = std::string(SEAWAY_DATA_DIR) + "/reference/wamit_sphere/sphere";
  const auto db = WamitReader(options).read();
  const auto set = compute_memory_kernels(db);
  set.require_accepted();
  const double dt = 0.05;  // the kernels' default step
  kernels::PartitionedConvolution engine(6, 6, set.convolution_kernels(), dt);
  for (std::size_t k : {24u, 49u, 99u}) {  // ω = 0.5, 1.0, 2.0 rad/s (file blocks 25, 50, 100)
    const double w = db.omega[k];
    const double b = db.damping[k](2, 2), a = db.added_mass[k](2, 2), a_inf = (*db.added_mass_infinite)(2, 2);
    const double amplitude = std::hypot(b, w * (a_inf - a));
    engine.reset();
    std::vector<double> u(6, 0.0), y(6);
    double worst = 0, worst_cross = 0;
    const std::size_t steps = 2000, settle = 800;  // settle: 40 s > t_trunc of every kernel
    for (std::size_t n = 0; n < steps; ++n) {
      const double t = static_cast<double>(n) * dt;
      u[2] = std::cos(w * t);
      engine.evaluate(u, y);
      if (n >= settle) {
        worst = std::max(worst, std::abs(y[2] - (b * std::cos(w * t) + w * (a_inf - a) * std::sin(w * t))));
        worst_cross = std::max(worst_cross, std::abs(y[0]));
      }
      engine.commit(u);
    }
    // 1 %: trapezoid-in-time error (ω dt)²/12 ≈ 8e-4 at 2 rad/s, truncation at t_trunc (|K̇| < 1e-3 max),
    // and the kernels' own rebuild error (check: 0.1 % RMS for b, 0.6 % max for a over the band).
    EXPECT_LE(worst, 0.01 * amplitude) << "omega " << w;
    EXPECT_LE(worst_cross, 1e-3 * amplitude) << "surge force from heave motion, omega " << w;
  }
}

}  // namespace
}  // namespace seaway::engine
