// traction study stiffness-sensitivity: Model 2 with one disc stiffness group
// at ±30%, both devices, 148 N (seed §5.4.2, Tables 16/17; docs/model-spec.md §9 check 8).
#include <memory>

#include "cli/model_options.hpp"
#include "cli/registry.hpp"
#include "cli/study_options.hpp"
#include "studies/stiffness_sensitivity.hpp"

namespace traction::cli {

namespace {

void add_stiffness_sensitivity_study(CLI::App& study, const CommandContext& ctx) {
  auto o = std::make_shared<report::StiffnessSensitivityOptions>();
  o->command_line = ctx.command_line;
  CLI::App* s = study.add_subcommand(
      "stiffness-sensitivity",
      "rotational/axial/shear/all-disc stiffness at ±30%, both devices, 148 N (seed Tables 16/17; check 8)");
  add_study_options(s, *o);
  s->add_option("--groups", o->groups, "parameter groups (see --scale)")->capture_default_str();
  s->add_option("--factors", o->factors, "scale factors")
      ->capture_default_str()
      ->check(plausible_number("--factors", Quantity::scale_factor));
  auto no_trials = std::make_shared<bool>(false);
  s->add_flag("--no-trial-outputs", *no_trials, "do not write each trial's outputs under OUT/trials/");
  set_study_run(s, ctx, [o, no_trials](const auto& progress) {
    o->write_trials = !*no_trials;
    return report::run_stiffness_sensitivity_study(*o, progress);
  });
}

StudyRegistrar stiffness_sensitivity_registrar("stiffness-sensitivity", &add_stiffness_sensitivity_study);

}  // namespace
}  // namespace traction::cli
