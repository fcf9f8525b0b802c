#pragma once
// The vessel reader on a parsed TOML table (engine-internal: toml++ stays out of the public headers). The vessel
// file (read_vessel_file) and the inline [vessel.*] tables of a campaign file (campaign_file.cpp) both use it.
#include <toml++/toml.h>

#include <string>

#include "seaway/engine/vessel/vessel_file.hpp"

namespace seaway::engine {

/// Reads and validates the vessel tables of `root` ([hull], [mass], …, each a sub-table), naming `file` and the
/// tables' lines in messages (InputError as read_vessel_file); a relative hull.file resolves against `file`'s
/// directory.
[[nodiscard]] VesselSpec read_vessel_table(const toml::table& root, const std::string& file);

}  // namespace seaway::engine
