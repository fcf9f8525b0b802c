#include "seaway/engine/geometry/lewis_section.hpp"

#include <cmath>
#include <numbers>

#include "seaway/kernels/error.hpp"

namespace seaway::engine {

SigmaRange lewis_sigma_range(double h0) {
  constexpr double pi = std::numbers::pi;
  SigmaRange range;
  range.min = h0 <= 1.0 ? 3.0 * pi / 32.0 * (2.0 - h0) : 3.0 * pi / 32.0 * (2.0 - 1.0 / h0);
  range.max = pi / 32.0 * (10.0 + h0 + 1.0 / h0);
  return range;
}

LewisCoefficients lewis_coefficients(double breadth, double draft, double sigma, const std::string& key) {
  const std::string value = format_value(breadth) + "," + format_value(draft) + "," + format_value(sigma);
  if (!(breadth > 0.0) || !(draft > 0.0)) {
    throw InputError({}, key, value, "breadth and draft must be positive", "B > 0 m, T > 0 m");
  }
  const double h0 = breadth / (2.0 * draft);
  const auto range = lewis_sigma_range(h0);
  if (!(sigma > range.min && sigma < range.max)) {
    throw InputError(
        {}, key, value, "no conventional Lewis form for this area coefficient",
        format_value(range.min) + " < sigma < " + format_value(range.max) + " for B/(2T) = " + format_value(h0));
  }
  constexpr double pi = std::numbers::pi;
  const double ratio = (h0 - 1.0) / (h0 + 1.0);
  const double c1 = 3.0 + 4.0 * sigma / pi + (1.0 - 4.0 * sigma / pi) * ratio * ratio;
  LewisCoefficients out;
  out.a3 = (-c1 + 3.0 + std::sqrt(9.0 - 2.0 * c1)) / c1;
  out.a1 = ratio * (out.a3 + 1.0);
  out.scale = 0.5 * breadth / (1.0 + out.a1 + out.a3);
  return out;
}

SectionContour lewis_contour(const LewisCoefficients& c, int segments) {
  SectionContour contour;
  for (int idx = 0; idx <= segments; ++idx) {
    const double theta = 0.5 * std::numbers::pi * idx / segments;
    const double y = c.scale * ((1.0 + c.a1) * std::sin(theta) - c.a3 * std::sin(3.0 * theta));
    const double z = idx == segments ? 0.0 : -c.scale * ((1.0 - c.a1) * std::cos(theta) + c.a3 * std::cos(3.0 * theta));
    contour.points.push_back({idx == 0 ? 0.0 : y, z});
  }
  return contour;
}

}  // namespace seaway::engine
