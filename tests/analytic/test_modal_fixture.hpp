#pragma once
// The example merchant hull of examples/merchant_lewis.toml (a parametric Lewis hull, L = 120 m), with fewer
// stations for test speed, used by the modal-model tests.

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "seaway/engine/timedomain/simulator.hpp"
#include "seaway/engine/vessel/vessel_file.hpp"
#include "seaway/spectra/parametric_spectra.hpp"

namespace seaway::test {

inline engine::Vessel merchant_vessel(int stations = 21, double roll_linear = 0.05, double roll_quadratic = 0.0) {
  auto spec = engine::read_vessel_file(std::string(SEAWAY_SOURCE_DIR) + "/examples/merchant_lewis.toml");
  spec.stations = stations;
  spec.roll_linear = roll_linear;
  spec.roll_quadratic = roll_quadratic;
  return engine::build_vessel(spec);
}

// The complex amplitude X of the steady harmonic in a sampled series: least squares of
// x(t) = c0 + c1 t + Re{X e^{iωt}} over t0 ≤ t ≤ t1 (samples j·dt); the offset and drift absorb the mean and a
// slow transient.
inline std::complex<double> harmonic_fit(const std::vector<double>& x, double dt, double omega, double t0,
                                         double t1 = 1e300) {
  std::vector<std::array<double, 4>> rows;
  std::vector<double> rhs;
  for (std::size_t j = 0; j < x.size(); ++j) {
    const double t = double(j) * dt;
    if (t < t0 || t > t1) continue;
    rows.push_back({1.0, t, std::cos(omega * t), -std::sin(omega * t)});
    rhs.push_back(x[j]);
  }
  Eigen::MatrixXd a(Eigen::Index(rows.size()), 4);
  Eigen::VectorXd b(Eigen::Index(rows.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (int c = 0; c < 4; ++c) a(Eigen::Index(r), c) = rows[r][std::size_t(c)];
    b(Eigen::Index(r)) = rhs[r];
  }
  const Eigen::Vector4d c = a.colPivHouseholderQr().solve(b);
  return {c(2), c(3)};
}

// The same run on two threads at once, each with its own workspace (the bitwise-reproducibility tests).
inline std::pair<engine::SimulationResult, engine::SimulationResult> run_on_two_threads(
    const engine::Simulator& sim, const engine::SeaCase& sea, const engine::RunSettings& settings) {
  engine::SimulationResult a, b;
  std::thread ta([&] {
    auto ws = sim.make_workspace();
    a = sim.run(sea, settings, {}, *ws);
  });
  std::thread tb([&] {
    auto ws = sim.make_workspace();
    b = sim.run(sea, settings, {}, *ws);
  });
  ta.join(), tb.join();
  return {std::move(a), std::move(b)};
}

// A long-crested JONSWAP sea (γ 3.3, exact normalisation) drawn with `rng`, heading [deg], repeat period [s].
inline engine::SeaCase jonswap_sea(double hs, double tp, double heading_deg, double repeat_period,
                                   const kernels::RealizationRng& rng) {
  const spectra::Jonswap spectrum(hs, tp, 3.3, spectra::JonswapNormalisation::exact);
  spectra::DiscretisationSettings discretisation;
  discretisation.repeat_period = repeat_period;
  engine::SeaCase sea;
  sea.realization = spectra::draw_realization(spectrum, spectra::LongCrested(), discretisation, rng);
  sea.heading = heading_deg * std::numbers::pi / 180.0;
  sea.repeat_period = repeat_period;
  return sea;
}

}  // namespace seaway::test
