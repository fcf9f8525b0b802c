// Large-angle rigid-body dynamics in the modal time-domain model (ModalSimulatorOptions::large_angle_dynamics,
// engine/rigid_body.hpp): the energy balance of a free decay from 30° of roll with pitch and yaw in motion
// (so that the Euler-angle map W = R T and the gyroscopic terms matter), calm water, U = 0:
//   E(t) − E(0) = W_nc(t),   E = ½ q̇ᵀ (M_rb(q) + M_added) q̇ + V(q),
// the work W_nc of the non-conservative forces (viscous roll damping, radiation memory, restraint dampers)
// reported by the engine (`nonconservative_work`, integrated with the state), the kinetic energy
// (`kinetic_energy`), and the potential V written here from its definition, independent of the engine's force
// routine: V = Σ_k w_k (m_k g z_G,k − ρ g A_k z_B,k) + ½ ηᵀ K_r η, the station sections clipped at the calm
// surface by clip_section (station_hydrostatics.hpp), z_B,k the earth height of the clipped centroid, z_G,k of
// the station's weight at (x_k, 0, z_G), plus the restraint springs. A Lagrangian system conserves E − W_nc
// (Goldstein §1.5), so the balance checks M_rb(q), c(q, q̇), the moment map and the hydrostatic force = −∇V
// together; the small-angle constant mass matrix (large_angle_dynamics = false) does not balance.

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <iostream>
#include <numbers>

#include "seaway/engine/vessel/hydrostatics.hpp"
#include "seaway/engine/modal/modal_model.hpp"
#include "seaway/engine/vessel/station_hydrostatics.hpp"
#include "seaway/engine/vessel/vessel_file.hpp"

namespace seaway::engine {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

double potential(const ModalSimulator& sim, const std::vector<std::vector<Eigen::Vector2d>>& polygons,
                 const Eigen::Matrix<double, 6, 1>& eta) {
  const auto& s = sim.sections();
  const double rho = s.strip().rho(), g = s.strip().g(), zg = s.vessel().mass.zg;
  const Eigen::Matrix3d r = rotation_matrix({eta(3), eta(4), eta(5)});
  double v = 0;
  for (std::size_t k = 0; k < s.stations().size(); ++k) {
    const auto& st = s.stations()[k];
    const auto cut = clip_section(polygons[k], Eigen::Vector2d(r(2, 1), r(2, 2)), -eta(2) - r(2, 0) * st.x);
    const double z_b = eta(2) + (r * Eigen::Vector3d(st.x, cut.centroid.x(), cut.centroid.y())).z();
    const double z_g = eta(2) + (r * Eigen::Vector3d(st.x, 0.0, zg)).z();
    v += st.weight * (st.mass * g * z_g - rho * g * cut.area * z_b);
  }
  return v + 0.5 * eta.dot(s.restraint_stiffness(0.0) * eta);
}

struct Balance {
  double worst = 0, loss = 0, work = 0;  // max |ΔE − W_nc| [J], E(0) − E(end), −W_nc(end)
};

Balance energy_balance(const Vessel& vessel, bool large_angle, double dt,
                       StepperKind stepper = StepperKind::runge_kutta4) {
  ModalSimulatorOptions options;
  options.large_angle_dynamics = large_angle;
  options.integrator = stepper;
  options.initial.assign(12, 0.0);
  options.initial[3] = 30 * deg, options.initial[4] = 1 * deg;                        // heel 30°, trim 1°
  options.initial[9] = 0.05, options.initial[10] = 0.01, options.initial[11] = 0.02;  // roll, pitch, yaw rates
  const ModalSimulator sim(vessel, 0.0, options);
  std::vector<std::vector<Eigen::Vector2d>> polygons;
  for (const auto& st : vessel.hull.stations) polygons.push_back(section_polygon(st.contour));
  RunSettings settings;
  settings.dt = dt, settings.duration = 60.0, settings.ramp = 1.0;
  auto ws = sim.make_workspace();
  const auto res = sim.run_regular(
      0.0, 0.5, std::numbers::pi, settings,
      {{"surge", "sway", "heave", "roll", "pitch", "yaw", "kinetic_energy", "nonconservative_work"}}, *ws);
  EXPECT_EQ(res.status, RunStatus::completed) << res.reason;
  Balance b;
  double e0 = 0;
  for (std::size_t n = 0; n < res.series[0].size(); ++n) {
    Eigen::Matrix<double, 6, 1> eta;
    for (int i = 0; i < 6; ++i) eta(i) = res.series[std::size_t(i)][n];
    const double e = res.series[6][n] + potential(sim, polygons, eta), w = res.series[7][n];
    if (n == 0) e0 = e;
    b.worst = std::max(b.worst, std::abs(e - e0 - w));
    b.loss = e0 - e, b.work = -w;
  }
  return b;
}

TEST(ModalLargeAngle, ThirtyDegreeRollDecayKeepsItsEnergyBalance) {
  auto spec = read_vessel_file(std::string(SEAWAY_SOURCE_DIR) + "/examples/parametric_roll.toml");
  spec.roll_linear = 0.05;  // a decay that loses a good part of its energy in 60 s
  const Vessel vessel = build_vessel(spec);
  // With RK4 the stepper's share of the balance error is far below the dynamics' (the bound 1e-5 of the loss);
  // the default Heun stepper is checked at its own (2nd) order.
  const Balance coarse = energy_balance(vessel, true, 0.1), fine = energy_balance(vessel, true, 0.05);
  const Balance small = energy_balance(vessel, false, 0.05);
  const Balance heun_coarse = energy_balance(vessel, true, 0.1, StepperKind::heun);
  const Balance heun_fine = energy_balance(vessel, true, 0.05, StepperKind::heun);
  std::cout << "30 deg roll decay, 60 s: loss of mechanical energy " << fine.loss << " J, W_nc " << -fine.work
            << " J; balance error, RK4: " << coarse.worst << " (dt 0.1) -> " << fine.worst
            << " J (dt 0.05); Heun: " << heun_coarse.worst << " -> " << heun_fine.worst
            << " J; small-angle mass matrix (RK4): " << small.worst << " J\n";
  EXPECT_GT(fine.loss, 0.0);
  EXPECT_LT(fine.worst, 1e-5 * fine.loss);    // measured 1.1 J of 1.05e7 J
  EXPECT_GT(coarse.worst, 2.0 * fine.worst);  // the balance error converges with dt
  // Heun's method, 2nd order: measured 10492 -> 1953 J (ratio 5.4; 2nd order gives 4).
  EXPECT_LT(heun_fine.worst, 1e-3 * fine.loss);
  EXPECT_GT(heun_coarse.worst, 3.0 * heun_fine.worst);
  EXPECT_GT(small.worst, 1e-2 * fine.loss);  // the constant mass matrix does not balance at 30° (17 %)
}

}  // namespace
}  // namespace seaway::engine
