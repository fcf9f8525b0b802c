// The twin's free decay by the inverse Fourier transform of its transfer function (modal_decay.hpp,
// docs/time_domain.md "Modal simulator: free decays").

#include "seaway/engine/modal/modal_decay.hpp"

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <numbers>

#include <tbb/parallel_for.h>
#include <boost/math/interpolators/cardinal_cubic_b_spline.hpp>

#include "seaway/kernels/error.hpp"

namespace seaway::engine {

namespace {

using Complex = std::complex<double>;

// S(ω) from the twin's radiation coefficients A, B (as response() returns them) and the constant parts.
Matrix6cd assemble(const ModalSections& sections, double omega, Matrix6d a, const Matrix6d& b_radiation) {
  // response() adds the constant surge added mass to A11; mass() holds it already.
  a(0, 0) -= sections.options().surge_added_mass_fraction * sections.vessel().mass.mass;
  Matrix6d b = b_radiation + sections.restraint_damping();
  // The twin spreads the viscous roll damping over the stations by the mass per length (its station sum).
  double spread = 0;
  for (const auto& s : sections.stations()) spread += s.weight * s.mass;
  b(3, 3) += sections.roll_damping_linear() * spread / sections.vessel().mass.mass;
  const Matrix6d c = sections.restoring() + sections.restraint_stiffness(0.0);
  return -omega * omega * (sections.mass() + a).cast<Complex>() + Complex(0.0, omega) * b.cast<Complex>() +
         c.cast<Complex>();
}

}  // namespace

Matrix6cd modal_system(const ModalSections& sections, double omega) {
  const auto r = sections.response(omega, std::numbers::pi, 0.0);
  return assemble(sections, omega, r.added_mass, r.damping);
}

TwinFreeDecay::TwinFreeDecay(const ModalSections& sections, const FreeDecayOptions& options) {
  if (!(options.d_omega > 0.0)) {
    throw InputError({}, "d_omega", format_value(options.d_omega), "not positive", "d_omega > 0 rad/s");
  }
  if (!(options.coefficient_step > 0.0)) {
    throw InputError({}, "coefficient_step", format_value(options.coefficient_step), "not positive",
                     "coefficient_step > 0 rad/s");
  }
  if (!(options.omega_max >= 0.0)) {
    throw InputError({}, "omega_max", format_value(options.omega_max), "negative", "omega_max >= 0 rad/s");
  }
  const double top = options.omega_max > 0.0 ? options.omega_max : sections.grid().back();
  const auto panels = static_cast<std::size_t>(std::ceil(top / options.d_omega));
  step_ = top / double(panels);
  holding_ = sections.restoring() + sections.restraint_stiffness(0.0);
  // Exact A, B every `coefficient_step` from ω = coefficient_step to past the top (each solve in its slot),
  // splined as ω²A and ωB with the node (0, 0): they vanish at ω = 0 and stay smooth there, where the 2D
  // heave a'33 grows like ln(1/ω).
  const double coarse = options.coefficient_step;
  const auto solves = static_cast<std::size_t>(std::ceil(top / coarse)) + 1;
  std::vector<Matrix6d> a(solves + 1, Matrix6d::Zero()), b(solves + 1, Matrix6d::Zero());
  tbb::parallel_for(std::size_t(1), solves + 1, [&](std::size_t i) {
    const double w = coarse * double(i);
    const auto r = sections.response(w, std::numbers::pi, 0.0);
    a[i] = w * w * r.added_mass, b[i] = w * r.damping;
  });
  std::array<std::array<boost::math::interpolators::cardinal_cubic_b_spline<double>, 36>, 2> splines;
  std::vector<double> values(solves + 1);
  for (int e = 0; e < 36; ++e) {
    for (int which = 0; which < 2; ++which) {
      for (std::size_t i = 0; i <= solves; ++i) values[i] = (which == 0 ? a[i] : b[i])(e / 6, e % 6);
      splines[std::size_t(which)][std::size_t(e)] =
          boost::math::interpolators::cardinal_cubic_b_spline<double>(values.data(), values.size(), 0.0, coarse);
    }
  }
  h_.resize(panels);
  tbb::parallel_for(std::size_t(0), panels, [&](std::size_t j) {
    const double w = step_ * double(j + 1);
    Matrix6d aw, bw;
    for (int e = 0; e < 36; ++e) {
      aw(e / 6, e % 6) = splines[0][std::size_t(e)](w) / (w * w);
      bw(e / 6, e % 6) = splines[1][std::size_t(e)](w) / w;
    }
    h_[j] = assemble(sections, w, aw, bw).inverse();
  });
}

std::vector<Vector6d> TwinFreeDecay::decay(const Vector6d& x0, double dt, std::size_t samples) const {
  if (!(dt > 0.0)) throw InputError({}, "dt", format_value(dt), "not positive", "dt > 0 s");
  if (samples == 0) throw InputError({}, "samples", "0", "no samples", ">= 1");
  const std::size_t panels = h_.size();
  const double h = step_, top = step_ * double(panels);
  // The holding force F0 = S(0) x0 (A, B drop out at ω = 0 at zero speed), and G(ω) = −Im[H(ω)] F0 / ω at
  // the nodes; G(0) ≈ G(dω) (its limit C⁻¹B(0)x0 is approached linearly, the first panel's error is O(dω² G′)).
  const Vector6cd f0 = (holding_ * x0).cast<Complex>();
  std::vector<Vector6d> g(panels + 1);
  for (std::size_t j = 1; j <= panels; ++j) g[j] = -(h_[j - 1] * f0).imag() / (h * double(j));
  g[0] = g[1];
  // Filon's rule for G piecewise linear: ∫_a^b G cos ωt dω = [G sin ωt / t]_a^b + (G_b − G_a)(cos bt − cos at)/(h t²),
  // the first term telescoping over the panels and the second written as −2 sin(mt) sin(ht/2) (G_b − G_a)/(h t²).
  std::vector<Vector6d> out(samples);
  tbb::parallel_for(std::size_t(0), samples, [&](std::size_t n) {
    const double t = dt * double(n);
    Vector6d sum = Vector6d::Zero();
    if (n == 0) {
      for (std::size_t j = 1; j <= panels; ++j) sum += 0.5 * h * (g[j - 1] + g[j]);
    } else {
      sum = g[panels] * std::sin(top * t) / t;
      const double factor = -2.0 * std::sin(0.5 * h * t) / (h * t * t);
      for (std::size_t j = 1; j <= panels; ++j) {
        sum += factor * std::sin((double(j) - 0.5) * h * t) * (g[j] - g[j - 1]);
      }
    }
    out[n] = (2.0 / std::numbers::pi) * sum;
  });
  return out;
}

}  // namespace seaway::engine
