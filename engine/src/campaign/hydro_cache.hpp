#pragma once
// The hydrodynamic cache of a campaign run (internal to the campaign layer; DESIGN §10–§11, docs/campaigns.md
// "Hydrodynamic cache"): the entries of the `hydro_cache` table read from the database before the models are
// built, and the entries built during the run, written to the database once it is open. An entry is found by
// its key text in full (modal_cache_key), and its blob is validated (format version, checksum) before use: a bad
// one is reported as a warning and rebuilt.

#include <string>
#include <vector>

#include "seaway/db/campaign_store.hpp"
#include "seaway/engine/campaign/hydro_cache.hpp"
#include "seaway/kernels/log.hpp"

namespace seaway::engine {

/// The cache entries of one run.
class HydroCache {
 public:
  /// `stored`: the entries of the database (db::read_hydro_cache); `source`: its path, for messages; `log`: where
  /// hits, builds and rejected entries are reported (may be null).
  HydroCache(std::vector<db::HydroCacheRow> stored, std::string source, kernels::Logger* log = nullptr);

  /// The entry with this key text, stored or built in this run; nullptr if none.
  [[nodiscard]] const db::HydroCacheRow* find(const std::string& key_text) const;
  /// Adds a freshly built entry (replacing one with the same key, e.g. a corrupt one).
  void add(db::HydroCacheRow row);
  /// Writes the entries built in this run to `store`; with `all`, the stored ones too (a new database that
  /// replaces the one they were read from, `--force-new`).
  void write_to(db::CampaignStore& store, bool all) const;

  /// Entries read and used / built in this run.
  [[nodiscard]] int hits() const { return hits_; }
  [[nodiscard]] int builds() const { return static_cast<int>(built_.size()); }
  void count_hit() { ++hits_; }

  [[nodiscard]] const std::string& source() const { return source_; }
  void info(const std::string& message) const;
  void warning(const std::string& message) const;

 private:
  std::vector<db::HydroCacheRow> stored_, built_;
  std::string source_;
  kernels::Logger* log_ = nullptr;
  int hits_ = 0;
};

}  // namespace seaway::engine
