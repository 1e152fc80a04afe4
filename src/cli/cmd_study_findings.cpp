// traction study findings: every check of docs/model-spec.md §9 with pass/fail and its
// numbers; exit status 1 if any fails.
#include <cstdio>
#include <memory>

#include "cli/model_options.hpp"
#include "cli/registry.hpp"
#include "cli/study_options.hpp"
#include "studies/findings.hpp"

namespace traction::cli {

namespace {

void add_findings_study(CLI::App& study, const CommandContext& ctx) {
  auto o = std::make_shared<report::FindingsOptions>();
  auto json = std::make_shared<bool>(false);
  o->command_line = ctx.command_line;
  CLI::App* c = study.add_subcommand(
      "findings", "run every check of docs/model-spec.md §9 and print pass/fail with the numbers");
  c->add_option("--model1", o->model1, "Model 1 for check 1 (Chapter 3)")->capture_default_str();
  c->add_option("--model1-ch45", o->model1_ch45, "Model 1 for checks 2 and 6")->capture_default_str();
  c->add_option("--model2", o->model2, "Model 2")->capture_default_str();
  add_study_options(c, *o);
  c->add_option("--ch3-angles", o->ch3_angles_deg, "check 1: angles, deg")
      ->capture_default_str()
      ->check(angle_deg_number("--ch3-angles"));
  c->add_option("--ch3-forces", o->ch3_forces, "check 1: forces, N")
      ->capture_default_str()
      ->check(force_n_number("--ch3-forces"));
  c->add_option("--hip-angles", o->hip_angles_deg, "check 7: angles, deg")
      ->capture_default_str()
      ->check(angle_deg_number("--hip-angles"));
  c->add_option("--sensitivity-angles", o->sensitivity_angles_deg, "check 8: angles, deg")
      ->capture_default_str()
      ->check(angle_deg_number("--sensitivity-angles"));
  c->add_flag("--json", *json, "print the findings as JSON on stdout");
  int* rc = ctx.rc;
  c->callback([o, json, rc] {
    report::FindingsResult r;
    {
      ProgressLine line("study findings");
      r = report::run_findings_study(*o, [&](double f, const std::string&) { line(f, -1.0); });
    }
    if (*json) {
      std::printf("%s\n", report::findings_json(r).dump(2).c_str());
    } else {
      for (const auto& f : r.findings)
        std::printf("%s  %d. %s\n         %s\n", f.pass ? "pass" : "FAIL", f.number, f.title.c_str(),
                    f.numbers.c_str());
      std::printf("%s; wrote %s\n", r.all_pass() ? "all checks pass" : "some checks fail",
                  r.report_path.c_str());
    }
    *rc = r.all_pass() ? 0 : 1;
  });
}

StudyRegistrar findings_registrar("findings", &add_findings_study);

}  // namespace
}  // namespace traction::cli
