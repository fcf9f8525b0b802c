#include "section_input.hpp"

#include "seaway/engine/geometry/lewis_section.hpp"
#include "seaway/engine/vessel/offsets_table.hpp"
#include "seaway/kernels/error.hpp"
#include "seaway/kernels/parse.hpp"

namespace seaway::cli {

void SectionOptions::add_to(CLI::App& command) {
  command.add_option("--semicircle", semicircle, "semicircle of radius R [m]");
  command.add_option("--lewis", lewis, "Lewis form B,T,SIGMA: breadth [m], draft [m], area coefficient [-]");
  command.add_option("--offsets", offsets, "offsets CSV (x,y,z; docs/hull_and_hydrostatics.md)");
  command.add_option("--station", station, "x of the station in the offsets file [m]");
  command.add_option("--panels", panels, "panels on each half of the section")->capture_default_str();
}

engine::SectionContour SectionOptions::contour() const {
  if (panels < 4 || panels > 400) {
    throw InputError({}, "--panels", std::to_string(panels), "out of range", "4 <= panels <= 400");
  }
  const int given = (semicircle.empty() ? 0 : 1) + (lewis.empty() ? 0 : 1) + (offsets.empty() ? 0 : 1);
  if (given != 1) {
    throw InputError({}, "--semicircle/--lewis/--offsets", std::to_string(given) + " given", "need exactly one section",
                     "one of --semicircle R, --lewis B,T,SIGMA, --offsets FILE --station X");
  }
  if (!semicircle.empty()) {
    const double radius = kernels::parse_number(semicircle, "--semicircle", "0 < R m");
    return engine::semicircle_contour(radius, panels, "--semicircle");
  }
  if (!lewis.empty()) {
    const auto v = kernels::parse_number_list(lewis, "--lewis", 3, 3, "B,T,SIGMA (m, m, -)");
    return engine::lewis_contour(engine::lewis_coefficients(v[0], v[1], v[2], "--lewis"), panels);
  }
  if (station.empty()) {
    throw InputError({}, "--station", "", "missing with --offsets", "the x of a station in the file [m]");
  }
  const auto table = engine::read_offsets(offsets);
  const double x = kernels::parse_number(station, "--station", "x of a station [m]");
  return engine::wetted_contour(engine::find_station(table, x, "--station").contour);
}

}  // namespace seaway::cli
