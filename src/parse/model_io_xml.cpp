// Reading tinyxml2 elements with units and line numbers (model_io_xml.hpp).
#include "model_io_xml.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace traction::io {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

void XmlContext::unknown(const SourceLoc& l, const std::string& element, const std::string& msg) const {
  if (strict)
    diags->error(l, element, msg + " (strict mode)");
  else
    diags->warning(l, element, msg + " (ignored)");
}

Attrs::Attrs(const XmlContext& ctx, const tinyxml2::XMLElement* e, std::string label)
    : ctx_(ctx), e_(e), label_(std::move(label)) {}

void Attrs::error(const std::string& msg) {
  ++errors_;
  ctx_.diags->error(loc(), label_, msg);
}

void Attrs::warning(const std::string& msg) { ctx_.diags->warning(loc(), label_, msg); }

const char* Attrs::raw(const char* name, bool required) {
  asked_.insert(name);
  const char* v = e_->Attribute(name);
  if (!v && required) error("missing required attribute '" + std::string(name) + "'");
  return v;
}

std::optional<std::string> Attrs::text(const char* name, bool required) {
  const char* v = raw(name, required);
  if (!v) return std::nullopt;
  return std::string(v);
}

std::optional<double> Attrs::quantity(const char* name, Dimension dim, bool required) {
  const char* v = raw(name, required);
  if (!v) return std::nullopt;
  const ParsedQuantity q = parse_quantity(v, dim);
  if (!q.error.empty()) {
    error("attribute '" + std::string(name) + "': " + q.error);
    return std::nullopt;
  }
  return q.si;
}

std::optional<std::pair<double, Dimension>> Attrs::any_quantity(const char* name, bool required) {
  const char* v = raw(name, required);
  if (!v) return std::nullopt;
  std::string s = v;
  const auto unit_start = s.find_first_not_of("+-0123456789.eE \t");
  const std::string unit = unit_start == std::string::npos ? "" : s.substr(unit_start);
  const auto dim = unit_dimension(unit);
  if (!dim) {
    error("attribute '" + std::string(name) + "': unknown unit '" + unit + "' in '" + s + "'");
    return std::nullopt;
  }
  const ParsedQuantity q = parse_quantity(s, *dim);
  if (!q.error.empty()) {
    error("attribute '" + std::string(name) + "': " + q.error);
    return std::nullopt;
  }
  return std::make_pair(q.si, *dim);
}

namespace {
/// Splits "a b rest" into two numbers and the rest; false if not two numbers.
bool two_numbers(const std::string& s, double& a, double& b, std::string& rest) {
  std::istringstream in(s);
  if (!(in >> a >> b)) return false;
  std::getline(in, rest);
  const auto first = rest.find_first_not_of(" \t");
  rest = first == std::string::npos ? "" : rest.substr(first);
  return true;
}
}  // namespace

std::optional<Vec2> Attrs::point(const char* name, bool required) {
  const char* v = raw(name, required);
  if (!v) return std::nullopt;
  double y = 0, z = 0;
  std::string unit;
  if (!two_numbers(v, y, z, unit)) {
    error("attribute '" + std::string(name) + "': expected 'y z unit' (e.g. '-0.260 1.050 m'), got '" + v +
          "'");
    return std::nullopt;
  }
  const ParsedQuantity q = parse_quantity("1 " + unit, Dimension::length);
  if (!q.error.empty()) {
    error("attribute '" + std::string(name) + "': '" + v +
          "': expected 'y z unit' with a length unit (m, mm, cm)");
    return std::nullopt;
  }
  if (!std::isfinite(y) || !std::isfinite(z)) {
    error("attribute '" + std::string(name) + "': coordinates must be finite, got '" + v + "'");
    return std::nullopt;
  }
  return Vec2(y * q.si, z * q.si);
}

std::optional<Vec2> Attrs::direction(const char* name, bool required) {
  const char* v = raw(name, required);
  if (!v) return std::nullopt;
  double y = 0, z = 0;
  std::string rest;
  if (!two_numbers(v, y, z, rest) || !rest.empty()) {
    error("attribute '" + std::string(name) + "': expected a direction 'y z' (plain numbers), got '" + v +
          "'");
    return std::nullopt;
  }
  const Vec2 n(y, z);
  if (!std::isfinite(n.norm()) || n.norm() == 0.0) {
    error("attribute '" + std::string(name) + "': direction must be finite and non-zero, got '" + v + "'");
    return std::nullopt;
  }
  return n.normalized();
}

std::optional<std::string> Attrs::choice(const char* name, std::initializer_list<const char*> choices,
                                         bool required) {
  auto v = text(name, required);
  if (!v) return std::nullopt;
  std::vector<std::string> all;
  for (const char* c : choices) {
    if (*v == c) return v;
    all.emplace_back(c);
  }
  error("attribute '" + std::string(name) + "': '" + *v + "' is not one of: " + join(all));
  return std::nullopt;
}

void Attrs::finish() {
  if (finished_) return;
  finished_ = true;
  for (const auto* a = e_->FirstAttribute(); a; a = a->Next())
    if (!asked_.count(a->Name())) {
      std::vector<std::string> known(asked_.begin(), asked_.end());
      ctx_.unknown(loc(), label_,
                   "unknown attribute '" + std::string(a->Name()) + "' on <" + e_->Name() +
                       "> (allowed here: " + join(known) + ")");
    }
}

void check_children(const XmlContext& ctx, const tinyxml2::XMLElement* e, const std::string& label,
                    std::initializer_list<const char*> allowed) {
  for (const auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    bool ok = false;
    std::vector<std::string> names;
    for (const char* a : allowed) {
      ok = ok || std::string(c->Name()) == a;
      names.emplace_back(a);
    }
    if (!ok)
      ctx.unknown(ctx.loc(c), label,
                  "unknown element <" + std::string(c->Name()) + "> in <" + e->Name() +
                      "> (allowed: " + (names.empty() ? "none" : join(names)) + ")");
  }
}

void check_version(Attrs& a) {
  const auto v = a.text("version", false);
  const std::string supported = "supported: " + std::to_string(kFormatVersion);
  if (!v) {
    a.error("missing required attribute 'version' (" + supported + ")");
    return;
  }
  if (*v != std::to_string(kFormatVersion))
    a.error("unsupported format version '" + *v + "' (" + supported +
            "); this build of traction cannot read it");
}

bool load_xml(const XmlContext& ctx, tinyxml2::XMLDocument& doc, const std::string& path) {
  const tinyxml2::XMLError rc = doc.LoadFile(path.c_str());
  if (rc == tinyxml2::XML_ERROR_FILE_NOT_FOUND || rc == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED) {
    ctx.diags->error({ctx.file, 0}, "", "cannot open file");
    return false;
  }
  if (rc != tinyxml2::XML_SUCCESS) {
    const char* what = doc.ErrorStr();
    ctx.diags->error({ctx.file, doc.ErrorLineNum()}, "",
                     std::string("malformed XML: ") + (what ? what : "parse error"));
    return false;
  }
  if (!doc.RootElement()) {
    ctx.diags->error({ctx.file, 0}, "", "no root element");
    return false;
  }
  return true;
}

}  // namespace traction::io
