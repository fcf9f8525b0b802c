#pragma once
/// \file
/// A 3D hydrodynamic database in SI units and DESIGN §3 conventions, as imported from a panel code
/// (WAMIT now; Capytaine or BEMIO readers implement the same HydroDatabaseReader interface).
///
/// Mode order: surge, sway, heave, roll, pitch, yaw (1..6 in files, 0..5 here). Rotational entries are
/// about the database's reference point (WAMIT: the body origin XBODY), not moved by the reader.
/// Units by mode pair (i, j): added mass kg, kg·m, kg·m²; damping kg/s, kg·m/s, kg·m²/s;
/// exciting force per unit wave amplitude N/m or N·m/m; stiffness N/m, N, N·m.

#include <Eigen/Core>

#include <complex>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace seaway::engine {

/// Exciting forces for one wave heading, x(t) = Re{X e^{iωt}} per unit incident amplitude at the origin.
struct ExcitingForces {
  double heading = 0;         ///< β [rad], DESIGN §3 (0 = following seas)
  std::vector<double> omega;  ///< ascending frequencies [rad/s]
  Eigen::Matrix<std::complex<double>, Eigen::Dynamic, Eigen::Dynamic> force;  ///< rows ω, columns modes [N/m, N·m/m]
};

/// Radiation coefficients, exciting forces and hydrostatics of one body.
struct HydroDatabase {
  std::string source;                                           ///< where it came from (file prefix), for messages
  std::size_t modes = 6;                                        ///< number of modes N
  double rho = 1025.0;                                          ///< water density used to dimensionalise [kg/m³]
  double g = 9.80665;                                           ///< gravity used to dimensionalise [m/s²]
  double ulen = 1.0;                                            ///< the panel code's length scale [m]
  std::vector<double> omega;                                    ///< finite frequencies, strictly ascending, > 0 [rad/s]
  std::vector<Eigen::MatrixXd> added_mass;                      ///< A(ω), N×N per frequency
  std::vector<Eigen::MatrixXd> damping;                         ///< B(ω), N×N per frequency
  std::optional<Eigen::MatrixXd> added_mass_zero;               ///< A(ω = 0) where given
  std::optional<Eigen::MatrixXd> added_mass_infinite;           ///< A(ω = ∞) where given
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> present;  ///< pairs (i, j) given in the source
  std::vector<ExcitingForces> exciting;                         ///< one entry per heading (may be empty)
  std::optional<Eigen::MatrixXd> hydrostatic_stiffness;         ///< C, N×N, where given

  /// B_ij(ω) over all frequencies, 0-based modes.
  [[nodiscard]] std::vector<double> damping_entry(std::size_t i, std::size_t j) const;
  /// A_ij(ω) over all frequencies, 0-based modes.
  [[nodiscard]] std::vector<double> added_mass_entry(std::size_t i, std::size_t j) const;
};

/// A source of hydrodynamic databases. Implementations throw InputError with file:line for malformed input.
class HydroDatabaseReader {
 public:
  virtual ~HydroDatabaseReader() = default;
  /// Reads and validates the database.
  [[nodiscard]] virtual HydroDatabase read() const = 0;
};

}  // namespace seaway::engine
