#pragma once
// The section options shared by `section2d` and `irf --section2d`: a semicircle, a Lewis form or a
// station of an offsets table.

#include <CLI/CLI.hpp>

#include <string>

#include "seaway/engine/geometry/section_contour.hpp"

namespace seaway::cli {

struct SectionOptions {
  std::string semicircle;
  std::string lewis;
  std::string offsets;
  std::string station;
  int panels = 40;

  /// Adds --semicircle, --lewis, --offsets, --station and --panels to `command`.
  void add_to(CLI::App& command);
  /// The validated contour; throws InputError naming the option.
  [[nodiscard]] engine::SectionContour contour() const;
};

}  // namespace seaway::cli
