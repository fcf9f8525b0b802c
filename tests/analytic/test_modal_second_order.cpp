#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <numbers>
#include "seaway/engine/modal/modal_model.hpp"
#include "test_modal_fixture.hpp"
using namespace seaway;
TEST(Scratch, Frozen) {
  const auto vessel = test::merchant_vessel();
  engine::ModalSimulatorOptions o1, o2;
  o2.fk_instantaneous = true;
  const engine::ModalSimulator d(vessel, 0.0, o1), f(vessel, 0.0, o2);
  const double pi = std::numbers::pi;
  for (double a : {0.01, 1.0, 2.0}) {
    for (double roll : {0.0, 0.1}) {
      for (double ph : {0.0, 1.0, 2.0, 3.0}) {
        std::array<double, 6> pose{0, 0, 0, roll, 0, 0};
        const auto r0 = d.restoring_load(pose, a, 0.6, pi / 2, ph, true);
        const auto r1 = f.restoring_load(pose, a, 0.6, pi / 2, ph, true);
        std::printf("a %.2f roll %.2f ph %.1f  default fy %10.4g fz %10.4g mx %10.4g | fk fy %10.4g fz %10.4g mx %10.4g\n", a, roll, ph,
                    r0[1], r0[2], r0[3], r1[1], r1[2], r1[3]);
      }
    }
  }
}
