// Quantities with units in model files (units.hpp). Model files state every
// unit; there is no default unit, so a bare number is an error except for
// dimensionless values.
#include "traction/model/units.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string_view>

namespace traction {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct UnitEntry {
  std::string_view text;  // canonical form: no '.', '*', '^', spaces; '²' -> '2'
  Dimension dim;
  double to_si;
};

// Canonical spellings. "N.m", "N·m", "N*m" all canonicalise to "Nm".
constexpr std::array kUnits{
    UnitEntry{"m", Dimension::length, 1.0},
    UnitEntry{"mm", Dimension::length, 1e-3},
    UnitEntry{"cm", Dimension::length, 1e-2},
    UnitEntry{"rad", Dimension::angle, 1.0},
    UnitEntry{"deg", Dimension::angle, kDeg},
    UnitEntry{"kg", Dimension::mass, 1.0},
    UnitEntry{"g", Dimension::mass, 1e-3},
    UnitEntry{"kgm2", Dimension::inertia, 1.0},
    UnitEntry{"kgcm2", Dimension::inertia, 1e-4},
    UnitEntry{"kgmm2", Dimension::inertia, 1e-6},
    UnitEntry{"N", Dimension::force, 1.0},
    UnitEntry{"kN", Dimension::force, 1e3},
    UnitEntry{"Nm", Dimension::moment, 1.0},
    UnitEntry{"Nmm", Dimension::moment, 1e-3},
    UnitEntry{"s", Dimension::time, 1.0},
    UnitEntry{"ms", Dimension::time, 1e-3},
    UnitEntry{"N/m", Dimension::lin_stiffness, 1.0},
    UnitEntry{"N/mm", Dimension::lin_stiffness, 1e3},
    UnitEntry{"kN/m", Dimension::lin_stiffness, 1e3},
    UnitEntry{"Nm/rad", Dimension::rot_stiffness, 1.0},
    UnitEntry{"Nm/deg", Dimension::rot_stiffness, 1.0 / kDeg},
    UnitEntry{"Ns/m", Dimension::lin_damping, 1.0},
    UnitEntry{"Ns/mm", Dimension::lin_damping, 1e3},
    UnitEntry{"Nms/rad", Dimension::rot_damping, 1.0},
    UnitEntry{"Nms/deg", Dimension::rot_damping, 1.0 / kDeg},
};

std::string canonical_unit(std::string_view u) {
  std::string out;
  for (std::size_t i = 0; i < u.size(); ++i) {
    const unsigned char ch = static_cast<unsigned char>(u[i]);
    if (ch == 0xC2 && i + 1 < u.size()) {  // UTF-8 '·' (B7) and '²' (B2)
      const unsigned char next = static_cast<unsigned char>(u[i + 1]);
      if (next == 0xB7) {
        ++i;
        continue;
      }
      if (next == 0xB2) {
        out += '2';
        ++i;
        continue;
      }
    }
    if (ch == '.' || ch == '*' || ch == '^' || ch == ' ' || ch == '\t') continue;
    out += static_cast<char>(ch);
  }
  return out;
}

const UnitEntry* find_unit(std::string_view unit) {
  const std::string c = canonical_unit(unit);
  for (const auto& e : kUnits)
    if (e.text == c) return &e;
  return nullptr;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

/// 'text' in quotes. (Built by appending: "'" + std::string(...) trips a
/// false -Wrestrict in GCC 12.)
std::string quoted(std::string_view t) {
  std::string s;
  s.reserve(t.size() + 2);
  s += '\'';
  s.append(t);
  s += '\'';
  return s;
}

/// "a length", "an angle".
std::string a_dim(Dimension dim) {
  const std::string n = dimension_name(dim);
  return (std::string("aeiou").find(n[0]) != std::string::npos ? "an " : "a ") + n;
}

std::string expected(Dimension dim) { return a_dim(dim) + " (e.g. " + display_unit(dim) + ")"; }

}  // namespace

const char* dimension_name(Dimension d) {
  switch (d) {
    case Dimension::length:
      return "length";
    case Dimension::angle:
      return "angle";
    case Dimension::mass:
      return "mass";
    case Dimension::inertia:
      return "moment of inertia";
    case Dimension::force:
      return "force";
    case Dimension::moment:
      return "moment";
    case Dimension::time:
      return "time";
    case Dimension::lin_stiffness:
      return "linear stiffness";
    case Dimension::rot_stiffness:
      return "rotational stiffness";
    case Dimension::lin_damping:
      return "linear damping";
    case Dimension::rot_damping:
      return "rotational damping";
    case Dimension::dimensionless:
      return "dimensionless number";
  }
  return "?";
}

const char* si_unit(Dimension d) {
  switch (d) {
    case Dimension::length:
      return "m";
    case Dimension::angle:
      return "rad";
    case Dimension::mass:
      return "kg";
    case Dimension::inertia:
      return "kg.m2";
    case Dimension::force:
      return "N";
    case Dimension::moment:
      return "Nm";
    case Dimension::time:
      return "s";
    case Dimension::lin_stiffness:
      return "N/m";
    case Dimension::rot_stiffness:
      return "Nm/rad";
    case Dimension::lin_damping:
      return "N.s/m";
    case Dimension::rot_damping:
      return "Nm.s/rad";
    case Dimension::dimensionless:
      return "";
  }
  return "";
}

const char* display_unit(Dimension d) {
  switch (d) {
    case Dimension::length:
      return "mm";
    case Dimension::angle:
      return "deg";
    case Dimension::mass:
      return "kg";
    case Dimension::inertia:
      return "kg.cm2";
    case Dimension::force:
      return "N";
    case Dimension::moment:
      return "Nm";
    case Dimension::time:
      return "s";
    case Dimension::lin_stiffness:
      return "N/mm";
    case Dimension::rot_stiffness:
      return "Nm/deg";
    case Dimension::lin_damping:
      return "N.s/mm";
    case Dimension::rot_damping:
      return "Nm.s/deg";
    case Dimension::dimensionless:
      return "";
  }
  return "";
}

std::string format_quantity(double si, Dimension d) {
  const UnitEntry* u = find_unit(display_unit(d));
  const double v = u ? si / u->to_si : si;
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  std::string s = buf;
  if (d != Dimension::dimensionless) s += std::string(" ") + display_unit(d);
  return s;
}

std::optional<Dimension> unit_dimension(const std::string& unit) {
  if (trim(unit).empty()) return Dimension::dimensionless;
  const UnitEntry* u = find_unit(unit);
  if (!u) return std::nullopt;
  return u->dim;
}

ParsedQuantity parse_quantity(const std::string& text, Dimension dim) {
  ParsedQuantity r;
  const std::string_view t = trim(text);
  if (t.empty()) {
    r.error = "empty value, expected " + expected(dim);
    return r;
  }
  double v = 0.0;
  // from_chars rejects a leading '+', which people write ("+1.5 mm").
  const char* first = t.data() + (t.front() == '+' && t.size() > 1 && t[1] != '-' ? 1 : 0);
  const auto [end, ec] = std::from_chars(first, t.data() + t.size(), v);
  if (ec == std::errc::result_out_of_range) {
    r.error = quoted(t) + ": the number is beyond the range of a double (about 1e-308 to 1e308)";
    return r;
  }
  if (ec != std::errc() || end == first) {
    r.error = quoted(t) + " does not start with a number";
    return r;
  }
  // from_chars reads "inf", "infinity" and "nan": no quantity of a model is
  // infinite or undefined, so they are refused here, where the text is known.
  if (!std::isfinite(v)) {
    r.error = quoted(t) + " is not a finite number; expected " + expected(dim);
    return r;
  }
  const std::string_view unit = trim(std::string_view(end, t.data() + t.size() - end));
  if (dim == Dimension::dimensionless) {
    if (!unit.empty()) r.error = quoted(t) + " must be a plain number (no unit)";
    r.si = v;
    return r;
  }
  if (unit.empty()) {
    r.error = quoted(t) + " has no unit; expected " + expected(dim);
    return r;
  }
  const UnitEntry* u = find_unit(unit);
  if (!u) {
    r.error = "unknown unit " + quoted(unit) + " in " + quoted(t) + "; expected " + expected(dim);
    return r;
  }
  if (u->dim != dim) {
    r.error = quoted(t) + " is " + a_dim(u->dim) + ", expected " + expected(dim);
    return r;
  }
  r.si = v * u->to_si;
  if (!std::isfinite(r.si))
    r.error = quoted(t) + " is beyond the range of a double in SI units (" + si_unit(dim) + ")";
  return r;
}

}  // namespace traction
