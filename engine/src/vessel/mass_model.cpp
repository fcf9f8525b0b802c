#include "seaway/engine/vessel/mass_model.hpp"

#include <Eigen/Dense>
#include <algorithm>

#include "seaway/kernels/error.hpp"

namespace seaway::engine {

WeightDistribution default_weight_distribution(const std::vector<double>& x, const MassModel& mass) {
  // Trapezoidal weights w_i, so that ∫ f dx = Σ w_i f_i exactly as elsewhere.
  const std::size_t n = x.size();
  std::vector<double> w(n, 0.0);
  for (std::size_t idx = 1; idx < n; ++idx) {
    w[idx - 1] += 0.5 * (x[idx] - x[idx - 1]);
    w[idx] += 0.5 * (x[idx] - x[idx - 1]);
  }
  // Moments Σ w x^p for p = 0..4, then the 3×3 system for (a, b, c).
  double moment[5] = {0, 0, 0, 0, 0};
  for (std::size_t idx = 0; idx < n; ++idx) {
    double power = 1.0;
    for (double& m : moment) {
      m += w[idx] * power;
      power *= x[idx];
    }
  }
  Eigen::Matrix3d system;
  system << moment[0], moment[1], moment[2], moment[1], moment[2], moment[3], moment[2], moment[3], moment[4];
  const double second = mass.mass * (mass.kyy * mass.kyy + mass.lcg * mass.lcg);
  const Eigen::Vector3d rhs(mass.mass, mass.mass * mass.lcg, second);
  const Eigen::Vector3d c = system.fullPivLu().solve(rhs);
  WeightDistribution out;
  out.x = x;
  for (double xs : x) {
    const double m = c(0) + c(1) * xs + c(2) * xs * xs;
    if (m < -1e-12 * mass.mass) {
      throw InputError("mass.kyy = " + format_value(mass.kyy) +
                       ": no non-negative weight distribution a + b x + c x^2 reproduces it with this LCG; give a "
                       "kyy nearer 0.25 L");
    }
    out.mass.push_back(std::max(m, 0.0));
  }
  return out;
}

WeightDistribution table_weight_distribution(const std::vector<double>& x, const std::vector<WeightItem>& items,
                                             double total_mass) {
  const std::size_t n = x.size();
  std::vector<double> lumped(n, 0.0), w(n, 0.0);
  double table_mass = 0.0;
  for (const auto& item : items) table_mass += item.mass;
  const double scale = table_mass > 0.0 ? total_mass / table_mass : 0.0;
  for (std::size_t i = 1; i < n; ++i) {
    const double x0 = x[i - 1], x1 = x[i], h = x1 - x0;
    w[i - 1] += 0.5 * h;
    w[i] += 0.5 * h;
    for (const auto& item : items) {
      const double l = std::max(item.x_from, x0), r = std::min(item.x_to, x1);
      if (!(r > l)) continue;
      const double q = scale * item.mass / (item.x_to - item.x_from);
      // ∫_l^r of the rising hat (x − x0)/h (station i) and the falling one (x1 − x)/h (station i − 1).
      lumped[i] += q * ((r - x0) * (r - x0) - (l - x0) * (l - x0)) / (2.0 * h);
      lumped[i - 1] += q * ((x1 - l) * (x1 - l) - (x1 - r) * (x1 - r)) / (2.0 * h);
    }
  }
  WeightDistribution out;
  out.x = x;
  for (std::size_t i = 0; i < n; ++i) out.mass.push_back(w[i] > 0.0 ? lumped[i] / w[i] : 0.0);
  return out;
}

WeightDistribution weight_distribution(const std::vector<double>& x, const Vessel& vessel) {
  if (vessel.weights.empty()) return default_weight_distribution(x, vessel.mass);
  return table_weight_distribution(x, vessel.weights, vessel.mass.mass);
}

}  // namespace seaway::engine
