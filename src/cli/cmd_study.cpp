// traction study NAME: the seed's studies as programs writing a report
// directory. Each study registers itself (see registry.hpp); this file adds
// the `study` command and the `positions` study, the main job.
#include <algorithm>
#include <memory>

#include "cli/model_options.hpp"
#include "cli/registry.hpp"
#include "cli/study_options.hpp"
#include "studies/positions.hpp"

namespace traction::cli {

namespace {

void add_positions_study(CLI::App& study, const CommandContext& ctx) {
  auto o = std::make_shared<report::PositionsStudyOptions>();
  o->command_line = ctx.command_line;
  CLI::App* pos = study.add_subcommand("positions", "inclined vs sitting at 10–40° and 148 N (the main job)");
  add_study_options(pos, *o);
  pos->add_option("--devices", o->devices, "devices compared (the answer compares the first two; add supine)")
      ->delimiter(',')
      ->capture_default_str();
  set_study_run(pos, ctx, [o](const auto& progress) { return report::run_positions_study(*o, progress); });
}

StudyRegistrar positions_registrar("positions", &add_positions_study);

void add_study_command(CLI::App& app, const CommandContext& ctx) {
  CLI::App* study = app.add_subcommand("study", "run one of the seed's studies and write its report");
  study->require_subcommand(1);
  auto adders = study_adders();
  std::sort(adders.begin(), adders.end());
  for (const auto& [name, add] : adders) add(*study, ctx);
}

CommandRegistrar study_registrar("study", &add_study_command);

}  // namespace
}  // namespace traction::cli
