// The modal model's diffraction (issue 14, defect 8; docs/time_domain.md "Modal model"): the wave part β_w of the
// modal amplitudes is the projection of −u_w·n tested with the radiation potentials, so the scattering force −Z β_w
// of every station is Haskind's strip-theory diffraction density h_D = −iω_e ρ ∫ ψ_j ∂φ0/∂n dl. The reference is
// STF's own per-station excitation (StripModel::station_excitation, engine/src/strip/strip_theory.cpp), an
// independent evaluation from its own close-fit solves.
//
// With the least-squares projection on N2, N3, N4 alone (seed 000 eq. 32) the heave diffraction of Wigley III in beam
// seas at the heave peak (ω = 7.25 rad/s) was 21–36 % below Haskind's at every station (the depth decay e^{kz} of
// the incident velocity, kT = 1, is lost), and the beam-sea heave RAO peak 22 % below STF's.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "seaway/engine/modal/modal_model.hpp"
#include "seaway/engine/vessel/vessel_file.hpp"

namespace {

using namespace seaway::engine;
constexpr double pi = std::numbers::pi;

Vessel wigley3() {
  return build_vessel(read_vessel_file(std::string(SEAWAY_SOURCE_DIR) + "/examples/wigley3.toml"));
}

class ModalDiffraction : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    vessel_ = new Vessel(wigley3());
    modal_ = new ModalSections(*vessel_, {});
  }
  static void TearDownTestSuite() {
    delete modal_;
    delete vessel_;
  }
  static Vessel* vessel_;
  static ModalSections* modal_;
};
Vessel* ModalDiffraction::vessel_ = nullptr;
ModalSections* ModalDiffraction::modal_ = nullptr;

// The largest |−Z β_w − h_D| over the stations and modes, relative to the largest |h_D| of that mode.
double station_diffraction_error(const ModalSections& modal, double omega, double beta, double speed,
                                 bool interpolated) {
  const double g = modal.strip().g();
  const double we = omega - omega * omega / g * speed * std::cos(beta);
  const auto exc = modal.strip().station_excitation(modal.strip().sections(we), omega, beta, speed);
  std::array<double, 3> scale{}, error{};
  for (std::size_t k = 0; k < modal.stations().size(); ++k) {
    if (modal.stations()[k].solver < 0) continue;
    const auto w = modal.wave(k, omega, beta, speed, interpolated);
    const auto z = interpolated ? modal.impedance_interpolated(k, we) : modal.impedance(k, we);
    const Vector3cd h = -z * w.beta;
    for (std::size_t j = 0; j < 3; ++j) {
      scale[j] = std::max(scale[j], std::abs(exc.diffraction[k][j]));
      error[j] = std::max(error[j], std::abs(h(Eigen::Index(j)) - exc.diffraction[k][j]));
    }
  }
  double worst = 0.0;
  for (std::size_t j = 0; j < 3; ++j) {
    if (scale[j] > 0.0) worst = std::max(worst, error[j] / scale[j]);
  }
  return worst;
}

TEST_F(ModalDiffraction, StationForceIsHaskindsDiffraction) {
  // Exact impedances and potentials: equal to round-off (measured ≤ 7e-16); those of the a', b' grid (the
  // time-domain model's): within the cubic interpolation of the potentials between grid points (measured ≤ 0.06 %;
  // linear interpolation gave 0.7 %).
  // With the least-squares projection alone: 4–33 % (heave at ω = 7.25 rad/s in beam seas 33 %).
  for (const auto& [omega, beta_deg, speed] :
       {std::tuple{7.25, 90.0, 0.0}, std::tuple{5.25, 90.0, 0.0}, std::tuple{5.0, 135.0, 0.0},
        std::tuple{6.0, 120.0, 0.6}, std::tuple{4.0, 30.0, 0.6}}) {
    const double beta = beta_deg * pi / 180.0;
    EXPECT_LT(station_diffraction_error(*modal_, omega, beta, speed, false), 1e-9)
        << "omega " << omega << " heading " << beta_deg << " U " << speed;
    EXPECT_LT(station_diffraction_error(*modal_, omega, beta, speed, true), 2e-3)
        << "omega " << omega << " heading " << beta_deg << " U " << speed;
  }
}

// The peak of |RAO| of `dof` over ω in [lo, hi] by golden-section search on the twin (interpolated impedances and
// potentials, as the time-domain model) and on STF; returns the relative difference of the peak values.
double peak_difference(const ModalSections& modal, int dof, double beta, double speed, double lo, double hi) {
  auto search = [&](auto amplitude) {
    double a = lo, b = hi;
    const double r = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int it = 0; it < 30; ++it) {
      const double c = b - r * (b - a), d = a + r * (b - a);
      if (amplitude(c) > amplitude(d)) {
        b = d;
      } else {
        a = c;
      }
    }
    return amplitude(0.5 * (a + b));
  };
  const double modal_peak = search([&](double w) { return std::abs(modal.response(w, beta, speed, true).rao(dof)); });
  const double stf_peak = search([&](double w) { return std::abs(modal.strip().response(w, beta, speed).rao(dof)); });
  return modal_peak / stf_peak - 1.0;
}

TEST_F(ModalDiffraction, RaoPeaksWithinFivePercentOfStfInBeamAndObliqueSeas) {
  // Reference: STF (Salvesen, Tuck & Faltinsen 1970) on the same stations. Measured (peak to peak; in brackets with
  // the least-squares projection alone): U = 0, beam seas heave +0.03 % (−21 %), roll −2.4 % (−4.0 %), sway −2.1 %
  // (−3.0 %), 135° roll −2.3 % (−3.0 %); U = 0.6 m/s (Fn 0.11), beam-sea heave +0.05 % (−22 %), pitch +1.1 % (+15 %),
  // 135° pitch +2.3 % (−0.3 %), 120° roll −2.6 % (−3.7 %). The rest of the roll and sway gap is the model's soft
  // sway/yaw restraints and its constant viscous roll damping (without both the RAOs at U = 0 agree to 1e-5).
  struct Peak {
    int dof;
    double beta_deg, speed, lo, hi;
  };
  const Peak peaks[] = {{2, 90.0, 0.0, 6.0, 8.5},  {3, 90.0, 0.0, 4.5, 6.0}, {1, 90.0, 0.0, 4.5, 6.5},
                        {3, 135.0, 0.0, 4.5, 6.0}, {2, 90.0, 0.6, 6.0, 8.5}, {4, 90.0, 0.6, 6.0, 8.5},
                        {4, 135.0, 0.6, 4.5, 6.5}, {3, 120.0, 0.6, 4.0, 5.5}};
  for (const auto& p : peaks) {
    const double d = peak_difference(*modal_, p.dof, p.beta_deg * pi / 180.0, p.speed, p.lo, p.hi);
    EXPECT_LT(std::abs(d), 0.05) << "dof " << p.dof << " heading " << p.beta_deg << " U " << p.speed;
  }
}

}  // namespace
