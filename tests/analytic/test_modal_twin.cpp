// The modal model's frequency-domain twin against STF strip theory (issue 5 "Its frequency-domain twin").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>

#include "seaway/engine/modal/modal_model.hpp"
#include "seaway/engine/strip/strip_theory.hpp"
#include "test_modal_fixture.hpp"

namespace {

using namespace seaway;

TEST(ModalTwin, RadiationCoefficientsEqualStf) {
  // The body part of the modal amplitudes reproduces STF Table 1 (Salvesen, Tuck & Faltinsen 1970) term
  // by term (docs/time_domain.md "Modal model"), so A and B agree to round-off at U = 0 and, at U > 0,
  // everywhere except A55, B55, A66, B66: there the modal model leaves out the memory part of the
  // U²/ω² terms, so A55 = STF − U²/ω² ∫(a33 − μ33) dx, B55 = STF − U²/ω² ∫b33 dx (22 likewise for 66).
  const auto vessel = test::merchant_vessel();
  const engine::ModalSections modal(vessel, {});
  for (double speed : {0.0, 6.9}) {
    for (double we : {0.4, 0.8, 1.3}) {
      const auto r = modal.response(we, 0.5 * std::numbers::pi, speed);  // beam seas: ω_e = ω
      auto c = modal.strip().coefficients(we, speed);
      const auto secs = modal.strip().sections(we);
      double a33 = 0, b33 = 0, a22 = 0, b22 = 0;
      for (const auto& s : modal.stations()) {
        if (s.solver < 0) continue;
        const auto& k = secs[std::size_t(s.solver)].coefficients;
        a33 += s.weight * (k.a33 - s.mu(1, 1)), b33 += s.weight * k.b33;
        a22 += s.weight * (k.a22 - s.mu(0, 0)), b22 += s.weight * k.b22;
      }
      const double f = speed * speed / (we * we);
      c.added_mass(4, 4) -= f * a33, c.damping(4, 4) -= f * b33;
      c.added_mass(5, 5) -= f * a22, c.damping(5, 5) -= f * b22;
      for (int i = 1; i < 6; ++i) {
        for (int j = 1; j < 6; ++j) {
          const double scale = std::sqrt(std::abs(c.added_mass(i, i) * c.added_mass(j, j))) + 1e-9;
          EXPECT_NEAR(r.added_mass(i, j), c.added_mass(i, j), 1e-9 * scale) << i << j << " U " << speed;
          EXPECT_NEAR(r.damping(i, j), c.damping(i, j), 1e-9 * we * scale) << i << j << " U " << speed;
        }
      }
    }
  }
}

TEST(ModalTwin, ExcitationEqualsStf) {
  // The wave part of the modal amplitudes is projected with the radiation potentials as test functions, so each
  // station's scattering force −Z β_w is STF's Haskind diffraction density (test_modal_diffraction.cpp) and, with
  // the same Froude–Krylov parts and the U/(iω) terms of P, the exciting forces of the twin equal STF's at every
  // heading and speed (exact impedances). With the least-squares projection on N2, N3, N4 alone they differed by
  // up to 10 % (roll 5 % at 0.5 rad/s in beam seas).
  const auto vessel = test::merchant_vessel();
  const engine::ModalSections modal(vessel, {});
  for (const auto& [w, heading_deg, speed] :
       {std::tuple{0.3, 90.0, 0.0}, std::tuple{0.5, 90.0, 0.0}, std::tuple{0.6, 135.0, 0.0},
        std::tuple{0.5, 150.0, 6.9}, std::tuple{0.7, 60.0, 6.9}}) {
    const double beta = heading_deg * std::numbers::pi / 180.0;
    const auto r = modal.response(w, beta, speed);
    const auto f = modal.strip().excitation(modal.strip().sections(r.omega_e), w, beta, speed);
    const double force = std::max({std::abs(f(0)), std::abs(f(1)), std::abs(f(2))});
    const double moment = std::max({std::abs(f(3)), std::abs(f(4)), std::abs(f(5))});
    for (int j = 0; j < 6; ++j) {
      EXPECT_LT(std::abs(r.excitation(j) - f(j)), 1e-9 * (j < 3 ? force : moment))
          << "mode " << j << " w " << w << " heading " << heading_deg << " U " << speed;
    }
  }
}

}  // namespace
