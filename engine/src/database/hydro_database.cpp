#include "seaway/engine/database/hydro_database.hpp"

namespace seaway::engine {

std::vector<double> HydroDatabase::damping_entry(std::size_t i, std::size_t j) const {
  std::vector<double> out;
  out.reserve(damping.size());
  for (const auto& matrix : damping) out.push_back(matrix(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
  return out;
}

std::vector<double> HydroDatabase::added_mass_entry(std::size_t i, std::size_t j) const {
  std::vector<double> out;
  out.reserve(added_mass.size());
  for (const auto& matrix : added_mass) {
    out.push_back(matrix(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
  }
  return out;
}

}  // namespace seaway::engine
