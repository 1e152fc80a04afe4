// traction study held-out: Model 1 -> Model 2 -> Model 3 side by side against
// Tables 7/8, in sample, leave one angle out and cross-device (docs/studies.md).
#include <memory>

#include "cli/discovery_options.hpp"
#include "cli/model_options.hpp"
#include "cli/registry.hpp"
#include "cli/study_options.hpp"
#include "studies/held_out.hpp"

namespace traction::cli {

namespace {

struct HeldOutCli {
  report::HeldOutOptions o;
  std::vector<std::string> entries;
};

void add_held_out_study(CLI::App& study, const CommandContext& ctx) {
  auto c = std::make_shared<HeldOutCli>();
  c->o.command_line = ctx.command_line;
  for (const auto& e : c->o.entries) c->entries.push_back(report::held_out_entry_text(e));
  CLI::App* s = study.add_subcommand("held-out",
                                     "Model 1, 2 and 3 side by side: in sample, leave one angle out and "
                                     "cross-device, on the subjects' spread");
  s->add_option("--models", c->entries,
                "rows: MODEL (as shipped) or MODEL:NAME,NAME (those calibration names refitted)")
      ->capture_default_str()
      ->check(CLI::Validator(
          [](std::string& text) {
            try {
              report::parse_held_out_entry(text);
            } catch (const std::exception& e) {
              return std::string(e.what());
            }
            return std::string();
          },
          "MODEL[:NAME,...]"));
  s->add_option("--noise-floor-mm", c->o.noise_floor_mm, "floor of the per-value sigmas, mm")
      ->capture_default_str()
      ->check(decimal_number("--noise-floor-mm", kMinNoiseMm, kMaxNoiseMm, "mm"));
  s->add_flag("--noise-pooled", c->o.noise_pooled,
              "each device and side's C2-C7 SD pooled over the angles (docs/discovery.md)");
  add_study_options(s, c->o);
  set_study_run(s, ctx, [c](const auto& progress) {
    const auto defaults = report::default_held_out_entries();
    std::vector<report::HeldOutEntry> rows;
    for (const auto& t : c->entries) {
      auto e = report::parse_held_out_entry(t);
      for (const auto& d : defaults)  // a default row keeps its description
        if (report::held_out_entry_text(d) == t) e.note = d.note;
      rows.push_back(e);
    }
    c->o.entries = rows;
    return report::run_held_out_study(c->o, progress);
  });
}

StudyRegistrar held_out_registrar("held-out", &add_held_out_study);

}  // namespace
}  // namespace traction::cli
