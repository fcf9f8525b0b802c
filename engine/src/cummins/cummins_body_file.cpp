// Reader of the Cummins body file (docs/time_domain.md "Body file").

#include "seaway/engine/cummins/cummins_body_file.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "seaway/kernels/error.hpp"

namespace seaway::engine {

namespace {

constexpr std::array<const char*, 6> mode_names = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

struct Line {
  InputLocation where;
  std::string key;
  std::vector<std::string> values;
  [[nodiscard]] std::string text() const {
    std::string out;
    for (const auto& v : values) out += (out.empty() ? "" : " ") + v;
    return out;
  }
};

double number(const Line& line, const std::string& text, const std::string& allowed) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(value)) {
    throw InputError(line.where, line.key, text, "not a finite number", allowed);
  }
  return value;
}

void expect_count(const Line& line, std::size_t count, const std::string& allowed) {
  if (line.values.size() != count)
    throw InputError(line.where, line.key, line.text(), "wrong number of values", allowed);
}

Eigen::Index mode_index(const Line& line, const std::string& text) {
  const std::string allowed = "I J VALUE with I, J in 1..6";
  const double v = number(line, text, allowed);
  if (v != std::floor(v) || v < 1 || v > 6)
    throw InputError(line.where, line.key, line.text(), "mode out of range", allowed);
  return static_cast<Eigen::Index>(v) - 1;
}

void read_modes(const Line& line, CumminsBody& body) {
  const std::string allowed = "one or more of surge, sway, heave, roll, pitch, yaw";
  if (line.values.empty()) throw InputError(line.where, line.key, "", "no modes", allowed);
  for (const auto& name : line.values) {
    const auto it = std::find(mode_names.begin(), mode_names.end(), name);
    if (it == mode_names.end()) throw InputError(line.where, line.key, name, "unknown mode", allowed);
    body.modes.push_back(static_cast<std::size_t>(it - mode_names.begin()));
  }
  std::sort(body.modes.begin(), body.modes.end());
  body.modes.erase(std::unique(body.modes.begin(), body.modes.end()), body.modes.end());
}

void read_positive(const Line& line, CumminsBody& body, Eigen::Index first, std::size_t count,
                   const std::string& allowed) {
  expect_count(line, count, allowed);
  for (std::size_t k = 0; k < count; ++k) {
    const double v = number(line, line.values[k], allowed);
    if (!(v > 0.0)) throw InputError(line.where, line.key, line.values[k], "must be positive", allowed);
    const Eigen::Index idx = first + static_cast<Eigen::Index>(count == 1 ? 0 : k);
    if (count == 1) {
      for (Eigen::Index i = 0; i < 3; ++i) body.mass(i, i) = v;
    } else {
      body.mass(idx, idx) = v;
    }
  }
}

void read_entry(const Line& line, Eigen::MatrixXd& matrix) {
  const std::string allowed = "I J VALUE with I, J in 1..6";
  expect_count(line, 3, allowed);
  const auto i = mode_index(line, line.values[0]), j = mode_index(line, line.values[1]);
  matrix(i, j) += number(line, line.values[2], allowed);
}

std::vector<Line> read_lines(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError({}, "--mass-file", path, "cannot open", "a readable body file");
  std::vector<Line> lines;
  std::string text;
  for (int number_of_line = 1; std::getline(in, text); ++number_of_line) {
    text = text.substr(0, text.find('#'));
    std::istringstream words(text);
    Line line{{path, number_of_line, 0}, {}, {}};
    if (!(words >> line.key)) continue;
    for (std::string word; words >> word;) line.values.push_back(word);
    lines.push_back(std::move(line));
  }
  return lines;
}

}  // namespace

CumminsBody read_cummins_body(const std::string& path, const HydroDatabase& db) {
  CumminsBody body;
  if (db.hydrostatic_stiffness) body.stiffness = *db.hydrostatic_stiffness;
  bool has_modes = false, has_mass = false;
  for (const auto& line : read_lines(path)) {
    if (line.key == "modes") {
      read_modes(line, body), has_modes = true;
    } else if (line.key == "mass") {
      read_positive(line, body, 0, 1, "> 0 kg"), has_mass = true;
    } else if (line.key == "inertia") {
      read_positive(line, body, 3, 3, "IXX IYY IZZ > 0 kg*m^2");
    } else if (line.key == "stiffness") {
      read_entry(line, body.stiffness);
    } else if (line.key == "damping") {
      read_entry(line, body.linear_damping);
    } else {
      throw InputError(line.where, line.key, line.text(), "unknown key", "modes, mass, inertia, stiffness, damping");
    }
  }
  const InputLocation file{path, 0, 0};
  if (!has_modes) throw InputError(file, "modes", "", "missing", "a line 'modes NAME...'");
  if (!has_mass) throw InputError(file, "mass", "", "missing", "a line 'mass KG' with KG > 0");
  for (const std::size_t mode : body.modes) {
    const auto m = static_cast<Eigen::Index>(mode);
    if (!(body.mass(m, m) > 0.0)) {
      throw InputError(file, "inertia", "", std::string("missing for active mode ") + mode_names[mode],
                       "a line 'inertia IXX IYY IZZ' > 0 kg*m^2");
    }
  }
  return body;
}

}  // namespace seaway::engine
