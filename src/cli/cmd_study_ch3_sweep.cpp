// traction study ch3-sweep: Model 1 over traction angle × force in both
// devices with the Chapter 3 protocol (seed §3.3.3, Figs. 27/28; docs/model-spec.md §9 check 1).
#include <memory>

#include "cli/model_options.hpp"
#include "cli/registry.hpp"
#include "cli/study_options.hpp"
#include "studies/ch3_sweep.hpp"

namespace traction::cli {

namespace {

void add_ch3_sweep_study(CLI::App& study, const CommandContext& ctx) {
  auto o = std::make_shared<report::Ch3SweepOptions>();
  o->command_line = ctx.command_line;
  CLI::App* s = study.add_subcommand(
      "ch3-sweep",
      "Model 1, both devices, 10–40° × 60–200 N, Chapter 3 protocol (seed Figs. 27/28; check 1)");
  add_study_options(s, *o);
  s->add_option("--forces", o->forces, "traction forces, N")
      ->capture_default_str()
      ->check(force_n_number("--forces"));
  auto no_trials = std::make_shared<bool>(false);
  s->add_flag("--no-trial-outputs", *no_trials, "do not write each trial's outputs under OUT/trials/");
  set_study_run(s, ctx, [o, no_trials](const auto& progress) {
    o->write_trials = !*no_trials;
    return report::run_ch3_sweep_study(*o, progress);
  });
}

StudyRegistrar ch3_sweep_registrar("ch3-sweep", &add_ch3_sweep_study);

}  // namespace
}  // namespace traction::cli
