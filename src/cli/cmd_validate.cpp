// traction validate FILE... [--strict]: reads every file completely and prints
// every problem as "file:line: error: element: message", like a compiler.
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "cli/commands.hpp"
#include "traction/parse/model_io.hpp"

namespace traction::cli {
namespace {

/// A file as given, or the model or device of that name.
std::string find_file(const std::string& arg) {
  const std::filesystem::path p(arg);
  if (std::filesystem::exists(p)) return arg;
  if (p.has_extension() || arg.find('/') != std::string::npos) throw std::runtime_error("no such file");
  try {
    return resolve_model_path(arg);
  } catch (const std::exception&) {
  }
  return resolve_device_path(arg);  // throws, listing where it looked
}

int validate_files(const std::vector<std::string>& files, bool strict, bool json) {
  int failed = 0;
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& f : files) {
    Diagnostics d;
    try {
      d = validate_file(find_file(f), LoadOptions{strict});
    } catch (const std::exception& e) {
      d.error({f, 0}, "", e.what());
    }
    if (json) {
      nlohmann::ordered_json items = nlohmann::ordered_json::array();
      for (const auto& item : d.items())
        items.push_back({{"severity", item.severity == Severity::error ? "error" : "warning"},
                         {"file", item.loc.file},
                         {"line", item.loc.line},
                         {"element", item.element},
                         {"message", item.message},
                         {"text", item.str()}});
      out.push_back({{"file", f}, {"ok", !d.has_errors()}, {"diagnostics", items}});
    } else {
      for (const auto& item : d.items()) std::cerr << item.str() << "\n";
    }
    if (d.has_errors()) ++failed;
  }
  if (json) std::cout << out.dump(2) << "\n";
  if (json) return failed ? 1 : 0;
  if (failed) {
    std::cerr << failed << " of " << files.size() << " file(s) have errors\n";
    return 1;
  }
  std::cout << files.size() << " file(s) OK\n";
  return 0;
}

}  // namespace

void add_validate_command(CLI::App& app, int& rc) {
  auto* cmd = app.add_subcommand("validate",
                                 "Check model and device files, reporting every problem with file and line");
  auto files = std::make_shared<std::vector<std::string>>();
  auto strict = std::make_shared<bool>(false);
  cmd->add_option("FILE", *files, "model files (.urdf, derived .xml), device files (.xml), or their names")
      ->required();
  cmd->add_flag("--strict", *strict, "treat unknown elements and attributes as errors");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "print [{file, ok, diagnostics}] as JSON on stdout");
  cmd->callback([files, strict, json, &rc] { rc = validate_files(*files, *strict, *json); });
}

}  // namespace traction::cli
