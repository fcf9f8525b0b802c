// The static roll moment of the modal engine itself (ModalSimulator::restoring_load, which runs the force
// routine of run(): the station buoyancy on the instantaneous clipped sections minus the weight distribution),
// issue 5 "Nonlinear hydrostatics":
//  - calm water, heel 5…40°, heave and trim free: GZ = −M_x/(m g) at the engine's equilibrium against the GZ
//    curve of the hydrostatics module with free trim (gz_curve_free_trim, its own clipping and nested root
//    searches), within 1 %;
//  - a stationary regular head wave λ = L, H = L/20 frozen with the crest and with the trough amidships: GZ
//    against StationHydrostatics::static_equilibrium in the same profile and against a direct integration
//    written here (own half-plane clip and polygon moments of the rotated sections, the wave level taken at
//    each station's earth x), within 1 %; crest < calm < trough (pure loss of stability on the crest, e.g.
//    Grim 1961, IMO second-generation intact stability criteria);
//  - the optional dynamic Froude–Krylov part is linear in the wave amplitude.

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <functional>
#include <iomanip>
#include <iostream>
#include <numbers>

#include "seaway/engine/vessel/hydrostatics.hpp"
#include "seaway/engine/modal/modal_model.hpp"
#include "seaway/engine/vessel/station_hydrostatics.hpp"
#include "seaway/engine/vessel/vessel_file.hpp"

namespace seaway::engine {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

Vessel parametric_roll_vessel() {
  return build_vessel(read_vessel_file(std::string(SEAWAY_SOURCE_DIR) + "/examples/parametric_roll.toml"));
}

// Earth-axes force and moment about the body origin at (heave, heel, trim).
using LoadAt = std::function<std::array<double, 6>(double heave, double heel, double trim)>;

struct Equilibrium {
  double heave = 0, trim = 0, gz = 0;
};

// Heave and trim with no vertical force and no pitch moment about G (G at `g_body`, body axes), Newton with a
// finite-difference Jacobian; GZ = −M_x/(m g) there (positive restoring at positive heel).
Equilibrium equilibrium(const LoadAt& load, double heel, double weight, const Eigen::Vector3d& g_body) {
  const auto residual = [&](double z, double trim) {
    const auto f = load(z, heel, trim);
    const Eigen::Vector3d rg = Eigen::Vector3d(0, 0, z) + rotation_matrix({heel, trim, 0.0}) * g_body;
    return Eigen::Vector2d(f[2] / weight, (f[4] + rg.x() * f[2]) / weight);  // M_G,y = M_O,y + x_G F_z
  };
  Eigen::Vector2d x(0.0, 0.0);
  for (int it = 0; it < 50; ++it) {
    const Eigen::Vector2d r = residual(x[0], x[1]);
    if (r.norm() < 1e-11) break;
    Eigen::Matrix2d jac;
    const double h = 1e-6;
    jac.col(0) = (residual(x[0] + h, x[1]) - residual(x[0] - h, x[1])) / (2 * h);
    jac.col(1) = (residual(x[0], x[1] + h) - residual(x[0], x[1] - h)) / (2 * h);
    x -= jac.lu().solve(r);
  }
  EXPECT_LT(residual(x[0], x[1]).norm(), 1e-9) << heel;
  return {x[0], x[1], -load(x[0], heel, x[1])[3] / weight};
}

// The direct integration of the test: each full section rotated by (heel, trim) and moved by heave, clipped
// by hand at the wave level ζ(X) at the station's earth X, buoyancy ρ g A at the clipped centroid, trapezoidal
// strips; the weight m g at G.
std::array<double, 6> direct_load(const Vessel& v, double rho, double g, const std::function<double(double)>& zeta,
                                  double heave, double heel, double trim) {
  const Eigen::Matrix3d r = rotation_matrix({heel, trim, 0.0});
  const auto& st = v.hull.stations;
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < st.size(); ++k) {
    const double strip =
        0.5 * ((k > 0 ? st[k].x - st[k - 1].x : 0.0) + (k + 1 < st.size() ? st[k + 1].x - st[k].x : 0.0));
    // Earth z of a section point (y, z) = r20 x + r21 y + r22 z + heave; wet below ζ.
    const double x = st[k].x, level = zeta(r(0, 0) * x) - heave - r(2, 0) * x;
    std::vector<Eigen::Vector2d> poly;
    const auto& pts = st[k].contour.points;
    for (auto it = pts.rbegin(); it != pts.rend(); ++it) poly.emplace_back(-it->y, it->z);
    for (const auto& p : pts) poly.emplace_back(p.y, p.z);
    std::vector<Eigen::Vector2d> wet;
    const auto dist = [&](const Eigen::Vector2d& p) { return r(2, 1) * p.x() + r(2, 2) * p.y() - level; };
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Eigen::Vector2d &a = poly[i], &b = poly[(i + 1) % poly.size()];
      const double da = dist(a), db = dist(b);
      if (da <= 0) wet.push_back(a);
      if ((da < 0) != (db < 0) && da != 0 && db != 0) wet.push_back(a + (b - a) * (da / (da - db)));
    }
    double area2 = 0, my = 0, mz = 0;
    for (std::size_t i = 0; i < wet.size(); ++i) {
      const Eigen::Vector2d &a = wet[i], &b = wet[(i + 1) % wet.size()];
      const double c = a.x() * b.y() - b.x() * a.y();
      area2 += c, my += c * (a.x() + b.x()), mz += c * (a.y() + b.y());
    }
    if (area2 <= 0) continue;
    const double buoyancy = rho * g * 0.5 * area2 * strip;
    const Eigen::Vector3d centre = r * Eigen::Vector3d(x, my / (3 * area2), mz / (3 * area2));
    force.z() += buoyancy;
    moment += centre.cross(Eigen::Vector3d(0, 0, buoyancy));
  }
  const Eigen::Vector3d weight(0, 0, -v.mass.mass * g);
  const Eigen::Vector3d rg = r * Eigen::Vector3d(v.mass.lcg, 0.0, v.mass.zg);
  force += weight;
  moment += rg.cross(weight);
  return {force.x(), force.y(), force.z(), moment.x(), moment.y(), moment.z()};
}

class ModalStaticMoment : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    vessel_ = new Vessel(parametric_roll_vessel());
    sim_ = new ModalSimulator(*vessel_, 0.0, ModalSimulatorOptions{});
  }
  static void TearDownTestSuite() {
    delete sim_;
    delete vessel_;
  }
  static LoadAt engine_load(double amplitude, double omega, double phase) {
    return [=](double z, double heel, double trim) {
      return sim_->restoring_load({0, 0, z, heel, trim, 0}, amplitude, omega, std::numbers::pi, phase);
    };
  }
  static Vessel* vessel_;
  static ModalSimulator* sim_;
};
Vessel* ModalStaticMoment::vessel_ = nullptr;
ModalSimulator* ModalStaticMoment::sim_ = nullptr;

TEST_F(ModalStaticMoment, CalmWaterGzToFortyDegreesMatchesHydrostaticsModule) {
  const auto& m = vessel_->mass;
  const double g = sim_->sections().strip().g();
  std::vector<double> heels;
  for (int d = 5; d <= 40; d += 5) heels.push_back(d * deg);
  const auto curve = gz_curve_free_trim(vessel_->hull, m.kg, m.lcg, heels);
  for (std::size_t i = 0; i < heels.size(); ++i) {
    const auto eq = equilibrium(engine_load(0, 0, 0), heels[i], m.mass * g, {m.lcg, 0.0, m.zg});
    std::cout << std::setprecision(8) << "heel " << heels[i] / deg << " deg: engine GZ " << eq.gz << " m (trim "
              << eq.trim / deg << " deg), hydrostatics GZ " << curve[i].gz << " m (trim " << curve[i].trim / deg
              << " deg)\n";
    EXPECT_NEAR(eq.gz, curve[i].gz, 0.01 * std::abs(curve[i].gz)) << heels[i] / deg;
  }
}

TEST(ModalStaticMomentTrimmed, CalmWaterGzWithTrimMatchesHydrostaticsModule) {
  // The merchant hull with G 1 m aft of its LCB (1.5 m forward): the equilibria are trimmed by the stern, so
  // the pitch moment and the trim search of both sides are exercised.
  auto spec = read_vessel_file(std::string(SEAWAY_SOURCE_DIR) + "/examples/merchant_lewis.toml");
  spec.stations = 21;
  Vessel vessel = build_vessel(spec);
  vessel.mass.lcg = 0.5;
  const ModalSimulator sim(vessel, 0.0, ModalSimulatorOptions{});
  const auto& m = vessel.mass;
  const double g = sim.sections().strip().g();
  std::vector<double> heels;
  for (int d = 5; d <= 40; d += 5) heels.push_back(d * deg);
  const auto curve = gz_curve_free_trim(vessel.hull, m.kg, m.lcg, heels);
  const LoadAt load = [&](double z, double heel, double trim) { return sim.restoring_load({0, 0, z, heel, trim, 0}); };
  for (std::size_t i = 0; i < heels.size(); ++i) {
    const auto eq = equilibrium(load, heels[i], m.mass * g, {m.lcg, 0.0, m.zg});
    std::cout << std::setprecision(8) << "merchant, heel " << heels[i] / deg << " deg: engine GZ " << eq.gz
              << " m (trim " << eq.trim / deg << " deg), hydrostatics GZ " << curve[i].gz << " m (trim "
              << curve[i].trim / deg << " deg)\n";
    EXPECT_NEAR(eq.gz, curve[i].gz, 0.01 * std::abs(curve[i].gz)) << heels[i] / deg;
    EXPECT_NEAR(eq.trim, curve[i].trim, 0.01 * std::abs(curve[i].trim)) << heels[i] / deg;
  }
  EXPECT_LT(curve.front().trim, -1e-3);
}

TEST_F(ModalStaticMoment, GzInRegularWaveMatchesIndependentIntegrations) {
  const auto& m = vessel_->mass;
  const double g = sim_->sections().strip().g(), rho = sim_->sections().strip().rho();
  const double length = vessel_->hull.length, k = 2 * std::numbers::pi / length, omega = std::sqrt(g * k);
  const double amplitude = length / 40.0;  // H = L/20
  const Eigen::Vector3d g_body(m.lcg, 0.0, m.zg);
  const StationHydrostatics stations(vessel_->hull, rho, g);
  for (int d : {10, 20, 30, 40}) {
    const double heel = d * deg;
    double gz[3] = {0, 0, 0};
    const char* names[3] = {"calm", "crest", "trough"};
    for (int w = 0; w < 3; ++w) {
      const double a = w == 0 ? 0.0 : amplitude, phase = w == 2 ? std::numbers::pi : 0.0;
      // Head seas, β = 180°: ζ(x) = Re{A e^{iε} e^{ikx}} = A cos(kx + ε); ε = 0 a crest at midship.
      const std::function<double(double)> zeta = [=](double x) { return a * std::cos(k * x + phase); };
      const auto eng = equilibrium(engine_load(a, omega, phase), heel, m.mass * g, g_body);
      const auto ref = static_equilibrium(stations, m.mass, g_body, heel, true, zeta);
      const auto own =
          equilibrium([&](double z, double h, double t) { return direct_load(*vessel_, rho, g, zeta, z, h, t); }, heel,
                      m.mass * g, g_body);
      std::cout << std::setprecision(8) << "heel " << d << " deg, " << names[w] << ": engine GZ " << eng.gz
                << " m, station hydrostatics " << ref.gz << " m, direct " << own.gz << " m\n";
      EXPECT_NEAR(eng.gz, ref.gz, 0.01 * std::abs(ref.gz)) << d << " " << names[w];
      EXPECT_NEAR(eng.gz, own.gz, 0.01 * std::abs(own.gz)) << d << " " << names[w];
      EXPECT_NEAR(eng.heave, ref.heave, 0.01) << d << " " << names[w];
      gz[w] = eng.gz;
    }
    EXPECT_LT(gz[1], gz[0]) << d;  // crest amidships: less stability
    EXPECT_GT(gz[2], gz[0]) << d;  // trough amidships: more
  }
}

TEST_F(ModalStaticMoment, DynamicFroudeKrylovPartIsLinearInAmplitude) {
  const double length = vessel_->hull.length,
               omega = std::sqrt(sim_->sections().strip().g() * 2 * std::numbers::pi / length);
  const std::array<double, 6> pose{0, 0, 0.1, 0.2, 0.01, 0};
  const auto part = [&](double a) {
    const auto with = sim_->restoring_load(pose, a, omega, std::numbers::pi, 0.3, true);
    const auto without = sim_->restoring_load(pose, a, omega, std::numbers::pi, 0.3, false);
    return Eigen::Vector3d(with[2] - without[2], with[3] - without[3], with[4] - without[4]);
  };
  const Eigen::Vector3d p1 = part(0.5), p2 = part(1.0);
  EXPECT_GT(p1.norm(), 0.0);
  EXPECT_LT((p2 - 2 * p1).norm(), 1e-9 * p2.norm());
}

}  // namespace
}  // namespace seaway::engine
