// Large-angle rotation kinematics and dynamics (engine/rigid_body.hpp): orthogonality, the small-angle limit, and a
// torque-free rigid body, whose kinetic energy ½ωᵀIω and earth-frame angular momentum R I ω are exact
// invariants of Euler's equations (Goldstein, Classical Mechanics, §5.6), conserved to the stepper's order.
// The Lagrangian dynamics in Euler-angle coordinates M(q) q̈ + c(q, q̇) = Q: M and c against a brute-force
// numerical differentiation of the kinetic energy written here from its definition; a torque-free body with
// an offset centre of mass (energy, linear and angular momentum about the earth origin conserved, order 4);
// the small-angle limit equals strip theory's constant mass matrix; a gyroscope pivoted at the origin against
// the closed-form steady precession rate of the heavy symmetric top (Goldstein §5.7).

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <functional>
#include <iomanip>
#include <iostream>
#include <tuple>

#include "seaway/engine/timedomain/integrator.hpp"
#include "seaway/engine/geometry/rigid_body.hpp"
#include "seaway/engine/strip/strip_theory.hpp"
#include "seaway/kernels/error.hpp"
#include "test_modal_fixture.hpp"

namespace seaway::engine {
namespace {

TEST(RigidBody, RotationIsOrthogonalAtLargeAngles) {
  for (const EulerAngles& a : {EulerAngles(0.9, -0.6, 2.5), EulerAngles(-1.4, 1.2, -3.0), EulerAngles(3.0, 0.1, 0.4)}) {
    const Eigen::Matrix3d r = rotation_matrix(a);
    EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
  }
}

TEST(RigidBody, SignConventionsOfDesignSection3) {
  // Positive pitch is bow down: the body x axis gets a negative earth z component.
  EXPECT_LT(rotation_matrix({0, 0.2, 0})(2, 0), 0.0);
  // Positive roll is starboard down: the starboard axis −y goes down.
  EXPECT_LT((rotation_matrix({0.2, 0, 0}) * Eigen::Vector3d(0, -1, 0))[2], 0.0);
  // Positive yaw turns the bow to port (+y).
  EXPECT_GT(rotation_matrix({0, 0, 0.2})(1, 0), 0.0);
}

TEST(RigidBody, SmallAngleLimit) {
  // R = I + [η×] + O(ε²) and T = I + O(ε) (linear seakeeping, e.g. Faltinsen 1990 eq. 3.3).
  const auto residual = [](double eps) {
    const EulerAngles a = eps * EulerAngles(1.0, -2.0, 3.0);
    Eigen::Matrix3d skew;
    skew << 0, -a[2], a[1], a[2], 0, -a[0], -a[1], a[0], 0;
    return (rotation_matrix(a) - Eigen::Matrix3d::Identity() - skew).norm();
  };
  EXPECT_LT(residual(1e-4), 14.0 * 1e-8);                   // ≤ |η|² = 14 ε²
  EXPECT_NEAR(residual(1e-4) / residual(5e-5), 4.0, 0.05);  // the remainder is O(ε²)
  EXPECT_LT((euler_rate_to_body_rate(1e-5 * EulerAngles(1.0, -2.0, 3.0)) - Eigen::Matrix3d::Identity()).norm(), 1e-4);
}

TEST(RigidBody, EulerRatesInvertTheBodyRateMap) {
  const EulerAngles a(1.1, -0.8, 0.3);
  const Eigen::Vector3d rates(0.3, -0.2, 0.7);
  EXPECT_LT((euler_rates(a, euler_rate_to_body_rate(a) * rates) - rates).norm(), 1e-13);
  EXPECT_THROW((void)euler_rates({0, std::acos(0.0), 0}, rates), NumericalError);
}

class TorqueFreeBody final : public DynamicModel {
 public:
  explicit TorqueFreeBody(Eigen::Matrix3d inertia) : inertia_(std::move(inertia)) {}
  [[nodiscard]] std::size_t state_size() const override { return 6; }
  void derivative(double, std::span<const double> s, std::span<const double>, std::span<double> r) const override {
    const EulerAngles a(s[0], s[1], s[2]);
    const Eigen::Vector3d w(s[3], s[4], s[5]);
    const Eigen::Vector3d rates = euler_rates(a, w);
    const Eigen::Vector3d wdot = angular_acceleration(inertia_, w, Eigen::Vector3d::Zero());
    for (int i = 0; i < 3; ++i) r[std::size_t(i)] = rates[i], r[std::size_t(i) + 3] = wdot[i];
  }
  [[nodiscard]] double energy(std::span<const double> s) const {
    const Eigen::Vector3d w(s[3], s[4], s[5]);
    return 0.5 * w.dot(inertia_ * w);
  }
  [[nodiscard]] Eigen::Vector3d momentum(std::span<const double> s) const {
    return rotation_matrix({s[0], s[1], s[2]}) * inertia_ * Eigen::Vector3d(s[3], s[4], s[5]);
  }

 private:
  Eigen::Matrix3d inertia_;
};

struct InvariantErrors {
  double energy, momentum, max_pitch;
};

InvariantErrors integrate(const TorqueFreeBody& body, double h) {
  // Large initial roll and pitch, spin mostly about the major axis with a wobble.
  std::vector<double> s{0.7, 0.4, 0.2, 0.3, -0.4, 1.2};
  const double e0 = body.energy(s);
  const Eigen::Vector3d l0 = body.momentum(s);
  RungeKutta4 stepper(body, h);
  MemoryConvolution none;
  double max_pitch = 0;
  const auto steps = static_cast<std::size_t>(std::llround(30.0 / h));
  for (std::size_t n = 0; n < steps; ++n) {
    stepper.step(body, double(n) * h, s, none);
    max_pitch = std::max(max_pitch, std::abs(s[1]));
  }
  return {std::abs(body.energy(s) - e0) / e0, (body.momentum(s) - l0).norm() / l0.norm(), max_pitch};
}

TEST(RigidBody, TorqueFreeBodyConservesEnergyAndMomentumToFourthOrder) {
  const TorqueFreeBody body(Eigen::Vector3d(2.0, 3.0, 5.0).asDiagonal());
  const auto coarse = integrate(body, 0.02), fine = integrate(body, 0.01);
  std::cout << "energy error " << coarse.energy << " -> " << fine.energy << ", momentum error " << coarse.momentum
            << " -> " << fine.momentum << ", max pitch " << coarse.max_pitch << " rad\n";
  EXPECT_GT(coarse.max_pitch, 0.3);  // the test does reach large angles
  EXPECT_LT(coarse.max_pitch, 1.3);  // but stays clear of the gimbal lock
  EXPECT_LT(fine.energy, 1e-6);
  EXPECT_LT(fine.momentum, 1e-6);
  // The momentum error converges at the nominal order 4; the energy error, whose leading term cancels for
  // this problem, converges faster (measured 5.5), so only "at least the nominal order" is asserted for it.
  EXPECT_GE(std::log2(coarse.energy / fine.energy), 3.7);
  EXPECT_NEAR(std::log2(coarse.momentum / fine.momentum), 4.0, 0.3);
}

// ---- Lagrangian dynamics in Euler-angle coordinates ----

RigidBodyInertia asymmetric_body() {
  RigidBodyInertia b;
  b.mass = 3.0;
  b.centre = Eigen::Vector3d(0.4, -0.3, 0.7);
  b.inertia << 2.0, 0.2, -0.1,  //
      0.2, 3.0, 0.15,           //
      -0.1, 0.15, 5.0;
  return b;
}

// Kinetic energy from its definition, with no use of T, W or the closed forms: the velocity of G and the body
// angular velocity from central differences of the rotation along the motion (Ṙ = [ω_e×] R, ω_b = vee(Rᵀ Ṙ)).
double brute_kinetic_energy(const RigidBodyInertia& b, const RigidVector6& q, const RigidVector6& qd) {
  const double h = 1e-5;
  const EulerAngles a = q.tail<3>(), ad = qd.tail<3>();
  const Eigen::Matrix3d rp = rotation_matrix(a + h * ad), rm = rotation_matrix(a - h * ad);
  // Fourth-order difference for Ṙ.
  const Eigen::Matrix3d rp2 = rotation_matrix(a + 2 * h * ad), rm2 = rotation_matrix(a - 2 * h * ad);
  const Eigen::Matrix3d rdot = (8.0 * (rp - rm) - (rp2 - rm2)) / (12.0 * h);
  const Eigen::Matrix3d omega_body = rotation_matrix(a).transpose() * rdot;
  const Eigen::Vector3d wb(omega_body(2, 1), omega_body(0, 2), omega_body(1, 0));
  const Eigen::Vector3d vg = qd.head<3>() + rdot * b.centre;
  return 0.5 * b.mass * vg.squaredNorm() + 0.5 * wb.dot(b.inertia * wb);
}

TEST(RigidBodyDynamics, MassMatrixAndCoriolisMatchNumericalLagrangian) {
  const RigidBodyInertia b = asymmetric_body();
  for (const auto& [q, qd] :
       {std::pair{RigidVector6(0.3, -1.0, 2.0, 0.9, -0.6, 2.5), RigidVector6(0.2, -0.5, 0.3, 0.7, -0.4, 1.1)},
        std::pair{RigidVector6(0, 0, 0, -1.4, 1.1, -3.0), RigidVector6(-0.3, 0.1, 0.4, -0.9, 0.6, 0.5)}}) {
    const auto terms = rigid_body_terms(b, q.tail<3>(), qd);
    // M = ∂²T/∂q̇² (T is quadratic in q̇, so the second difference is exact up to round-off).
    Eigen::Matrix<double, 6, 6> m_num;
    const double e = 1e-2;
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        RigidVector6 ei = RigidVector6::Zero(), ej = RigidVector6::Zero();
        ei[i] = e, ej[j] = e;
        m_num(i, j) = (brute_kinetic_energy(b, q, qd + ei + ej) - brute_kinetic_energy(b, q, qd + ei - ej) -
                       brute_kinetic_energy(b, q, qd - ei + ej) + brute_kinetic_energy(b, q, qd - ei - ej)) /
                      (4 * e * e);
      }
    }
    EXPECT_LT((terms.mass - m_num).norm(), 1e-6 * terms.mass.norm());  // round-off of the nested differences
    EXPECT_LT((terms.mass - terms.mass.transpose()).norm(), 1e-14 * terms.mass.norm());
    EXPECT_NEAR(terms.kinetic_energy, brute_kinetic_energy(b, q, qd), 1e-8 * terms.kinetic_energy);
    // c = d/dt(∂T/∂q̇)|_{q̈=0} − ∂T/∂q = Σ_j ∂²T/∂q̇∂q_j q̇_j − ∂T/∂q, the q-derivatives by central differences of
    // the numerical momentum p(q, q̇) = ∂T/∂q̇ (itself a central difference in q̇).
    const auto momentum = [&](const RigidVector6& qq) {
      RigidVector6 p;
      for (int i = 0; i < 6; ++i) {
        RigidVector6 ei = RigidVector6::Zero();
        ei[i] = e;
        p[i] = (brute_kinetic_energy(b, qq, qd + ei) - brute_kinetic_energy(b, qq, qd - ei)) / (2 * e);
      }
      return p;
    };
    const double hq = 1e-4;
    const RigidVector6 dpdt = (momentum(q + hq * qd) - momentum(q - hq * qd)) / (2 * hq);
    RigidVector6 dtdq;
    for (int i = 0; i < 6; ++i) {
      RigidVector6 ei = RigidVector6::Zero();
      ei[i] = hq;
      dtdq[i] = (brute_kinetic_energy(b, q + ei, qd) - brute_kinetic_energy(b, q - ei, qd)) / (2 * hq);
    }
    const RigidVector6 c_num = dpdt - dtdq;
    std::cout << "|c| " << terms.coriolis.norm() << ", |c - numerical| " << (terms.coriolis - c_num).norm()
              << ", |M - numerical| " << (terms.mass - m_num).norm() << "\n";
    EXPECT_LT((terms.coriolis - c_num).norm(), 1e-5 * terms.coriolis.norm());
    EXPECT_GT(terms.coriolis.norm(), 0.1);  // large angles and rates: the terms are not small here
  }
}

// RigidBody::terms evaluates c in body axes (rigid_body.hpp); against the earth-axes form of the header,
// c = [m(ω̇₀ × r + ω_e × (ω_e × r)); Wᵀ(I_Oe ω̇₀ + ω_e × I_Oe ω_e)], written here with R, T and W from the public
// functions, Ṫ q̇_a by a fourth-order central difference along q̇_a and I_O from its definition (Goldstein §5.3,
// the parallel-axis theorem). The mass matrix is exactly symmetric; the kinetic energy only on request.
TEST(RigidBodyDynamics, PreparedBodyEqualsTheEarthAxesForm) {
  const RigidBodyInertia b = asymmetric_body();
  const RigidBody body(b);
  for (const auto& [a, qd] : {std::pair{EulerAngles(0.9, -0.6, 2.5), RigidVector6(0.2, -0.5, 0.3, 0.7, -0.4, 1.1)},
                              std::pair{EulerAngles(-1.4, 1.1, -3.0), RigidVector6(-0.3, 0.1, 0.4, -0.9, 0.6, 0.5)}}) {
    const Eigen::Vector3d ad = qd.tail<3>();
    const Eigen::Matrix3d r = rotation_matrix(a), t = euler_rate_to_body_rate(a), w = r * t;
    const double h = 1e-3;
    const Eigen::Matrix3d tdot = (8.0 * (euler_rate_to_body_rate(a + h * ad) - euler_rate_to_body_rate(a - h * ad)) -
                                  (euler_rate_to_body_rate(a + 2 * h * ad) - euler_rate_to_body_rate(a - 2 * h * ad))) /
                                 (12.0 * h);
    const Eigen::Vector3d g = b.centre, rg = r * g, omega = w * ad, omega_dot0 = r * (tdot * ad);
    const Eigen::Matrix3d io = b.inertia + b.mass * (g.dot(g) * Eigen::Matrix3d::Identity() - g * g.transpose());
    const Eigen::Matrix3d ioe = r * io * r.transpose();
    RigidVector6 c;
    c.head<3>() = b.mass * (omega_dot0.cross(rg) + omega.cross(omega.cross(rg)));
    c.tail<3>() = w.transpose() * (ioe * omega_dot0 + omega.cross(ioe * omega));
    RigidBodyTerms terms;
    body.terms(a, qd, terms, false);
    EXPECT_LT((terms.coriolis - c).norm(), 1e-9 * c.norm());  // the difference's O(h⁴) error
    EXPECT_GT(c.norm(), 0.1);
    EXPECT_EQ(terms.mass, terms.mass.transpose());  // bitwise
    EXPECT_LT((terms.rotation - r).norm(), 1e-15);
    EXPECT_LT((terms.earth_rate - w).norm(), 1e-15);
    EXPECT_LT((terms.body_rate - t * ad).norm(), 1e-15 * ad.norm());
    EXPECT_EQ(terms.kinetic_energy, 0.0);  // not requested
    body.terms(a, qd, terms);
    EXPECT_NEAR(terms.kinetic_energy, 0.5 * qd.dot(terms.mass * qd), 1e-14 * terms.kinetic_energy);
    EXPECT_NEAR(terms.kinetic_energy, brute_kinetic_energy(b, RigidVector6(0, 0, 0, a[0], a[1], a[2]), qd),
                1e-8 * terms.kinetic_energy);
  }
}

TEST(RigidBodyDynamics, SmallAngleLimitIsStripTheoryMassMatrix) {
  const Vessel vessel = test::merchant_vessel(11);
  const StripModel strip(vessel, StripOptions{});
  const auto& m = vessel.mass;
  RigidBodyInertia b;
  b.mass = m.mass;
  b.centre = Eigen::Vector3d(m.lcg, 0.0, m.zg);
  b.inertia = (m.mass * Eigen::Vector3d(m.kxx * m.kxx, m.kyy * m.kyy, m.kzz * m.kzz)).asDiagonal();
  const RigidMatrix6 m0 = rigid_body_mass_matrix(b, EulerAngles::Zero());
  EXPECT_LT((m0 - strip.mass_matrix()).norm(), 1e-12 * m0.norm());
  // M(q) − M(0) = O(|q|): halving the angles halves the change.
  const EulerAngles a(0.02, -0.01, 0.015);
  const double d1 = (rigid_body_mass_matrix(b, a) - m0).norm(), d2 = (rigid_body_mass_matrix(b, 0.5 * a) - m0).norm();
  EXPECT_NEAR(d1 / d2, 2.0, 0.05);
  // For pure roll W = R T = I: the earth angular velocity is (φ̇, 0, 0) and a moment maps to itself.
  EXPECT_LT((euler_rate_to_earth_rate({0.8, 0, 0}) - Eigen::Matrix3d::Identity()).norm(), 1e-15);
}

// q, q̇ under M q̈ = Q(q, q̇) − c with Q from `force` (earth force on the origin, earth moment about it).
class LagrangianBody final : public DynamicModel {
 public:
  using Load = std::function<void(const RigidVector6&, Eigen::Vector3d&, Eigen::Vector3d&)>;
  LagrangianBody(RigidBodyInertia body, bool pinned, Load load = {})
      : body_(std::move(body)), pinned_(pinned), load_(std::move(load)) {}
  [[nodiscard]] std::size_t state_size() const override { return 12; }
  void derivative(double, std::span<const double> s, std::span<const double>, std::span<double> r) const override {
    const RigidVector6 q = Eigen::Map<const RigidVector6>(s.data()), qd = Eigen::Map<const RigidVector6>(s.data() + 6);
    const auto terms = rigid_body_terms(body_, q.tail<3>(), qd);
    Eigen::Vector3d f = Eigen::Vector3d::Zero(), m = Eigen::Vector3d::Zero();
    if (load_) load_(q, f, m);
    RigidVector6 rhs;
    rhs << f, generalised_moment(q.tail<3>(), m);
    rhs -= terms.coriolis;
    RigidVector6 acc = RigidVector6::Zero();
    if (pinned_) {  // origin fixed: the angular block alone (the pivot reaction does no work)
      acc.tail<3>() = terms.mass.bottomRightCorner<3, 3>().ldlt().solve(rhs.tail<3>());
    } else {
      acc = terms.mass.ldlt().solve(rhs);
    }
    for (int i = 0; i < 6; ++i) r[std::size_t(i)] = qd[i], r[std::size_t(i) + 6] = acc[i];
  }
  [[nodiscard]] const RigidBodyInertia& body() const { return body_; }

 private:
  RigidBodyInertia body_;
  bool pinned_;
  Load load_;
};

struct FreeInvariants {
  double energy, linear, angular, max_pitch;
};

FreeInvariants integrate_free(const LagrangianBody& model, double h) {
  const auto& b = model.body();
  std::vector<double> s{0.1, -0.2, 0.3, 0.7, 0.4, 0.2, 0.3, -0.1, 0.2, 0.3, -0.4, 1.2};
  // Invariants in earth axes: T, m v_G and L_O = m r_G × v_G + R I_G ω_b (about the fixed earth origin).
  const auto invariants = [&](const std::vector<double>& st) {
    const RigidVector6 q = Eigen::Map<const RigidVector6>(st.data()),
                       qd = Eigen::Map<const RigidVector6>(st.data() + 6);
    const Eigen::Matrix3d rot = rotation_matrix(q.tail<3>());
    const Eigen::Vector3d wb = euler_rate_to_body_rate(q.tail<3>()) * qd.tail<3>();
    const Eigen::Vector3d rg = q.head<3>() + rot * b.centre;
    const Eigen::Vector3d vg = qd.head<3>() + rot * wb.cross(b.centre);
    const Eigen::Vector3d lin = b.mass * vg;
    const Eigen::Vector3d ang = b.mass * rg.cross(vg) + rot * b.inertia * wb;
    const double t = 0.5 * b.mass * vg.squaredNorm() + 0.5 * wb.dot(b.inertia * wb);
    return std::tuple{t, lin, ang};
  };
  const auto [e0, p0, l0] = invariants(s);
  RungeKutta4 stepper(model, h);
  MemoryConvolution none;
  double max_pitch = 0;
  const auto steps = static_cast<std::size_t>(std::llround(20.0 / h));
  for (std::size_t n = 0; n < steps; ++n) {
    stepper.step(model, double(n) * h, s, none);
    max_pitch = std::max(max_pitch, std::abs(s[4]));
  }
  const auto [e1, p1, l1] = invariants(s);
  return {std::abs(e1 - e0) / e0, (p1 - p0).norm() / p0.norm(), (l1 - l0).norm() / l0.norm(), max_pitch};
}

TEST(RigidBodyDynamics, TorqueFreeBodyWithOffsetCentreConservesInvariantsToFourthOrder) {
  const LagrangianBody model(asymmetric_body(), false);
  const auto coarse = integrate_free(model, 0.01), fine = integrate_free(model, 0.005);
  std::cout << "Lagrangian torque-free body: energy error " << coarse.energy << " -> " << fine.energy
            << ", linear momentum " << coarse.linear << " -> " << fine.linear << ", angular momentum " << coarse.angular
            << " -> " << fine.angular << ", max pitch " << coarse.max_pitch << " rad\n";
  EXPECT_GT(coarse.max_pitch, 0.3);
  EXPECT_LT(coarse.max_pitch, 1.35);
  EXPECT_LT(fine.energy, 1e-6);
  EXPECT_LT(fine.linear, 1e-6);
  EXPECT_LT(fine.angular, 1e-6);
  EXPECT_GE(std::log2(coarse.energy / fine.energy), 3.7);
  EXPECT_NEAR(std::log2(coarse.angular / fine.angular), 4.0, 0.4);
}

TEST(RigidBodyDynamics, GyroscopeMatchesSteadyPrecessionOfTheHeavyTop) {
  // A symmetric rotor spinning about its body x axis, pivoted at the origin, G at l on that axis, tilted by the
  // pitch θ0 (axis below the horizontal for θ0 > 0). Steady precession about the vertical at rate Ω satisfies
  // m g l = Ω (I_a ω_a − I_t Ω cos α) (Goldstein §5.7, eq. 5.76), α = 90° + θ0 the tilt of the axis from the
  // upward vertical, ω_a the spin component along the axis, I_a axial, I_t transverse inertia about the pivot:
  // I_t sin θ0 Ω² + I_a ω_a Ω − m g l = 0, slow root.
  const double m = 2.0, l = 0.5, grav = 9.81, ia = 0.6, it_g = 0.4, spin = 40.0, theta0 = 0.35;
  RigidBodyInertia b;
  b.mass = m;
  b.centre = Eigen::Vector3d(l, 0.0, 0.0);
  b.inertia = Eigen::Vector3d(ia, it_g, it_g).asDiagonal();
  const double it = it_g + m * l * l;
  const double qa = it * std::sin(theta0), qb = ia * spin, qc = -m * grav * l;
  const double omega = (-qb + std::sqrt(qb * qb - 4 * qa * qc)) / (2 * qa);
  const LagrangianBody model(b, true, [&](const RigidVector6& q, Eigen::Vector3d& f, Eigen::Vector3d& mo) {
    const Eigen::Vector3d weight(0.0, 0.0, -m * grav);
    f = weight;
    mo = (rotation_matrix(q.tail<3>()) * b.centre).cross(weight);
  });
  // ω_a = p = φ̇ − sin θ ψ̇ with ψ̇ = Ω, θ̇ = 0.
  const double h = 0.002, duration = 5.0;
  const auto run = [&](double precession, double& max_dev) {
    std::vector<double> s{0, 0, 0, 0.0, theta0, 0.0, 0, 0, 0, spin + std::sin(theta0) * precession, 0.0, precession};
    RungeKutta4 stepper(model, h);
    MemoryConvolution none;
    max_dev = 0;
    const auto steps = static_cast<std::size_t>(std::llround(duration / h));
    for (std::size_t n = 0; n < steps; ++n) {
      stepper.step(model, double(n) * h, s, none);
      max_dev = std::max(max_dev, std::abs(s[4] - theta0));
    }
    return s[5] / duration;
  };
  double max_dev = 0, wrong_dev = 0;
  const double rate = run(omega, max_dev);
  // Started at the gyroscopic-limit rate instead, the axis nutates: the steady state is specific to Ω.
  (void)run(m * grav * l / (ia * spin), wrong_dev);
  std::cout << std::setprecision(10) << "nutation when started at the gyroscopic limit: " << wrong_dev << " rad\n";
  EXPECT_GT(wrong_dev, 1e3 * std::max(max_dev, 1e-12));
  std::cout << "gyroscope: precession " << rate << " rad/s vs closed form " << omega << " (gyroscopic limit "
            << m * grav * l / (ia * spin) << "), max tilt deviation " << max_dev << " rad\n";
  EXPECT_NEAR(rate, omega, 1e-6 * omega);
  EXPECT_LT(max_dev, 1e-6);
  // Not the trivial gyroscopic limit m g l/(I_a ω_a): the tilt term is resolved.
  EXPECT_GT(std::abs(omega - m * grav * l / (ia * spin)), 1e3 * 1e-6 * omega);
}

}  // namespace
}  // namespace seaway::engine
