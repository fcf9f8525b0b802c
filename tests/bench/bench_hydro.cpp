// Benchmark: build the full strip-theory hydrodynamic database of a 20-station hull (Wigley I, 100 m)
// over 200 frequencies — 2D radiation and diffraction of every station, all modes — then the exciting
// forces at 12 headings and 3 speeds from those sections, on one core. Prints the figures.
//
//   build/tests/bench/bench_hydro [panels_per_side]

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <numbers>

#include "seaway/engine/vessel/vessel_file.hpp"
#include "seaway/engine/strip/strip_theory.hpp"

int main(int argc, char** argv) {
  using namespace seaway::engine;
  using Clock = std::chrono::steady_clock;
  VesselSpec spec;
  spec.wigley = {100.0, 10.0, 6.25, 10.0, 0.2, 0.0, 1.0};
  spec.stations = 22;  // 20 immersed stations between the two dry stems
  spec.points = 31;
  spec.kg = 4.0;
  const Vessel vessel = build_vessel(spec);
  StripOptions options;
  if (argc > 1) options.panels_per_side = std::atoi(argv[1]);
  const StripModel model(vessel, options);

  const int frequencies = 200, headings = 12;
  const double speeds[3] = {0.0, 5.0, 10.0};
  const std::clock_t cpu_start = std::clock();
  const auto start = Clock::now();
  double checksum = 0.0;
  std::vector<std::vector<SectionSolution>> database;
  database.reserve(frequencies);
  for (int f = 0; f < frequencies; ++f) {
    const double omega_e = 0.1 + 2.4 * f / (frequencies - 1);
    database.push_back(model.sections(omega_e));
  }
  const auto sections_done = Clock::now();
  for (int f = 0; f < frequencies; ++f) {
    const double omega = 0.1 + 2.4 * f / (frequencies - 1);
    for (int h = 0; h < headings; ++h) {
      const double beta = 2.0 * std::numbers::pi * h / headings;
      for (double speed : speeds) {
        const auto force = model.excitation(database[static_cast<std::size_t>(f)], omega, beta, speed);
        checksum += std::abs(force(2));
      }
    }
  }
  const auto end = Clock::now();
  const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  const double t_sections = std::chrono::duration<double>(sections_done - start).count();
  const double t_excitation = std::chrono::duration<double>(end - sections_done).count();
  std::printf("bench_hydro: %zu immersed stations, %d panels per half section, %d frequencies\n",
              model.solvers().size(), options.panels_per_side, frequencies);
  std::printf("  2D radiation + diffraction, all stations and modes: %.3f s (%.2f ms per section solve)\n", t_sections,
              1e3 * t_sections / (frequencies * static_cast<double>(model.solvers().size())));
  std::printf("  excitation at %d headings x 3 speeds:               %.3f s\n", headings, t_excitation);
  std::printf("  total wall time:                                    %.3f s (checksum %.6g)\n",
              t_sections + t_excitation, checksum);
  std::printf("  total CPU time (one thread):                        %.3f s\n", cpu);
  return 0;
}
