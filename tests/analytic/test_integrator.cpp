// Convergence order of the fixed-step stepper (DESIGN §8 "Rigid-body dynamics": order shown by a
// convergence test), against closed forms:
//  - the damped oscillator ẍ + 2ζω0 ẋ + ω0² x = 0, x(0) = 1, ẋ(0) = 0, whose solution is
//    x = e^{−ζω0 t}(cos ωd t + ζω0/ωd sin ωd t), ωd = ω0√(1 − ζ²) (any vibration text, e.g. Meirovitch 1986 §2.6);
//  - an oscillator with an exponential memory, ẍ + ω0² x + ∫₀^t c e^{−a(t−τ)} ẋ(τ) dτ = 0, which with
//    z = ∫ c e^{−a(t−τ)} ẋ dτ (ż = −a z + c ẋ) is the linear system y' = A y, y = e^{At} y0 (eigen-decomposition).
// The memory runs through the partitioned convolution engine, so the second test checks the stage handling.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <complex>
#include <iostream>

#include "seaway/engine/timedomain/integrator.hpp"

namespace seaway::engine {
namespace {

constexpr double omega0 = 1.3, zeta = 0.1;

class DampedOscillator final : public DynamicModel {
 public:
  [[nodiscard]] std::size_t state_size() const override { return 2; }
  void derivative(double, std::span<const double> s, std::span<const double>, std::span<double> r) const override {
    r[0] = s[1];
    r[1] = -2.0 * zeta * omega0 * s[1] - omega0 * omega0 * s[0];
  }
};

double damped_exact(double t) {
  const double wd = omega0 * std::sqrt(1.0 - zeta * zeta);
  return std::exp(-zeta * omega0 * t) * (std::cos(wd * t) + zeta * omega0 / wd * std::sin(wd * t));
}

constexpr double memory_c = 0.8, memory_a = 0.6;

class MemoryOscillator final : public DynamicModel {
 public:
  [[nodiscard]] std::size_t state_size() const override { return 2; }
  [[nodiscard]] std::size_t memory_inputs() const override { return 1; }
  [[nodiscard]] std::size_t memory_outputs() const override { return 1; }
  void memory_input(std::span<const double> s, std::span<double> u) const override { u[0] = s[1]; }
  void derivative(double, std::span<const double> s, std::span<const double> y, std::span<double> r) const override {
    r[0] = s[1];
    r[1] = -omega0 * omega0 * s[0] - y[0];
  }
};

double memory_exact(double t) {
  Eigen::Matrix3d a;
  a << 0, 1, 0, -omega0 * omega0, 0, -1, 0, memory_c, -memory_a;
  Eigen::EigenSolver<Eigen::Matrix3d> solver(a);
  const Eigen::Matrix3cd v = solver.eigenvectors();
  const Eigen::Vector3cd coeff = v.lu().solve(Eigen::Vector3cd(1, 0, 0));
  Eigen::Vector3cd y = Eigen::Vector3cd::Zero();
  for (int k = 0; k < 3; ++k) y += coeff[k] * std::exp(solver.eigenvalues()[k] * t) * v.col(k);
  return y[0].real();
}

MemoryConvolution exponential_memory(double h, std::size_t taps) {
  kernels::ConvolutionKernel kernel;
  for (std::size_t m = 0; m < taps; ++m) kernel.taps.push_back(memory_c * std::exp(-memory_a * h * double(m)));
  kernel.taps[0] *= 0.5;  // trapezoidal rule, as MemoryKernelSet::convolution_kernels
  return MemoryConvolution(kernels::PartitionedConvolution(1, 1, {kernel}, h));
}

double error_at_end(const DynamicModel& model, double h, double t_end, bool memory, double (*exact)(double),
                    StepperKind kind = StepperKind::runge_kutta4) {
  const auto stepper_ptr = make_stepper(kind, model, h);
  Stepper& stepper = *stepper_ptr;
  const auto steps = static_cast<std::size_t>(std::llround(t_end / h));
  MemoryConvolution conv = memory ? exponential_memory(h, steps + 1) : MemoryConvolution();
  std::vector<double> state{1.0, 0.0};
  for (std::size_t n = 0; n < steps; ++n) stepper.step(model, double(n) * h, state, conv);
  return std::abs(state[0] - exact(t_end));
}

double measured_order(const DynamicModel& model, bool memory, double (*exact)(double),
                      StepperKind kind = StepperKind::runge_kutta4) {
  const double e1 = error_at_end(model, 0.1, 20.0, memory, exact, kind);
  const double e2 = error_at_end(model, 0.05, 20.0, memory, exact, kind);
  const double e3 = error_at_end(model, 0.025, 20.0, memory, exact, kind);
  EXPECT_GT(e1, e2);
  return 0.5 * (std::log2(e1 / e2) + std::log2(e2 / e3));
}

TEST(Integrator, RungeKutta4IsFourthOrderOnDampedOscillator) {
  const double order = measured_order(DampedOscillator(), false, damped_exact);
  EXPECT_NEAR(order, 4.0, 0.3);
}

TEST(Integrator, MemoryThroughConvolutionEngineIsSecondOrder) {
  // Nominal order 2: the trapezoidal memory quadrature and the half-stage interpolation are O(h²).
  const double order = measured_order(MemoryOscillator(), true, memory_exact);
  EXPECT_NEAR(order, 2.0, 0.3);
  EXPECT_LT(error_at_end(MemoryOscillator(), 0.025, 20.0, true, memory_exact), 1e-4);
}

// Heun's method (the modal simulator's default stepper) is 2nd order with and without memory.
TEST(Integrator, HeunIsSecondOrderWithAndWithoutMemory) {
  const double plain = measured_order(DampedOscillator(), false, damped_exact, StepperKind::heun);
  const double with_memory = measured_order(MemoryOscillator(), true, memory_exact, StepperKind::heun);
  std::cout << "Heun: order " << plain << " (damped oscillator), " << with_memory << " (memory oscillator)\n";
  EXPECT_NEAR(plain, 2.0, 0.3);
  EXPECT_NEAR(with_memory, 2.0, 0.3);
  // The memory oscillator's error at h = 0.025 against RK4's (the memory quadrature's part is common to both).
  const double heun = error_at_end(MemoryOscillator(), 0.025, 20.0, true, memory_exact, StepperKind::heun);
  const double rk4 = error_at_end(MemoryOscillator(), 0.025, 20.0, true, memory_exact);
  std::cout << "memory oscillator error at h = 0.025: Heun " << heun << ", RK4 " << rk4 << "\n";
  EXPECT_LT(heun, 1e-3);
}

TEST(Integrator, RejectsNonPositiveStep) {
  EXPECT_THROW(RungeKutta4(DampedOscillator(), 0.0), std::invalid_argument);
  EXPECT_THROW(Heun(DampedOscillator(), -0.1), std::invalid_argument);
}

}  // namespace
}  // namespace seaway::engine
