#pragma once
/// \file
/// The key of the hydrodynamic cache of a campaign run (DESIGN §10–§11, docs/campaigns.md "Hydrodynamic cache"):
/// an entry of the database's `hydro_cache` table is found by its key text in full (its hash is the table's key).
/// The cache itself (engine/src/campaign/hydro_cache.hpp) is internal to the runner.

#include <string>

#include "seaway/engine/vessel/vessel_file.hpp"
#include "seaway/engine/campaign/campaign.hpp"
#include "seaway/engine/modal/modal_model.hpp"

namespace seaway::engine {

/// The key of the strip modal model of `spec`'s vessel (`vessel`, as campaign_vessel_spec() gives it) at the time
/// step dt [s] with `model` options: the vessel file's text (or the inline tables'), the hull file it names (offsets
/// CSV or GDF), the options, dt, modal_build_version and modal_cache_format, as text (the hash of which keys the
/// hydro_cache table). The speed is not part of it: nothing stored depends on the speed.
[[nodiscard]] std::string modal_cache_key(const CampaignSpec& spec, const VesselSpec& vessel, double dt,
                                          const ModalOptions& model);

}  // namespace seaway::engine
