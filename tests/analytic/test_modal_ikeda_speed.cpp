// Ikeda's roll damping in the modal model at the simulation's speed (issue 5 "Other forces: the Ikeda components";
// docs/time_domain.md "Ikeda roll damping at the run's speed"). The vessel file's operation.speed (15 kn) is
// neither of the speeds simulated: ModalSections::roll_damping(U) and the simulator at U must use Ikeda's
// components at U (ikeda_roll_damping.hpp, the reference implementation here), not at the file speed.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "seaway/engine/vessel/vessel_file.hpp"
#include "seaway/engine/strip/ikeda_roll_damping.hpp"
#include "seaway/engine/modal/modal_model.hpp"
#include "seaway/engine/modal/modal_sections_cache.hpp"
#include "test_modal_fixture.hpp"

namespace {

using namespace seaway;
constexpr double pi = std::numbers::pi;

// The merchant hull with Ikeda's damping (bilge keels as tests/analytic/test_ikeda_roll_damping.cpp), no
// fractions; operation.speed = `file_speed`.
engine::Vessel ikeda_vessel(double file_speed) {
  auto spec = engine::read_vessel_file(std::string(SEAWAY_SOURCE_DIR) + "/examples/merchant_lewis.toml");
  spec.stations = 21;
  spec.roll_linear = 0.0;
  spec.roll_quadratic = 0.0;
  spec.roll_model = engine::RollDampingModel::ikeda;
  spec.ikeda.bilge_keel_breadth = 0.4;
  spec.ikeda.bilge_keel_length = 36.0;
  spec.speed = file_speed;
  return engine::build_vessel(spec);
}

// Decay rate σ of the positive peaks of x (least squares of ln peak against time) and the mean period.
struct Decay {
  double sigma = 0, period = 0;
};
Decay decay_of(const std::vector<double>& x, double dt) {
  std::vector<double> t, lp;
  for (std::size_t j = 1; j + 1 < x.size(); ++j) {
    if (x[j] > x[j - 1] && x[j] >= x[j + 1] && x[j] > 0.0) {
      const double a = 0.5 * (x[j + 1] + x[j - 1]) - x[j], b = 0.5 * (x[j + 1] - x[j - 1]);
      t.push_back((double(j) - b / (2.0 * a)) * dt);
      lp.push_back(std::log(x[j] - b * b / (4.0 * a)));
    }
  }
  Decay d;
  if (t.size() < 3) return d;
  double st = 0, sl = 0, stt = 0, stl = 0;
  const double n = double(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) st += t[i], sl += lp[i], stt += t[i] * t[i], stl += t[i] * lp[i];
  d.sigma = -(n * stl - st * sl) / (n * stt - st * st);
  d.period = (t.back() - t.front()) / (n - 1.0);
  return d;
}

TEST(ModalIkedaSpeed, SectionsAndSimulatorUseIkedaAtTheirSpeed) {
  const auto vessel = ikeda_vessel(15.0 * 1852.0 / 3600.0);
  const engine::IkedaRollDamping ikeda(vessel);  // the reference: the Ikeda module itself
  const engine::ModalSections sections(vessel, {});
  const double wn = sections.roll_frequency(), phi = ikeda.parameters().reference_amplitude;
  ASSERT_GT(wn, 0.0);
  const auto at0 = ikeda.components(wn, phi, 0.0), at5 = ikeda.components(wn, phi, 5.0);
  std::printf("omega_n %.4f rad/s; lift B_L %.4g (U = 0), %.4g (U = 5); B1 %.4g, %.4g; B2 %.4g, %.4g\n", wn,
              at0.lift.linear, at5.lift.linear, at0.total().linear, at5.total().linear, at0.total().quadratic,
              at5.total().quadratic);
  // Ikeda's lift component is zero at rest and grows linearly with U ([IHT78]; ikeda_roll_damping.hpp).
  EXPECT_EQ(at0.lift.linear, 0.0);
  EXPECT_GT(at5.lift.linear, 0.05 * at5.total().linear);
  for (double u : {0.0, 5.0}) {
    const auto reference = ikeda.components(wn, phi, u).total();
    const auto part = sections.roll_damping(u);
    EXPECT_NEAR(part.linear / reference.linear, 1.0, 1e-12) << u;
    EXPECT_NEAR(part.quadratic / reference.quadratic, 1.0, 1e-12) << u;
    // The simulator at U: its coefficients are those at U, whatever the file's speed.
    const engine::ModalSimulator sim(vessel, u, {});
    EXPECT_NEAR(sim.sections().roll_damping_linear() / reference.linear, 1.0, 1e-12) << u;
    EXPECT_NEAR(sim.sections().roll_damping_quadratic() / reference.quadratic, 1.0, 1e-12) << u;
  }
}

TEST(ModalIkedaSpeed, CacheBlobKeepsTheSpeedDependence) {
  // A blob built from a vessel file at 15 kn restores sections whose roll damping at U is Ikeda's at U.
  const auto vessel = ikeda_vessel(15.0 * 1852.0 / 3600.0);
  const engine::ModalSimulator built(vessel, 0.0, {});
  engine::RunSettings settings;
  settings.dt = 0.1;
  settings.duration = 30.0;
  settings.ramp = 5.0;
  built.check(settings, {});
  const auto blob = engine::ModalSectionsCodec::encode(built.sections(), settings.dt, *built.station_kernels(0.1));
  auto restored = engine::ModalSectionsCodec::decode(blob, vessel, {});
  for (double u : {0.0, 5.0}) {
    const auto a = built.sections().roll_damping(u), b = restored.sections.roll_damping(u);
    EXPECT_EQ(a.linear, b.linear) << u;
    EXPECT_EQ(a.quadratic, b.quadratic) << u;
  }
  const engine::ModalSimulator from_cache(std::move(restored.sections), 5.0, {});
  EXPECT_EQ(from_cache.sections().roll_damping_linear(), built.sections().roll_damping(5.0).linear);
}

TEST(ModalIkedaSpeed, LinearRollDecayRateFollowsTheSpeedOfIkedasB1) {
  // Free roll decays of the linear model (10°, calm water) at U = 0 and U = 5 m/s. For a lightly damped roll
  // mode the decay rate is σ = (B_w + B1)/(2 (I44 + A44)), with I44 + A44 = C44/ω_d² (ω_d the measured
  // frequency): the change of σ between the speeds must be ΔB1/(2 (I44 + A44)) with B1 Ikeda's at each speed
  // (the wave damping B_w of roll does not depend on U in the modal model: its forward-speed terms act on
  // pitch and yaw only).
  const auto vessel = ikeda_vessel(15.0 * 1852.0 / 3600.0);
  const engine::IkedaRollDamping ikeda(vessel);
  std::array<Decay, 2> d;
  std::array<double, 2> b1{};
  const std::array<double, 2> speeds{0.0, 5.0};
  for (std::size_t i = 0; i < 2; ++i) {
    engine::ModalSimulatorOptions options;
    options.initial.assign(12, 0.0);
    options.initial[3] = 10.0 * pi / 180.0;
    const engine::ModalSimulator sim(vessel, speeds[i], options);
    engine::RunSettings settings;
    settings.dt = 0.05;
    settings.duration = 150.0;
    settings.ramp = 1.0;
    settings.linear = true;
    auto ws = sim.make_workspace();
    const auto r = sim.run_regular(1e-12, 0.5, 0.5 * pi, settings, {{"roll"}}, *ws);
    ASSERT_EQ(r.status, engine::RunStatus::completed);
    d[i] = decay_of(r.series[0], settings.dt);
    b1[i] = ikeda.components(sim.sections().roll_frequency(), ikeda.parameters().reference_amplitude, speeds[i])
                .total()
                .linear;
  }
  const auto sections = engine::ModalSections(vessel, {});
  const double w = 2.0 * pi / d[0].period, inertia = sections.restoring()(3, 3) / (w * w);
  const double predicted = (b1[1] - b1[0]) / (2.0 * inertia), measured = d[1].sigma - d[0].sigma;
  std::printf(
      "roll decay: sigma %.5f (U 0), %.5f (U 5) 1/s, periods %.3f %.3f s; B1 %.4g -> %.4g; "
      "delta sigma %.5f, predicted %.5f\n",
      d[0].sigma, d[1].sigma, d[0].period, d[1].period, b1[0], b1[1], measured, predicted);
  ASSERT_GT(predicted, 0.0);
  EXPECT_NEAR(measured / predicted, 1.0, 0.05);
}

TEST(ModalIkedaSpeed, LinearLimitMatchesTheTwinAtFroude02) {
  // Small regular waves, --linear, Fn 0.2, beam and bow-quartering seas around the roll resonance: the time-domain
  // steady state matches the twin's RAO at that speed within 2 % and 3° (as test_modal_linear.cpp), with
  // Ikeda's B1 at Fn 0.2 in both (the file speed 15 kn differs).
  const auto vessel = ikeda_vessel(15.0 * 1852.0 / 3600.0);
  const double speed = 0.2 * std::sqrt(9.80665 * vessel.hull.length);
  const engine::ModalSimulator sim(vessel, speed, {});
  // The twin at U is independent of the file's speed (the same answer from a vessel file at rest).
  const engine::ModalSections at_rest(ikeda_vessel(0.0), {});
  const double wn = sim.sections().roll_frequency();
  EXPECT_EQ(std::abs(at_rest.response(wn, 0.5 * pi, speed).rao(3)),
            std::abs(sim.sections().response(wn, 0.5 * pi, speed).rao(3)));
  engine::RunSettings settings;
  settings.dt = 0.05;
  settings.duration = 700.0;
  settings.ramp = 40.0;
  settings.linear = true;
  const std::vector<std::string> outputs{"heave", "roll"};
  auto workspace = sim.make_workspace();
  const double amplitude = 0.05;
  for (double heading_deg : {90.0, 120.0}) {
    const double beta = heading_deg * pi / 180.0;
    for (double omega : {wn, 0.45}) {
      const double we = omega - omega * omega / 9.80665 * speed * std::cos(beta);
      const auto result = sim.run_regular(amplitude, omega, beta, settings, outputs, *workspace);
      ASSERT_EQ(result.status, engine::RunStatus::completed) << result.reason;
      for (std::size_t o = 0; o < outputs.size(); ++o) {
        const auto reference = sim.transfer_function(outputs[o], omega, beta) * amplitude;
        const auto measured = test::harmonic_fit(result.series[o], settings.dt, we, 400.0);
        std::printf("%s beta %.0f omega %.4f: |td| %.6g |twin| %.6g, phase %.2f deg\n", outputs[o].c_str(), heading_deg,
                    omega, std::abs(measured), std::abs(reference), std::arg(measured / reference) * 180 / pi);
        EXPECT_NEAR(std::abs(measured) / std::abs(reference), 1.0, 0.02) << outputs[o] << heading_deg << omega;
        EXPECT_NEAR(std::arg(measured / reference) * 180 / pi, 0.0, 3.0) << outputs[o] << heading_deg << omega;
      }
    }
  }
}

}  // namespace
