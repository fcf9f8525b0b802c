#pragma once
// The campaign key table with its bindings (internal to the campaign layer; campaign.hpp has the public rows):
// each key names the field of the spec it sets, its default as a typed value (the documented default text is
// written from it) and its range, so the parser (campaign_file.cpp) is driven by the table and no default is
// written twice.
#include <toml++/toml.h>

#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "seaway/engine/campaign/campaign.hpp"

namespace seaway::engine::detail {

/// How a key sets its field of a `Spec` (CampaignSpec, or the element of an array of tables: SeaStateSpec,
/// FatigueSpec, CriterionSpec).
template <class Spec>
struct KeySetter {
  std::function<void(Spec&)> set_default;             ///< empty when the key has no default value
  std::function<void(Spec&, const toml::node&)> set;  ///< from a node the walk has validated
};

/// The field a key sets; none for tables and arrays of tables.
using KeyBinding = std::variant<std::monostate, KeySetter<CampaignSpec>, KeySetter<SeaStateSpec>,
                                KeySetter<FatigueSpec>, KeySetter<CriterionSpec>>;

/// One row of the key table.
struct KeyRow {
  CampaignKey key;
  KeyBinding binding;
};

/// Every key in documentation order.
[[nodiscard]] const std::vector<KeyRow>& campaign_key_rows();

/// The key `path` (e.g. "simulation.duration", "seas.states[].hs"); nullptr if none.
[[nodiscard]] const KeyRow* find_key_row(const std::string& path);

}  // namespace seaway::engine::detail
