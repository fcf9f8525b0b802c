// seaway merge A.db B.db ... -o OUT.db: joins shard databases of one campaign and recomputes the results.
#include <filesystem>
#include <memory>

#include "campaign_report.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "seaway/engine/campaign/campaign_results.hpp"

namespace seaway::cli {

namespace {

struct MergeArgs {
  std::vector<std::string> inputs;
  std::string output;
};

void run_merge(const MergeArgs& args, Context& ctx) {
  const auto first = db::stored_campaign(args.inputs.front());
  for (const auto& path : args.inputs) {
    if (std::filesystem::exists(args.output) && std::filesystem::equivalent(path, args.output)) {
      throw InputError({}, "-o", args.output, "the output is one of the inputs", "a new database path");
    }
  }
  db::CampaignStore out(args.output, first, db::OpenPolicy::resume);
  for (const auto& path : args.inputs) out.merge_from(path);
  engine::compute_results(out, stored_spec(first, args.output));
  ctx.out << "seaway merge: " << args.inputs.size() << " databases into " << args.output << ": "
          << out.count(db::RealizationStatus::done) << " done, " << out.count(db::RealizationStatus::failed)
          << " failed, " << out.count(db::RealizationStatus::pending) << " pending\n";
}

}  // namespace

void add_merge_command(CLI::App& app, CommandList& commands) {
  auto args = std::make_shared<MergeArgs>();
  auto* cmd = app.add_subcommand("merge", "Join shard databases of one campaign into one database");
  cmd->add_option("DB", args->inputs, "shard databases")->required();
  cmd->add_option("-o,--out", args->output, "merged database")->required();
  commands.push_back({cmd, [args](Context& ctx) { run_merge(*args, ctx); }});
}

}  // namespace seaway::cli
