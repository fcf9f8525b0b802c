// WAMIT reader spot checks against the files in tests/data/reference/wamit_sphere (values quoted from
// sphere.1 and sphere.3, dimensionalised by hand with the README's rules: A = ρ L^k Ā, B = ρ ω L^k B̄,
// X = ρ g L^m X̄, C = ρ g L^k C̄).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "seaway/engine/database/wamit_reader.hpp"
#include "seaway/kernels/error.hpp"

namespace seaway::engine {
namespace {

const std::string kSphere = std::string(SEAWAY_DATA_DIR) + "/reference/wamit_sphere/sphere";
constexpr double kRho = 1025.0, kG = 9.81;

HydroDatabase sphere(double ulen = 1.0) {
  WamitOptions options;
  options.prefix = kSphere;
  options.rho = kRho;
  options.g = kG;
  options.ulen = ulen;
  return WamitReader(options).read();
}

TEST(WamitReader, FrequencyGridFromPeriods) {
  const auto db = sphere();
  ASSERT_EQ(db.omega.size(), 420u);                                         // README: 420 finite periods
  EXPECT_NEAR(db.omega.front(), 2 * std::numbers::pi / 3.141593e2, 1e-15);  // first finite block
  EXPECT_NEAR(db.omega.back(), 2 * std::numbers::pi / 7.479981e-1, 1e-12);  // last line of sphere.1
  for (std::size_t k = 1; k < db.omega.size(); ++k) EXPECT_GT(db.omega[k], db.omega[k - 1]);
  EXPECT_TRUE(db.present.all());
}

TEST(WamitReader, ZeroAndInfiniteFrequencyRows) {
  const auto db = sphere();
  ASSERT_TRUE(db.added_mass_zero && db.added_mass_infinite);
  EXPECT_DOUBLE_EQ((*db.added_mass_zero)(0, 0), kRho * 1.308978e2);      // line 2: −1, 1, 1
  EXPECT_DOUBLE_EQ((*db.added_mass_zero)(2, 2), kRho * 2.015387e2);      // −1, 3, 3
  EXPECT_DOUBLE_EQ((*db.added_mass_infinite)(0, 0), kRho * 7.172882e1);  // 0, 1, 1
  EXPECT_DOUBLE_EQ((*db.added_mass_infinite)(2, 2), kRho * 1.308590e2);  // line 52: 0, 3, 3
  EXPECT_DOUBLE_EQ((*db.added_mass_infinite)(0, 4), kRho * 1.434187e2);  // 0, 1, 5 (k = 4, L = 1)
}

TEST(WamitReader, FiniteFrequencyValuesAndUlenScaling) {
  const double w = 2 * std::numbers::pi / 3.141593e2;
  const auto db = sphere();
  EXPECT_DOUBLE_EQ(db.added_mass[0](2, 2), kRho * 2.646304e2);  // 314.1593 s, 3, 3
  EXPECT_DOUBLE_EQ(db.damping[0](2, 2), kRho * w * 3.082726e1);
  EXPECT_DOUBLE_EQ(db.added_mass[0](3, 1), kRho * -2.617398e2);  // 4, 2: k = 4
  const auto scaled = sphere(2.0);
  EXPECT_DOUBLE_EQ(scaled.added_mass[0](2, 2), kRho * 8.0 * 2.646304e2);     // L³
  EXPECT_DOUBLE_EQ(scaled.added_mass[0](3, 1), kRho * 16.0 * -2.617398e2);   // L⁴
  EXPECT_DOUBLE_EQ(scaled.damping[0](4, 4), kRho * w * 32.0 * 1.256682e-3);  // L⁵, 5, 5
}

TEST(WamitReader, ExcitingForces) {
  const auto db = sphere();
  ASSERT_EQ(db.exciting.size(), 1u);
  const auto& x = db.exciting[0];
  EXPECT_EQ(x.heading, 0.0);
  ASSERT_EQ(x.omega.size(), 420u);
  // sphere.3 line 2: 314.1593 s, 0°, mode 1, Re 1.169741e-06, Im 3.544126e-01 (phase +90°: Re{X e^{iωt}})
  EXPECT_DOUBLE_EQ(x.force(0, 0).real(), kRho * kG * 1.169741e-6);
  EXPECT_DOUBLE_EQ(x.force(0, 0).imag(), kRho * kG * 3.544126e-1);
  EXPECT_DOUBLE_EQ(x.force(0, 2).real(), kRho * kG * 7.846609e1);  // heave ≈ C33 ζ at long waves
  const auto scaled = sphere(2.0);
  EXPECT_DOUBLE_EQ(scaled.exciting[0].force(0, 4).imag(), kRho * kG * 8.0 * 7.086258e-1);  // L³ for moments
}

TEST(WamitReader, HeadingSelection) {
  WamitOptions options;
  options.prefix = kSphere;
  options.heading = 0.0;
  EXPECT_EQ(WamitReader(options).read().exciting.size(), 1u);
  options.heading = std::numbers::pi / 2;
  try {
    (void)WamitReader(options).read();
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              "command line: --heading = 90: heading not in " + kSphere + ".3; allowed: 0 deg");
  }
}

// Hydrostatics: the README's C33/(ρg) = 78.48768 m², C44/(ρg) = C55/(ρg) = 522.9197 m⁴, written as a .hst.
TEST(WamitReader, Hydrostatics) {
  const auto dir = std::filesystem::temp_directory_path() / "seaway_wamit_hst";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(kSphere + ".1", dir / "s.1", std::filesystem::copy_options::overwrite_existing);
  {
    std::ofstream out(dir / "s.hst");
    out << "     3     3  7.848768E+01\n     4     4  5.229197E+02\n     5     5  5.229197E+02\n";
  }
  WamitOptions options;
  options.prefix = (dir / "s").string();
  options.rho = kRho;
  options.g = kG;
  options.ulen = 2.0;
  const auto db = WamitReader(options).read();
  ASSERT_TRUE(db.hydrostatic_stiffness);
  EXPECT_DOUBLE_EQ((*db.hydrostatic_stiffness)(2, 2), kRho * kG * 4.0 * 78.48768);   // L²
  EXPECT_DOUBLE_EQ((*db.hydrostatic_stiffness)(3, 3), kRho * kG * 16.0 * 522.9197);  // L⁴
  EXPECT_EQ((*db.hydrostatic_stiffness)(0, 0), 0.0);
  EXPECT_TRUE(db.exciting.empty());  // no s.3
  std::filesystem::remove_all(dir);
}

TEST(WamitReader, RejectsNonPositiveDensity) {
  WamitOptions options;
  options.prefix = kSphere;
  options.rho = 0;
  EXPECT_THROW(WamitReader{options}, InputError);
}

}  // namespace
}  // namespace seaway::engine
