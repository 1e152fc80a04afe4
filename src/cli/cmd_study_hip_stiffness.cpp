// traction study hip-stiffness: Model 2 with the hip stiffness at 30/50/100%
// in both devices, 10–40° at 148 N (seed §5.4.1, Figs. 70/71; docs/model-spec.md §9 check 7).
#include <memory>

#include "cli/model_options.hpp"
#include "cli/registry.hpp"
#include "cli/study_options.hpp"
#include "studies/hip_stiffness.hpp"

namespace traction::cli {

namespace {

void add_hip_stiffness_study(CLI::App& study, const CommandContext& ctx) {
  auto o = std::make_shared<report::HipStiffnessOptions>();
  o->command_line = ctx.command_line;
  CLI::App* s = study.add_subcommand(
      "hip-stiffness",
      "hip stiffness 30/50/100% of 10 Nm/rad, both devices, 10–40° at 148 N (seed Figs. 70/71; check 7)");
  add_study_options(s, *o);
  s->add_option("--hip-percent", o->hip_percent, "hip stiffness, % of the model's (at least two)")
      ->capture_default_str()
      ->check(decimal_number("--hip-percent", 100 * plausible_range(Quantity::scale_factor).min,
                             100 * plausible_range(Quantity::scale_factor).max, "%"));
  auto no_trials = std::make_shared<bool>(false);
  s->add_flag("--no-trial-outputs", *no_trials, "do not write each trial's outputs under OUT/trials/");
  set_study_run(s, ctx, [o, no_trials](const auto& progress) {
    o->write_trials = !*no_trials;
    return report::run_hip_stiffness_study(*o, progress);
  });
}

StudyRegistrar hip_stiffness_registrar("hip-stiffness", &add_hip_stiffness_study);

}  // namespace
}  // namespace traction::cli
