// The campaign file: the key table, parsing with file:line messages, and the expansion into conditions
// (campaign.hpp, docs/campaigns.md).
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>

#include "seaway/engine/campaign/campaign.hpp"
#include "seaway/kernels/error.hpp"
#include "seaway/spectra/scatter_diagram.hpp"
#include "seaway/spectra/spectral_moments.hpp"
#include "seaway/spectra/spectrum_factory.hpp"
#include "../vessel/vessel_file_table.hpp"

namespace seaway::engine {

namespace {

constexpr double inf = 1e300;

CampaignKey key(std::string path, std::string type, std::string unit, std::string def, std::string description,
                double min = -inf, bool min_inclusive = true, double max = inf, bool max_inclusive = true) {
  return {std::move(path),        std::move(type),
          std::move(unit),        std::move(def),
          std::move(description), min,
          min_inclusive,          max,
          max_inclusive};
}

std::string text_of(const toml::node& node) {
  if (node.is_boolean()) return *node.value<bool>() ? "true" : "false";
  if (auto v = node.value<double>()) return format_value(*v);
  if (auto s = node.value<std::string>()) return "\"" + *s + "\"";
  return node.is_table() ? "a table" : node.is_array() ? "an array" : "a value";
}

InputLocation where_of(const std::string& file, const toml::node& node) {
  return {file, static_cast<int>(node.source().begin.line), 0};
}

const CampaignKey* find_key(const std::string& path) {
  for (const auto& k : campaign_keys()) {
    if (k.path == path) return &k;
  }
  return nullptr;
}

std::string keys_under(const std::string& prefix) {
  std::string list;
  for (const auto& k : campaign_keys()) {
    const auto dot = k.path.rfind('.');
    const std::string parent = dot == std::string::npos ? "" : k.path.substr(0, dot);
    if (parent == prefix) list += (list.empty() ? "" : ", ") + k.path.substr(dot == std::string::npos ? 0 : dot + 1);
  }
  return list;
}

bool is_table_key(const std::string& path) {
  for (const auto& k : campaign_keys()) {
    if (k.path.rfind(path + ".", 0) == 0) return true;
  }
  return false;
}

// The validated leaves: path → node (elements of arrays of tables are "a[i].k").
struct Leaves {
  std::string file;
  std::map<std::string, const toml::node*> nodes;
};

void check_number(const Leaves& leaves, const CampaignKey& k, const std::string& path, const toml::node& node) {
  const auto v = node.value<double>();
  if (!v || node.is_boolean())
    throw InputError(where_of(leaves.file, node), path, text_of(node), "not a number", k.allowed());
  const bool above = k.min_inclusive ? *v >= k.min : *v > k.min;
  const bool below = k.max_inclusive ? *v <= k.max : *v < k.max;
  if (!above || !below)
    throw InputError(where_of(leaves.file, node), path, format_value(*v), "out of range", k.allowed());
  if (k.type == "integer" && std::floor(*v) != *v) {
    throw InputError(where_of(leaves.file, node), path, format_value(*v), "not an integer", k.allowed());
  }
}

void check_leaf(const Leaves& leaves, const CampaignKey& k, const std::string& path, const toml::node& node) {
  const auto where = where_of(leaves.file, node);
  if (k.type == "number" || k.type == "integer") return check_number(leaves, k, path, node);
  if (k.type == "boolean") {
    if (!node.is_boolean()) throw InputError(where, path, text_of(node), "not a boolean", "true, false");
    return;
  }
  if (k.type == "string") {
    if (!node.is_string()) throw InputError(where, path, text_of(node), "not a string", k.allowed());
    return;
  }
  if (!node.is_array()) throw InputError(where, path, text_of(node), "not an array", k.allowed());
  const auto& array = *node.as_array();
  for (std::size_t i = 0; i < array.size(); ++i) {
    const auto& element = *array.get(i);
    const std::string element_path = path + "[" + std::to_string(i) + "]";
    if (k.type == "number list") check_number(leaves, k, element_path, element);
    if (k.type == "string list" && !element.is_string()) {
      throw InputError(where_of(leaves.file, element), element_path, text_of(element), "not a string", k.allowed());
    }
  }
}

void walk(Leaves& leaves, const toml::table& table, const std::string& prefix, const std::string& key_prefix) {
  for (auto&& [name, node] : table) {
    const std::string path = (prefix.empty() ? "" : prefix + ".") + std::string(name.str());
    const std::string key_path = (key_prefix.empty() ? "" : key_prefix + ".") + std::string(name.str());
    const auto* k = find_key(key_path);
    if (k && k->type == "table list") {
      const auto* array = node.as_array();
      if (!array)
        throw InputError(where_of(leaves.file, node), path, text_of(node), "not an array of tables",
                         "[[" + key_path + "]] tables");
      for (std::size_t i = 0; i < array->size(); ++i) {
        const auto* element = array->get(i)->as_table();
        if (!element) {
          throw InputError(where_of(leaves.file, *array->get(i)), path + "[" + std::to_string(i) + "]",
                           text_of(*array->get(i)), "not a table", "tables with keys " + keys_under(key_path + "[]"));
        }
        walk(leaves, *element, path + "[" + std::to_string(i) + "]", key_path + "[]");
      }
      leaves.nodes[path] = &node;
      continue;
    }
    if (k) {
      check_leaf(leaves, *k, path, node);
      leaves.nodes[path] = &node;
      continue;
    }
    if (node.is_table() && is_table_key(key_path)) {
      walk(leaves, *node.as_table(), path, key_path);
      continue;
    }
    throw InputError(where_of(leaves.file, node), path, text_of(node), "unknown key",
                     keys_under(key_prefix).empty() ? "see docs/campaigns.md" : keys_under(key_prefix));
  }
}

struct Reader {
  const Leaves& leaves;
  [[nodiscard]] const toml::node* node(const std::string& path) const {
    const auto it = leaves.nodes.find(path);
    return it == leaves.nodes.end() ? nullptr : it->second;
  }
  void number(const std::string& path, double& out) const {
    if (const auto* n = node(path)) out = *n->value<double>();
  }
  void integer(const std::string& path, std::int64_t& out) const {
    if (const auto* n = node(path)) out = static_cast<std::int64_t>(*n->value<double>());
  }
  void boolean(const std::string& path, bool& out) const {
    if (const auto* n = node(path)) out = *n->value<bool>();
  }
  void string(const std::string& path, std::string& out) const {
    if (const auto* n = node(path)) out = *n->value<std::string>();
  }
  void numbers(const std::string& path, std::vector<double>& out) const {
    if (const auto* n = node(path)) {
      out.clear();
      for (const auto& e : *n->as_array()) out.push_back(*e.value<double>());
    }
  }
  void strings(const std::string& path, std::vector<std::string>& out) const {
    if (const auto* n = node(path)) {
      out.clear();
      for (const auto& e : *n->as_array()) out.push_back(*e.value<std::string>());
    }
  }
  [[nodiscard]] std::size_t count(const std::string& path) const {
    const auto* n = node(path);
    return n ? n->as_array()->size() : 0;
  }
  [[nodiscard]] InputLocation where(const std::string& path) const {
    const auto* n = node(path);
    return n ? where_of(leaves.file, *n) : InputLocation{leaves.file, 0, 0};
  }
};

void require_one_of(const std::string& value, const std::vector<std::string>& allowed, const Reader& r,
                    const std::string& path) {
  if (std::find(allowed.begin(), allowed.end(), value) != allowed.end()) return;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  throw InputError(r.where(path), path, "\"" + value + "\"", "unknown value", list);
}

void check_probabilities(const std::vector<double>& p, std::size_t n, const Reader& r, const std::string& path,
                         const std::string& values_path) {
  if (p.empty()) return;
  if (p.size() != n) {
    throw InputError(r.where(path), path, std::to_string(p.size()) + " values", "not one per entry of " + values_path,
                     std::to_string(n) + " values");
  }
  if (std::accumulate(p.begin(), p.end(), 0.0) <= 0.0) {
    throw InputError(r.where(path), path, "sum 0", "probabilities sum to 0", "non-negative values with a positive sum");
  }
}

void read_spec(const Reader& r, CampaignSpec& s) {
  r.string("name", s.name);
  r.string("vessel.file", s.vessel_file);
  r.string("vessel.wamit", s.wamit);
  r.string("vessel.mass_file", s.mass_file);
  r.number("vessel.rho", s.rho);
  r.number("vessel.g", s.g);
  r.number("vessel.ulen", s.ulen);
  if (s.vessel && !s.vessel_file.empty()) {
    throw InputError(r.where("vessel.file"), "vessel.file", "\"" + s.vessel_file + "\"",
                     "given with inline vessel tables",
                     "vessel.file or the inline [vessel.hull], [vessel.mass], ... tables");
  }
  if (s.vessel && !s.wamit.empty()) {
    throw InputError(r.where("vessel.wamit"), "vessel.wamit", "\"" + s.wamit + "\"", "given with inline vessel tables",
                     "vessel.wamit or the inline [vessel.hull], [vessel.mass], ... tables");
  }
  if (!s.vessel && s.vessel_file.empty() == s.wamit.empty()) {
    throw InputError(InputLocation{s.file, 0, 0}, "vessel", s.vessel_file.empty() ? "neither" : "both",
                     "exactly one hydrodynamic source is required",
                     "vessel.file (vessel file), inline [vessel.hull], ... tables, or vessel.wamit + vessel.mass_file");
  }
  if (!s.wamit.empty() && s.mass_file.empty()) {
    throw InputError(r.where("vessel.wamit"), "vessel.mass_file", "", "required with vessel.wamit", "a body file");
  }
  r.string("seas.scatter", s.scatter);
  const std::size_t states = r.count("seas.states");
  for (std::size_t i = 0; i < states; ++i) {
    const std::string p = "seas.states[" + std::to_string(i) + "]";
    SeaStateSpec state;
    if (!r.node(p + ".hs")) throw InputError(r.where(p), p + ".hs", "", "required", "0 < hs <= 30 m");
    r.number(p + ".hs", state.hs);
    r.number(p + ".tp", state.tp);
    r.number(p + ".tz", state.tz);
    r.number(p + ".probability", state.probability);
    if ((state.tp > 0) == (state.tz > 0)) {
      throw InputError(r.where(p + ".hs"), p, "", "exactly one of tp and tz is required", "tp or tz");
    }
    s.states.push_back(state);
  }
  if (s.scatter.empty() == s.states.empty()) {
    throw InputError(InputLocation{s.file, 0, 0}, "seas", s.scatter.empty() ? "neither" : "both",
                     "exactly one sea description is required", "seas.scatter (CSV) or [[seas.states]]");
  }
  if (!s.states.empty()) {
    double total = 0;
    for (const auto& st : s.states) total += st.probability;
    if (total <= 0) {
      throw InputError(r.where("seas.states"), "seas.states.probability", "sum 0", "probabilities sum to 0",
                       "non-negative values with a positive sum");
    }
  }
  r.string("seas.spectrum", s.spectrum);
  require_one_of(s.spectrum, {"jonswap", "pierson-moskowitz"}, r, "seas.spectrum");
  r.number("seas.gamma", s.gamma);
  r.string("seas.spreading", s.spreading);
  r.number("seas.probability_cover", s.probability_cover);
  r.number("seas.min_cell_probability", s.min_cell_probability);
  r.numbers("headings.values", s.headings_deg);
  r.numbers("headings.probabilities", s.heading_probabilities);
  check_probabilities(s.heading_probabilities, s.headings_deg.size(), r, "headings.probabilities", "headings.values");
  r.numbers("speeds.values", s.speeds);
  r.numbers("speeds.probabilities", s.speed_probabilities);
  check_probabilities(s.speed_probabilities, s.speeds.size(), r, "speeds.probabilities", "speeds.values");
  if (s.headings_deg.empty())
    throw InputError(r.where("headings.values"), "headings.values", "[]", "empty", "one heading or more");
  if (s.speeds.empty()) throw InputError(r.where("speeds.values"), "speeds.values", "[]", "empty", "one speed or more");
  r.number("simulation.duration", s.duration);
  r.number("simulation.dt", s.dt);
  r.number("simulation.ramp", s.ramp);
  r.number("simulation.transient", s.transient);
  r.number("simulation.repeat_period", s.repeat_period);
  r.number("simulation.energy_fraction", s.energy_fraction);
  r.integer("simulation.realizations", s.realizations);
  std::int64_t seed = static_cast<std::int64_t>(s.seed);
  r.integer("simulation.seed", seed);
  s.seed = static_cast<std::uint64_t>(seed);
  r.boolean("simulation.linear", s.linear);
  if (s.transient >= s.duration) {
    throw InputError(r.where("simulation.transient"), "simulation.transient", format_value(s.transient),
                     "not shorter than the duration", "0 <= transient < duration = " + format_value(s.duration) + " s");
  }
  if (s.ramp >= s.duration) {
    throw InputError(r.where("simulation.ramp"), "simulation.ramp", format_value(s.ramp),
                     "not shorter than the duration", "0 < ramp < duration = " + format_value(s.duration) + " s");
  }
  if (s.repeat_period > 0 && s.repeat_period < s.duration) {
    throw InputError(r.where("simulation.repeat_period"), "simulation.repeat_period", format_value(s.repeat_period),
                     "shorter than the duration (the sea would repeat)",
                     "0 (= duration) or >= " + format_value(s.duration) + " s");
  }
  if (!s.linear && !s.wamit.empty()) {
    throw InputError(r.where("simulation.linear"), "simulation.linear", "false",
                     "the global Cummins model of a WAMIT database is linear", "true (or a vessel.file campaign)");
  }
  r.strings("responses.outputs", s.outputs);
  r.integer("responses.histogram_bins", s.histogram_bins);
  for (std::size_t i = 0; i < r.count("responses.fatigue"); ++i) {
    const std::string p = "responses.fatigue[" + std::to_string(i) + "]";
    FatigueSpec f;
    r.string(p + ".output", f.output);
    r.string(p + ".sn", f.sn);
    r.number(p + ".stress_factor", f.stress_factor);
    r.number(p + ".scf", f.scf);
    if (f.output.empty()) throw InputError(r.where(p + ".sn"), p + ".output", "", "required", "a response name");
    if (f.sn.empty()) f.sn = "dnv:in_air:D";
    s.fatigue.push_back(f);
  }
  r.strings("statistics.fits", s.fits);
  for (std::size_t i = 0; i < s.fits.size(); ++i) {
    require_one_of(s.fits[i], {"gumbel", "gev", "gpd"}, r, "statistics.fits");
  }
  r.number("statistics.target_duration", s.target_duration);
  r.number("statistics.pot_quantile", s.pot_quantile);
  r.number("long_term.life_years", s.life_years);
  r.numbers("long_term.return_periods", s.return_periods);
  r.numbers("long_term.probability_levels", s.probability_levels);
  r.integer("long_term.bootstrap", s.bootstrap);
  r.string("long_term.peak_model", s.peak_model);
  require_one_of(s.peak_model, {"weibull", "rayleigh"}, r, "long_term.peak_model");
  for (std::size_t i = 0; i < r.count("operability.criteria"); ++i) {
    const std::string p = "operability.criteria[" + std::to_string(i) + "]";
    CriterionSpec c;
    r.string(p + ".output", c.output);
    r.string(p + ".statistic", c.statistic);
    r.number(p + ".limit", c.limit);
    r.number(p + ".threshold", c.threshold);
    r.number(p + ".velocity_threshold", c.velocity_threshold);
    if (c.output.empty()) throw InputError(r.where(p), p + ".output", "", "required", "a response name");
    if (!r.node(p + ".limit")) throw InputError(r.where(p), p + ".limit", "", "required", "limit > 0");
    if (c.statistic.empty()) c.statistic = "rms";
    require_one_of(c.statistic, {"rms", "max", "slamming", "green_water"}, r, p + ".statistic");
    if (c.is_event()) {
      if (c.output.rfind("relmot@", 0) != 0) {
        throw InputError(r.where(p + ".output"), p + ".output", c.output,
                         "not a relative motion output for " + c.statistic, "relmot@X:Y");
      }
      if (!r.node(p + ".threshold")) {
        throw InputError(r.where(p + ".output"), p + ".threshold", "", "required with statistic " + c.statistic,
                         c.statistic == "slamming" ? "the local draft > 0 m" : "the local freeboard > 0 m");
      }
      if (c.limit > 1.0) {
        throw InputError(r.where(p + ".limit"), p + ".limit", format_value(c.limit), "a probability per cycle above 1",
                         "0 < limit <= 1 for " + c.statistic);
      }
    }
    if (c.statistic == "slamming" && !r.node(p + ".velocity_threshold")) {
      throw InputError(r.where(p + ".output"), p + ".velocity_threshold", "", "required with statistic slamming",
                       "velocity_threshold > 0 m/s (Ochi 1964: 0.093 sqrt(g L))");
    }
    s.criteria.push_back(c);
  }
  r.number("storage.series_budget_mb", s.series_budget_mb);
}

// The inline vessel tables ([vessel.hull], [vessel.mass], … : every sub-table of [vessel]), moved out of the
// campaign's tree with their source lines, for the vessel reader.
toml::table take_vessel_tables(toml::table& root) {
  toml::table out;
  auto* vessel = root["vessel"].as_table();
  if (vessel == nullptr) return out;
  std::vector<std::string> names;
  for (auto&& [name, node] : *vessel) {
    if (node.is_table()) names.emplace_back(name.str());
  }
  for (const auto& name : names) {
    out.insert(name, std::move(*vessel->get(name)->as_table()));
    vessel->erase(name);
  }
  return out;
}

// The inline vessel, read by the vessel file's reader: the campaign file and its lines in messages, a relative
// hull.file against the campaign file's directory.
void read_inline_vessel(const toml::table& tables, CampaignSpec& spec) {
  spec.vessel = read_vessel_table(tables, spec.file);
  if (const auto hull_file = tables["hull"]["file"].value<std::string>()) {
    spec.vessel->offsets_file = spec.resolve(*hull_file);
  }
  std::ostringstream text;
  text << tables;
  spec.vessel_text = text.str();
}

}  // namespace

std::string CampaignKey::allowed() const {
  if (type == "boolean") return "true, false";
  if (type == "string" || type == "string list" || type == "table list" || type == "table") return description;
  const std::string name = path.substr(path.rfind('.') == std::string::npos ? 0 : path.rfind('.') + 1);
  std::string out;
  if (min > -inf) out += format_value(min) + (min_inclusive ? " <= " : " < ");
  out += name;
  if (max < inf) out += std::string(max_inclusive ? " <= " : " < ") + format_value(max);
  if (unit != "-") out += " " + unit;
  return out;
}

const std::vector<CampaignKey>& campaign_keys() {
  static const std::vector<CampaignKey> keys{
      key("name", "string", "-", "\"campaign\"", "a name for reports"),
      key("vessel.file", "string", "-", "—", "vessel file (docs/hull_and_hydrostatics.md) for the strip modal model"),
      key("vessel.<table>", "table", "-", "—",
          "inline vessel tables instead of vessel.file: [vessel.hull], [vessel.mass], ... with the vessel file's keys"),
      key("vessel.wamit", "string", "-", "—", "WAMIT output prefix (PREFIX.1, PREFIX.3) for the global Cummins model"),
      key("vessel.mass_file", "string", "-", "—", "Cummins body file (docs/time_domain.md), required with wamit"),
      key("vessel.rho", "number", "kg/m^3", "1025", "water density of the WAMIT database", 0, false, 2000),
      key("vessel.g", "number", "m/s^2", "9.80665", "gravity of the WAMIT database", 0, false, 20),
      key("vessel.ulen", "number", "m", "1", "WAMIT length scale ULEN", 0, false),
      key("seas.scatter", "string", "-", "—", "scatter diagram CSV (docs/input.md, IACS Rec. 34 layout)"),
      key("seas.states", "table list", "-", "—",
          "explicit sea states: [[seas.states]] tables with hs, tp or tz, probability"),
      key("seas.states[].hs", "number", "m", "required", "significant wave height", 0, false, 30),
      key("seas.states[].tp", "number", "s", "—", "peak period (or tz)", 0, false, 40),
      key("seas.states[].tz", "number", "s", "—", "zero up-crossing period (or tp)", 0, false, 40),
      key("seas.states[].probability", "number", "-", "1", "weight of the sea state", 0, true, 1e12),
      key("seas.spectrum", "string", "-", "\"jonswap\"", "jonswap, pierson-moskowitz"),
      key("seas.gamma", "number", "-", "3.3", "JONSWAP peak enhancement", 1, true, 10),
      key("seas.spreading", "string", "-", "\"none\"", "none, cos2s:S, cosn:N, wrapped-normal:SIGMA_DEG"),
      key("seas.probability_cover", "number", "-", "1", "keep the most probable sea states holding this fraction", 0,
          false, 1),
      key("seas.min_cell_probability", "number", "-", "0", "and drop sea states below this probability", 0, true, 1,
          false),
      key("headings.values", "number list", "deg", "[180]", "wave headings (0 following, 180 head seas)", 0, true, 360),
      key("headings.probabilities", "number list", "-", "uniform", "heading weights", 0, true, 1e12),
      key("speeds.values", "number list", "m/s", "[0]", "ship speeds", 0, true, 30),
      key("speeds.probabilities", "number list", "-", "uniform", "speed weights", 0, true, 1e12),
      key("simulation.duration", "number", "s", "1200", "simulated time per realization", 0, false, 1e6),
      key("simulation.dt", "number", "s", "0.05", "time step", 0, false, 10),
      key("simulation.ramp", "number", "s", "20", "ramp-in time of the sea", 0, false, 1e5),
      key("simulation.transient", "number", "s", "30", "time left out of the statistics", 0, true, 1e6),
      key("simulation.repeat_period", "number", "s", "0", "T_repeat of the sea discretisation (0: the duration)", 0,
          true, 1e7),
      key("simulation.energy_fraction", "number", "-", "0.999", "fraction of m0 kept by the discretisation", 0.5, true,
          1, false),
      key("simulation.realizations", "integer", "-", "2", "realizations per condition", 1, true, 1e6),
      key("simulation.seed", "integer", "-", "1", "campaign seed (Philox key)", 0, true, 9.007199254740992e15),
      key("simulation.linear", "boolean", "-", "true", "every nonlinear part off"),
      key("responses.outputs", "string list", "-", "the model's defaults", "responses recorded, e.g. [\"heave\"]"),
      key("responses.histogram_bins", "integer", "-", "32", "range and mean bins of the rainflow histograms", 2, true,
          1000),
      key("responses.fatigue", "table list", "-", "—",
          "fatigue cuts: [[responses.fatigue]] with output, sn, stress_factor, scf"),
      key("responses.fatigue[].output", "string", "-", "required", "response whose ranges are counted"),
      key("responses.fatigue[].sn", "string", "-", "\"dnv:in_air:D\"",
          "S-N curve: dnv:ENV:CURVE or custom:m,loga[,...]"),
      key("responses.fatigue[].stress_factor", "number", "MPa/unit", "1", "load range to stress range", 0, false),
      key("responses.fatigue[].scf", "number", "-", "1", "stress concentration factor", 0, false, 100),
      key("statistics.fits", "string list", "-", "[\"gumbel\"]", "fits per condition: gumbel, gev (maxima), gpd (peaks)"),
      key("statistics.target_duration", "number", "s", "10800", "duration of the most probable maximum", 0, false, 1e9),
      key("long_term.life_years", "number", "year", "25", "design life", 0, false, 1000),
      key("long_term.return_periods", "number list", "year", "[1, 25]", "return periods of the return levels", 0, false,
          1e6),
      key("long_term.probability_levels", "number list", "-", "[1e-8]", "exceedance probabilities per peak", 0, false,
          1, false),
      key("long_term.bootstrap", "integer", "-", "200", "bootstrap replicates of the uncertainty", 10, true, 100000),
      key("long_term.peak_model", "string", "-", "\"weibull\"", "weibull, rayleigh"),
      key("operability.criteria", "table list", "-", "—",
          "criteria: [[operability.criteria]] with output, statistic, limit"),
      key("operability.criteria[].output", "string", "-", "required", "response name"),
      key("operability.criteria[].statistic", "string", "-", "\"rms\"",
          "rms, max, slamming, green_water (probability per cycle of relmot@X:Y)"),
      key("operability.criteria[].limit", "number", "unit", "required",
          "largest operable value (a probability per cycle for slamming, green_water)", 0, false),
      key("operability.criteria[].threshold", "number", "m", "required for slamming, green_water",
          "slamming: the local draft at the station; green_water: the local freeboard", 0, false, 1e3),
      key("operability.criteria[].velocity_threshold", "number", "m/s", "required for slamming",
          "re-entry relative velocity of slamming, Ochi (1964): 0.093 sqrt(g L)", 0, false, 1e3),
      key("storage.series_budget_mb", "number", "MB", "512", "disk budget of --save-series", 0, true),
      key("statistics.pot_quantile", "number", "-", "0.9",
          "threshold of the gpd fit (peaks over threshold): this quantile of each condition's peaks", 0.5, true, 1, false),
  };
  return keys;
}

std::string campaign_keys_markdown() {
  std::string out = "| key | type | unit | default | allowed | description |\n|---|---|---|---|---|---|\n";
  for (const auto& k : campaign_keys()) {
    const bool text = k.type == "string" || k.type == "string list" || k.type == "table list" || k.type == "table";
    out += "| `" + k.path + "` | " + k.type + " | " + k.unit + " | " + k.default_text + " | " +
           (text ? std::string("—") : k.allowed()) + " | " + k.description + " |\n";
  }
  return out;
}

std::string CampaignSpec::resolve(const std::string& path) const {
  if (path.empty() || std::filesystem::path(path).is_absolute()) return path;
  return (std::filesystem::path(dir) / path).string();
}

CampaignSpec parse_campaign(const std::string& text, const std::string& file, const std::string& dir) {
  toml::table root;
  try {
    root = toml::parse(text, file);
  } catch (const toml::parse_error& error) {
    throw InputError(
        InputLocation{file, static_cast<int>(error.source().begin.line), static_cast<int>(error.source().begin.column)},
        "", "", std::string(error.description()), "TOML (docs/campaigns.md)");
  }
  const auto inline_vessel = take_vessel_tables(root);
  Leaves leaves{file, {}};
  walk(leaves, root, "", "");
  CampaignSpec spec;
  spec.file = file;
  spec.dir = dir;
  spec.text = text;
  if (!inline_vessel.empty()) read_inline_vessel(inline_vessel, spec);
  read_spec(Reader{leaves}, spec);
  return spec;
}

std::string event_response_name(const CriterionSpec& criterion, std::size_t index) {
  return "criterion" + std::to_string(index) + ":" + criterion.statistic + ":" + criterion.output;
}

CampaignSpec read_campaign_file(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw InputError(InputLocation{path, 0, 0}, "CAMPAIGN", path, "cannot open the campaign file",
                     "a readable TOML file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_campaign(buffer.str(), path, std::filesystem::path(path).parent_path().string());
}

namespace {

spectra::SpectrumPtr make_sea(const CampaignSpec& s, double hs, double tp, double tz) {
  spectra::SpectrumSpec spec;
  spec.type = s.spectrum;
  spec.type_location = InputLocation{s.file, 0, 0};
  spec.values["hs"] = hs;
  if (tp > 0)
    spec.values["tp"] = tp;
  else
    spec.values["tz"] = tz;
  if (s.spectrum == "jonswap") spec.values["gamma"] = s.gamma;
  return spectra::make_spectrum(spec);
}

struct SeaState {
  double hs, period, probability;
  bool is_tz;
  std::int64_t cell, row, column;
};

}  // namespace

CampaignPlan expand_campaign(const CampaignSpec& s) {
  CampaignPlan plan;
  std::vector<SeaState> states;
  if (!s.scatter.empty()) {
    const auto diagram = spectra::read_scatter_diagram(s.resolve(s.scatter));
    const bool is_tz = diagram.period_kind() == spectra::ScatterPeriod::tz;
    plan.period_kind = is_tz ? "tz" : "tp";
    plan.column_periods = diagram.period();
    for (const auto& c : diagram.cells()) {
      states.push_back({c.hs, c.period, c.probability, is_tz,
                        static_cast<std::int64_t>(c.hs_index * diagram.period().size() + c.period_index),
                        static_cast<std::int64_t>(c.hs_index), static_cast<std::int64_t>(c.period_index)});
    }
  } else {
    double total = 0;
    for (const auto& st : s.states) total += st.probability;
    for (std::size_t i = 0; i < s.states.size(); ++i) {
      const auto& st = s.states[i];
      if (st.probability <= 0) continue;
      states.push_back({st.hs, st.tp > 0 ? st.tp : st.tz, st.probability / total, st.tp <= 0, -1, -1, -1});
    }
  }
  plan.cells_total = states.size();
  // The most probable states first (ties: the earlier one), kept until their sum reaches the cover.
  std::vector<std::size_t> order(states.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return states[a].probability > states[b].probability; });
  std::vector<bool> keep(states.size(), false);
  double covered = 0;
  for (const std::size_t i : order) {
    if (covered >= s.probability_cover * (1 - 1e-12)) break;
    if (states[i].probability < s.min_cell_probability) continue;
    keep[i] = true;
    covered += states[i].probability;
  }
  const auto weights = [](const std::vector<double>& p, std::size_t n) {
    std::vector<double> w(n, 1.0 / static_cast<double>(n));
    if (!p.empty()) {
      const double total = std::accumulate(p.begin(), p.end(), 0.0);
      for (std::size_t i = 0; i < n; ++i) w[i] = p[i] / total;
    }
    return w;
  };
  const auto wh = weights(s.heading_probabilities, s.headings_deg.size());
  const auto ws = weights(s.speed_probabilities, s.speeds.size());
  plan.skipped_probability = covered > 1.0 - 1e-12 ? 0.0 : 1.0 - covered;  // rounding of the sum
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (!keep[i]) continue;
    ++plan.cells_kept;
    const auto& st = states[i];
    const auto spectrum = make_sea(s, st.hs, st.is_tz ? 0 : st.period, st.is_tz ? st.period : 0);
    const double m0 = spectra::spectral_moment(*spectrum, 0), m2 = spectra::spectral_moment(*spectrum, 2);
    const double tz = st.is_tz ? st.period : 2 * M_PI * std::sqrt(m0 / m2);
    const double tp = st.is_tz ? 2 * M_PI / spectra::peak_frequency(*spectrum, 0.05, 10.0) : st.period;
    for (std::size_t h = 0; h < s.headings_deg.size(); ++h) {
      for (std::size_t v = 0; v < s.speeds.size(); ++v) {
        Condition c;
        c.id = static_cast<std::int64_t>(plan.conditions.size());
        c.hs = st.hs, c.tp = tp, c.tz = tz;
        c.heading_deg = s.headings_deg[h];
        c.speed = s.speeds[v];
        c.probability = st.probability * wh[h] * ws[v];
        c.cell = st.cell, c.hs_index = st.row, c.period_index = st.column;
        c.spectrum = spectrum;
        c.spectrum_text = spectrum->describe();
        plan.conditions.push_back(std::move(c));
      }
    }
  }
  return plan;
}

}  // namespace seaway::engine
