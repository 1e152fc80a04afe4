// Models and devices: loading (errors carry file:line), editing a spec with
// scale_group / set_parameter (values in SI or as "63.5 N/mm"), describing.
#include <pybind11/stl.h>

#include <cctype>
#include <optional>

#include "common.hpp"
#include "traction/analysis/calibration.hpp"
#include "traction/model/units.hpp"
#include "traction/parse/model_io.hpp"

namespace traction::python {
namespace {

py::dict source(const SourceLoc& l) {
  py::dict d;
  d["file"] = l.file;
  d["line"] = l.line;
  return d;
}

py::list mm(const Vec2& p) { return py::cast(std::vector<double>{p.x() * 1e3, p.y() * 1e3}); }

/// The dimension a set_parameter() name takes (for values given with a unit);
/// nullopt when the name is not of a known form (set_parameter then says why).
std::optional<Dimension> parameter_dimension(const std::string& name) {
  std::vector<std::string> part;
  for (std::size_t p = 0;;) {
    const auto q = name.find('.', p);
    part.push_back(name.substr(p, q - p));
    if (q == std::string::npos) break;
    p = q + 1;
  }
  if (part.size() == 2 && part[0] == "halter") return Dimension::dimensionless;
  if (part.size() != 3) return std::nullopt;
  const std::string& what = part[2];
  if (part[0] == "ligament") {
    if (what == "k") return Dimension::lin_stiffness;
    if (what == "c") return Dimension::lin_damping;
    if (what == "slack") return Dimension::length;
    return std::nullopt;
  }
  const bool rot = part[1] == "theta";
  if (what == "k" || what == "k_pos" || what == "k_neg" || what == "rom_k_lo" || what == "rom_k_hi")
    return rot ? Dimension::rot_stiffness : Dimension::lin_stiffness;
  if (what == "c") return rot ? Dimension::rot_damping : Dimension::lin_damping;
  if (what == "q0" || what == "rom_min" || what == "rom_max")
    return rot ? Dimension::angle : Dimension::length;
  if (what == "scale") return Dimension::dimensionless;
  return std::nullopt;
}

/// A value for set_parameter(): a number (SI) or "VALUE UNIT" converted to SI
/// after checking the unit's dimension against the parameter's.
double si_value(const std::string& name, const py::handle& value) {
  if (!py::isinstance<py::str>(value)) return value.cast<double>();
  const std::string text = value.cast<std::string>();
  std::size_t i = 0;
  while (i < text.size() &&
         (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.' || text[i] == '-' ||
          text[i] == '+' || text[i] == 'e' || text[i] == 'E' || text[i] == ' '))
    ++i;
  std::string unit = text.substr(i);
  const auto dim = unit_dimension(unit);
  if (!dim) throw std::invalid_argument("parameter '" + name + "': unknown unit in '" + text + "'");
  const auto want = parameter_dimension(name);
  if (want && *want != *dim)
    throw std::invalid_argument("parameter '" + name + "' is a " + dimension_name(*want) + " (e.g. " +
                                display_unit(*want) + "), got '" + text + "' (a " + dimension_name(*dim) +
                                ")");
  const ParsedQuantity q = parse_quantity(text, *dim);
  if (!q.error.empty()) throw std::invalid_argument("parameter '" + name + "': " + q.error);
  return q.si;
}

py::dict describe_dof(const DofSpec& d, bool rot) {
  py::dict x;
  x["mode"] = dof_mode_name(d.mode);
  x["law"] = d.law ? py::cast(d.law->describe(rot)) : py::none();
  x["rom"] = d.rom ? py::cast(d.rom->describe(rot)) : py::none();
  return x;
}

py::dict describe_spec(const ModelSpec& s) {
  py::dict out;
  out["name"] = s.name;
  out["version"] = s.version;
  out["description"] = s.description;
  out["source"] = source(s.loc);
  out["moving_mass_kg"] = Model::compile(s)->moving_mass();
  py::list bodies, joints, ligs, sensors, contacts, params;
  for (const auto& b : s.bodies) {
    py::dict x;
    x["name"] = b.name;
    x["base"] = b.is_base;
    x["mass_kg"] = b.mass;
    x["inertia_kg_cm2"] =
        py::cast(std::vector<double>{b.inertia[0] * 1e4, b.inertia[1] * 1e4, b.inertia[2] * 1e4});
    x["com_mm"] = mm(b.com_ref);
    x["source"] = source(b.loc);
    bodies.append(x);
  }
  for (const auto& j : s.joints) {
    py::dict x, dofs;
    x["name"] = j.name;
    x["kind"] = j.kind;
    x["group"] = j.group;
    x["parent"] = j.parent;
    x["child"] = j.child;
    x["anchor_mm"] = mm(j.anchor_ref);
    for (Dof d : kAllDofs) dofs[dof_name(d)] = describe_dof(j.dof(d), d == Dof::theta);
    x["dofs"] = dofs;
    x["source"] = source(j.loc);
    joints.append(x);
  }
  for (const auto& l : s.ligaments) {
    py::dict x;
    const double L0 = l.slack_length ? *l.slack_length : (l.point_b_ref - l.point_a_ref).norm();
    x["name"] = l.name;
    x["body_a"] = l.body_a;
    x["body_b"] = l.body_b;
    x["point_a_mm"] = mm(l.point_a_ref);
    x["point_b_mm"] = mm(l.point_b_ref);
    x["law"] = TensionOnlyLaw(l.stiffness, l.damping, L0).describe(false);
    x["source"] = source(l.loc);
    ligs.append(x);
  }
  for (const auto& c : s.sensors) {
    py::dict x;
    x["name"] = c.name;
    x["upper"] = c.upper;
    x["lower"] = c.lower;
    x["anterior_height_mm"] = (c.ai_ref - c.as_ref).norm() * 1e3;
    x["posterior_height_mm"] = (c.pi_ref - c.ps_ref).norm() * 1e3;
    x["source"] = source(c.loc);
    sensors.append(x);
  }
  for (const auto& c : s.contacts) {
    py::dict x;
    x["name"] = c.name;
    x["body"] = c.body;
    x["point_mm"] = mm(c.point_ref);
    x["plane"] = c.plane;
    x["source"] = source(c.loc);
    contacts.append(x);
  }
  for (const auto& p : s.parameters) {
    py::dict x;
    x["name"] = p.name;
    x["value"] = p.value;
    x["unit"] = p.unit;
    x["doc"] = p.doc;
    x["source"] = source(p.loc);
    params.append(x);
  }
  py::dict h;
  h["body"] = s.halter.body;
  h["mode"] = s.halter.mode == HalterMode::split ? "split" : "sling";
  h["chin_fraction"] = s.halter.chin_fraction;
  h["chin_mm"] = mm(s.halter.chin_ref);
  h["occiput_mm"] = mm(s.halter.occiput_ref);
  h["apex_mm"] = mm(s.halter.apex_ref);
  out["bodies"] = bodies;
  out["joints"] = joints;
  out["ligaments"] = ligs;
  out["sensors"] = sensors;
  out["contacts"] = contacts;
  out["halter"] = h;
  out["parameters"] = params;
  return out;
}

py::dict describe_device(const DeviceSpec& d) {
  py::dict out;
  out["name"] = d.name;
  out["description"] = d.description;
  out["source"] = source(d.loc);
  out["recline_by_angle"] = d.recline_by_angle;
  out["extra_recline_deg"] = rad2deg(d.extra_recline);
  out["pull"] = d.pull == PullMode::vertical ? "vertical" : "rotated_forward";
  out["pull_extra_rotation_deg"] = rad2deg(d.pull_extra_rotation);
  out["vertex_mm"] = mm(d.vertex_ref);
  out["pulley_distance_mm"] = d.pulley_distance * 1e3;
  out["angle_range_deg"] = py::make_tuple(rad2deg(d.angle_min), rad2deg(d.angle_max));
  out["force_range_n"] = py::make_tuple(d.force_min, d.force_max);
  py::list planes;
  for (const auto& p : d.planes) {
    py::dict x;
    x["name"] = p.name;
    x["point_mm"] = mm(p.point);
    x["normal"] = py::cast(std::vector<double>{p.normal.x(), p.normal.y()});
    x["stiffness_n_per_mm"] = p.stiffness * 1e-3;
    x["damping_ns_per_mm"] = p.damping * 1e-3;
    x["friction"] = p.friction;
    x["source"] = source(p.loc);
    planes.append(x);
  }
  out["planes"] = planes;
  return out;
}

std::vector<std::string> names_of(const auto& items) {
  std::vector<std::string> out;
  for (const auto& x : items) out.push_back(x.name);
  return out;
}

}  // namespace

void bind_model(py::module_& m) {
  py::class_<ModelSpec>(m, "ModelSpec", "An editable model (bodies, joints, laws, ligaments, ...), SI units")
      .def(py::init<>())
      .def_readwrite("name", &ModelSpec::name)
      .def_readwrite("description", &ModelSpec::description)
      .def_property_readonly("file", [](const ModelSpec& s) { return s.loc.file; })
      .def_property_readonly("bodies", [](const ModelSpec& s) { return names_of(s.bodies); })
      .def_property_readonly("joints", [](const ModelSpec& s) { return names_of(s.joints); })
      .def_property_readonly("ligaments", [](const ModelSpec& s) { return names_of(s.ligaments); })
      .def_property_readonly("segments", [](const ModelSpec& s) { return names_of(s.sensors); })
      .def(
          "scale", [](ModelSpec& s, const std::string& g, double f) { scale_group(s, g, f); },
          "Scale a parameter group's stiffness (and ROM stiffness; not damping) by factor (> 0).\n"
          "group: rotational, axial, tension, compression, shear, ligament, hip or all_disc.\n"
          "Raises ValueError for an unknown group or a factor <= 0.",
          py::arg("group"), py::arg("factor"))
      .def(
          "set",
          [](ModelSpec& s, const std::string& name, const py::handle& value) {
            set_parameter(s, name, si_value(name, value));
          },
          "Set a named parameter: JOINT.DOF.PARAM (e.g. C45.axial.k_neg, hip.theta.k; PARAM k, k_pos,\n"
          "k_neg, c, q0, scale, rom_min, rom_max, rom_k_lo, rom_k_hi), ligament.NAME.PARAM (k, c, slack)\n"
          "or halter.chin_fraction. value: a number in SI units (N/m, Nm/rad, N.s/m, m, rad), or a string\n"
          "with its unit, e.g. '63.5 N/mm', '1.5 Nm/deg', whose dimension must be the parameter's.\n"
          "Raises ValueError naming what exists for an unknown name, or for a wrong unit.",
          py::arg("name"), py::arg("value"))
      .def("get", &get_parameter, "The value of a set() name, SI units.", py::arg("name"))
      .def(
          "copy", [](const ModelSpec& s) { return ModelSpec(s); }, "An independent copy.")
      .def("__copy__", [](const ModelSpec& s) { return ModelSpec(s); })
      .def("__deepcopy__", [](const ModelSpec& s, py::handle) { return ModelSpec(s); })
      .def(
          "validate",
          [](const ModelSpec& s) {
            Diagnostics d;
            Model::validate(s, d);
            std::vector<std::string> out;
            for (const auto& x : d.items()) out.push_back(x.str());
            return out;
          },
          "Every problem of the spec, one 'file:line: error: element: message' each ([] if valid).")
      .def(
          "check", [](const ModelSpec& s) { Model::compile(s); },
          "Raise ModelError (every problem, with file:line) if the spec is invalid.")
      .def("describe", &describe_spec,
           "What the model contains, as data in display units (mm, deg, kg, kg.cm2; laws as text in "
           "N/mm, Nm/deg): bodies, joints with each DOF's mode, law and ROM, ligaments, sensors, "
           "contacts, halter, parameters, moving_mass_kg; every element with its source file and line.");

  py::class_<DeviceSpec>(m, "Device", "A traction device (chair placement, planes, pull direction)")
      .def_readonly("name", &DeviceSpec::name)
      .def_readonly("description", &DeviceSpec::description)
      .def_property_readonly("file", [](const DeviceSpec& d) { return d.loc.file; })
      .def("describe", &describe_device,
           "The device as data: recline, pull, vertex (mm), pulley distance (mm), allowed angle (deg) "
           "and force (N) ranges, planes (mm, N/mm, N.s/mm), each with its source file and line.");

  m.def(
      "load_model",
      [](const std::string& what, bool strict) {
        // As the command line reads --model: the file's spec, its errors raised.
        LoadOptions o;
        o.strict = strict;
        Diagnostics d;
        ModelSpec spec = read_model_file(resolve_model_path(what), d, o);
        d.throw_if_errors("cannot read model '" + what + "'");
        Model::compile(spec);
        return spec;
      },
      py::arg("name_or_path"), py::arg("strict") = false);
  m.def(
      "load_device",
      [](const std::string& what, bool strict) {
        LoadOptions o;
        o.strict = strict;
        return load_device(what, o);
      },
      py::arg("name_or_path"), py::arg("strict") = false);
  m.def("validate_file", [](const std::string& path, bool strict) {
    LoadOptions o;
    o.strict = strict;
    std::vector<std::string> out;
    const Diagnostics d = validate_file(path, o);
    for (const auto& x : d.items()) out.push_back(x.str());
    return out;
  });
  m.def("list_models", &list_models);
  m.def("list_devices", &list_devices);
  m.def("model_search_path", &model_search_path);
  m.def("resolve_model_path", &resolve_model_path);
  m.def("scale_group_names", &scale_group_names);
}

}  // namespace traction::python
