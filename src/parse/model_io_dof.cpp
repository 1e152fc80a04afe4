// <joint> and <dof> elements of the <traction> part: per-DOF mode, force law
// and range-of-motion limit (docs/model-spec.md §4). Values are checked here, before the law
// objects are built (their constructors throw on bad values), so that each
// problem is reported with its element and line.
#include <cmath>
#include <limits>

#include "model_io_dof.hpp"

#include "traction/model/plausibility.hpp"

namespace traction::io {
namespace {

bool is_rotational(Dof d) { return d == Dof::theta; }
Dimension q_dim(Dof d) { return is_rotational(d) ? Dimension::angle : Dimension::length; }
Dimension k_dim(Dof d) { return is_rotational(d) ? Dimension::rot_stiffness : Dimension::lin_stiffness; }
Dimension c_dim(Dof d) { return is_rotational(d) ? Dimension::rot_damping : Dimension::lin_damping; }

/// What k_pos / k_neg mean for each DOF, for messages.
std::string side_name(Dof d, bool pos) {
  switch (d) {
    case Dof::axial:
      return pos ? "tension stiffness" : "compression stiffness";
    case Dof::shear:
      return pos ? "anterior shear stiffness" : "posterior shear stiffness";
    case Dof::theta:
      return pos ? "extension stiffness" : "flexion stiffness";
  }
  return "stiffness";
}

std::optional<Dof> dof_by_name(const std::string& n) {
  for (Dof d : kAllDofs)
    if (n == dof_name(d)) return d;
  return std::nullopt;
}

bool dof_exists(const std::string& kind, Dof d) {
  if (kind == "planar" || kind.empty()) return true;
  if (kind == "revolute") return d == Dof::theta;
  return false;  // fixed (or unsupported)
}

std::string dofs_of(const std::string& kind) {
  if (kind == "planar") return "shear, axial, theta";
  if (kind == "revolute") return "theta";
  return "none";
}

/// A stiffness that must be finite and > 0 (zero stiffness: use mode "free").
std::optional<double> stiffness(Attrs& a, const char* attr, const std::string& what, Dof d) {
  auto k = a.quantity(attr, k_dim(d), true);
  if (k && !(std::isfinite(*k) && *k > 0.0)) {
    a.error("dof '" + std::string(dof_name(d)) + "': " + what + " (" + attr + ") must be > 0, got " +
            format_quantity(*k, k_dim(d)));
    return std::nullopt;
  }
  return k;
}

std::optional<double> damping(Attrs& a, const char* attr, Dof d, bool required) {
  auto c = a.quantity(attr, c_dim(d), required);
  if (c && !(std::isfinite(*c) && *c >= 0.0)) {
    a.error("dof '" + std::string(dof_name(d)) + "': damping (" + attr + ") must be >= 0, got " +
            format_quantity(*c, c_dim(d)));
    return std::nullopt;
  }
  return c;
}

std::optional<double> finite_q(Attrs& a, const char* attr, Dof d) {
  auto q = a.quantity(attr, q_dim(d), false);
  if (q && !std::isfinite(*q)) {
    a.error("dof '" + std::string(dof_name(d)) + "': " + attr + " must be finite");
    return std::nullopt;
  }
  return q;
}

ForceLawPtr linear_law(Attrs& a, Dof d) {
  const auto k = stiffness(a, "k", "stiffness", d);
  const auto c = damping(a, "damping", d, true);
  const auto q0 = finite_q(a, "q0", d);
  if (!k || !c || !a.ok()) return nullptr;
  return std::make_shared<LinearLaw>(*k, *c, q0.value_or(0.0));
}

ForceLawPtr bilinear_law(Attrs& a, Dof d) {
  const auto kp = stiffness(a, "k_pos", side_name(d, true), d);
  const auto kn = stiffness(a, "k_neg", side_name(d, false), d);
  const auto c = damping(a, "damping", d, true);
  const auto q0 = finite_q(a, "q0", d);
  if (!kp || !kn || !c || !a.ok()) return nullptr;
  return std::make_shared<BilinearLaw>(*kp, *kn, *c, q0.value_or(0.0));
}

ForceLawPtr curve_law(Attrs& a, Dof d, const ReadState& st) {
  const auto name = a.text("curve", true);
  const auto scale = a.quantity("scale", Dimension::dimensionless, false);
  const auto c = damping(a, "damping", d, true);
  const auto q0 = finite_q(a, "q0", d);
  if (d != Dof::theta) a.error("dof '" + std::string(dof_name(d)) + "': law 'curve' is for theta only");
  if (scale && !(std::isfinite(*scale) && *scale > 0.0))
    a.error("dof 'theta': curve scale must be > 0, got " + format_quantity(*scale, Dimension::dimensionless));
  if (!name || !c || !a.ok()) return nullptr;
  const auto it = st.curves.find(*name);
  if (it == st.curves.end()) {
    std::vector<std::string> known;
    for (const auto& [n, _] : st.curves) known.push_back(n);
    a.error("dof 'theta': curve '" + *name +
            "' is not defined (curves: " + (known.empty() ? "none" : join(known)) + ")");
    return nullptr;
  }
  if (!it->second.ok) return nullptr;  // its problems were reported at the <curve>
  return std::make_shared<CurveLaw>(it->second.q, it->second.m, *c, scale.value_or(1.0), q0.value_or(0.0));
}

/// 100 x the law's stiffness just outside the bound (docs/model-spec.md §4 [chosen]).
double default_rom_k(const ForceLaw& law, double bound, double outward) {
  const double q = bound + outward * 1e-9 * std::max(1.0, std::abs(bound));
  return 100.0 * law.evaluate(q, 0.0).stiffness;
}

std::optional<RangeLimit> read_rom(const XmlContext& ctx, const tinyxml2::XMLElement* e,
                                   const std::string& label, Dof d, const ForceLaw* law) {
  Attrs a(ctx, e, label);
  const std::string pre = "dof '" + std::string(dof_name(d)) + "': rom: ";
  const double inf = std::numeric_limits<double>::infinity();
  const auto lo = a.quantity("min", q_dim(d), false), hi = a.quantity("max", q_dim(d), false);
  if (!lo && !hi && a.ok()) a.error(pre + "needs 'min', 'max' or both");
  const double qmin = lo.value_or(-inf), qmax = hi.value_or(inf);
  if (std::isnan(qmin) || std::isnan(qmax)) a.error(pre + "bounds must not be NaN");
  if (qmin > qmax)
    a.error(pre + "lower bound min " + format_quantity(qmin, q_dim(d)) + " is above upper bound max " +
            format_quantity(qmax, q_dim(d)));
  const bool need = law == nullptr;  // a free DOF has no stiffness to default from
  const auto klo = a.quantity("k_lo", k_dim(d), need && lo), khi = a.quantity("k_hi", k_dim(d), need && hi);
  const auto clo = damping(a, "damping_lo", d, need && lo), chi = damping(a, "damping_hi", d, need && hi);
  for (auto k : {klo, khi})
    if (k && !(std::isfinite(*k) && *k >= 0.0))
      a.error(pre + "stiffness must be >= 0, got " + format_quantity(*k, k_dim(d)));
  if (!a.ok()) return std::nullopt;
  const double law_c = law ? law->evaluate(0.0, 0.0).damping : 0.0;
  return RangeLimit(qmin, qmax, klo ? *klo : (law && lo ? default_rom_k(*law, qmin, -1) : 0.0),
                    khi ? *khi : (law && hi ? default_rom_k(*law, qmax, +1) : 0.0), clo.value_or(law_c),
                    chi.value_or(law_c));
}

ForceLawPtr read_law(Attrs& a, Dof d, const ReadState& st) {
  const auto law = a.choice("law", {"linear", "bilinear", "curve"}, true);
  if (!law) return nullptr;
  try {
    if (*law == "linear") return linear_law(a, d);
    if (*law == "bilinear") return bilinear_law(a, d);
    return curve_law(a, d, st);
  } catch (const std::exception& ex) {  // a law's own check we did not anticipate
    a.error("dof '" + std::string(dof_name(d)) + "': " + ex.what());
    return nullptr;
  }
}

}  // namespace

void read_dof(const XmlContext& ctx, const tinyxml2::XMLElement* e, JointSpec& j, const ReadState& st) {
  const std::string label = "joint '" + j.name + "'";
  Attrs a(ctx, e, label);
  const auto name = a.choice("name", {"shear", "axial", "theta"}, true);
  const auto mode = a.choice("mode", {"locked", "free", "spring"}, true);
  check_children(ctx, e, label, {"rom"});
  if (!name) return;
  const Dof d = *dof_by_name(*name);
  if (!dof_exists(j.kind, d)) {
    a.error("dof '" + *name + "' does not exist on a " + j.kind + " joint (it has: " + dofs_of(j.kind) + ")");
    return;
  }
  DofSpec ds;
  ds.loc = a.loc();
  ds.mode = !mode               ? DofMode::locked
            : *mode == "spring" ? DofMode::spring
            : *mode == "free"   ? DofMode::free
                                : DofMode::locked;
  if (ds.mode == DofMode::spring) ds.law = read_law(a, d, st);
  const auto* rom = e->FirstChildElement("rom");
  if (rom && rom->NextSiblingElement("rom"))
    ctx.diags->error(ctx.loc(rom->NextSiblingElement("rom")), label,
                     "more than one <rom> in dof '" + *name + "'");
  if (rom && ds.mode == DofMode::locked)
    ctx.diags->warning(ctx.loc(rom), label, "dof '" + *name + "' is locked: its <rom> is ignored");
  else if (rom && (ds.law || ds.mode == DofMode::free))
    ds.rom = read_rom(ctx, rom, label, d, ds.law.get());
  // A DOF whose values were wrong is kept locked: the error already says why,
  // and a half-read law would only add follow-on errors.
  if (!a.ok() || (ds.mode == DofMode::spring && !ds.law)) {
    ds.mode = DofMode::locked;
    ds.law = nullptr;
    ds.rom.reset();
  }
  j.dof(d) = std::move(ds);
}

void read_joint(const XmlContext& ctx, const tinyxml2::XMLElement* e, ModelSpec& spec, const ReadState& st,
                bool complete, const std::unordered_map<std::string, std::size_t>* index) {
  Attrs a(ctx, e, "joint");
  const auto name = a.text("name", true);
  if (!name) return;
  JointSpec* j = nullptr;
  if (index) {
    if (const auto it = index->find(*name); it != index->end()) j = &spec.joints[it->second];
  } else {
    j = spec.find_joint(*name);
  }
  const std::string label = "joint '" + *name + "'";
  if (!j) {
    std::vector<std::string> known;
    for (const auto& x : spec.joints) {
      if (known.size() == 20) {
        known.push_back("... (" + std::to_string(spec.joints.size()) + " in all)");
        break;
      }
      known.push_back(x.name);
    }
    ctx.diags->error(a.loc(), label, "no such joint in the model (joints: " + join(known) + ")");
    return;
  }
  if (auto g = a.text("group", false)) j->group = *g;
  if (auto shift = a.point("anchor_shift", false))
    if (check_plausible(Quantity::anchor_shift, shift->norm(), a.loc(), label, "attribute 'anchor_shift'",
                        *ctx.diags))
      j->anchor_ref += *shift;
  check_children(ctx, e, label, {"dof"});
  std::set<std::string> seen;
  for (const auto* d = e->FirstChildElement("dof"); d; d = d->NextSiblingElement("dof")) {
    const char* n = d->Attribute("name");
    if (n && !seen.insert(n).second) {
      ctx.diags->error(ctx.loc(d), label, "dof '" + std::string(n) + "' is given twice");
      continue;
    }
    read_dof(ctx, d, *j, st);
  }
  if (complete)
    for (Dof d : kAllDofs)
      if (dof_exists(j->kind, d) && !seen.count(dof_name(d)) && j->dof(d).mode == DofMode::free)
        ctx.diags->warning(a.loc(), label,
                           "no <dof name=\"" + std::string(dof_name(d)) + "\">: it is free (no stiffness)");
}

}  // namespace traction::io
