#include "seaway/engine/vessel/offsets_table.hpp"

#include <algorithm>
#include <cmath>

#include "seaway/kernels/csv.hpp"
#include "seaway/kernels/error.hpp"

namespace seaway::engine {

namespace {

void check_station_order(const OffsetsTable& table, const Station& next, std::size_t row, const kernels::CsvTable& csv,
                         std::size_t x_column) {
  if (table.stations.empty() || next.x > table.stations.back().x) return;
  InputLocation where{csv.file, csv.row_lines[row], 0};
  throw InputError(where, "x", csv.rows[row][x_column], "stations are not in increasing x",
                   "each station's rows together, stations in increasing x");
}

}  // namespace

OffsetsTable read_offsets(const std::string& path) {
  const auto csv = kernels::read_csv(path);
  const auto cx = csv.column_index("x"), cy = csv.column_index("y"), cz = csv.column_index("z");
  OffsetsTable table;
  table.file = path;
  Station current;
  std::vector<int> lines;
  auto finish = [&] {
    validate_contour(current.contour, path, lines);
    table.stations.push_back(current);
  };
  for (std::size_t row = 0; row < csv.rows.size(); ++row) {
    const double x = csv.number(row, cx), y = csv.number(row, cy), z = csv.number(row, cz);
    if (row == 0 || x != current.x) {
      if (row > 0) finish();
      current = Station{x, {}, csv.row_lines[row]};
      check_station_order(table, current, row, csv, cx);
      lines.clear();
    }
    current.contour.points.push_back({y, z});
    lines.push_back(csv.row_lines[row]);
  }
  if (!csv.rows.empty()) finish();
  if (table.stations.size() < 2) {
    throw InputError(InputLocation{path, csv.header_line, 0}, "x", std::to_string(table.stations.size()) + " stations",
                     "too few stations", "at least 2 stations");
  }
  return table;
}

const Station& find_station(const OffsetsTable& table, double x, const std::string& key) {
  const double first = table.stations.front().x, last = table.stations.back().x;
  const std::string range = format_value(first) + " <= x <= " + format_value(last) + " m";
  if (x < first - 1e-6 || x > last + 1e-6) {
    throw InputError({}, key, format_value(x), "station outside the hull", range);
  }
  for (const auto& station : table.stations) {
    if (std::abs(station.x - x) <= 1e-6) return station;
  }
  std::string list;
  for (const auto& station : table.stations) list += (list.empty() ? "" : ", ") + format_value(station.x);
  throw InputError({}, key, format_value(x), "no station at this x in " + table.file, "one of " + list + " m");
}

namespace {

/// Normalised girth (0 at the keel, 1 at the deck) of each point of a half contour; uniform if it has no length.
std::vector<double> girth_positions(const SectionContour& contour) {
  const auto& p = contour.points;
  std::vector<double> s(p.size(), 0.0);
  for (std::size_t i = 1; i < p.size(); ++i) s[i] = s[i - 1] + std::hypot(p[i].y - p[i - 1].y, p[i].z - p[i - 1].z);
  const double total = s.back();
  for (std::size_t i = 0; i < s.size(); ++i) {
    s[i] = total > 0.0 ? s[i] / total : static_cast<double>(i) / static_cast<double>(s.size() - 1);
  }
  s.back() = 1.0;
  return s;
}

/// The contour's point at normalised girth `u`, linear along its segments.
ContourPoint point_at(const SectionContour& contour, const std::vector<double>& s, double u) {
  const auto& p = contour.points;
  const auto it = std::upper_bound(s.begin(), s.end(), u);
  const std::size_t hi = std::clamp<std::size_t>(static_cast<std::size_t>(it - s.begin()), 1, s.size() - 1);
  const double span = s[hi] - s[hi - 1];
  const double t = span > 0.0 ? std::clamp((u - s[hi - 1]) / span, 0.0, 1.0) : 0.0;
  return {p[hi - 1].y + t * (p[hi].y - p[hi - 1].y), p[hi - 1].z + t * (p[hi].z - p[hi - 1].z)};
}

}  // namespace

Station station_at(const OffsetsTable& table, double x, const std::string& key) {
  const auto& stations = table.stations;
  const double first = stations.front().x, last = stations.back().x;
  if (x < first - 1e-6 || x > last + 1e-6) {
    throw InputError({}, key, format_value(x), "station outside the hull",
                     format_value(first) + " <= x <= " + format_value(last) + " m");
  }
  for (const auto& station : stations) {
    if (std::abs(station.x - x) <= 1e-6) return station;
  }
  const auto after =
      std::upper_bound(stations.begin(), stations.end(), x, [](double value, const Station& s) { return value < s.x; });
  const Station& aft = *(after - 1);
  const Station& fwd = *after;
  const double t = (x - aft.x) / (fwd.x - aft.x);
  Station out;
  out.x = x;
  out.first_line = aft.first_line;
  if (aft.contour.points.size() == fwd.contour.points.size()) {
    // Point i of one station corresponds to point i of the other: a ruled surface between them.
    for (std::size_t i = 0; i < aft.contour.points.size(); ++i) {
      const auto& p0 = aft.contour.points[i];
      const auto& p1 = fwd.contour.points[i];
      out.contour.points.push_back({(1.0 - t) * p0.y + t * p1.y, (1.0 - t) * p0.z + t * p1.z});
    }
    validate_contour(out.contour, table.file, {});
    return out;
  }
  const auto s0 = girth_positions(aft.contour), s1 = girth_positions(fwd.contour);
  std::vector<double> u(s0);
  u.insert(u.end(), s1.begin(), s1.end());
  std::sort(u.begin(), u.end());
  u.erase(std::unique(u.begin(), u.end(), [](double a, double b) { return b - a <= 1e-12; }), u.end());
  for (double v : u) {
    const auto p0 = point_at(aft.contour, s0, v), p1 = point_at(fwd.contour, s1, v);
    out.contour.points.push_back({(1.0 - t) * p0.y + t * p1.y, (1.0 - t) * p0.z + t * p1.z});
  }
  validate_contour(out.contour, table.file, {});
  return out;
}

}  // namespace seaway::engine
