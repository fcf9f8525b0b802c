#pragma once
/// \file
/// WAMIT low-order geometry files (.gdf; WAMIT User Manual §6.1) and their cutting into stations.
///
///     line 1: a title
///     line 2: ULEN GRAV          (length scale [m], gravity [m/s²])
///     line 3: ISX ISY            (0/1: symmetry about x = 0 and y = 0)
///     line 4: NPAN [IGDEF]       (panel count; IGDEF = 0 or absent: flat quadrilaterals)
///     then 4 vertices (x y z) per panel, 12 numbers each, in any line layout.
/// Coordinates: x forward, y to port, z up from the waterline (WAMIT's body frame, the frame of DESIGN §3).

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "seaway/engine/vessel/hull.hpp"

namespace seaway::engine {

/// A quadrilateral panel mesh of the wetted hull.
struct GdfMesh {
  std::string file;                                    ///< the file read
  double ulen = 1.0;                                   ///< length scale [m]
  double grav = 9.80665;                               ///< gravity [m/s²]
  bool symmetric_x = false;                            ///< ISX = 1: only x ≥ 0 (or one half) given
  bool symmetric_y = false;                            ///< ISY = 1: only one side of y = 0 given
  std::vector<std::array<Eigen::Vector3d, 4>> panels;  ///< vertices [m]
};

/// Reads a GDF file. Throws InputError with file:line for a bad header (each of lines 2-4 must hold its numbers,
/// ISX/ISY 0 or 1, NPAN > 0, IGDEF 0) or too few vertex numbers.
[[nodiscard]] GdfMesh read_gdf(const std::string& path);

/// The hull of a mesh: `stations` equally spaced stations between the mesh's x extremes (ends inset by half a
/// spacing), each the port half contour where the plane x = const cuts the panels, keel to waterline.
/// Throws InputError if a station's cut does not form one chain from the centre plane to the waterline.
[[nodiscard]] Hull gdf_hull(const GdfMesh& mesh, int stations);

}  // namespace seaway::engine
