// The options the `traction study` subcommands share, added from the fields
// their options struct has (each study's own options follow them).
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "cli/model_options.hpp"
#include "cli/registry.hpp"

namespace traction::cli {

/// Adds --model, --engine, --protocol, --angles, --force, --data, --out and
/// --jobs for whichever of model, engine, protocol, angles_deg, force, data,
/// out and jobs `O` has, with its values as the defaults shown by --help.
template <class O>
void add_study_options(CLI::App* s, O& o) {
  if constexpr (requires { o.model; }) s->add_option("--model", o.model, "model")->capture_default_str();
  if constexpr (requires { o.engine; })
    s->add_option("--engine", o.engine, "physics engine")->capture_default_str();
  if constexpr (requires { o.protocol; })
    s->add_option("--protocol", o.protocol, "protocol")->capture_default_str();
  if constexpr (requires { o.angles_deg; })
    s->add_option("--angles", o.angles_deg, "traction angles, deg")
        ->capture_default_str()
        ->check(angle_deg_number("--angles"));
  if constexpr (requires { o.force; })
    s->add_option("--force", o.force, "traction force, N")
        ->capture_default_str()
        ->check(force_n_number("--force"));
  if constexpr (requires { o.data; })
    s->add_option("--data", o.data, "measured data CSV")->capture_default_str();
  if constexpr (requires { o.out; }) s->add_option("--out", o.out, "report directory")->capture_default_str();
  if constexpr (requires { o.jobs; })
    s->add_option("--jobs", o.jobs, "worker threads (0: one per core; results do not depend on it)")
        ->capture_default_str()
        ->check(jobs_number());
}

/// A study's run: takes the progress callback (fraction done, label) and
/// returns the path of the report it wrote.
using StudyRun = std::function<std::string(const std::function<void(double, const std::string&)>& progress)>;

/// Makes `s` run a study whose report directory holds report.md and
/// results.json: `run` works with a progress line on stderr; then the command
/// prints "wrote REPORT" or, with --json (added here), one JSON object on
/// stdout, {"report": REPORT, "results": the results.json next to REPORT},
/// and exits 0.
void set_study_run(CLI::App* s, const CommandContext& ctx, StudyRun run);

}  // namespace traction::cli
