// seaway section2d: 2D sectional added mass and damping (Frank close-fit) for a semicircle, a Lewis form or
// a station of an offsets table, per unit length about the waterline centre point.

#include <cmath>
#include <memory>

#include "cli_common.hpp"
#include "commands.hpp"
#include "seaway/engine/hydro2d/frank_close_fit.hpp"
#include "seaway/engine/vessel/offsets_table.hpp"
#include "seaway/kernels/parse.hpp"
#include "section_input.hpp"

namespace seaway::cli {

namespace {

struct Section2dArgs {
  SectionOptions section;
  std::string omega;
  double rho = 1025.0;
  double g = 9.80665;
  bool infinite = false;
  bool keep_irregular = false;
  std::string format = "csv";
};

std::string row_of(const engine::SectionCoefficients& c, const std::string& omega) {
  return omega + "," + shortest(c.a22) + "," + shortest(c.b22) + "," + shortest(c.a24) + "," + shortest(c.b24) + "," +
         shortest(c.a44) + "," + shortest(c.b44) + "," + shortest(c.a33) + "," + shortest(c.b33) + "\n";
}

/// The section: an offsets station, or between two stations the blend of engine::station_at(); otherwise
/// SectionOptions::contour() (which validates the choice of source and reports its errors).
engine::SectionContour section_contour(const SectionOptions& s) {
  const bool offsets_only = s.semicircle.empty() && s.lewis.empty() && !s.offsets.empty() && !s.station.empty();
  if (!offsets_only || s.panels < 4 || s.panels > 400) return s.contour();
  const auto table = engine::read_offsets(s.offsets);
  const double x = kernels::parse_number(s.station, "--station", "x of a station [m]");
  return engine::wetted_contour(engine::station_at(table, x, "--station").contour);
}

void run_section2d(const Section2dArgs& args, Context& ctx) {
  check_format(args.format, {"csv"});
  if (!(args.rho > 0.0)) throw InputError({}, "--rho", shortest(args.rho), "out of range", "rho > 0 kg/m^3");
  if (!(args.g > 0.0)) throw InputError({}, "--g", shortest(args.g), "out of range", "g > 0 m/s^2");
  const auto omega = kernels::parse_range(args.omega, "--omega", 0.0).values();
  if (omega.front() <= 0.0) throw InputError({}, "--omega", args.omega, "MIN must be positive", "MIN > 0 rad/s");
  engine::CloseFitOptions options;
  options.rho = args.rho;
  options.g = args.g;
  options.panels_per_side = args.section.panels;
  options.remove_irregular_frequencies = !args.keep_irregular;
  const engine::FrankCloseFit solver(engine::wetted_contour(section_contour(args.section)), options);
  std::string text = "omega,a22,b22,a24,b24,a44,b44,a33,b33\n";
  for (double w : omega) text += row_of(solver.solve(w).coefficients, shortest(w));
  if (args.infinite) text += row_of(solver.solve_infinite().coefficients, "inf");
  ctx.out << text;
}

}  // namespace

void add_section2d_command(CLI::App& app, CommandList& commands) {
  auto args = std::make_shared<Section2dArgs>();
  auto* cmd =
      app.add_subcommand("section2d",
                         "2D sectional added mass a' [kg/m, kg m/m, kg m^2/m] and damping b' [per s] by the Frank "
                         "close-fit method, about the waterline centre point");
  args->section.add_to(*cmd);
  cmd->add_option("--omega", args->omega, "frequency range MIN:MAX:STEP [rad/s]")->required();
  cmd->add_option("--rho", args->rho, "water density [kg/m^3]")->capture_default_str();
  cmd->add_option("--g", args->g, "gravity [m/s^2]")->capture_default_str();
  cmd->add_flag("--infinite", args->infinite, "add a row omega=inf with the infinite-frequency added mass");
  cmd->add_flag("--keep-irregular", args->keep_irregular,
                "do not remove irregular frequencies (no interior lid; for demonstration only)");
  cmd->add_option("--format", args->format, "output format: csv")->capture_default_str();
  commands.push_back({cmd, [args](Context& ctx) { run_section2d(*args, ctx); }});
}

}  // namespace seaway::cli
