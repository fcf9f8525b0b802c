// Benchmark of the modal-potential time-domain model (issue 5 "Benchmark", docs/time_domain.md "Benchmark"):
// the 20-station parametric Lewis merchant hull of examples/merchant_lewis.toml (L = 120 m) in a JONSWAP sea
// (Hs 5 m, Tp 11 s, γ 3.3), head seas, Fn 0.15, one hour at dt = 0.05 s on one core, all outputs (six
// motions and five loads at each of the three cuts). Prints the wall time per realization split into
// synthesis, memory convolution, FK/hydrostatics and the rest: for the weakly nonlinear model, with
// --linear, and with the convolution as a direct sum (and the ratio to the partitioned FFT engine).
//
//   build/tests/bench/bench_modal [--duration S] [--realizations N] [--no-direct] [--no-linear] [--rk4]
//                                 [--submergence] [--fk-instantaneous]
// The default stepper is Heun's method; --rk4 adds the row of the classical RK4 stepper and the ratio.

#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <numbers>
#include <string>

#include "seaway/engine/vessel/vessel_file.hpp"
#include "seaway/engine/modal/modal_model.hpp"
#include "seaway/spectra/parametric_spectra.hpp"

namespace {

using namespace seaway;

struct Figures {
  engine::ModalTimings t;
  double cpu = 0;      // process CPU time per realization [s] (independent of the machine's load)
  double cpu_min = 0;  // the smallest of the realizations' CPU times [s] (the least disturbed one)
  double rest() const { return t.total - t.synthesis - t.convolution - t.hydrostatics; }
};

Figures measure(const engine::ModalSimulator& sim, const engine::SeaCase& sea, engine::RunSettings settings,
                int realizations) {
  auto workspace = sim.make_workspace();
  const std::vector<std::string> outputs = sim.default_outputs();
  sim.check(settings, outputs);  // kernels for this dt, outside the timing (built once per campaign)
  // One realization outside the timing: it builds the per-condition transfer-function table (shared by
  // every realization of a condition) and the workspace's buffers, as the first realization of a campaign.
  const auto first = std::chrono::steady_clock::now();
  workspace->recycle(sim.run(sea, settings, outputs, *workspace));  // as a campaign worker does
  std::printf("  first realization (builds the per-condition table and buffers): wall %.3f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - first).count());
  Figures sum;
  for (int r = 0; r < realizations; ++r) {
    const std::clock_t c0 = std::clock();
    auto result = sim.run(sea, settings, outputs, *workspace);
    const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
    sum.cpu += cpu / realizations;
    sum.cpu_min = r == 0 ? cpu : std::min(sum.cpu_min, cpu);
    if (result.status != engine::RunStatus::completed) std::printf("  run failed: %s\n", result.reason.c_str());
    workspace->recycle(std::move(result));
    const auto t = engine::ModalSimulator::timings(*workspace);
    sum.t.synthesis += t.synthesis / realizations, sum.t.convolution += t.convolution / realizations;
    sum.t.hydrostatics += t.hydrostatics / realizations, sum.t.total += t.total / realizations;
  }
  return sum;
}

void print(const char* label, const Figures& f) {
  std::printf(
      "%-34s wall %7.3f s (cpu %7.3f s, min %7.3f s)  synthesis %7.3f  convolution %7.3f  FK/hydrostatics %7.3f  "
      "rest %7.3f\n",
      label, f.t.total, f.cpu, f.cpu_min, f.t.synthesis, f.t.convolution, f.t.hydrostatics, f.rest());
}

}  // namespace

int main(int argc, char** argv) {
  double duration = 3600.0;
  int realizations = 1;
  bool with_direct = true;  // --no-direct: skip the direct-sum row (for profiling the other two)
  bool with_linear = true;  // --no-linear: skip the --linear row
  bool with_fk = false;     // --fk-instantaneous: add the rows of the FK option on the instantaneous contour
  // --submergence: add the row of the submergence-corrected model.
  bool with_submergence = false;
  bool with_rk4 = false;  // --rk4: add the row of the classical RK4 stepper (4 evaluations per step)
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--no-direct") == 0) with_direct = false;
    if (std::strcmp(argv[i], "--no-linear") == 0) with_linear = false;
    if (std::strcmp(argv[i], "--fk-instantaneous") == 0) with_fk = true;
    if (std::strcmp(argv[i], "--submergence") == 0) with_submergence = true;
    if (std::strcmp(argv[i], "--rk4") == 0) with_rk4 = true;
    if (i + 1 == argc) break;
    if (std::strcmp(argv[i], "--duration") == 0) duration = std::stod(argv[i + 1]);
    if (std::strcmp(argv[i], "--realizations") == 0) realizations = std::stoi(argv[i + 1]);
  }
  const tbb::global_control one_core(tbb::global_control::max_allowed_parallelism, 1);
  auto spec = engine::read_vessel_file(std::string(SEAWAY_SOURCE_DIR) + "/examples/merchant_lewis.toml");
  spec.stations = 20;
  const auto vessel = engine::build_vessel(spec);
  const double speed = 0.15 * std::sqrt(vessel.g * vessel.hull.length);
  const auto built = std::chrono::steady_clock::now();
  engine::ModalSimulatorOptions options;
  const engine::ModalSimulator sim(vessel, speed, options);
  options.direct_sum = true;
  const engine::ModalSimulator direct(vessel, speed, options);
  const double construction = std::chrono::duration<double>(std::chrono::steady_clock::now() - built).count() / 2;
  const spectra::Jonswap spectrum(5.0, 11.0, 3.3, spectra::JonswapNormalisation::exact);
  spectra::DiscretisationSettings discretisation;
  discretisation.repeat_period = 10800.0;
  engine::SeaCase sea;
  sea.realization =
      spectra::draw_realization(spectrum, spectra::LongCrested(), discretisation, kernels::RealizationRng(1, 0, 0));
  sea.heading = std::numbers::pi;
  sea.repeat_period = discretisation.repeat_period;
  engine::RunSettings settings;
  settings.dt = 0.05;
  settings.duration = duration;
  std::printf(
      "modal model: %zu stations, U = %.3f m/s (Fn 0.15), %zu wave components, %.0f s at dt = %.2f s, "
      "%zu outputs, one core\n",
      sim.sections().stations().size(), speed, sea.realization.components.size(), duration, settings.dt,
      sim.default_outputs().size());
  std::printf("construction (once per vessel and speed): %.3f s\n", construction);
  const auto nonlinear = measure(sim, sea, settings, realizations);
  print("weakly nonlinear, partitioned FFT", nonlinear);
  if (with_submergence) {  // the submergence correction β′ (docs/time_domain.md), same sea and settings
    engine::ModalSimulatorOptions corrected_options;
    corrected_options.submergence_correction = true;
    const engine::ModalSimulator corrected(vessel, speed, corrected_options);
    const auto with_beta = measure(corrected, sea, settings, realizations);
    print("weakly nonlinear + submergence correction", with_beta);
    std::printf("submergence correction / weakly nonlinear: total %.2f, cpu %.2f\n",
                with_beta.t.total / nonlinear.t.total, with_beta.cpu / nonlinear.cpu);
  }
  if (with_rk4) {  // the default stepper is Heun's method (docs/time_domain.md "Model and stepper")
    engine::ModalSimulatorOptions rk4_options;
    rk4_options.integrator = engine::StepperKind::runge_kutta4;
    const engine::ModalSimulator rk4(vessel, speed, rk4_options);
    const auto classical = measure(rk4, sea, settings, realizations);
    print("weakly nonlinear, RK4 stepper", classical);
    std::printf("RK4 / Heun: total %.2f, cpu %.2f\n", classical.t.total / nonlinear.t.total,
                classical.cpu / nonlinear.cpu);
  }
  if (with_linear) {
    settings.linear = true;
    const auto linear = measure(sim, sea, settings, realizations);
    print("linear, partitioned FFT", linear);
    settings.linear = false;
  }
  if (with_fk) {  // the FK option on the instantaneous contour (docs/time_domain.md), head seas and 150°
    engine::ModalSimulatorOptions fk_options;
    fk_options.fk_instantaneous = true;
    const engine::ModalSimulator fk(vessel, speed, fk_options);
    print("weakly nonlinear, FK on the instantaneous contour", measure(fk, sea, settings, realizations));
    engine::SeaCase oblique = sea;
    oblique.heading = 150.0 * std::numbers::pi / 180.0;
    print("weakly nonlinear, 150 deg", measure(sim, oblique, settings, realizations));
    print("weakly nonlinear, 150 deg, FK on the instantaneous contour", measure(fk, oblique, settings, realizations));
  }
  if (!with_direct) return 0;
  const auto summed = measure(direct, sea, settings, realizations);
  print("weakly nonlinear, direct sum", summed);
  std::printf("convolution time direct / partitioned: %.2f; total: %.2f\n",
              summed.t.convolution / nonlinear.t.convolution, summed.t.total / nonlinear.t.total);
  return 0;
}
