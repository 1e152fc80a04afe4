// traction describe MODEL|DEVICE: what a model contains, in the seed's units:
// bodies, joints with each DOF's mode and law, ligaments, sensors, contacts,
// the halter and the parameters; or a device's placement, pull and planes.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/commands.hpp"
#include "traction/model/units.hpp"
#include "traction/parse/model_io.hpp"

namespace traction::cli {
namespace {

std::string mm(const Vec2& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.1f, %.1f) mm", p.x() * 1e3, p.y() * 1e3);
  return buf;
}

void print_bodies(std::ostream& o, const ModelSpec& s) {
  o << "bodies (" << s.bodies.size()
    << "): mass, inertia Ixx Iyy Izz, centre of mass (y, z) in the reference pose\n";
  for (const auto& b : s.bodies) {
    o << "  " << b.name << ": ";
    if (b.is_base) {
      o << "base (fixed to the chair), frame at " << mm(b.com_ref) << "\n";
      continue;
    }
    char buf[160];
    std::snprintf(buf, sizeof buf, "%g kg, I %g %g %g kg.cm2, CoM ", b.mass, b.inertia[0] * 1e4,
                  b.inertia[1] * 1e4, b.inertia[2] * 1e4);
    o << buf << mm(b.com_ref) << "\n";
  }
}

void print_dof(std::ostream& o, const DofSpec& d, Dof which) {
  const bool rot = which == Dof::theta;
  o << "    " << dof_name(which) << ": " << dof_mode_name(d.mode);
  if (d.law) o << ", " << d.law->describe(rot);
  if (d.rom) o << "; " << d.rom->describe(rot);
  o << "\n";
}

/// The ligaments spanning a joint (between its two bodies), e.g. the posterior ligament of a segment.
void print_spanning_ligaments(std::ostream& o, const ModelSpec& s, const JointSpec& j) {
  for (const auto& l : s.ligaments)
    if ((l.body_a == j.parent && l.body_b == j.child) || (l.body_a == j.child && l.body_b == j.parent)) {
      const double L0 = l.slack_length ? *l.slack_length : (l.point_b_ref - l.point_a_ref).norm();
      o << "    ligament " << l.name << ": " << TensionOnlyLaw(l.stiffness, l.damping, L0).describe(false)
        << "\n";
    }
}

void print_joint(std::ostream& o, const ModelSpec& s, const JointSpec& j) {
  o << "  " << j.name << " (" << j.kind << ", group " << j.group << "): " << j.parent << " -> " << j.child;
  if (j.kind == "fixed") {
    o << ", welded (fixed joint)\n";
    return;
  }
  std::string active, locked;
  for (Dof d : kAllDofs) {
    std::string& list = j.dof(d).mode == DofMode::locked ? locked : active;
    list += (list.empty() ? "" : ", ") + std::string(dof_name(d));
  }
  o << ", centre of rotation " << mm(j.anchor_ref) << "\n    DOFs: " << (active.empty() ? "none" : active);
  if (!locked.empty()) o << "; locked: " << locked;
  o << "\n";
  for (Dof d : kAllDofs)
    if (j.dof(d).mode != DofMode::locked) print_dof(o, j.dof(d), d);
  print_spanning_ligaments(o, s, j);
}

void print_attachments(std::ostream& o, const ModelSpec& s) {
  o << "ligaments (" << s.ligaments.size() << "): tension-only lines between two bodies\n";
  for (const auto& l : s.ligaments) {
    const double L0 = l.slack_length ? *l.slack_length : (l.point_b_ref - l.point_a_ref).norm();
    o << "  " << l.name << ": " << l.body_a << " " << mm(l.point_a_ref) << " -> " << l.body_b << " "
      << mm(l.point_b_ref) << ", " << TensionOnlyLaw(l.stiffness, l.damping, L0).describe(false) << "\n";
  }
  o << "sensors (" << s.sensors.size() << "): endplate corners, reference disc height anterior / posterior\n";
  for (const auto& x : s.sensors) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.3f / %.3f mm", (x.ai_ref - x.as_ref).norm() * 1e3,
                  (x.pi_ref - x.ps_ref).norm() * 1e3);
    o << "  " << x.name << ": " << x.upper << " AI " << mm(x.ai_ref) << " PI " << mm(x.pi_ref) << ", "
      << x.lower << " AS " << mm(x.as_ref) << " PS " << mm(x.ps_ref) << "; " << buf << "\n";
  }
  o << "contacts (" << s.contacts.size() << "):\n";
  for (const auto& c : s.contacts)
    o << "  " << c.name << ": " << c.body << " " << mm(c.point_ref) << " against plane '" << c.plane << "'\n";
  const HalterSpec& h = s.halter;
  o << "halter: on " << h.body << ", " << (h.mode == HalterMode::split ? "split" : "sling")
    << ", chin fraction " << h.chin_fraction << ", chin " << mm(h.chin_ref) << ", occiput "
    << mm(h.occiput_ref) << ", apex " << mm(h.apex_ref)
    << (h.pretension > 0 ? ", pre-tension " + format_quantity(h.pretension, Dimension::force) : std::string())
    << "\n";
  if (!s.muscles.empty()) {
    o << "muscles (" << s.muscles.size()
      << "): tension = preload + gain x halter pull, along the via points\n";
    for (const auto& m : s.muscles) {
      o << "  " << m.name << ": preload " << format_quantity(m.preload, Dimension::force) << ", gain "
        << m.gain << ", via";
      for (const auto& v : m.via) o << " " << v.body << " " << mm(v.point_ref);
      o << "\n";
    }
  }
  if (!s.tones.empty()) {
    o << "tones (" << s.tones.size() << "): rotational spring-damper holding a body's angle to a reference\n";
    for (const auto& t : s.tones)
      o << "  " << t.name << ": " << t.body << " to " << t.reference << ", stiffness "
        << format_quantity(t.stiffness, Dimension::rot_stiffness) << ", damping "
        << format_quantity(t.damping, Dimension::rot_damping) << ", rest "
        << format_quantity(t.rest, Dimension::angle)
        << (t.resists == ToneSide::both ? ""
                                        : std::string(", resists ") + tone_side_name(t.resists) + " only")
        << "\n";
  }
  o << "parameters (" << s.parameters.size() << "):\n";
  for (const auto& p : s.parameters)
    o << "  " << p.name << " = " << p.value << (p.unit.empty() ? "" : " " + p.unit)
      << (p.doc.empty() ? "" : "  (" + p.doc + ")") << "\n";
}

void describe_model(std::ostream& o, const std::string& path) {
  const ModelPtr m = load_model(path);
  const ModelSpec& s = m->spec();
  o << "model " << s.name << " (format version " << s.version << ", " << path << ")\n";
  if (!s.description.empty()) o << "  " << s.description << "\n";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f kg", m->moving_mass());
  o << "moving mass " << buf << "\n";
  print_bodies(o, s);
  o << "joints (" << s.joints.size() << "):\n";
  for (const auto& j : s.joints) print_joint(o, s, j);
  print_attachments(o, s);
}

void describe_device(std::ostream& o, const std::string& path) {
  const DeviceSpec d = load_device(path);
  o << "device " << d.name << " (" << path << ")\n";
  if (!d.description.empty()) o << "  " << d.description << "\n";
  o << "chair: " << (d.recline_by_angle ? "reclined by the traction angle" : "upright")
    << " about the vertex " << mm(d.vertex_ref) << ", extra recline "
    << format_quantity(d.extra_recline, Dimension::angle) << "\n";
  o << "pull: " << (d.pull == PullMode::vertical ? "vertical" : "rotated forward by the traction angle")
    << ", extra rotation " << format_quantity(d.pull_extra_rotation, Dimension::angle) << ", pulley distance "
    << format_quantity(d.pulley_distance, Dimension::length) << "\n";
  o << "allowed: angle " << format_quantity(d.angle_min, Dimension::angle) << " .. "
    << format_quantity(d.angle_max, Dimension::angle) << ", force "
    << format_quantity(d.force_min, Dimension::force) << " .. "
    << format_quantity(d.force_max, Dimension::force) << "\n";
  o << "planes (" << d.planes.size() << "):\n";
  for (const auto& p : d.planes)
    o << "  " << p.name << ": through " << mm(p.point) << ", normal (" << p.normal.x() << ", " << p.normal.y()
      << "), stiffness " << format_quantity(p.stiffness, Dimension::lin_stiffness) << ", damping "
      << format_quantity(p.damping, Dimension::lin_damping) << ", friction " << p.friction << "\n";
}

nlohmann::ordered_json vec_mm(const Vec2& v) { return {v[0] * 1e3, v[1] * 1e3}; }

nlohmann::ordered_json model_json(const std::string& path) {
  const ModelPtr m = load_model(path);
  const ModelSpec& s = m->spec();
  nlohmann::ordered_json j;
  j["kind"] = "model";
  j["name"] = s.name;
  j["path"] = path;
  j["format_version"] = s.version;
  j["description"] = s.description;
  j["units"] = "mm, kg, deg; reference coordinates";
  j["moving_mass_kg"] = m->moving_mass();
  for (const auto& b : s.bodies)
    j["bodies"].push_back(
        {{"name", b.name}, {"mass_kg", b.mass}, {"com_mm", vec_mm(b.com_ref)}, {"is_base", b.is_base}});
  for (const auto& jt : s.joints)
    j["joints"].push_back({{"name", jt.name},
                           {"parent", jt.parent},
                           {"child", jt.child},
                           {"kind", jt.kind},
                           {"group", jt.group},
                           {"anchor_mm", vec_mm(jt.anchor_ref)}});
  for (const auto& c : s.contacts)
    j["contacts"].push_back(
        {{"name", c.name}, {"body", c.body}, {"point_mm", vec_mm(c.point_ref)}, {"plane", c.plane}});
  for (const auto& p : s.parameters)
    j["parameters"].push_back({{"name", p.name}, {"value", p.value}, {"unit", p.unit}, {"doc", p.doc}});
  return j;
}

nlohmann::ordered_json device_json(const std::string& path) {
  const DeviceSpec d = load_device(path);
  nlohmann::ordered_json j;
  j["kind"] = "device";
  j["name"] = d.name;
  j["path"] = path;
  j["description"] = d.description;
  j["recline_by_angle"] = d.recline_by_angle;
  j["extra_recline_deg"] = rad2deg(d.extra_recline);
  j["vertex_mm"] = vec_mm(d.vertex_ref);
  j["pull"] = {{"direction", d.pull == PullMode::vertical ? "vertical" : "rotated_forward"},
               {"extra_rotation_deg", rad2deg(d.pull_extra_rotation)},
               {"pulley_distance_m", d.pulley_distance}};
  j["angle_range_deg"] = {rad2deg(d.angle_min), rad2deg(d.angle_max)};
  j["force_range_N"] = {d.force_min, d.force_max};
  for (const auto& p : d.planes)
    j["planes"].push_back({{"name", p.name},
                           {"point_mm", vec_mm(p.point)},
                           {"normal", {p.normal.x(), p.normal.y()}},
                           {"stiffness_N_per_m", p.stiffness},
                           {"damping_N_s_per_m", p.damping},
                           {"friction", p.friction}});
  return j;
}

int describe(const std::string& what, bool json) {
  // A name is looked up as a model first; a path is described by what it holds.
  std::string path;
  try {
    path = resolve_model_path(what);
  } catch (const std::exception& model_error) {
    try {
      path = resolve_device_path(what);
    } catch (const std::exception& device_error) {
      std::string dirs;
      for (const auto& d : model_search_path()) dirs += (dirs.empty() ? "" : ", ") + d;
      throw std::runtime_error("'" + what + "' is neither a model nor a device (search path: " +
                               (dirs.empty() ? std::string("empty") : dirs) +
                               "; set TRACTION_MODEL_PATH to add directories). " + model_error.what() + ". " +
                               device_error.what());
    }
  }
  const bool device = file_kind(path) == FileKind::device;
  if (json)
    std::cout << (device ? device_json(path) : model_json(path)).dump(2) << "\n";
  else if (device)
    describe_device(std::cout, path);
  else
    describe_model(std::cout, path);
  return 0;
}

}  // namespace

void add_describe_command(CLI::App& app, int& rc) {
  auto* cmd = app.add_subcommand("describe",
                                 "Show a model's bodies, joints and laws (or a device), in the seed's units");
  auto what = std::make_shared<std::string>();
  cmd->add_option("MODEL", *what, "model (or device) name or path, e.g. model2, models/model1.urdf, inclined")
      ->required();
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "print the model or device as JSON (mm, kg, deg)");
  cmd->callback([what, json, &rc] { rc = describe(*what, *json); });
}

}  // namespace traction::cli
