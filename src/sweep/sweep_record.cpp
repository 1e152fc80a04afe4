// Result files of a sweep: one flat JSON object per trial, one field per line,
// ending with a checksum of everything before it; and the combined CSV.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "sweep_internal.hpp"
#include "traction/model/units.hpp"
#include "traction/sweep/sweep.hpp"

namespace traction {

using sweep_detail::exact;
using sweep_detail::json_quote;

namespace {

constexpr const char* kFormat = "traction-sweep-result/1";

struct Writer {
  std::string s = "{\n";
  void raw(const std::string& k, const std::string& v) { s += "  " + json_quote(k) + ": " + v + ",\n"; }
  void str(const std::string& k, const std::string& v) { raw(k, json_quote(v)); }
  void num(const std::string& k, double v) { raw(k, exact(v)); }
  void boolean(const std::string& k, bool v) { raw(k, v ? "true" : "false"); }
  void strings(const std::string& k, const std::vector<std::string>& v) {
    std::string a = "[";
    for (std::size_t i = 0; i < v.size(); ++i) a += (i ? ", " : "") + json_quote(v[i]);
    raw(k, a + "]");
  }
};

// ---- a strict reader of exactly what Writer writes ---------------------------

struct Value {
  enum Kind { string, number, boolean, null, strings } kind = null;
  std::string text;
  double num = 0;
  bool b = false;
  std::vector<std::string> list;
};

bool parse_string(const std::string& s, std::size_t& i, std::string& out) {
  if (i >= s.size() || s[i] != '"') return false;
  ++i;
  out.clear();
  while (i < s.size() && s[i] != '"') {
    char c = s[i++];
    if (c != '\\') {
      out += c;
      continue;
    }
    if (i >= s.size()) return false;
    c = s[i++];
    switch (c) {
      case '"':
        out += '"';
        break;
      case '\\':
        out += '\\';
        break;
      case '/':
        out += '/';
        break;
      case 'n':
        out += '\n';
        break;
      case 't':
        out += '\t';
        break;
      case 'r':
        out += '\r';
        break;
      case 'b':
        out += '\b';
        break;
      case 'f':
        out += '\f';
        break;
      case 'u': {
        if (i + 4 > s.size()) return false;
        unsigned v = 0;
        const auto r = std::from_chars(s.data() + i, s.data() + i + 4, v, 16);
        if (r.ptr != s.data() + i + 4) return false;
        i += 4;
        if (v >= 0x80) return false;  // the writer escapes control characters only
        out += static_cast<char>(v);
        break;
      }
      default:
        return false;
    }
  }
  if (i >= s.size()) return false;
  ++i;
  return true;
}

bool parse_value(const std::string& s, std::size_t& i, Value& v) {
  if (i >= s.size()) return false;
  if (s[i] == '"') {
    v.kind = Value::string;
    return parse_string(s, i, v.text);
  }
  if (s[i] == '[') {
    v.kind = Value::strings;
    ++i;
    if (i < s.size() && s[i] == ']') return ++i, true;
    for (;;) {
      std::string e;
      if (!parse_string(s, i, e)) return false;
      v.list.push_back(e);
      if (i < s.size() && s[i] == ']') return ++i, true;
      if (s.compare(i, 2, ", ") != 0) return false;
      i += 2;
    }
  }
  for (const char* w : {"true", "false", "null"})
    if (s.compare(i, std::strlen(w), w) == 0) {
      i += std::strlen(w);
      v.kind = w[0] == 'n' ? Value::null : Value::boolean;
      v.b = w[0] == 't';
      v.num = NAN;
      return true;
    }
  v.kind = Value::number;
  const auto r = std::from_chars(s.data() + i, s.data() + s.size(), v.num);
  if (r.ec != std::errc()) return false;
  i = static_cast<std::size_t>(r.ptr - s.data());
  return true;
}

bool fail(std::string* why, const std::string& w) {
  if (why) *why = w;
  return false;
}

}  // namespace

std::string SweepRecord::input(const std::string& name) const {
  for (const auto& [k, v] : inputs)
    if (k == name) return v;
  return "";
}

std::string format_sweep_record(const SweepRecord& rec) {
  Writer w;
  w.str("format", kFormat);
  w.str("key", rec.key);
  for (const auto& [k, v] : rec.inputs) w.str("input." + k, v);
  w.str("status", rec.ok ? "ok" : "error");
  if (!rec.ok) {
    w.str("error", rec.error);
  } else {
    const TrialResult& r = rec.result;
    const SeparationSummary& c = r.changes;
    w.num("angle_deg", rad2deg(r.angle));
    w.num("force_N", r.force);
    w.num("dt_s", r.dt);
    w.num("substeps", r.substeps);
    w.strings("segments", c.names);
    auto side = [&](const std::string& p, const SidePair& x) {
      w.num(p + ".anterior_mm", x.anterior * kMmPerM);
      w.num(p + ".posterior_mm", x.posterior * kMmPerM);
    };
    for (std::size_t i = 0; i < c.names.size(); ++i) side("change." + c.names[i], c.segments[i]);
    side("change.c2c7", c.c2c7);
    side("change.upper_c2c4", c.upper);
    side("change.lower_c4c7", c.lower);
    for (std::size_t i = 0; i < r.baseline.size() && i < c.names.size(); ++i)
      side("baseline." + c.names[i], r.baseline[i]);
    w.num("movement.head_displacement_mm", r.movement.head_displacement * kMmPerM);
    w.num("movement.c2_displacement_mm", r.movement.c2_displacement * kMmPerM);
    w.num("movement.c2_rotation_deg", rad2deg(r.movement.c2_rotation));
    w.num("movement.trunk_lean_deg", rad2deg(r.movement.trunk_lean));
    w.boolean("movement.left_backrest", r.movement.left_backrest);
    w.num("end_state.max_body_speed_mm_s", r.max_body_speed_end * kMmPerM);
    w.str("end_state.fastest_body", r.fastest_body_end);
    w.num("settle.time_s", r.settle_time_s);
    w.num("settle.max_body_speed_mm_s", r.max_body_speed_settle * kMmPerM);
    w.str("settle.fastest_body", r.fastest_body_settle);
    w.boolean("settle.at_rest", r.settled);
    w.strings("warnings", r.warnings);
  }
  const std::string body = w.s;
  return body + "  \"checksum\": \"fnv1a64:" + hex64(fnv1a64(body)) + "\"\n}\n";
}

bool parse_sweep_record(const std::string& content, SweepRecord& out, std::string* why) {
  static const std::string tail_head = "  \"checksum\": \"fnv1a64:";
  static const std::size_t tail_len = tail_head.size() + 16 + std::string("\"\n}\n").size();
  if (content.size() < tail_len + 2) return fail(why, "truncated (too short)");
  const std::size_t t = content.size() - tail_len;
  if (content.compare(t, tail_head.size(), tail_head) != 0 ||
      content.compare(content.size() - 4, 4, "\"\n}\n") != 0)
    return fail(why, "truncated (no checksum at the end)");
  const std::string body = content.substr(0, t);
  if (content.substr(t + tail_head.size(), 16) != hex64(fnv1a64(body))) return fail(why, "checksum mismatch");
  if (body.compare(0, 2, "{\n") != 0) return fail(why, "not a result file");

  std::map<std::string, Value> f;
  SweepRecord r;
  std::size_t pos = 2;
  while (pos < body.size()) {
    const std::size_t eol = body.find('\n', pos);
    if (eol == std::string::npos) return fail(why, "unterminated line");
    const std::string line = body.substr(pos, eol - pos);
    pos = eol + 1;
    std::size_t i = 2;
    std::string k;
    Value v;
    if (line.compare(0, 2, "  ") != 0 || !parse_string(line, i, k) || line.compare(i, 2, ": ") != 0)
      return fail(why, "malformed line '" + line + "'");
    i += 2;
    if (!parse_value(line, i, v) || i + 1 != line.size() || line[i] != ',')
      return fail(why, "malformed value in '" + line + "'");
    if (k.rfind("input.", 0) == 0) {
      if (v.kind != Value::string) return fail(why, "input '" + k + "' is not a string");
      r.inputs.emplace_back(k.substr(6), v.text);
    }
    if (!f.emplace(k, std::move(v)).second) return fail(why, "duplicate field '" + k + "'");
  }
  auto str = [&](const std::string& k, std::string& dst) {
    const auto it = f.find(k);
    if (it == f.end() || it->second.kind != Value::string) return false;
    dst = it->second.text;
    return true;
  };
  auto num = [&](const std::string& k, double& dst, double scale = 1.0) {
    const auto it = f.find(k);
    if (it == f.end() || (it->second.kind != Value::number && it->second.kind != Value::null)) return false;
    dst = it->second.num / scale;
    return true;
  };
  std::string format, status;
  if (!str("format", format) || format != kFormat) return fail(why, "unknown format '" + format + "'");
  if (!str("key", r.key) || !str("status", status)) return fail(why, "no key or status");
  if (status == "error") {
    if (!str("error", r.error)) return fail(why, "error record without a message");
    r.ok = false;
  } else if (status == "ok") {
    r.ok = true;
    TrialResult& x = r.result;
    SeparationSummary& c = x.changes;
    double substeps = 0;
    bool good = num("angle_deg", x.angle) && num("force_N", x.force) && num("dt_s", x.dt) &&
                num("substeps", substeps);
    x.angle = deg2rad(x.angle);
    x.substeps = static_cast<int>(substeps);
    const auto seg = f.find("segments");
    if (!good || seg == f.end() || seg->second.kind != Value::strings)
      return fail(why, "missing result fields");
    c.names = seg->second.list;
    auto side = [&](const std::string& p, SidePair& s) {
      return num(p + ".anterior_mm", s.anterior, kMmPerM) && num(p + ".posterior_mm", s.posterior, kMmPerM);
    };
    c.segments.resize(c.names.size());
    x.baseline.resize(c.names.size());
    for (std::size_t i = 0; i < c.names.size(); ++i)
      good = good && side("change." + c.names[i], c.segments[i]) &&
             side("baseline." + c.names[i], x.baseline[i]);
    good = good && side("change.c2c7", c.c2c7) && side("change.upper_c2c4", c.upper) &&
           side("change.lower_c4c7", c.lower);
    good = good && num("movement.head_displacement_mm", x.movement.head_displacement, kMmPerM) &&
           num("movement.c2_displacement_mm", x.movement.c2_displacement, kMmPerM) &&
           num("movement.c2_rotation_deg", x.movement.c2_rotation) &&
           num("movement.trunk_lean_deg", x.movement.trunk_lean) &&
           num("end_state.max_body_speed_mm_s", x.max_body_speed_end, kMmPerM) &&
           str("end_state.fastest_body", x.fastest_body_end) && num("settle.time_s", x.settle_time_s) &&
           num("settle.max_body_speed_mm_s", x.max_body_speed_settle, kMmPerM) &&
           str("settle.fastest_body", x.fastest_body_settle);
    x.movement.c2_rotation = deg2rad(x.movement.c2_rotation);
    x.movement.trunk_lean = deg2rad(x.movement.trunk_lean);
    const auto lb = f.find("movement.left_backrest");
    const auto wn = f.find("warnings");
    const auto sr = f.find("settle.at_rest");
    if (!good || lb == f.end() || lb->second.kind != Value::boolean || wn == f.end() ||
        wn->second.kind != Value::strings || sr == f.end() || sr->second.kind != Value::boolean)
      return fail(why, "missing result fields");
    x.movement.left_backrest = lb->second.b;
    x.settled = sr->second.b;
    x.warnings = wn->second.list;
    x.engine = r.input("engine");
    x.model = r.input("model");
    x.device = r.input("device");
    x.protocol = r.input("protocol");
  } else {
    return fail(why, "unknown status '" + status + "'");
  }
  out = std::move(r);
  return true;
}

bool read_sweep_record(const std::string& dir, const std::string& key, SweepRecord& out, std::string* why) {
  std::ifstream in(dir + "/trials/" + key + ".json", std::ios::binary);
  if (!in) return fail(why, "missing");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (!parse_sweep_record(ss.str(), out, why)) return false;
  if (out.key != key) return fail(why, "holds key " + out.key);
  return true;
}

namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string o = "\"";
  for (const char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

std::string fmt(double v) {
  if (!std::isfinite(v)) return "";
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

}  // namespace

std::string sweep_results_csv(const std::vector<SweepRecord>& records) {
  // Columns: the inputs and tags in first-seen order, then the results.
  std::vector<std::string> inputs, segments;
  std::set<std::string> seen_in, seen_seg;
  for (const auto& r : records) {
    for (const auto& [k, v] : r.inputs)
      if (k != "model_fingerprint" && k != "device_fingerprint" && seen_in.insert(k).second)
        inputs.push_back(k);
    for (const auto& n : r.result.changes.names)
      if (seen_seg.insert(n).second) segments.push_back(n);
  }
  std::ostringstream o;
  o << "key";
  for (const auto& k : inputs) o << ',' << (k == "angle_rad" ? std::string("angle_deg") : k);
  o << ",status,substeps_used";
  for (const char* p : {"c2c7", "upper_c2c4", "lower_c4c7"})
    o << ',' << p << "_anterior_mm," << p << "_posterior_mm";
  o << ",head_displacement_mm,c2_displacement_mm,c2_rotation_deg,trunk_lean_deg,left_backrest"
       ",end_max_body_speed_mm_s,end_fastest_body";
  for (const auto& s : segments) o << ',' << s << "_anterior_mm," << s << "_posterior_mm";
  o << ",warnings,error\n";
  for (const auto& r : records) {
    o << r.key;
    for (const auto& k : inputs) {
      std::string v = r.input(k);
      if (k == "angle_rad" && !v.empty()) v = fmt(rad2deg(std::stod(v)));
      o << ',' << csv_field(v);
    }
    const TrialResult& x = r.result;
    const SeparationSummary& c = x.changes;
    o << ',' << (r.key.empty() ? "not_run" : r.ok ? "ok" : "error");
    if (!r.ok) {
      o << std::string(15 + 2 * segments.size(), ',') << ',' << csv_field(r.error) << '\n';
      continue;
    }
    o << ',' << x.substeps;
    for (const SidePair* p : {&c.c2c7, &c.upper, &c.lower})
      o << ',' << fmt(p->anterior * kMmPerM) << ',' << fmt(p->posterior * kMmPerM);
    o << ',' << fmt(x.movement.head_displacement * kMmPerM) << ','
      << fmt(x.movement.c2_displacement * kMmPerM) << ',' << fmt(rad2deg(x.movement.c2_rotation)) << ','
      << fmt(rad2deg(x.movement.trunk_lean)) << ',' << (x.movement.left_backrest ? "yes" : "no") << ','
      << fmt(x.max_body_speed_end * kMmPerM) << ',' << csv_field(x.fastest_body_end);
    for (const auto& s : segments) {
      std::size_t i = 0;
      while (i < c.names.size() && c.names[i] != s) ++i;
      if (i < c.names.size())
        o << ',' << fmt(c.segments[i].anterior * kMmPerM) << ',' << fmt(c.segments[i].posterior * kMmPerM);
      else
        o << ",,";
    }
    std::string w;
    for (std::size_t i = 0; i < x.warnings.size(); ++i) w += (i ? "; " : "") + x.warnings[i];
    o << ',' << csv_field(w) << ",\n";
  }
  return o.str();
}

}  // namespace traction
