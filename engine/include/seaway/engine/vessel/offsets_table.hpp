#pragma once
/// \file
/// Hull offsets from a CSV file (format in docs/hull_and_hydrostatics.md):
///
///     # x [m] from midship, positive forward; y half-breadth [m] >= 0; z [m] up from the design waterline
///     x,y,z
///     -50,0,-6        <- first station, keel
///     -50,4.1,-5.5
///     -50,5,0
///     -50,5,2         <- deck
///     0,0,-6          <- next station
///     ...
///
/// Rows with the same x form one station, listed from keel to deck; stations in increasing x.

#include <string>
#include <vector>

#include "seaway/engine/geometry/section_contour.hpp"

namespace seaway::engine {

/// One station of an offsets table.
struct Station {
  double x = 0.0;          ///< longitudinal position, positive forward of midship [m]
  SectionContour contour;  ///< half contour, keel to deck
  int first_line = 0;      ///< source line of its first point, for messages
};

/// A validated offsets table.
struct OffsetsTable {
  std::string file;               ///< the file read, for messages
  std::vector<Station> stations;  ///< in increasing x
};

/// Reads and validates an offsets CSV: columns x, y, z; every contour checked by validate_contour();
/// stations in increasing x, at least two. Throws InputError with file:line.
[[nodiscard]] OffsetsTable read_offsets(const std::string& path);

/// The station at `x` [m] (within 1e-6 m). Throws InputError naming `key`: "station outside the hull" if x is
/// beyond the first or last station, "no station at this x" otherwise.
[[nodiscard]] const Station& find_station(const OffsetsTable& table, double x, const std::string& key);

/// The section at `x` [m]: the station itself within 1e-6 m, otherwise the linear blend (1 − t) P0 + t P1,
/// t = (x − x0)/(x1 − x0), of the two stations either side: point by point when both have the same number of
/// points (a ruled surface between corresponding points: keel to keel, chine to chine, deck to deck), else with
/// both half contours resampled at common normalised girth positions (the union of both contours' vertices; a
/// corner at different girth positions is then cut). The blend is checked by validate_contour(). Throws
/// InputError "station outside the hull" (naming `key`) beyond the first or last station.
[[nodiscard]] Station station_at(const OffsetsTable& table, double x, const std::string& key);

}  // namespace seaway::engine
