// The text of a run status (simulator.hpp).
#include "seaway/engine/timedomain/simulator.hpp"

namespace seaway::engine {

const char* to_string(RunStatus status) {
  switch (status) {
    case RunStatus::completed:
      return "completed";
    case RunStatus::non_finite:
      return "numerical divergence";
    case RunStatus::diverged:
      return "numerical divergence";
    case RunStatus::capsized:
      return "capsize";
  }
  return "unknown";
}

void SimulatorWorkspace::recycle(SimulationResult&& result) {
  for (auto& series : result.series) {
    if (series.capacity() != 0) recycled_.push_back(std::move(series));
  }
  result.series.clear();
}

std::vector<std::vector<double>> SimulatorWorkspace::take_series(std::size_t count, std::size_t capacity) {
  std::vector<std::vector<double>> out(count);
  for (auto& series : out) {
    if (!recycled_.empty()) series = std::move(recycled_.back()), recycled_.pop_back();
    series.clear();
    series.reserve(capacity);
  }
  recycled_.clear();  // more than this run needs: released
  return out;
}

std::vector<std::complex<double>> Simulator::transfer_functions(std::span<const std::string> outputs, double omega,
                                                                double heading) const {
  std::vector<std::complex<double>> out;
  out.reserve(outputs.size());
  for (const auto& name : outputs) out.push_back(transfer_function(name, omega, heading));
  return out;
}

}  // namespace seaway::engine
