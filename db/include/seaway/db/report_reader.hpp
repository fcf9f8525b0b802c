#pragma once
/// \file
/// The report tables of a campaign database (docs/campaigns.md "Report"): each a query over the schema of
/// docs/db_schema.md, read as named columns of cells. Formatting is the caller's.

#include <string>
#include <vector>

#include "seaway/db/campaign_store.hpp"

namespace seaway::db {

/// One cell of a report table.
struct ReportCell {
  bool is_null = true;
  std::string text;  ///< SQLite's text of the value ("" for NULL)
  double real = 0;   ///< the value read as a double (full precision; SQLite's text keeps 15 digits)
};

/// The rows of one report table.
struct ReportRows {
  std::vector<std::string> columns;
  std::vector<std::vector<ReportCell>> rows;
};

/// The report tables, in report order: summary, conditions, fits, events, events_by_heading, events_long_term,
/// long_term, operability_limits, operability, failures.
[[nodiscard]] const std::vector<std::string>& report_table_names();

/// Reads the report table `name` (one of report_table_names()) from `store`. Throws StorageError for an
/// unknown name or an unreadable database.
[[nodiscard]] ReportRows read_report_table(CampaignStore& store, const std::string& name);

}  // namespace seaway::db
