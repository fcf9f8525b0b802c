#pragma once
/// \file
/// The model/stepper separation of the time-domain engine (DESIGN §8, STYLE habit 7, docs/time_domain.md):
/// a model states its derivative `derivative(t, state, memory, rates)`; a fixed-step classical Runge–Kutta
/// stepper advances it and drives the model's convolution memory through the engine's stage interface
/// (evaluate at every stage with the stage value, commit once per step).
///
/// Memory at stages. The convolution engine samples its input on the step grid t_n = n h. At the start of
/// step n its history holds u_0 … u_{n−1}; stage 1 (t_n) evaluates with the step's initial u_n, which is
/// then final and committed. Stage 4 (t_{n+1}) evaluates step n + 1 with its stage value. The half-step
/// stages (t_n + h/2) use the mean of y(t_n) and y(t_{n+1}) with u_{n+1} extrapolated linearly from the
/// stage value, 2 u_s − u_n: an O(h²) interpolation, the order of the engine's trapezoidal quadrature.
/// So a model without memory is integrated to 4th order, a model with memory to 2nd order.

#include <cmath>
#include <cstddef>
#include <memory>
#include <numbers>
#include <span>
#include <variant>
#include <vector>

#include "seaway/kernels/partitioned_convolution.hpp"

namespace seaway::engine {

/// The smooth ramp-in of the sea (DESIGN §8) shared by the time-domain models: r(t) = ½ (1 − cos(π t/T)) for
/// t < T, 1 after (and for T ≤ 0); `ramp` = T [s].
[[nodiscard]] inline double ramp_factor(double t, double ramp) {
  if (t >= ramp || ramp <= 0.0) return 1.0;
  return 0.5 * (1.0 - std::cos(std::numbers::pi * t / ramp));
}
/// dr/dt [1/s] of ramp_factor (0 outside 0 < t < T).
[[nodiscard]] inline double ramp_rate(double t, double ramp) {
  if (t >= ramp || ramp <= 0.0 || t <= 0.0) return 0.0;
  return 0.5 * std::numbers::pi / ramp * std::sin(std::numbers::pi * t / ramp);
}

/// A system of first-order ODEs, possibly with a causal convolution memory y = Δt Σ K u (DESIGN §7).
class DynamicModel {
 public:
  virtual ~DynamicModel() = default;
  /// Length of the state vector.
  [[nodiscard]] virtual std::size_t state_size() const = 0;
  /// Number of convolution inputs u the model feeds (0: no memory).
  [[nodiscard]] virtual std::size_t memory_inputs() const { return 0; }
  /// Number of convolution outputs y the model reads.
  [[nodiscard]] virtual std::size_t memory_outputs() const { return 0; }
  /// The convolution input u(state), e.g. the body velocities; `input` holds memory_inputs() values.
  virtual void memory_input(std::span<const double> state, std::span<double> input) const;
  /// d(state)/dt at time t [s] given the memory outputs y(t) (empty without memory).
  virtual void derivative(double t, std::span<const double> state, std::span<const double> memory,
                          std::span<double> rates) const = 0;
};

/// The causal convolution used by a model's memory: the partitioned FFT engine or the direct sum.
class MemoryConvolution {
 public:
  /// No memory.
  MemoryConvolution() = default;
  explicit MemoryConvolution(kernels::PartitionedConvolution engine);
  explicit MemoryConvolution(kernels::DirectConvolution engine);
  /// y at the current step with the newest input sample equal to `stage`.
  void evaluate(std::span<const double> stage, std::span<double> out) const;
  /// Fixes the newest sample and advances one step.
  void commit(std::span<const double> value);
  /// True when there is a convolution.
  [[nodiscard]] bool active() const { return !std::holds_alternative<std::monostate>(engine_); }

 private:
  std::variant<std::monostate, kernels::PartitionedConvolution, kernels::DirectConvolution> engine_;
};

/// The explicit fixed-step schemes of the engine (docs/time_domain.md "Model and stepper").
enum class StepperKind {
  runge_kutta4,  ///< classical 4-stage Runge–Kutta: 4th order without memory, 2nd with (4 evaluations per step)
  heun,          ///< Heun's method (explicit trapezoidal rule): 2nd order with or without memory (2 per step)
};

/// A fixed-step explicit Runge–Kutta stepper driving the model's convolution memory through the engine's
/// stage interface: the step's initial input u_n is committed once, at stage 1.
class Stepper {
 public:
  virtual ~Stepper() = default;
  /// Advances `state` from t to t + h; `memory` must have been built with the same h and be at the step
  /// index t/h (it is committed once here). Returns the memory outputs y(t) of stage 1 in `memory_at_t`
  /// when it is non-empty (for reporting forces at t).
  virtual void step(const DynamicModel& model, double t, std::span<double> state, MemoryConvolution& memory,
                    std::span<double> memory_at_t = {}) = 0;
  /// The step [s].
  [[nodiscard]] double h() const { return h_; }

 protected:
  Stepper(const DynamicModel& model, double h);
  /// Stage 1: y_n = evaluate(u_n), then commit(u_n); y_n left in y_now_ and copied to `memory_at_t`.
  void begin_step(const DynamicModel& model, std::span<const double> state, MemoryConvolution& memory,
                  std::span<double> memory_at_t);
  /// y at a later stage, in y_stage_: weight_next = 1 is t_{n+1} with u_{n+1} = u(stage); 1/2 is the half
  /// step, the mean of y_n and y_{n+1} with u_{n+1} = 2 u(stage) − u_n.
  void stage_memory(const DynamicModel& model, std::span<const double> stage, double weight_next,
                    MemoryConvolution& memory);
  double h_;
  std::vector<double> u_now_, u_stage_, y_now_, y_next_, y_stage_;
};

/// Classical 4-stage Runge–Kutta (Kutta 1901) with a fixed step and preallocated stage buffers.
class RungeKutta4 final : public Stepper {
 public:
  /// A stepper for `model` with step h [s]; throws std::invalid_argument for h ≤ 0.
  RungeKutta4(const DynamicModel& model, double h);
  void step(const DynamicModel& model, double t, std::span<double> state, MemoryConvolution& memory,
            std::span<double> memory_at_t = {}) override;

 private:
  std::vector<double> k1_, k2_, k3_, k4_, stage_;
};

/// Heun's method, the explicit trapezoidal rule (Heun 1900; Hairer, Nørsett & Wanner, Solving ODEs I, §II.1):
/// k1 = f(t_n, x_n), k2 = f(t_n + h, x_n + h k1), x_{n+1} = x_n + h (k1 + k2)/2. Both stages sit on the
/// step grid, so the memory is read exactly where the engine samples it (stage 2 evaluates step n + 1 with its
/// predicted input) and no half-step wave samples are needed. Second order with or without memory.
class Heun final : public Stepper {
 public:
  /// A stepper for `model` with step h [s]; throws std::invalid_argument for h ≤ 0.
  Heun(const DynamicModel& model, double h);
  void step(const DynamicModel& model, double t, std::span<double> state, MemoryConvolution& memory,
            std::span<double> memory_at_t = {}) override;

 private:
  std::vector<double> k1_, k2_, stage_;
};

/// The stepper of `kind` for `model` with step h [s].
std::unique_ptr<Stepper> make_stepper(StepperKind kind, const DynamicModel& model, double h);

}  // namespace seaway::engine
