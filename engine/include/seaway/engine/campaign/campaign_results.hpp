#pragma once
/// \file
/// The results of a campaign computed from its database (DESIGN §9, issue 7 "Results"): per condition and
/// response the Monte Carlo statistics and fits next to the spectral references; the long-term exceedance
/// curves, return levels and lifetime damage with bootstrap uncertainty; operability. Written to the
/// result tables of docs/db_schema.md, replacing what they held.

#include "seaway/engine/campaign/campaign.hpp"

namespace seaway::db {
class CampaignStore;  // seaway/db/campaign_store.hpp: the store stays behind engine/src
}  // namespace seaway::db

namespace seaway::engine {

/// Computes every result table from the realizations stored in `store` (run, merge and report call it). Throws
/// StorageError when the database cannot be read or written.
void compute_results(db::CampaignStore& store, const CampaignSpec& spec);

}  // namespace seaway::engine
