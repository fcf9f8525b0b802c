#pragma once
/// \file
/// Plain row structs of the campaign database (docs/db_schema.md). No engine types.

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace seaway::db {

/// The campaign: one row per database.
struct CampaignRow {
  std::string name;
  std::string input_text;    ///< the full campaign input, as read
  std::string input_hash;    ///< hex digest of the input (and anything else that defines results)
  std::string code_version;  ///< seaway version that created the database
  std::uint64_t seed = 0;    ///< campaign seed (Philox key)
};

/// One condition: a sea state × heading × speed.
struct ConditionRow {
  std::int64_t condition_id = 0;
  double hs = 0;           ///< [m]
  double tp = 0;           ///< [s]
  double tz = 0;           ///< [s]
  double heading_deg = 0;  ///< [deg], DESIGN §3 convention
  double speed_mps = 0;    ///< [m/s]
  double probability = 0;  ///< long-term weight [-]
  std::string spectrum;    ///< description of the spectrum
  std::int64_t realizations = 0;
};

/// Status of one realization.
enum class RealizationStatus { pending, done, failed };

/// Per-response statistics of one realization.
struct StatisticRow {
  std::string response;
  double max = 0, min = 0, mean = 0, std_dev = 0, skewness = 0, kurtosis = 0;
  std::int64_t upcrossings = 0;
  double damage = 0;  ///< Miner damage over the record [-]
};

/// The peaks of one response (schema v2): the global maxima between successive up-crossings [unit].
struct PeakRow {
  std::string response;
  std::vector<double> peaks;
};

/// A saved time series of one response (schema v2, `--save-series`).
struct SeriesRow {
  std::string response;
  double dt = 0;                ///< sample interval [s]
  std::vector<double> samples;  ///< from t = 0 [unit]
};

/// One cell of a range–mean rainflow histogram.
struct HistogramRow {
  std::string response;
  std::int64_t range_bin = 0, mean_bin = 0;
  double range_lo = 0, range_hi = 0, mean_lo = 0, mean_hi = 0;
  double count = 0;  ///< cycles (half cycles count ½)
};

/// Everything one realization writes, committed in one transaction.
struct RealizationRecord {
  std::int64_t condition_id = 0;
  std::int64_t realization_index = 0;
  RealizationStatus status = RealizationStatus::done;
  double wall_time_s = 0;
  std::string host;
  std::string failure_reason;  ///< empty unless failed
  std::string replay_command;  ///< the command that replays exactly this realization
  std::vector<StatisticRow> statistics;
  std::vector<HistogramRow> histogram;
  std::vector<SeriesRow> series;  ///< saved series (usually empty)
  std::vector<PeakRow> peaks;     ///< per response
};

/// One value of a result table row (integer, real or text).
using Value = std::variant<std::int64_t, double, std::string>;

/// The rows of one result table, replacing what the table held.
struct TableRows {
  std::string table;
  std::vector<std::string> columns;
  std::vector<std::vector<Value>> rows;
};

/// A (condition, realization) task key.
struct TaskKey {
  std::int64_t condition_id = 0;
  std::int64_t realization_index = 0;
  friend bool operator==(const TaskKey&, const TaskKey&) = default;
};

/// One entry of the hydrodynamic cache (hydro_cache): a blob keyed by the hash of everything it was built from.
struct HydroCacheRow {
  std::string input_hash;              ///< FNV-1a 64 of key_text, 16 hex digits
  std::string kind;                    ///< what the payload holds, e.g. "modal_sections"
  std::string key_text;                ///< the key in full (compared on read, so a hash collision is a miss)
  std::int64_t format_version = 0;     ///< the payload's layout version
  std::string checksum;                ///< FNV-1a 64 of the payload's body, as in the payload's trailer
  std::vector<unsigned char> payload;  ///< the blob
  double wall_time_s = 0;              ///< time the build took [s]
};

}  // namespace seaway::db
