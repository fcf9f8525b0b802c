// seaway hydro: strip-theory RAOs, added mass and damping (and sectional loads) of a vessel file.

#include <cmath>
#include <memory>
#include <numbers>

#include "cli_common.hpp"
#include "commands.hpp"
#include "seaway/engine/modal/modal_model.hpp"
#include "seaway/engine/strip/sectional_loads.hpp"
#include "seaway/engine/strip/strip_theory.hpp"
#include "seaway/engine/vessel/vessel_file.hpp"
#include "seaway/kernels/parse.hpp"

namespace seaway::cli {

namespace {

struct HydroArgs {
  std::string vessel;
  std::string speed;
  double heading = 180.0;
  std::string omega;
  std::string quantity = "rao";
  std::string model = "stf";
  std::string format = "csv";
  int panels = 12;
  bool transom = false;
};

constexpr const char* dof_names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

std::string amplitude_phase(std::complex<double> value) {
  return "," + shortest(std::abs(value)) + "," + shortest(std::arg(value) * 180.0 / std::numbers::pi);
}

// The motion RAOs of either model (StripModel or ModalSections: response(ω, β, U) with omega_e and rao).
template <typename Model>
std::string rao_csv(const Model& model, const std::vector<double>& omega, double beta, double speed) {
  std::string text = "omega,omega_e";
  for (const char* name : dof_names) text += std::string(",") + name + "_amp," + name + "_phase";
  text += "\n";
  for (double w : omega) {
    const auto r = model.response(w, beta, speed);
    text += shortest(w) + "," + shortest(r.omega_e);
    for (int dof = 0; dof < 6; ++dof) text += amplitude_phase(r.rao(dof));
    text += "\n";
  }
  return text;
}

void write_rao(const engine::StripModel& model, const std::vector<double>& omega, double beta, double speed,
               Context& ctx) {
  ctx.out << rao_csv(model, omega, beta, speed);
}

// The (i, j) pairs STF couples for a port-starboard symmetric hull (1-based), the columns of both models' tables.
const std::vector<std::pair<int, int>>& coupled_pairs() {
  static const std::vector<std::pair<int, int>> pairs{{1, 1}, {2, 2}, {2, 4}, {2, 6}, {3, 3}, {3, 5}, {4, 2},
                                                      {4, 4}, {4, 6}, {5, 3}, {5, 5}, {6, 2}, {6, 4}, {6, 6}};
  return pairs;
}

// The header row of the coefficients CSV: omega_e, then A_ij, B_ij per coupled pair.
std::string coefficients_header() {
  std::string text = "omega_e";
  for (const auto& [i, j] : coupled_pairs())
    text += ",A" + std::to_string(i) + std::to_string(j) + ",B" + std::to_string(i) + std::to_string(j);
  return text + "\n";
}

void write_coefficients(const engine::StripModel& model, const std::vector<double>& omega_e, double speed,
                        Context& ctx) {
  const auto& pairs = coupled_pairs();
  std::string text = coefficients_header();
  for (double we : omega_e) {
    const auto c = model.coefficients(we, speed);
    text += shortest(we);
    for (const auto& [i, j] : pairs) {
      text += "," + shortest(c.added_mass(i - 1, j - 1)) + "," + shortest(c.damping(i - 1, j - 1));
    }
    text += "\n";
  }
  ctx.out << text;
}

void write_loads(const engine::StripModel& model, const engine::Vessel& vessel, const std::vector<double>& omega,
                 double beta, double speed, Context& ctx) {
  const auto& cuts = vessel.cuts;
  if (cuts.empty()) {
    throw InputError(InputLocation{vessel.source, 0, 0}, "loads.cuts", "", "missing for --quantity loads",
                     "[x1, x2, ...] m in the [loads] table");
  }
  const auto weights = engine::weight_distribution(model.x(), vessel);
  std::string text = "omega,omega_e";
  for (const char* load : {"vsf", "hsf", "vbm", "hbm", "torsion"}) {
    for (double cut : cuts)
      text += std::string(",") + load + "_" + shortest(cut) + "_amp," + load + "_" + shortest(cut) + "_phase";
  }
  text += "\n";
  for (double w : omega) {
    const auto r = engine::sectional_loads(model, vessel, weights, cuts, w, beta, speed);
    text += shortest(w) + "," + shortest(r.response.omega_e);
    for (auto member : {&engine::SectionalLoad::vertical_shear, &engine::SectionalLoad::horizontal_shear,
                        &engine::SectionalLoad::vertical_bending, &engine::SectionalLoad::horizontal_bending,
                        &engine::SectionalLoad::torsion}) {
      for (const auto& load : r.loads) text += amplitude_phase(load.*member);
    }
    text += "\n";
  }
  ctx.out << text;
}

// The modal twin's added mass and damping per encounter frequency (the stf columns).
std::string modal_coefficients_csv(const engine::ModalSections& model, const std::vector<double>& omega_e,
                                   double speed) {
  const auto& pairs = coupled_pairs();
  std::string text = coefficients_header();
  for (double we : omega_e) {
    // A and B do not depend on the wave: a beam-sea wave at U = 0 has ω = ω_e; with speed, the wave
    // frequency of a beam sea still gives ω_e = ω.
    const auto r = model.response(we, 0.5 * std::numbers::pi, speed);
    text += shortest(we);
    for (const auto& [i, j] : pairs) {
      text += "," + shortest(r.added_mass(i - 1, j - 1)) + "," + shortest(r.damping(i - 1, j - 1));
    }
    text += "\n";
  }
  return text;
}

// The modal twin's sectional-load RAOs at the vessel's cuts (the stf columns).
std::string modal_loads_csv(const engine::ModalSections& model, const engine::Vessel& vessel,
                            const std::vector<double>& omega, double beta, double speed) {
  const auto& cuts = vessel.cuts;
  if (cuts.empty()) {
    throw InputError(InputLocation{vessel.source, 0, 0}, "loads.cuts", "", "missing for --quantity loads",
                     "[x1, x2, ...] m in the [loads] table");
  }
  std::string text = "omega,omega_e";
  // The stf column order: vsf, hsf, vbm, hbm, torsion; the modal loads are stored vsf, hsf, tm, vbm, hbm.
  const std::array<std::pair<const char*, int>, 5> order{{{"vsf", 0}, {"hsf", 1}, {"vbm", 3}, {"hbm", 4}, {"torsion", 2}}};
  for (const auto& [load, q] : order) {
    for (double cut : cuts)
      text += std::string(",") + load + "_" + shortest(cut) + "_amp," + load + "_" + shortest(cut) + "_phase";
  }
  text += "\n";
  for (double w : omega) {
    const auto r = model.response(w, beta, speed);
    text += shortest(w) + "," + shortest(r.omega_e);
    for (const auto& [load, q] : order) {
      for (const auto& l : r.loads) text += amplitude_phase(l[std::size_t(q)]);
    }
    text += "\n";
  }
  return text;
}

// The modal model's frequency-domain twin (docs/time_domain.md "Modal model"): the same columns as stf.
void run_modal(const engine::Vessel& vessel, const std::vector<double>& omega, const HydroArgs& args, double speed,
               Context& ctx) {
  engine::ModalOptions options;
  options.panels_per_side = args.panels;
  const engine::ModalSections model(vessel, options);
  const double beta = args.heading * std::numbers::pi / 180.0;
  if (args.quantity == "coefficients") {
    ctx.out << modal_coefficients_csv(model, omega, speed);
  } else if (args.quantity == "loads") {
    ctx.out << modal_loads_csv(model, vessel, omega, beta, speed);
  } else {
    ctx.out << rao_csv(model, omega, beta, speed);
  }
}

void run_hydro(const HydroArgs& args, Context& ctx) {
  check_format(args.format, {"csv"});
  if (args.model != "stf" && args.model != "modal") {
    throw InputError({}, "--model", args.model, "unknown model", "stf, modal");
  }
  if (args.quantity != "rao" && args.quantity != "coefficients" && args.quantity != "loads") {
    throw InputError({}, "--quantity", args.quantity, "unknown quantity", "rao, coefficients, loads");
  }
  if (args.panels < 4 || args.panels > 200) {
    throw InputError({}, "--panels", std::to_string(args.panels), "out of range", "4 <= panels <= 200");
  }
  if (!(args.heading >= -360.0 && args.heading <= 360.0)) {
    throw InputError({}, "--heading", shortest(args.heading), "out of range", "-360 <= heading <= 360 deg");
  }
  const auto vessel = engine::build_vessel(engine::read_vessel_file(args.vessel));
  const double speed = args.speed.empty() ? vessel.speed.value_or(0.0)
                                          : kernels::parse_number(args.speed, "--speed", "a speed in m/s");
  const auto range = kernels::parse_range(args.omega, "--omega", 0.0);
  if (range.min <= 0.0) throw InputError({}, "--omega", args.omega, "MIN must be positive", "MIN > 0 rad/s");
  if (args.model == "modal") {
    run_modal(vessel, range.values(), args, speed, ctx);
    return;
  }
  engine::StripOptions options;
  options.panels_per_side = args.panels;
  options.transom_terms = args.transom;
  const engine::StripModel model(vessel, options);
  if (args.quantity == "coefficients") {
    write_coefficients(model, range.values(), speed, ctx);
    return;
  }
  const double beta = args.heading * std::numbers::pi / 180.0;
  if (args.quantity == "loads") {
    write_loads(model, vessel, range.values(), beta, speed, ctx);
    return;
  }
  write_rao(model, range.values(), beta, speed, ctx);
}

}  // namespace

void add_hydro_command(CLI::App& app, CommandList& commands) {
  auto args = std::make_shared<HydroArgs>();
  auto* cmd =
      app.add_subcommand("hydro",
                         "Strip-theory (STF) RAOs [m/m, rad/m, phase deg re the wave at the origin], added mass and "
                         "damping, or sectional-load RAOs of a vessel file");
  cmd->add_option("vessel", args->vessel, "vessel file (TOML, docs/hull_and_hydrostatics.md)")->required();
  cmd->add_option("--speed", args->speed, "forward speed U [m/s] (default: the vessel file's, else 0)");
  cmd->add_option("--heading", args->heading, "wave heading [deg]: 0 following, 90 beam from starboard, 180 head")
      ->capture_default_str();
  cmd->add_option("--omega", args->omega,
                  "wave frequencies MIN:MAX:STEP [rad/s]; encounter frequencies for --quantity coefficients")
      ->required();
  cmd->add_option("--quantity", args->quantity,
                  "rao, coefficients, or loads (sectional-load RAOs [N/m, N m/m] at the vessel file's loads.cuts)")
      ->capture_default_str();
  cmd->add_option(
         "--model", args->model,
         "frequency-domain model: stf (Salvesen-Tuck-Faltinsen) or modal (the modal time-domain model's linear twin)")
      ->capture_default_str();
  cmd->add_option("--panels", args->panels, "close-fit panels per half section")->capture_default_str();
  cmd->add_option("--format", args->format, "output format: csv")->capture_default_str();
  cmd->add_flag("--transom", args->transom, "add the STF transom terms (aft-section end terms) at forward speed");
  commands.push_back({cmd, [args](Context& ctx) { run_hydro(*args, ctx); }});
}

}  // namespace seaway::cli
