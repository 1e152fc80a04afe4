// The URDF part of a model file: links (bodies) and joints (the kinematic
// tree), read with urdfdom and converted to the core's convention (every point
// in reference world coordinates, body frame origin at the centre of mass).
//
// urdfdom gives no line numbers and rejects some broken trees outright (a body
// with two parents, a loop). Line numbers come from the tinyxml2 tree of the
// same file; when urdfdom rejects the file, the links and joints are taken from
// the tinyxml2 tree instead, so that Model::validate can still say exactly what
// is wrong and where.
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <deque>
#include <mutex>
#include <regex>
#include <sstream>
#include <unordered_map>

#include "model_io_xml.hpp"

namespace traction::io {
namespace {

using V3 = Eigen::Vector3d;

struct RawLink {
  std::string name;
  bool has_inertial = false;
  double mass = 0.0;
  V3 com{0, 0, 0}, com_rpy{0, 0, 0}, inertia{0, 0, 0};
  SourceLoc loc;
};

struct RawJoint {
  std::string name, type, parent, child;
  V3 xyz{0, 0, 0}, rpy{0, 0, 0}, axis{1, 0, 0};
  SourceLoc loc;
};

struct RawTree {
  std::vector<RawLink> links;
  std::vector<RawJoint> joints;
};

// ---- urdfdom, with its console messages captured ---------------------------

/// Collects urdfdom's error and warning messages instead of printing them.
class Capture : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages.push_back({text, level});
  }
  std::vector<std::pair<std::string, console_bridge::LogLevel>> messages;
};

urdf::ModelInterfaceSharedPtr parse_with_urdfdom(const std::string& xml, Capture& cap) {
  // console_bridge's handler is global: one parse at a time.
  static std::mutex m;
  std::lock_guard<std::mutex> lock(m);
  console_bridge::useOutputHandler(&cap);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    cap.messages.push_back(
        {std::string("urdfdom threw: ") + e.what(), console_bridge::CONSOLE_BRIDGE_LOG_ERROR});
    model.reset();
  }
  console_bridge::restorePreviousOutputHandler();
  return model;
}

std::string joint_type_name(int t) {
  switch (t) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

V3 v3(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }
V3 rpy(const urdf::Rotation& r) {
  double a, b, c;
  r.getRPY(a, b, c);
  return {a, b, c};
}

/// Links and joints in document order (urdfdom keeps them in maps by name).
RawTree from_urdfdom(const urdf::ModelInterface& m, const XmlContext& ctx,
                     const tinyxml2::XMLElement* robot) {
  RawTree t;
  for (const auto* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) {
    const char* n = e->Attribute("name");
    auto it = n ? m.links_.find(n) : m.links_.end();
    if (it == m.links_.end()) continue;
    RawLink l;
    l.name = it->first;
    l.loc = ctx.loc(e);
    if (const auto& in = it->second->inertial) {
      l.has_inertial = true;
      l.mass = in->mass;
      l.com = v3(in->origin.position);
      l.com_rpy = rpy(in->origin.rotation);
      l.inertia = {in->ixx, in->iyy, in->izz};
    }
    t.links.push_back(l);
  }
  for (const auto* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
    const char* n = e->Attribute("name");
    auto it = n ? m.joints_.find(n) : m.joints_.end();
    if (it == m.joints_.end()) continue;
    const urdf::Joint& j = *it->second;
    RawJoint r;
    r.name = j.name;
    r.type = joint_type_name(j.type);
    r.parent = j.parent_link_name;
    r.child = j.child_link_name;
    r.xyz = v3(j.parent_to_joint_origin_transform.position);
    r.rpy = rpy(j.parent_to_joint_origin_transform.rotation);
    r.axis = v3(j.axis);
    r.loc = ctx.loc(e);
    t.joints.push_back(r);
  }
  return t;
}

// ---- fallback: the same from the tinyxml2 tree -----------------------------

V3 attr_v3(const tinyxml2::XMLElement* e, const char* name, V3 dflt) {
  const char* v = e ? e->Attribute(name) : nullptr;
  if (!v) return dflt;
  std::istringstream in(v);
  V3 r = dflt;
  in >> r.x() >> r.y() >> r.z();
  return r;
}

double attr_d(const tinyxml2::XMLElement* e, const char* name) {
  return e ? e->DoubleAttribute(name, 0.0) : 0.0;
}

std::string child_link(const tinyxml2::XMLElement* j, const char* which) {
  const auto* c = j->FirstChildElement(which);
  const char* v = c ? c->Attribute("link") : nullptr;
  return v ? v : "";
}

RawTree from_tinyxml(const XmlContext& ctx, const tinyxml2::XMLElement* robot) {
  RawTree t;
  for (const auto* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) {
    RawLink l;
    l.name = e->Attribute("name") ? e->Attribute("name") : "";
    l.loc = ctx.loc(e);
    if (const auto* in = e->FirstChildElement("inertial")) {
      l.has_inertial = true;
      l.mass = attr_d(in->FirstChildElement("mass"), "value");
      l.com = attr_v3(in->FirstChildElement("origin"), "xyz", {0, 0, 0});
      l.com_rpy = attr_v3(in->FirstChildElement("origin"), "rpy", {0, 0, 0});
      const auto* i = in->FirstChildElement("inertia");
      l.inertia = {attr_d(i, "ixx"), attr_d(i, "iyy"), attr_d(i, "izz")};
    }
    t.links.push_back(l);
  }
  for (const auto* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
    RawJoint r;
    r.name = e->Attribute("name") ? e->Attribute("name") : "";
    r.type = e->Attribute("type") ? e->Attribute("type") : "";
    r.parent = child_link(e, "parent");
    r.child = child_link(e, "child");
    r.xyz = attr_v3(e->FirstChildElement("origin"), "xyz", {0, 0, 0});
    r.rpy = attr_v3(e->FirstChildElement("origin"), "rpy", {0, 0, 0});
    r.axis = attr_v3(e->FirstChildElement("axis"), "xyz", {1, 0, 0});
    r.loc = ctx.loc(e);
    t.joints.push_back(r);
  }
  return t;
}

/// The line of the link or joint a urdfdom message names ("Joint [C45] ...").
using Where = std::unordered_map<std::string, SourceLoc>;
Where element_lines(const RawTree& t) {
  Where where;
  for (const auto& j : t.joints) where.emplace(j.name, j.loc);  // a joint's name wins over a link's
  for (const auto& l : t.links) where.emplace(l.name, l.loc);
  return where;
}

SourceLoc locate_message(const std::string& msg, const Where& where, const SourceLoc& fallback) {
  static const std::regex bracket(R"(\[([^\]]+)\])");
  for (std::sregex_iterator it(msg.begin(), msg.end(), bracket), end; it != end; ++it)
    if (const auto w = where.find((*it)[1]); w != where.end()) return w->second;
  return fallback;
}

// ---- conversion to the core's convention -----------------------------------

bool is_zero(const V3& v) { return v.cwiseAbs().maxCoeff() < 1e-12; }

/// World position of every link frame in the reference pose (all joints at
/// zero), walking the tree from the links that are nobody's child.
std::map<std::string, V3> link_frames(const RawTree& t) {
  std::map<std::string, V3> frame;
  std::set<std::string> children;
  std::unordered_map<std::string, std::vector<const RawJoint*>> joints_of;  // by parent, document order
  for (const auto& j : t.joints) {
    children.insert(j.child);
    joints_of[j.parent].push_back(&j);
  }
  std::deque<std::string> open;
  for (const auto& l : t.links)
    if (!children.count(l.name)) {
      frame[l.name] = V3::Zero();
      open.push_back(l.name);
    }
  while (!open.empty()) {
    const std::string p = open.front();
    open.pop_front();
    const auto it = joints_of.find(p);
    if (it == joints_of.end()) continue;
    for (const RawJoint* j : it->second)
      if (!frame.count(j->child)) {
        frame[j->child] = frame[p] + j->xyz;
        open.push_back(j->child);
      }
  }
  return frame;
}

void check_planar_frames(const XmlContext& ctx, const RawTree& t) {
  for (const auto& j : t.joints)
    if (!is_zero(j.rpy))
      ctx.diags->error(j.loc, "joint '" + j.name + "'",
                       "origin rpy must be '0 0 0' (frames are aligned with the world in the "
                       "reference pose)");
  for (const auto& l : t.links)
    if (l.has_inertial && !is_zero(l.com_rpy))
      ctx.diags->error(l.loc, "link '" + l.name + "'",
                       "inertial origin rpy must be '0 0 0' (inertia about world-aligned axes)");
}

JointSpec to_joint(const XmlContext& ctx, const RawJoint& r, const std::map<std::string, V3>& frame) {
  JointSpec j;
  j.name = r.name;
  j.parent = r.parent;
  j.child = r.child;
  j.kind = r.type == "continuous" ? "revolute" : r.type;
  j.loc = r.loc;
  V3 anchor = r.xyz;
  if (auto c = frame.find(r.child); c != frame.end()) anchor = c->second;
  j.anchor_ref = {anchor.y(), anchor.z()};
  const std::string el = "joint '" + r.name + "'";
  if (j.kind == "fixed") {
    j.group = "fixed";
  } else if (j.kind == "revolute" || j.kind == "planar") {
    const V3 ax = r.axis.normalized();
    const bool along_x =
        std::abs(ax.x() - 1.0) < 1e-9 || (j.kind == "planar" && std::abs(ax.x() + 1.0) < 1e-9);
    if (!along_x)
      ctx.diags->error(r.loc, el, "axis must be '1 0 0' (the model is planar in y-z, rotating about +x)");
    for (Dof d : kAllDofs)
      if (j.kind == "planar" || d == Dof::theta) j.dof(d).mode = DofMode::free;
  } else {
    ctx.diags->error(r.loc, el,
                     "joint type '" + r.type +
                         "' is not supported (allowed: fixed, "
                         "revolute, continuous, planar)");
  }
  for (auto& d : j.dofs) d.loc = r.loc;
  return j;
}

void convert(const XmlContext& ctx, const RawTree& t, ModelSpec& spec) {
  check_planar_frames(ctx, t);
  const auto frame = link_frames(t);
  std::set<std::string> children;
  for (const auto& j : t.joints) children.insert(j.child);
  for (const auto& l : t.links) {
    BodySpec b;
    b.name = l.name;
    b.loc = l.loc;
    b.mass = l.mass;
    b.inertia = l.inertia;
    const auto f = frame.count(l.name) ? frame.at(l.name) : V3::Zero();
    b.com_ref = {f.y() + l.com.y(), f.z() + l.com.z()};
    b.x_ref = f.x() + l.com.x();
    b.is_base = !children.count(l.name);
    spec.bodies.push_back(b);
  }
  for (const auto& r : t.joints) spec.joints.push_back(to_joint(ctx, r, frame));
}

}  // namespace

void read_urdf_part(const XmlContext& ctx, const tinyxml2::XMLElement* robot, const std::string& xml_text,
                    ModelSpec& spec) {
  std::size_t links = 0;
  for (const auto* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) ++links;
  if (links > kMaxLinks) {
    ctx.diags->error(ctx.loc(robot), "urdf",
                     std::to_string(links) + " links: at most " + std::to_string(kMaxLinks) +
                         " bodies in one model (the limit; the cervical models have 14)");
    return;
  }
  Capture cap;
  const auto model = parse_with_urdfdom(xml_text, cap);
  const RawTree t = model ? from_urdfdom(*model, ctx, robot) : from_tinyxml(ctx, robot);
  const Where where = cap.messages.empty() ? Where{} : element_lines(t);
  for (const auto& [msg, level] : cap.messages) {
    const SourceLoc l = locate_message(msg, where, ctx.loc(robot));
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
      ctx.diags->error(l, "urdf", msg);
    else
      ctx.diags->warning(l, "urdf", msg);
  }
  if (!model && cap.messages.empty())
    ctx.diags->error(ctx.loc(robot), "urdf", "urdfdom rejected the URDF part");
  convert(ctx, t, spec);
}

}  // namespace traction::io
