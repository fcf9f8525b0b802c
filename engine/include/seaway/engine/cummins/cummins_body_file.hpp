#pragma once
/// \file
/// The body file of the global Cummins model (`seaway simulate --wamit PREFIX --mass-file FILE`,
/// docs/time_domain.md "Body file"). One `key values…` per line, `#` starts a comment, SI units, all about
/// the database's reference point (WAMIT XBODY) with the centre of mass on it:
///
///     modes heave pitch          # active modes: surge sway heave roll pitch yaw (required)
///     mass 267900                # m [kg] (required)
///     inertia 1e6 2e6 2e6        # Ixx Iyy Izz [kg·m²] (required when a rotation is active)
///     stiffness 3 3 7.89e5       # C_ij, modes 1..6 [N/m, N, N·m]; repeatable; adds to PREFIX.hst
///     damping 3 3 1.0e4          # extra linear viscous damping B_ij [N·s/m, N·s, N·m·s]; repeatable

#include <string>

#include "seaway/engine/cummins/cummins_model.hpp"
#include "seaway/engine/database/hydro_database.hpp"

namespace seaway::engine {

/// Reads FILE into a CumminsBody; C starts from the database's hydrostatic stiffness when it has one.
/// Throws InputError `FILE:line: key = value: problem; allowed: …` for an unknown key, a non-numeric or
/// non-finite value, a mode index outside 1..6, a non-positive mass or inertia, a missing `modes`/`mass`,
/// or an active mode with zero restoring and inertia; InputError naming the file when it cannot be opened.
[[nodiscard]] CumminsBody read_cummins_body(const std::string& path, const HydroDatabase& db);

}  // namespace seaway::engine
