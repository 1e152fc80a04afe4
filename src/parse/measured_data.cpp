#include "traction/parse/measured_data.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "traction/model/diagnostics.hpp"
#include "traction/parse/model_io.hpp"

namespace traction {

std::optional<double> MeasuredData::find(const std::string& position, const std::string& side,
                                         const std::string& segment, double angle_deg) const {
  for (const auto& v : values)
    if (v.position == position && v.side == side && v.segment == segment &&
        std::abs(v.angle_deg - angle_deg) < 1e-9)
      return v.change;
  return std::nullopt;
}

namespace {
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> f;
  std::string cur;
  std::istringstream in(line);
  while (std::getline(in, cur, ',')) {
    while (!cur.empty() && (cur.back() == '\r' || cur.back() == ' ')) cur.pop_back();
    while (!cur.empty() && cur.front() == ' ') cur.erase(cur.begin());
    f.push_back(cur);
  }
  if (!line.empty() && line.back() == ',') f.emplace_back();
  return f;
}

bool parse_number(const std::string& s, double& v) {
  try {
    std::size_t used = 0;
    v = std::stod(s, &used);
    return used == s.size() && std::isfinite(v);
  } catch (const std::exception&) {
    return false;
  }
}
}  // namespace

MeasuredData read_measured_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open measured data '" + path + "'");
  MeasuredData d;
  d.file = path;
  Diagnostics diags;
  std::string line;
  int n = 0;
  bool header = true;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    const auto f = split_csv(line);
    const SourceLoc loc{path, n};
    if (header) {
      header = false;
      if (f.size() != 5 || f[0] != "position" || f[4] != "change_mm")
        diags.error(loc, "header", "expected 'position,side,segment,angle_deg,change_mm'");
      continue;
    }
    if (f.size() != 5) {
      diags.error(loc, "row", "expected 5 columns, found " + std::to_string(f.size()));
      continue;
    }
    MeasuredValue v;
    v.position = f[0];
    v.side = f[1];
    v.segment = f[2];
    v.line = n;
    double mm = 0;
    if (v.side != "anterior" && v.side != "posterior")
      diags.error(loc, "row", "side must be 'anterior' or 'posterior', got '" + v.side + "'");
    if (!parse_number(f[3], v.angle_deg)) diags.error(loc, "row", "angle_deg '" + f[3] + "' is not a number");
    if (!parse_number(f[4], mm)) diags.error(loc, "row", "change_mm '" + f[4] + "' is not a number");
    v.change = mm * 1e-3;
    d.values.push_back(v);
  }
  diags.throw_if_errors("bad measured data in '" + path + "'");
  return d;
}

std::string resolve_data_path(const std::string& path_or_name) {
  namespace fs = std::filesystem;
  if (fs::exists(path_or_name)) return path_or_name;
  std::string looked;
  for (const auto& dir : model_search_path()) {
    const fs::path p = fs::path(dir) / "data" / path_or_name;
    if (fs::exists(p)) return p.string();
    looked += "\n  " + p.string();
  }
  throw std::runtime_error("no data file '" + path_or_name + "'; looked in:" + looked);
}

}  // namespace traction
