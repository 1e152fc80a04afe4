#include "cli/study_options.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace traction::cli {

namespace {

/// {"report": REPORT, "results": <the results.json next to REPORT>}.
nlohmann::ordered_json report_json(const std::string& report) {
  const std::string results = (std::filesystem::path(report).parent_path() / "results.json").string();
  std::ifstream in(results);
  if (!in) throw std::runtime_error("cannot read '" + results + "'");
  nlohmann::ordered_json j;
  j["report"] = report;
  j["results"] = nlohmann::ordered_json::parse(in);
  return j;
}

}  // namespace

void set_study_run(CLI::App* s, const CommandContext& ctx, StudyRun run) {
  auto json = std::make_shared<bool>(false);
  s->add_flag("--json", *json, "print {\"report\", \"results\"} as JSON on stdout");
  int* rc = ctx.rc;
  s->callback([run = std::move(run), json, rc, label = "study " + s->get_name()] {
    std::string report;
    {
      ProgressLine line(label);
      report = run([&](double f, const std::string&) { line(f, -1.0); });
    }
    if (*json)
      std::cout << report_json(report).dump(2) << "\n";
    else
      std::printf("wrote %s\n", report.c_str());
    *rc = 0;
  });
}

}  // namespace traction::cli
