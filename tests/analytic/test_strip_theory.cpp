// STF strip theory: symmetry and Timman-Newman relations (Timman & Newman 1962; DESIGN §6), positive
// semi-definite damping at zero speed (energy is radiated, never absorbed), the coupling pattern of a
// port-starboard symmetric hull, the Haskind form of the diffraction force against the direct 2D diffraction
// solution in beam seas, and the long- and short-wave limits of the RAOs (Salvesen, Tuck & Faltinsen 1970).

#include <gtest/gtest.h>

#include "wigley_fixture.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

#include "seaway/engine/strip/strip_theory.hpp"

namespace {

using namespace seaway::engine;
constexpr double pi = std::numbers::pi;

Vessel wigley_vessel() {
  return seaway::test::wigley_vessel();
}

StripModel make_model(const Vessel& vessel) {
  StripOptions options;
  options.panels_per_side = 10;
  return StripModel(vessel, options);
}

class StripTheory : public ::testing::Test {
 protected:
  Vessel vessel = wigley_vessel();
  StripModel model = make_model(vessel);
};

TEST_F(StripTheory, ZeroSpeedSymmetry) {
  const auto c = model.coefficients(5.0, 0.0);
  const double scale_a = c.added_mass.cwiseAbs().maxCoeff(), scale_b = c.damping.cwiseAbs().maxCoeff();
  EXPECT_LT((c.added_mass - c.added_mass.transpose()).cwiseAbs().maxCoeff(), 1e-12 * scale_a);
  EXPECT_LT((c.damping - c.damping.transpose()).cwiseAbs().maxCoeff(), 1e-12 * scale_b);
}

TEST_F(StripTheory, TimmanNewmanRelations) {
  const auto sections = model.sections(6.0);
  const auto ahead = model.coefficients(sections, 6.0, 1.2), astern = model.coefficients(sections, 6.0, -1.2);
  const double scale_a = ahead.added_mass.cwiseAbs().maxCoeff(), scale_b = ahead.damping.cwiseAbs().maxCoeff();
  EXPECT_LT((ahead.added_mass - astern.added_mass.transpose()).cwiseAbs().maxCoeff(), 1e-12 * scale_a);
  EXPECT_LT((ahead.damping - astern.damping.transpose()).cwiseAbs().maxCoeff(), 1e-12 * scale_b);
  // Forward speed does change the cross-coupling (the relation is not trivially A = Aᵀ).
  EXPECT_GT(std::abs(ahead.added_mass(2, 4) - ahead.added_mass(4, 2)), 1e-3 * std::abs(ahead.added_mass(2, 4)));
}

TEST_F(StripTheory, DampingPositiveSemiDefiniteAtZeroSpeed) {
  for (double we : {2.0, 5.0, 9.0}) {
    const auto c = model.coefficients(we, 0.0);
    const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(c.damping);
    EXPECT_GE(eig.eigenvalues().minCoeff(), -1e-10 * eig.eigenvalues().cwiseAbs().maxCoeff()) << we;
  }
}

TEST_F(StripTheory, NoSymmetricAntisymmetricCoupling) {
  // Surge-heave-pitch against sway-roll-yaw: zero in A, B, C and M, and no lateral excitation in head seas.
  const auto c = model.coefficients(5.0, 1.0);
  const std::array<int, 3> symmetric{0, 2, 4}, antisymmetric{1, 3, 5};
  for (int i : symmetric) {
    for (int j : antisymmetric) {
      EXPECT_EQ(c.added_mass(i, j), 0.0);
      EXPECT_EQ(c.damping(j, i), 0.0);
      EXPECT_EQ(model.restoring()(i, j), 0.0);
      EXPECT_EQ(model.mass_matrix()(j, i), 0.0);
    }
  }
  const auto r = model.response(5.0, pi, 1.0);
  const double vertical = std::abs(r.excitation(2));
  for (int j : antisymmetric) EXPECT_LT(std::abs(r.excitation(j)), 1e-10 * vertical) << j;
}

TEST_F(StripTheory, HaskindDiffractionMatchesDirectSolutionInBeamSeas) {
  // β = 90°, U = 0: the incident wave is exactly 2D on every section, so STF's Haskind form equals the
  // direct diffraction solution of each section (Green's second identity; Newman 1962).
  const double omega = 6.0;
  const auto sections = model.sections(omega);
  const auto f = model.excitation(sections, omega, pi / 2.0, 0.0);
  std::vector<std::complex<double>> direct_sway, direct_heave;
  std::vector<double> x;
  std::size_t solver_index = 0;
  for (double xs : model.x()) {
    x.push_back(xs);
    const bool immersed = std::abs(xs) < 1.499;  // the Wigley ends (x = ±L/2) are dry stems
    if (!immersed) {
      direct_sway.emplace_back(0.0);
      direct_heave.emplace_back(0.0);
      continue;
    }
    const auto& s = sections[solver_index++];
    direct_sway.push_back(s.froude_krylov[0] + s.diffraction[0]);
    direct_heave.push_back(s.froude_krylov[1] + s.diffraction[1]);
  }
  ASSERT_EQ(solver_index, sections.size());
  auto trapezoid = [&](const std::vector<std::complex<double>>& v) {
    std::complex<double> sum{};
    for (std::size_t i = 1; i < x.size(); ++i) sum += 0.5 * (x[i] - x[i - 1]) * (v[i] + v[i - 1]);
    return sum;
  };
  // Agreement to the panel discretisation of the two routes (midpoint integrals of different fields).
  EXPECT_LT(std::abs(f(1) - trapezoid(direct_sway)) / std::abs(f(1)), 1e-2);
  EXPECT_LT(std::abs(f(2) - trapezoid(direct_heave)) / std::abs(f(2)), 1e-2);
}

TEST_F(StripTheory, LongWaveLimits) {
  // kL = 0.019: the ship follows the wave, heave → 1 and pitch → the wave slope k (head seas). The
  // remainder is O(kL) (inertia, the wave's variation along the ship): observed 2.7 % at kL = 0.077.
  const double omega = 0.25, k = omega * omega / vessel.g;
  const auto r = model.response(omega, pi, 0.0);
  EXPECT_NEAR(std::abs(r.rao(2)), 1.0, 2e-2);
  EXPECT_NEAR(std::abs(r.rao(4)) / k, 1.0, 2e-2);
  const auto moving = model.response(omega, pi, 0.5);
  EXPECT_NEAR(std::abs(moving.rao(2)), 1.0, 2e-2);
  EXPECT_NEAR(std::abs(moving.rao(4)) / k, 1.0, 3e-2);
}

TEST_F(StripTheory, ShortWavesGiveNoMotion) {
  // λ = 2πg/ω² = 0.1 m ≪ L = 3 m: the exciting forces cancel along the hull and decay with depth.
  const auto r = model.response(25.0, pi, 0.0);
  for (int dof : {0, 2, 4}) EXPECT_LT(std::abs(r.rao(dof)) * (dof == 4 ? 3.0 : 1.0), 1e-2) << dof;
  // Beam seas: the wall-sided hull reflects short waves, so sway decays more slowly (force ~ ρgζa/k).
  const auto beam = model.response(40.0, pi / 2.0, 0.0);
  for (int dof : {1, 2, 3}) EXPECT_LT(std::abs(beam.rao(dof)), 2e-2) << dof;
}

}  // namespace

namespace {

TEST_F(StripTheory, OvertakingWavesUseTheHermitianContinuation) {
  // Following seas at U = 1 m/s: ω_e = ω − ω²U/g < 0 beyond ω = g/U. A real time response makes every
  // transfer function Hermitian: the sections at ω_e < 0 are those at |ω_e| conjugated, a' and b' even.
  const auto plus = model.sections(3.0), minus = model.sections(-3.0);
  ASSERT_EQ(plus.size(), minus.size());
  for (std::size_t s = 0; s < plus.size(); ++s) {
    EXPECT_EQ(plus[s].coefficients.a33, minus[s].coefficients.a33);
    EXPECT_EQ(plus[s].coefficients.b22, minus[s].coefficients.b22);
    for (std::size_t p = 0; p < plus[s].potential[1].size(); ++p) {
      EXPECT_EQ(plus[s].potential[1][p], std::conj(minus[s].potential[1][p]));
    }
  }
  // Far beyond the crossing the waves are short (kL ≈ 75): the RAOs are finite and small.
  const double crossing = vessel.g / 1.0;
  const auto beyond = model.response(1.6 * crossing, 0.0, 1.0);
  ASSERT_LT(beyond.omega_e, 0.0);
  EXPECT_TRUE(beyond.rao.allFinite());
  for (int dof : {0, 2, 4}) EXPECT_LT(std::abs(beyond.rao(dof)), 2e-2) << dof;
}

}  // namespace
