// The report tables of a campaign database (campaign_report.hpp).
#include "campaign_report.hpp"

#include <filesystem>
#include <fstream>
#include <vector>

#include "cli_common.hpp"
#include "seaway/kernels/error.hpp"

namespace seaway::cli {

namespace {

struct ReportTable {
  const char* name;
  const char* title;
  const char* sql;
};

// Every table of the report, as SQL over the schema of docs/db_schema.md.
const std::vector<ReportTable>& report_tables() {
  static const std::vector<ReportTable> tables{
      {"summary", "Campaign",
       "SELECT (SELECT name FROM campaign) AS campaign, (SELECT count(*) FROM conditions) AS conditions, "
       "(SELECT count(*) FROM realizations) AS realizations, "
       "(SELECT count(*) FROM realizations WHERE status = 'done') AS done, "
       "(SELECT count(*) FROM realizations WHERE status = 'failed') AS failed, "
       "(SELECT count(*) FROM realizations WHERE status = 'pending') AS pending, "
       "(SELECT 1.0 - coalesce(sum(probability), 0) FROM conditions) AS skipped_probability"},
      {"conditions",
       "Per condition and response: Monte Carlo (mean over realizations, standard error) and spectral (linear) "
       "references: RMS, expected record maximum (Rice), damage per record (narrow band, Dirlik)",
       "SELECT c.condition_id AS cond, c.hs, c.tz, c.heading_deg AS heading, c.speed_mps AS speed, s.response, "
       "(SELECT realizations FROM condition_results r WHERE r.condition_id = c.condition_id AND r.response = "
       "s.response AND quantity = 'rms') AS n, "
       "(SELECT value FROM condition_results r WHERE r.condition_id = c.condition_id AND r.response = s.response "
       "AND quantity = 'rms') AS rms_mc, "
       "(SELECT standard_error FROM condition_results r WHERE r.condition_id = c.condition_id AND r.response = "
       "s.response AND quantity = 'rms') AS rms_se, s.rms AS rms_spectral, "
       "(SELECT value FROM condition_results r WHERE r.condition_id = c.condition_id AND r.response = s.response "
       "AND quantity = 'mean_max') AS max_mc, "
       "(SELECT standard_error FROM condition_results r WHERE r.condition_id = c.condition_id AND r.response = "
       "s.response AND quantity = 'mean_max') AS max_se, "
       "(SELECT value FROM condition_results r WHERE r.condition_id = c.condition_id AND r.response = s.response "
       "AND quantity = 'spectral_expected_max') AS max_rice, "
       "(SELECT value FROM condition_results r WHERE r.condition_id = c.condition_id AND r.response = s.response "
       "AND quantity = 'damage') AS damage_mc, "
       "(SELECT standard_error FROM condition_results r WHERE r.condition_id = c.condition_id AND r.response = "
       "s.response AND quantity = 'damage') AS damage_se, s.damage_narrow_band AS damage_narrow_band, "
       "s.damage_dirlik AS damage_dirlik "
       "FROM conditions c JOIN spectral_references s USING (condition_id) ORDER BY c.condition_id, s.response"},
      {"fits",
       "Fits per condition: Gumbel, GEV of the realization maxima, GPD of the peaks over threshold; level_target "
       "is exceeded once in statistics.target_duration, next to the spectral Rayleigh most probable maximum",
       "SELECT r.condition_id AS cond, r.response, r.quantity, r.value, r.standard_error, r.realizations, "
       "CASE WHEN r.quantity LIKE '%_level_target' THEN s.mpm_rayleigh END AS mpm_spectral FROM condition_results r "
       "LEFT JOIN spectral_references s ON s.condition_id = r.condition_id AND s.response = r.response "
       "WHERE r.quantity LIKE 'gumbel%' OR r.quantity LIKE 'gev%' OR r.quantity LIKE 'gpd%' "
       "ORDER BY r.condition_id, r.response, r.quantity"},
      {"events", "Slamming and green water per condition: events per cycle and per hour, Monte Carlo and spectral",
       "SELECT m.condition_id AS cond, m.response AS criterion, m.value AS probability_mc, m.standard_error AS "
       "probability_se, s.value AS probability_spectral, h.value AS per_hour_mc, h.standard_error AS per_hour_se, "
       "hs.value AS per_hour_spectral, m.realizations FROM condition_results m "
       "LEFT JOIN condition_results s ON s.condition_id = m.condition_id AND s.response = m.response AND "
       "s.quantity = 'spectral_probability' "
       "LEFT JOIN condition_results h ON h.condition_id = m.condition_id AND h.response = m.response AND "
       "h.quantity = 'events_per_hour' "
       "LEFT JOIN condition_results hs ON hs.condition_id = m.condition_id AND hs.response = m.response AND "
       "hs.quantity = 'spectral_events_per_hour' "
       "WHERE m.quantity = 'probability' ORDER BY m.condition_id, m.response"},
      {"events_by_heading",
       "Slamming and green water per heading and speed: events per hour weighted over the sea states",
       "SELECT c.heading_deg, c.speed_mps, h.response AS criterion, "
       "sum(c.probability * h.value) / sum(c.probability) AS per_hour_mc, "
       "sum(c.probability * hs.value) / sum(c.probability) AS per_hour_spectral, "
       "sum(c.probability) AS probability_cells FROM condition_results h JOIN conditions c USING (condition_id) "
       "LEFT JOIN condition_results hs ON hs.condition_id = h.condition_id AND hs.response = h.response AND "
       "hs.quantity = 'spectral_events_per_hour' WHERE h.quantity = 'events_per_hour' "
       "GROUP BY c.heading_deg, c.speed_mps, h.response ORDER BY c.heading_deg, c.speed_mps, h.response"},
      {"events_long_term",
       "Slamming and green water long term over the scatter diagram x headings x speeds (bootstrap standard error "
       "and 95 % interval)",
       "SELECT m.response AS criterion, m.value AS per_hour_mc, m.standard_error AS per_hour_se, m.lo AS "
       "per_hour_lo, m.hi AS per_hour_hi, ms.value AS per_hour_spectral, p.value AS per_cycle_mc, "
       "p.standard_error AS per_cycle_se, ps.value AS per_cycle_spectral, m.skipped_probability FROM "
       "long_term_results m "
       "LEFT JOIN long_term_results ms ON ms.response = m.response AND ms.quantity = 'spectral_events_per_hour' "
       "LEFT JOIN long_term_results p ON p.response = m.response AND p.quantity = 'probability_per_cycle' "
       "LEFT JOIN long_term_results ps ON ps.response = m.response AND ps.quantity = "
       "'spectral_probability_per_cycle' WHERE m.quantity = 'events_per_hour' ORDER BY m.response"},
      {"long_term", "Long-term results (bootstrap standard error and 95 % interval)",
       "SELECT response, quantity, argument, value, standard_error, lo, hi, skipped_probability FROM "
       "long_term_results WHERE response NOT LIKE 'criterion%' ORDER BY response, quantity, argument"},
      {"operability_limits", "Limiting Hs per heading, speed and period column",
       "SELECT heading_deg, speed_mps, period, limiting_hs, bounded FROM operability_limits "
       "ORDER BY heading_deg, speed_mps, period"},
      {"operability", "Percentage of time operable",
       "SELECT heading_deg, speed_mps, percent_operable, probability_cells, skipped_probability FROM "
       "operability_summary ORDER BY heading_deg, speed_mps"},
      {"failures", "Failed realizations",
       "SELECT condition_id AS cond, realization_index AS real, failure_reason, replay_command FROM realizations "
       "WHERE status = 'failed' ORDER BY condition_id, realization_index"},
  };
  return tables;
}

struct Rows {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> cells;  // as text; "" for NULL
  std::vector<std::vector<bool>> numeric;
};

// The column names of a query: the aliases of its select list, from SQLite's view of it.
std::vector<std::string> column_names(db::Connection& con, const std::string& sql) {
  std::vector<std::string> names;
  con.exec("DROP VIEW IF EXISTS temp.report_columns");
  con.exec("CREATE TEMP VIEW report_columns AS " + sql);
  auto info = con.prepare("SELECT name FROM pragma_table_info('report_columns')");
  while (info.step()) names.push_back(info.column_text(0));
  con.exec("DROP VIEW temp.report_columns");
  return names;
}

Rows query(db::Connection& con, const std::string& sql) {
  Rows rows;
  rows.columns = column_names(con, sql);
  auto statement = con.prepare(sql);
  while (statement.step()) {
    std::vector<std::string> cells;
    std::vector<bool> numeric;
    for (int i = 0; i < static_cast<int>(rows.columns.size()); ++i) {
      if (statement.column_is_null(i)) {
        cells.emplace_back(), numeric.push_back(true);
        continue;
      }
      const std::string text = statement.column_text(i);
      char* end = nullptr;
      (void)std::strtod(text.c_str(), &end);
      const bool is_number = !text.empty() && end && *end == '\0';
      // Reals read as doubles (SQLite's text form keeps only 15 digits), written back in shortest round-trip form.
      cells.push_back(is_number ? shortest(statement.column_double(i)) : text);
      numeric.push_back(is_number);
    }
    rows.cells.push_back(std::move(cells));
    rows.numeric.push_back(std::move(numeric));
  }
  return rows;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

db::CampaignRow stored_campaign(const std::string& path) {
  if (!std::filesystem::exists(path)) throw StorageError(path + ": no such database");
  db::Connection con(path, db::OpenMode::read_only);
  const auto tables = con.scalar_int("SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'campaign'");
  if (!tables || *tables == 0) throw StorageError(path + ": not a seaway campaign database");
  auto q = con.prepare("SELECT name, input_text, input_hash, code_version, seed FROM campaign WHERE id = 1");
  if (!q.step()) throw StorageError(path + ": the database has no campaign row");
  return {q.column_text(0), q.column_text(1), q.column_text(2), q.column_text(3),
          static_cast<std::uint64_t>(q.column_int(4))};
}

engine::CampaignSpec stored_spec(const db::CampaignRow& row, const std::string& path) {
  return engine::parse_campaign(row.input_text, path + " (stored campaign)", "");
}

void print_report(db::CampaignStore& store, std::ostream& out, const std::string& format, const std::string& out_dir) {
  check_format(format, {"text", "csv", "json"});
  auto& con = store.connection();
  if (!out_dir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(out_dir, error);
    if (error) throw StorageError(out_dir + ": cannot create the report directory: " + error.message());
  }
  std::ofstream json_file;
  std::ostream* json = &out;
  if (format == "json" && !out_dir.empty()) {
    json_file.open(std::filesystem::path(out_dir) / "report.json");
    if (!json_file) throw StorageError(out_dir + "/report.json: cannot write");
    json = &json_file;
  }
  if (format == "json") *json << "{";
  bool first_table = true;
  for (const auto& t : report_tables()) {
    auto rows = query(con, t.sql);
    if (format == "text") {
      // Six significant digits in the text tables; CSV and JSON keep every digit.
      for (std::size_t k = 0; k < rows.cells.size(); ++k) {
        for (std::size_t i = 0; i < rows.cells[k].size(); ++i) {
          if (!rows.numeric[k][i] || rows.cells[k][i].empty()) continue;
          char text[32];
          std::snprintf(text, sizeof text, "%.6g", std::strtod(rows.cells[k][i].c_str(), nullptr));
          rows.cells[k][i] = text;
        }
      }
      out << "\n" << t.title << "\n";
      std::vector<std::size_t> width(rows.columns.size());
      for (std::size_t i = 0; i < width.size(); ++i) width[i] = rows.columns[i].size();
      for (const auto& r : rows.cells) {
        for (std::size_t i = 0; i < r.size() && i < width.size(); ++i) width[i] = std::max(width[i], r[i].size());
      }
      const auto line = [&](const std::vector<std::string>& cells) {
        std::string text;
        for (std::size_t i = 0; i < width.size(); ++i) {
          const std::string cell = i < cells.size() ? cells[i] : "";
          text += (i ? "  " : "") + cell + std::string(width[i] - cell.size(), ' ');
        }
        while (!text.empty() && text.back() == ' ') text.pop_back();
        out << text << "\n";
      };
      line(rows.columns);
      for (const auto& r : rows.cells) line(r);
      if (rows.cells.empty()) out << "(none)\n";
    } else if (format == "csv") {
      std::ofstream file;
      std::ostream* target = &out;
      if (!out_dir.empty()) {
        const auto path = std::filesystem::path(out_dir) / (std::string(t.name) + ".csv");
        file.open(path);
        if (!file) throw StorageError(path.string() + ": cannot write");
        target = &file;
        out << path.string() << "\n";
      } else {
        out << "# " << t.name << "\n";
      }
      for (std::size_t i = 0; i < rows.columns.size(); ++i) *target << (i ? "," : "") << rows.columns[i];
      *target << "\n";
      for (const auto& r : rows.cells) {
        for (std::size_t i = 0; i < r.size(); ++i) {
          const bool quote = r[i].find_first_of(",\"") != std::string::npos;
          *target << (i ? "," : "") << (quote ? json_string(r[i]) : r[i]);
        }
        *target << "\n";
      }
    } else {
      *json << (first_table ? "" : ",") << "\n\"" << t.name << "\":[";
      for (std::size_t k = 0; k < rows.cells.size(); ++k) {
        *json << (k ? "," : "") << "{";
        for (std::size_t i = 0; i < rows.cells[k].size() && i < rows.columns.size(); ++i) {
          const auto& v = rows.cells[k][i];
          *json << (i ? "," : "") << json_string(rows.columns[i]) << ":"
                << (v.empty()                                                       ? "null"
                    : rows.numeric[k][i] && v != "nan" && v != "inf" && v != "-inf" ? v
                                                                                    : json_string(v));
        }
        *json << "}";
      }
      *json << "]";
    }
    first_table = false;
  }
  if (format == "json") *json << "\n}\n";
  if (format == "json" && !out_dir.empty()) out << (std::filesystem::path(out_dir) / "report.json").string() << "\n";
}

}  // namespace seaway::cli
