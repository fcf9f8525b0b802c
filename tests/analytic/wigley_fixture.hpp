#pragma once
// The Wigley I model of Journée (1992) used by the strip-theory and sectional-load tests:
// L = 3 m, B = 0.3 m, T = 0.1875 m, 21 stations × 21 points.

#include "seaway/engine/vessel/vessel_file.hpp"

namespace seaway::test {

/// Journée's Wigley I model as the vessel file would give it.
inline engine::VesselSpec wigley_spec(double roll_linear = 0.0) {
  engine::VesselSpec spec;
  spec.wigley = {3.0, 0.3, 0.1875, 0.3, 0.2, 0.0, 1.0};  // Journée's Wigley I model
  spec.stations = 21;
  spec.points = 21;
  spec.kg = 0.12;
  spec.kxx = 0.105;
  spec.kyy = 0.75;
  spec.kzz = 0.75;
  spec.roll_linear = roll_linear;
  return spec;
}

inline engine::Vessel wigley_vessel(double roll_linear = 0.0) {
  return engine::build_vessel(wigley_spec(roll_linear));
}

}  // namespace seaway::test
