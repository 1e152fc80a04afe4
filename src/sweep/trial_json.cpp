// A trial's result as JSON (trial_json.hpp): written with nlohmann-json, read
// back field by field.
#include "trial_json.hpp"

#include <cmath>

#include "traction/model/units.hpp"

namespace traction {

using nlohmann::ordered_json;

namespace sweep_detail {

namespace {
const ordered_json& empty_object() {
  static const ordered_json e = ordered_json::object();
  return e;
}
}  // namespace

JsonFields::JsonFields(const ordered_json& j) : j_(j) {
  if (!j_.is_object()) problem_ = "not a JSON object";
}

const ordered_json* JsonFields::get(const std::string& key, bool (*ok)(const ordered_json&),
                                    const char* kind) {
  if (!j_.is_object()) return nullptr;
  const auto it = j_.find(key);
  if (it != j_.end() && ok(*it)) return &*it;
  if (problem_.empty())
    problem_ = "field '" + key + "' " + (it == j_.end() ? "missing" : "is not " + std::string(kind));
  return nullptr;
}

double JsonFields::num(const std::string& key) {
  const auto* v = get(
      key, [](const ordered_json& x) { return x.is_number() || x.is_null(); }, "a number");
  return v && v->is_number() ? v->get<double>() : NAN;
}

std::string JsonFields::str(const std::string& key) {
  const auto* v = get(
      key, [](const ordered_json& x) { return x.is_string(); }, "a string");
  return v ? v->get<std::string>() : std::string();
}

bool JsonFields::boolean(const std::string& key) {
  const auto* v = get(
      key, [](const ordered_json& x) { return x.is_boolean(); }, "true or false");
  return v && v->get<bool>();
}

std::vector<std::string> JsonFields::strings(const std::string& key) {
  const auto* v = get(
      key,
      [](const ordered_json& x) {
        if (!x.is_array()) return false;
        for (const auto& e : x)
          if (!e.is_string()) return false;
        return true;
      },
      "a list of strings");
  return v ? v->get<std::vector<std::string>>() : std::vector<std::string>();
}

const ordered_json& JsonFields::object(const std::string& key) {
  const auto* v = get(
      key, [](const ordered_json& x) { return x.is_object(); }, "an object");
  return v ? *v : empty_object();
}

}  // namespace sweep_detail

using sweep_detail::JsonFields;

ordered_json sides_json(const SidePair& p) {
  return {{"anterior_mm", p.anterior * kMmPerM}, {"posterior_mm", p.posterior * kMmPerM}};
}

void add_sums_json(ordered_json& j, const SeparationSummary& changes) {
  j["c2c7"] = sides_json(changes.c2c7);
  j["upper_c2c4"] = sides_json(changes.upper);
  j["lower_c4c7"] = sides_json(changes.lower);
}

ordered_json trial_result_json(const TrialResult& r) {
  ordered_json j;
  j["engine"] = r.engine;
  j["model"] = r.model;
  j["device"] = r.device;
  const double angle = std::round(rad2deg(r.angle) * 1e9) / 1e9;  // 30, not 29.999999999999996 or 30.0
  if (angle == std::floor(angle) && std::abs(angle) < 1e6)
    j["angle_deg"] = static_cast<long long>(angle);
  else
    j["angle_deg"] = angle;
  j["force_N"] = r.force;
  j["protocol"] = r.protocol;
  j["dt_s"] = r.dt;
  j["substeps"] = r.substeps;
  ordered_json seg;
  for (std::size_t i = 0; i < r.changes.names.size(); ++i)
    seg[r.changes.names[i]] = sides_json(r.changes.segments[i]);
  j["segments"] = seg;
  add_sums_json(j, r.changes);
  j["movement"] = {{"head_displacement_mm", r.movement.head_displacement * kMmPerM},
                   {"c2_displacement_mm", r.movement.c2_displacement * kMmPerM},
                   {"c2_rotation_deg", rad2deg(r.movement.c2_rotation)},
                   {"trunk_lean_deg", rad2deg(r.movement.trunk_lean)},
                   {"left_backrest", r.movement.left_backrest}};
  j["end_state"] = {{"max_body_speed_mm_s", r.max_body_speed_end * kMmPerM},
                    {"fastest_body", r.fastest_body_end}};
  j["settle"] = {{"time_s", r.settle_time_s},
                 {"max_body_speed_mm_s", r.max_body_speed_settle * kMmPerM},
                 {"fastest_body", r.fastest_body_settle},
                 {"at_rest", r.settled},
                 {"started_at_rest", r.rest_solve.used}};
  j["warnings"] = r.warnings;
  return j;
}

namespace {

/// A sides_json object, back in m; its problem (if any) goes to `problem`.
SidePair sides_from(const ordered_json& j, std::string& problem) {
  JsonFields f(j);
  const SidePair p{f.num("anterior_mm") / kMmPerM, f.num("posterior_mm") / kMmPerM};
  if (problem.empty() && !f.problem().empty()) problem = f.problem();
  return p;
}

}  // namespace

bool trial_result_from_json(const ordered_json& j, TrialResult& out, std::string* why) {
  JsonFields f(j);
  std::string problem;
  TrialResult x;
  x.engine = f.str("engine");
  x.model = f.str("model");
  x.device = f.str("device");
  x.angle = deg2rad(f.num("angle_deg"));
  x.force = f.num("force_N");
  x.protocol = f.str("protocol");
  x.dt = f.num("dt_s");
  const double substeps = f.num("substeps");
  x.substeps = std::isfinite(substeps) ? static_cast<int>(substeps) : 0;
  const auto seg = j.find("segments");  // null when there are none
  if (seg == j.end() || !(seg->is_object() || seg->is_null())) problem = "field 'segments' is not an object";
  if (seg != j.end() && seg->is_object())
    for (const auto& [name, v] : seg->items()) {
      x.changes.names.push_back(name);
      x.changes.segments.push_back(sides_from(v, problem));
    }
  x.changes.c2c7 = sides_from(f.object("c2c7"), problem);
  x.changes.upper = sides_from(f.object("upper_c2c4"), problem);
  x.changes.lower = sides_from(f.object("lower_c4c7"), problem);
  JsonFields mv(f.object("movement")), end(f.object("end_state")), settle(f.object("settle"));
  x.movement.head_displacement = mv.num("head_displacement_mm") / kMmPerM;
  x.movement.c2_displacement = mv.num("c2_displacement_mm") / kMmPerM;
  x.movement.c2_rotation = deg2rad(mv.num("c2_rotation_deg"));
  x.movement.trunk_lean = deg2rad(mv.num("trunk_lean_deg"));
  x.movement.left_backrest = mv.boolean("left_backrest");
  x.max_body_speed_end = end.num("max_body_speed_mm_s") / kMmPerM;
  x.fastest_body_end = end.str("fastest_body");
  x.settle_time_s = settle.num("time_s");
  x.max_body_speed_settle = settle.num("max_body_speed_mm_s") / kMmPerM;
  x.fastest_body_settle = settle.str("fastest_body");
  x.settled = settle.boolean("at_rest");
  // Absent in records written before the start at rest: they started at the reference pose.
  if (const auto& so = f.object("settle"); so.contains("started_at_rest"))
    x.rest_solve.used = settle.boolean("started_at_rest");
  x.warnings = f.strings("warnings");
  for (const JsonFields* g : {&f, &mv, &end, &settle})
    if (problem.empty()) problem = g->problem();
  if (!problem.empty()) {
    if (why) *why = problem;
    return false;
  }
  out = std::move(x);
  return true;
}

}  // namespace traction
