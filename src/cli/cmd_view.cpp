// traction view TRIAL_DIR [TRIAL_DIR ...] [--out FILE]: a self-contained HTML
// page that plays one trial, or several side by side on one time slider.
#include <iostream>
#include <memory>

#include "cli/registry.hpp"
#include "report/trial_view.hpp"

namespace traction::cli {
namespace {

struct ViewOptions {
  std::vector<std::string> dirs, labels;
  std::string out, title;
};

void add_view_command(CLI::App& app, const CommandContext& ctx) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* c = app.add_subcommand(
      "view", "write an HTML page (one file, works offline) that plays trials written by `run --out`");
  c->add_option("trial_dirs", o->dirs, "trial directories (two or more: side by side)")->required();
  c->add_option("--out", o->out, "HTML file (default: TRIAL_DIR/view.html for one trial, compare.html else)");
  c->add_option("--label", o->labels, "a label per trial (default: the directory)");
  c->add_option("--title", o->title, "page title");
  int* rc = ctx.rc;
  c->callback([o, rc] {
    std::string out = o->out;
    if (out.empty()) out = o->dirs.size() == 1 ? o->dirs[0] + "/view.html" : "compare.html";
    std::string title = o->title;
    if (title.empty())
      title = o->dirs.size() == 1 ? "traction trial: " + o->dirs[0] : "traction trials side by side";
    report::write_trial_view(o->dirs, o->labels, title, out);
    std::cout << "wrote " << out << "\n";
    *rc = 0;
  });
}

CommandRegistrar reg("view", &add_view_command);

}  // namespace
}  // namespace traction::cli
