#pragma once
/// \file
/// The longitudinal weight distribution for sectional loads (DESIGN §5).

#include <vector>

#include "seaway/engine/vessel/vessel.hpp"

namespace seaway::engine {

/// Mass per unit length at the stations; z_G and the roll radius are the ship's (uniform).
struct WeightDistribution {
  std::vector<double> x;     ///< station positions [m]
  std::vector<double> mass;  ///< mass per unit length m(x) [kg/m]
};

/// The default distribution m(x) = a + b x + c x² whose trapezoidal integrals over the stations reproduce
/// the total mass, the LCG and the pitch radius of gyration kyy exactly:
/// ∫ m = M, ∫ x m = M·LCG, ∫ (x − LCG)² m = M kyy². Throws InputError if it would be negative somewhere
/// (kyy too large or too small for the hull length).
[[nodiscard]] WeightDistribution default_weight_distribution(const std::vector<double>& x, const MassModel& mass);

/// The weight table lumped on the stations `x` by the linear hat functions of the station grid, scaled to
/// `total_mass` [kg]: station i gets M_i = s ∫ q(x) φ_i(x) dx (q the blocks' uniform densities, s = total/Σ mass),
/// and m_i = M_i / w_i with the trapezoidal weight w_i. Since Σ φ_i = 1 and Σ x_i φ_i = x on the station span,
/// the trapezoidal ∫ m dx and ∫ x m dx equal the scaled table's mass and first moment exactly.
[[nodiscard]] WeightDistribution table_weight_distribution(const std::vector<double>& x,
                                                           const std::vector<WeightItem>& items, double total_mass);

/// The vessel's distribution at stations `x`: the weight table's if the vessel file gives one, else the default.
[[nodiscard]] WeightDistribution weight_distribution(const std::vector<double>& x, const Vessel& vessel);

}  // namespace seaway::engine
