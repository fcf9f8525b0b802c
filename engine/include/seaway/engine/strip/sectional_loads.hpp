#pragma once
/// \file
/// Wave-induced sectional-load RAOs at cuts along the hull (after Papanikolaou & Schellin 1992, seed 002,
/// and Salvesen, Tuck & Faltinsen 1970 §7): the internal load the aft part exerts on the part forward of
/// the cut = inertia of the forward part minus the radiation, viscous, hydrostatic and wave forces on it.
/// Moments are about the cut point on the waterline (x_cut, 0, 0); axes of DESIGN §3. Linear, per unit wave
/// amplitude; with the strip integrals of strip_theory.hpp, so the loads vanish at both ends of the hull
/// whenever the RAOs satisfy the global equations.

#include <complex>
#include <vector>

#include "seaway/engine/vessel/mass_model.hpp"
#include "seaway/engine/strip/strip_theory.hpp"

namespace seaway::engine {

/// Load RAOs at one cut, per unit wave amplitude.
struct SectionalLoad {
  double x = 0.0;                           ///< cut position [m]
  std::complex<double> vertical_shear;      ///< z force [N/m]
  std::complex<double> horizontal_shear;    ///< y force [N/m]
  std::complex<double> vertical_bending;    ///< moment about y [N·m/m]
  std::complex<double> horizontal_bending;  ///< moment about z [N·m/m]
  std::complex<double> torsion;             ///< moment about x [N·m/m]
};

/// The response and the load RAOs at `cuts` [m] for a wave ω [rad/s], heading β [rad], speed U [m/s].
struct LoadResponse {
  StripResponse response;
  std::vector<SectionalLoad> loads;
};

/// Computes the RAOs and the sectional loads. `weights` gives m(x) at the model's stations. Cuts outside
/// the hull give zero loads. If ω_e = 0 every value is NaN.
[[nodiscard]] LoadResponse sectional_loads(const StripModel& model, const Vessel& vessel,
                                           const WeightDistribution& weights, const std::vector<double>& cuts,
                                           double omega, double beta, double speed);

}  // namespace seaway::engine
