#include "cli/usage_errors.hpp"

#include <algorithm>
#include <vector>

namespace traction::cli {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> d(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = d[0];
    d[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return d[b.size()];
}

namespace {

/// The deepest subcommand that was named on the command line (the app itself if none).
const CLI::App* deepest_parsed(const CLI::App* app) {
  for (const CLI::App* s : app->get_subcommands())
    if (s->parsed()) return deepest_parsed(s);
  return app;
}

std::string path_of(const CLI::App* app) {
  std::string p;
  for (const CLI::App* a = app; a && a->get_parent(); a = a->get_parent())
    p = a->get_name() + (p.empty() ? "" : " " + p);
  return p;
}

std::string closest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(3, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) best_d = d, best = c;
  }
  return best;
}

std::vector<std::string> command_names(const CLI::App* app) {
  std::vector<std::string> out;
  for (const CLI::App* s : app->get_subcommands({})) out.push_back(s->get_name());
  return out;
}

std::vector<std::string> option_names(const CLI::App* app) {
  std::vector<std::string> out;
  for (const CLI::Option* o : app->get_options())
    for (const auto& n : o->get_lnames()) out.push_back("--" + n);
  return out;
}

/// The first token of the command line that the parsed (sub)command did not expect.
std::string first_extra(const CLI::App* at, int argc, char** argv) {
  const auto names = command_names(at), opts = option_names(at);
  // Find the token after the subcommand's own name that is neither a known
  // option nor a subcommand: CLI11's message lists them, but we prefer argv.
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.size() > 1 && a[0] == '-') {
      const std::string name = a.substr(0, a.find('='));
      bool known = std::find(opts.begin(), opts.end(), name) != opts.end();
      for (const CLI::App* p = at; !known && p; p = p->get_parent()) {
        const auto po = option_names(p);
        known = std::find(po.begin(), po.end(), name) != po.end();
      }
      if (!known && name != "-h" && name != "--help") return name;
    }
  }
  return "";
}

}  // namespace

std::string usage_error_message(const CLI::App& app, const CLI::ParseError& e, int argc, char** argv) {
  const CLI::App* at = deepest_parsed(&app);
  const std::string where = path_of(at);
  const std::string help = "; see 'traction " + (where.empty() ? "" : where + " ") + "--help'";
  const std::string what = e.what();
  const bool extras = dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr;
  const bool no_command = what.find("subcommand is required") != std::string::npos ||
                          what.find("subcommand required") != std::string::npos;
  if (extras || no_command) {
    const std::string opt = first_extra(at, argc, argv);
    if (!opt.empty()) {
      const std::string near = closest(opt, option_names(at));
      return "unknown option '" + opt + "'" + (where.empty() ? "" : " for '" + where + "'") +
             (near.empty() ? "" : "; did you mean '" + near + "'?") + help;
    }
    // A word where a command was expected.
    const auto names = command_names(at);
    std::string word;
    for (int i = 1; i < argc && word.empty(); ++i) {
      const std::string a = argv[i];
      if (!a.empty() && a[0] != '-' && std::find(names.begin(), names.end(), a) == names.end() &&
          a != where && (where.empty() || where.rfind(a, 0) != 0 || extras))
        word = a;
    }
    if (no_command && (word.empty() || !extras)) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      if (!word.empty() && !extras) {
        const std::string near = closest(word, names);
        return "unknown command '" + word + "'" + (where.empty() ? "" : " for '" + where + "'") +
               (near.empty() ? "" : "; did you mean '" + near + "'?") + " (commands: " + list + ")";
      }
      return "no command given" + (where.empty() ? std::string() : " to '" + where + "'") +
             " (commands: " + list + ")" + help;
    }
    if (!word.empty()) {
      const std::string near = closest(word, names);
      return (names.empty() ? "unexpected argument '" + word + "'" : "unknown command '" + word + "'") +
             (where.empty() ? "" : " for '" + where + "'") +
             (near.empty() ? "" : "; did you mean '" + near + "'?") + help;
    }
  }
  return what + help;
}

}  // namespace traction::cli
