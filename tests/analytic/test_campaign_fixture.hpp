#pragma once
// Test support of the campaign tests: a campaign file on the WAMIT sphere (global Cummins model, heave;
// tests/data/reference/wamit_sphere, hydrostatics from its README) written to a temporary directory, and a
// dump of a campaign database's result rows for SQL comparison (every column but wall_time_s, host,
// created_utc and replay_command, which names the database path).

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../support/run_cli.hpp"
#include "seaway/db/connection.hpp"

namespace seaway::test {

/// The sphere's body file: m = ρ·261.364 m³, C33 = ρg·78.48768 m² (README of the reference data).
inline std::string sphere_body_file() {
  const auto path = unique_temp_path("sphere_body.txt");
  std::ofstream(path) << "modes heave\nmass 267898.1\nstiffness 3 3 788943.74\n";
  return path.string();
}

/// The seas, simulation and result tables of a campaign; `seas` and `extra` are TOML text.
struct SphereCampaign {
  std::string seas =
      "[[seas.states]]\nhs = 1.0\ntz = 5.0\nprobability = 0.5\n"
      "[[seas.states]]\nhs = 2.0\ntz = 6.0\nprobability = 0.35\n"
      "[[seas.states]]\nhs = 3.5\ntz = 7.0\nprobability = 0.15\n";
  double duration = 300;
  int realizations = 4;
  int seed = 7;
  std::string outputs = "[\"heave\", \"heave_acceleration\"]";
  std::string extra =
      "[[responses.fatigue]]\noutput = \"heave\"\nsn = \"dnv:in_air:D\"\nstress_factor = 20.0\n"
      "[long_term]\nbootstrap = 30\npeak_model = \"rayleigh\"\n"
      "[[operability.criteria]]\noutput = \"heave_acceleration\"\nlimit = 0.5\n";

  [[nodiscard]] std::string text() const {
    return "name = \"sphere-test\"\n[vessel]\nwamit = \"" + std::string(SEAWAY_DATA_DIR) +
           "/reference/wamit_sphere/sphere\"\nmass_file = \"" + sphere_body_file() + "\"\n[seas]\n" + seas +
           "[headings]\nvalues = [0]\n[simulation]\nduration = " + std::to_string(duration) +
           "\ndt = 0.05\nramp = 20\ntransient = 30\nrealizations = " + std::to_string(realizations) +
           "\nseed = " + std::to_string(seed) + "\n[responses]\noutputs = " + outputs + "\n" + extra;
  }
  /// Writes the campaign file and returns its path.
  [[nodiscard]] std::string write() const { return write_temp_file("campaign.toml", text()); }
};

/// A fresh database path.
inline std::string temp_db(const std::string& name) {
  const auto path = unique_temp_path(name + ".db");
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + suffix);
  return path.string();
}

/// Every table's rows as text, ordered, without wall_time_s, host, created_utc and replay_command.
inline std::vector<std::pair<std::string, std::string>> dump_results(const std::string& path) {
  db::Connection con(path, db::OpenMode::read_only);
  std::vector<std::string> tables;
  {
    auto q = con.prepare("SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name");
    while (q.step()) tables.push_back(q.column_text(0));
  }
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& table : tables) {
    std::vector<std::string> columns;
    auto info = con.prepare("SELECT name FROM pragma_table_info('" + table + "')");
    while (info.step()) {
      const auto name = info.column_text(0);
      if (name != "wall_time_s" && name != "host" && name != "created_utc" && name != "replay_command") {
        columns.push_back(name);
      }
    }
    std::string select, order;
    for (std::size_t i = 0; i < columns.size(); ++i) {
      // Reals with 21 significant digits (exact for a double), everything else quoted.
      select += (i ? " || '|' || " : "") + std::string("(CASE typeof(") + columns[i] +
                ") WHEN 'real' THEN printf('%!.20e', " + columns[i] + ") ELSE quote(" + columns[i] + ") END)";
      order += (i ? ", " : "") + columns[i];
    }
    auto q = con.prepare("SELECT " + select + " FROM " + table + " ORDER BY " + order);
    std::string rows;
    while (q.step()) rows += q.column_text(0) + "\n";
    out.emplace_back(table, rows);
  }
  return out;
}

/// The integer result of one SQL query on a database.
inline std::int64_t sql_int(const std::string& path, const std::string& sql) {
  db::Connection con(path, db::OpenMode::read_only);
  return con.scalar_int(sql).value_or(-1);
}

}  // namespace seaway::test
