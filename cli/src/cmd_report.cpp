// seaway report DB [--format text|csv|json] [--out DIR]: recomputes and prints a campaign's result tables.
#include <memory>

#include "campaign_report.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "seaway/engine/campaign/campaign_results.hpp"

namespace seaway::cli {

namespace {

struct ReportArgs {
  std::string db, format = "text", out;
};

void run_report(const ReportArgs& args, Context& ctx) {
  check_format(args.format, {"text", "csv", "json"});
  const auto row = db::stored_campaign(args.db);
  db::CampaignStore store(args.db, row, db::OpenPolicy::resume);
  engine::compute_results(store, stored_spec(row, args.db));
  print_report(store, ctx.out, args.format, args.out);
}

}  // namespace

void add_report_command(CLI::App& app, CommandList& commands) {
  auto args = std::make_shared<ReportArgs>();
  auto* cmd = app.add_subcommand("report", "Recompute and print the results of a campaign database");
  cmd->add_option("DB", args->db, "campaign database")->required();
  cmd->add_option("--format", args->format, "text, csv or json")->capture_default_str();
  cmd->add_option("--out", args->out, "directory for the CSV files or report.json (default: stdout)");
  commands.push_back({cmd, [args](Context& ctx) { run_report(*args, ctx); }});
}

}  // namespace seaway::cli
