#pragma once
// Test support: uniform numbers on (−1, 1) from the counter-based Philox generator (RealizationRng), one
// stream per `stream_id` (e.g. kernels apart from inputs), reproducible from `seed`.

#include <cstdint>

#include "seaway/kernels/rng.hpp"

namespace seaway::test {

class UniformDraw {
 public:
  UniformDraw(std::uint64_t seed, std::uint32_t stream_id) : rng_(seed, stream_id, 0) {}
  double operator()() { return 2.0 * rng_.uniform(kernels::Stream::phase, counter_++) - 1.0; }

 private:
  kernels::RealizationRng rng_;
  std::uint32_t counter_ = 0;
};

}  // namespace seaway::test
