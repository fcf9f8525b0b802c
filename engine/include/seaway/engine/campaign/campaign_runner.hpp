#pragma once
/// \file
/// Running a campaign (DESIGN §11, issue 7): a TBB flow graph of a source of pending (condition,
/// realization) tasks read from the database → a limiter bounding the work in flight → a parallel node
/// that draws the sea, runs the Simulator and reduces the series with a per-thread workspace → a sequencer
/// restoring task order → the single database writer. The random numbers of a realization come from
/// (seed, condition, realization) only, so the database content (apart from wall time and host) does not
/// depend on the thread count, the shard or an interruption.

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

#include "seaway/engine/campaign/campaign.hpp"
#include "seaway/engine/timedomain/simulator.hpp"
#include "seaway/kernels/log.hpp"
#include "seaway/kernels/progress.hpp"

namespace seaway::engine {

/// The simulator of a campaign's vessel at one forward speed [m/s], with the time step dt [s]. The one place
/// that chooses the hydrodynamic model (engine/src/campaign/campaign_simulators.cpp): a WAMIT database → the global
/// Cummins model; a vessel file → the strip modal-potential model.
[[nodiscard]] std::unique_ptr<Simulator> make_campaign_simulator(const CampaignSpec& spec, double speed, double dt);

class HydroCache;
/// The same, reading the strip modal model from `cache` when it holds it and adding it there when built
/// (hydro_cache.hpp; the WAMIT model is read directly: its set-up is cheap). `cache` may be null.
[[nodiscard]] std::unique_ptr<Simulator> make_campaign_simulator(const CampaignSpec& spec, double speed, double dt,
                                                                 HydroCache* cache);

/// The input hash of a campaign: FNV-1a 64 over the campaign text and the content of every file it reads.
[[nodiscard]] std::string campaign_hash(const CampaignSpec& spec);

/// One realization of a campaign: its condition (CampaignPlan::conditions index) and its index in the condition.
struct RealizationKey {
  std::int64_t condition_id = 0;
  std::int64_t realization_index = 0;
};

/// How `seaway run` runs.
struct RunOptions {
  std::string db_path;              ///< database file
  int threads = 0;                  ///< worker threads; 0 = all cores
  std::int64_t shard_index = 0;     ///< this shard, 0 ≤ index < count
  std::int64_t shard_count = 1;     ///< shards: task k (in condition-major order) belongs to k mod count
  std::optional<RealizationKey> only;  ///< rerun just this realization
  bool save_series = false;         ///< store the full series of every realization run
  bool force_new = false;           ///< discard an existing database of another campaign
  kernels::ProgressMode progress = kernels::ProgressMode::off;
  std::string campaign_file;  ///< for the replay command of failures
  std::string code_version;   ///< stored in the campaign row
  bool results = true;        ///< compute the result tables at the end (campaign_results.hpp)
  double max_db_mb = 0;       ///< database size quota [MB] (SQLite max_page_count), 0 = none
  kernels::Logger* log = nullptr;  ///< hydrodynamic cache messages (hits, builds, rejected entries); may be null
};

/// What a run did.
struct RunSummary {
  std::int64_t total = 0;   ///< realizations in this database
  std::int64_t done = 0;    ///< done in the database after the run
  std::int64_t failed = 0;  ///< failed in the database after the run
  std::int64_t ran = 0;     ///< realizations run by this invocation
  double seconds = 0;       ///< wall time of the simulations [s]
  int peak_parallel = 0;    ///< most realizations simulated at the same time
};

/// Estimated wall time of a campaign [s]: one realization of the first condition is timed. The models are read
/// from the hydrodynamic cache of the database at `db_path` where it holds them (nothing is written; "" or a
/// missing file: built), reported to `log` (may be null).
[[nodiscard]] double estimate_run_time(const CampaignSpec& spec, const CampaignPlan& plan, int threads,
                                       const std::string& db_path = "", kernels::Logger* log = nullptr);

/// Saved-series size of `realizations` realizations [MB]; InputError when it exceeds storage.series_budget_mb.
double check_series_budget(const CampaignSpec& spec, std::int64_t realizations, std::size_t outputs);

/// Runs the pending realizations of this shard (or `options.only`) and then the results (campaign_results.hpp).
/// Throws StorageError (exit 4) when the database cannot be written; everything committed stays.
RunSummary run_campaign(const CampaignSpec& spec, const CampaignPlan& plan, const RunOptions& options,
                        std::ostream& progress_out);

}  // namespace seaway::engine
