// Benchmark of the global Cummins model (docs/time_domain.md "Benchmark"): a 3-hour surge/heave/pitch
// simulation of the WAMIT sphere in a JONSWAP sea (Hs 2 m, Tp 7 s, dt 0.05 s), with the memory
// convolution by the partitioned FFT engine and by the direct sum; prints steps per second and the ratio.
//
//   build/tests/bench/bench_time_domain [--duration S]

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>

#include "seaway/engine/cummins/cummins_model.hpp"
#include "seaway/engine/database/wamit_reader.hpp"
#include "seaway/spectra/parametric_spectra.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The sphere of the README (radius 5 m, centre on the waterline, body origin 2 m below it): m = ρ·261.364 m³,
// C33 = ρg·78.48768 m², C55 = ρg·522.9197 m⁴; Iyy of a uniform solid hemisphere about the origin (order of
// magnitude only); a soft surge spring with a 100 s period.
seaway::engine::CumminsBody sphere_body(const seaway::engine::HydroDatabase& db) {
  seaway::engine::CumminsBody body;
  const double m = db.rho * 261.364;
  for (Eigen::Index i = 0; i < 3; ++i) body.mass(i, i) = m;
  body.mass(4, 4) = 0.4 * m * 25.0;
  body.stiffness(2, 2) = db.rho * db.g * 78.48768;
  body.stiffness(4, 4) = db.rho * db.g * 522.9197;
  const double a11 = (*db.added_mass_infinite)(0, 0);
  body.stiffness(0, 0) = (m + a11) * std::pow(2.0 * std::numbers::pi / 100.0, 2);
  body.modes = {0, 2, 4};
  return body;
}

}  // namespace

int main(int argc, char** argv) {
  double duration = 10800.0;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--duration") == 0) duration = std::stod(argv[i + 1]);
  }
  seaway::engine::WamitOptions options;
  options.prefix = std::string(SEAWAY_DATA_DIR) + "/reference/wamit_sphere/sphere";
  const auto db = seaway::engine::WamitReader(options).read();
  const auto body = sphere_body(db);
  seaway::engine::CumminsSettings settings;
  settings.duration = duration;
  settings.ramp = 30.0;
  auto start = Clock::now();
  const auto set = seaway::engine::compute_memory_kernels(db, {});
  set.require_accepted();
  const double kernel_time = seconds_since(start);

  const seaway::spectra::Jonswap spectrum(2.0, 7.0, 3.3, seaway::spectra::JonswapNormalisation::exact);
  seaway::spectra::DiscretisationSettings discretisation;
  discretisation.repeat_period = std::max(10800.0, duration);
  const auto sea = seaway::spectra::draw_realization(spectrum, seaway::spectra::LongCrested(), discretisation,
                                                     seaway::kernels::RealizationRng(1, 0, 0));
  start = Clock::now();
  auto excitation =
      seaway::engine::synthesize_excitation(db, body, sea, 0.0, {}, discretisation.repeat_period, settings);
  const double synthesis_time = seconds_since(start);

  const seaway::engine::CumminsModel model(db, set, body, std::move(excitation), settings.ramp);
  std::size_t taps = 0;
  for (const auto& k : model.convolution_kernels()) taps = std::max(taps, k.taps.size());
  const double steps = duration / settings.dt;
  double rate[2] = {0, 0};
  double heave_std[2] = {0, 0};
  for (int direct = 0; direct < 2; ++direct) {
    settings.direct_sum = direct == 1;
    start = Clock::now();
    const auto run = seaway::engine::run_cummins(model, settings, std::vector<double>(6, 0.0));
    rate[direct] = steps / seconds_since(start);
    double s2 = 0;
    for (const double x : run.position[1]) s2 += x * x;
    heave_std[direct] = std::sqrt(s2 / double(run.position[1].size()));
  }
  std::printf("global Cummins model, WAMIT sphere, surge/heave/pitch, %zu kernels up to %zu taps, dt %.3g s, %.0f s\n",
              model.convolution_kernels().size(), taps, settings.dt, duration);
  std::printf("kernels: %.3f s; excitation synthesis (3 modes, %zu components): %.3f s\n", kernel_time,
              sea.components.size(), synthesis_time);
  std::printf("partitioned FFT convolution: %.0f steps/s (%.3f s per %.0f s)\n", rate[0], steps / rate[0], duration);
  std::printf("direct-sum convolution:      %.0f steps/s (%.3f s per %.0f s)\n", rate[1], steps / rate[1], duration);
  std::printf("ratio partitioned/direct: %.2f; heave rms %.6g m vs %.6g m\n", rate[0] / rate[1], heave_std[0],
              heave_std[1]);
  return 0;
}
