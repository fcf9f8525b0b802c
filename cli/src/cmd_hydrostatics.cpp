// seaway hydrostatics: upright hydrostatics of a vessel file (JSON), or its GZ curve (CSV) with --heel.

#include <cmath>
#include <memory>
#include <numbers>

#include "cli_common.hpp"
#include "commands.hpp"
#include "seaway/engine/vessel/hydrostatics.hpp"
#include "seaway/engine/vessel/vessel_file.hpp"
#include "seaway/kernels/parse.hpp"

namespace seaway::cli {

namespace {

struct HydrostaticsArgs {
  std::string vessel;
  std::string heel;
  std::string format = "json";
  bool free_trim = false;
};

void run_hydrostatics(const HydrostaticsArgs& args, Context& ctx) {
  const auto vessel = engine::build_vessel(engine::read_vessel_file(args.vessel));
  if (!args.heel.empty()) {
    check_format(args.format, {"csv", "json"});
    const auto range = kernels::parse_range(args.heel, "--heel", 0.0);
    if (range.max >= 90.0) throw InputError({}, "--heel", args.heel, "MAX is not below 90", "0 <= MIN < MAX < 90 deg");
    const auto degrees = range.values();
    std::vector<double> heel;
    for (double deg : degrees) heel.push_back(deg * std::numbers::pi / 180.0);
    if (args.free_trim) {
      const auto curve = engine::gz_curve_free_trim(vessel.hull, vessel.mass.kg, vessel.mass.lcg, heel);
      std::string text = "heel,gz,trim\n";
      for (std::size_t idx = 0; idx < curve.size(); ++idx) {
        text += shortest(degrees[idx]) + "," + shortest(curve[idx].gz) + "," +
                shortest(curve[idx].trim * 180.0 / std::numbers::pi) + "\n";
      }
      ctx.out << text;
      return;
    }
    const auto curve = engine::gz_curve(vessel.hull, vessel.mass.kg, heel);
    std::string text = "heel,gz\n";
    for (std::size_t idx = 0; idx < curve.size(); ++idx) {
      text += shortest(degrees[idx]) + "," + shortest(curve[idx].gz) + "\n";
    }
    ctx.out << text;
    return;
  }
  check_format(args.format, {"json"});
  const auto h = engine::compute_hydrostatics(vessel.hull, vessel.mass.kg);
  write_json_object(ctx.out, {{"volume", h.volume},
                              {"displacement", vessel.rho * h.volume},
                              {"lcb", h.lcb},
                              {"kb", h.kb},
                              {"vcb", h.vcb},
                              {"awp", h.awp},
                              {"lcf", h.lcf},
                              {"bmt", h.bmt},
                              {"bml", h.bml},
                              {"kg", h.kg},
                              {"gmt", h.gmt},
                              {"gml", h.gml},
                              {"cb", h.cb},
                              {"cm", h.cm},
                              {"cwp", h.cwp},
                              {"length", h.length},
                              {"breadth", h.breadth},
                              {"draft", h.draft},
                              {"mass", vessel.mass.mass},
                              {"lcg", vessel.mass.lcg},
                              {"kxx", vessel.mass.kxx},
                              {"kyy", vessel.mass.kyy},
                              {"kzz", vessel.mass.kzz}});
}

}  // namespace

void add_hydrostatics_command(CLI::App& app, CommandList& commands) {
  auto args = std::make_shared<HydrostaticsArgs>();
  auto* cmd =
      app.add_subcommand("hydrostatics",
                         "Hydrostatics of a vessel file: volume [m^3], centres [m], waterplane [m^2], BM, GM [m], "
                         "form coefficients; or the GZ curve [m] with --heel");
  cmd->add_option("vessel", args->vessel, "vessel file (TOML, docs/hull_and_hydrostatics.md)")->required();
  cmd->add_option("--heel", args->heel, "GZ curve over heel MIN:MAX:STEP [deg] (CSV heel,gz)");
  cmd->add_option("--format", args->format, "output format: json (csv with --heel)")->capture_default_str();
  cmd->add_flag("--free-trim", args->free_trim,
                "with --heel: GZ at free trim (LCB under LCG), CSV heel,gz,trim [deg, m, deg; trim positive bow down]");
  commands.push_back({cmd, [args](Context& ctx) { run_hydrostatics(*args, ctx); }});
}

}  // namespace seaway::cli
