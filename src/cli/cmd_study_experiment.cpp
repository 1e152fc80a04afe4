// traction study experiment: Model 1, Model 1 modified and Model 2 against
// Tables 7/8 (seed Figs. 67–69).
#include <memory>

#include "cli/model_options.hpp"
#include "cli/registry.hpp"
#include "cli/study_options.hpp"
#include "studies/experiment.hpp"

namespace traction::cli {

namespace {

void add_experiment_study(CLI::App& study, const CommandContext& ctx) {
  auto o = std::make_shared<report::ExperimentStudyOptions>();
  o->command_line = ctx.command_line;
  CLI::App* c = study.add_subcommand(
      "experiment", "Model 1, Model 1 modified and Model 2 against Tables 7/8 (Figs. 67-69)");
  c->add_option("--models", o->models, "models to compare")->capture_default_str();
  add_study_options(c, *o);
  set_study_run(c, ctx, [o](const auto& progress) { return report::run_experiment_study(*o, progress); });
}

StudyRegistrar experiment_registrar("experiment", &add_experiment_study);

}  // namespace
}  // namespace traction::cli
