// Fixed-step Runge–Kutta stepper driving the convolution stage interface (docs/time_domain.md "Integrator").

#include "seaway/engine/timedomain/integrator.hpp"

#include <stdexcept>

namespace seaway::engine {

void DynamicModel::memory_input(std::span<const double> /*state*/, std::span<double> input) const {
  for (auto& value : input) value = 0.0;
}

MemoryConvolution::MemoryConvolution(kernels::PartitionedConvolution engine) : engine_(std::move(engine)) {}
MemoryConvolution::MemoryConvolution(kernels::DirectConvolution engine) : engine_(std::move(engine)) {}

void MemoryConvolution::evaluate(std::span<const double> stage, std::span<double> out) const {
  std::visit(
      [&](const auto& engine) {
        if constexpr (!std::is_same_v<std::decay_t<decltype(engine)>, std::monostate>) engine.evaluate(stage, out);
      },
      engine_);
}

void MemoryConvolution::commit(std::span<const double> value) {
  std::visit(
      [&](auto& engine) {
        if constexpr (!std::is_same_v<std::decay_t<decltype(engine)>, std::monostate>) engine.commit(value);
      },
      engine_);
}

Stepper::Stepper(const DynamicModel& model, double h)
    : h_(h),
      u_now_(model.memory_inputs()),
      u_stage_(model.memory_inputs()),
      y_now_(model.memory_outputs()),
      y_next_(model.memory_outputs()),
      y_stage_(model.memory_outputs()) {
  if (!(h > 0.0)) throw std::invalid_argument("stepper: step must be positive");
}

void Stepper::begin_step(const DynamicModel& model, std::span<const double> state, MemoryConvolution& memory,
                         std::span<double> memory_at_t) {
  if (memory.active()) {
    model.memory_input(state, u_now_);
    memory.evaluate(u_now_, y_now_);
    memory.commit(u_now_);
  }
  for (std::size_t i = 0; i < memory_at_t.size() && i < y_now_.size(); ++i) memory_at_t[i] = y_now_[i];
}

void Stepper::stage_memory(const DynamicModel& model, std::span<const double> stage, double weight_next,
                           MemoryConvolution& memory) {
  if (!memory.active()) return;
  model.memory_input(stage, u_stage_);
  const double extrapolation = 1.0 / weight_next;
  for (std::size_t i = 0; i < u_stage_.size(); ++i) {
    u_stage_[i] = extrapolation * u_stage_[i] + (1.0 - extrapolation) * u_now_[i];
  }
  memory.evaluate(u_stage_, y_next_);
  for (std::size_t i = 0; i < y_stage_.size(); ++i) {
    y_stage_[i] = weight_next * y_next_[i] + (1.0 - weight_next) * y_now_[i];
  }
}

RungeKutta4::RungeKutta4(const DynamicModel& model, double h)
    : Stepper(model, h),
      k1_(model.state_size()),
      k2_(model.state_size()),
      k3_(model.state_size()),
      k4_(model.state_size()),
      stage_(model.state_size()) {}

void RungeKutta4::step(const DynamicModel& model, double t, std::span<double> state, MemoryConvolution& memory,
                       std::span<double> memory_at_t) {
  const std::size_t n = state.size();
  const double h = h_;
  begin_step(model, state, memory, memory_at_t);
  model.derivative(t, state, y_now_, k1_);
  for (std::size_t i = 0; i < n; ++i) stage_[i] = state[i] + 0.5 * h * k1_[i];
  stage_memory(model, stage_, 0.5, memory);
  model.derivative(t + 0.5 * h, stage_, y_stage_, k2_);
  for (std::size_t i = 0; i < n; ++i) stage_[i] = state[i] + 0.5 * h * k2_[i];
  stage_memory(model, stage_, 0.5, memory);
  model.derivative(t + 0.5 * h, stage_, y_stage_, k3_);
  for (std::size_t i = 0; i < n; ++i) stage_[i] = state[i] + h * k3_[i];
  stage_memory(model, stage_, 1.0, memory);
  model.derivative(t + h, stage_, y_stage_, k4_);
  for (std::size_t i = 0; i < n; ++i) state[i] += h / 6.0 * (k1_[i] + 2.0 * k2_[i] + 2.0 * k3_[i] + k4_[i]);
}

Heun::Heun(const DynamicModel& model, double h)
    : Stepper(model, h), k1_(model.state_size()), k2_(model.state_size()), stage_(model.state_size()) {}

void Heun::step(const DynamicModel& model, double t, std::span<double> state, MemoryConvolution& memory,
                std::span<double> memory_at_t) {
  const std::size_t n = state.size();
  const double h = h_;
  begin_step(model, state, memory, memory_at_t);
  model.derivative(t, state, y_now_, k1_);
  for (std::size_t i = 0; i < n; ++i) stage_[i] = state[i] + h * k1_[i];
  stage_memory(model, stage_, 1.0, memory);
  model.derivative(t + h, stage_, y_stage_, k2_);
  for (std::size_t i = 0; i < n; ++i) state[i] += 0.5 * h * (k1_[i] + k2_[i]);
}

std::unique_ptr<Stepper> make_stepper(StepperKind kind, const DynamicModel& model, double h) {
  if (kind == StepperKind::heun) return std::make_unique<Heun>(model, h);
  return std::make_unique<RungeKutta4>(model, h);
}

}  // namespace seaway::engine
