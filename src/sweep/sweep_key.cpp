// Stable keys of sweep trials: fingerprints of models and devices, and the
// canonical list of a trial's inputs.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "sweep_internal.hpp"
#include "traction/sweep/sweep.hpp"

namespace traction {

namespace sweep_detail {

std::string exact(double v) {
  if (!std::isfinite(v)) return "null";
  if (v == 0) return "0";  // also -0: the sign of a zero never matters here
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, v);
  return std::string(b, r.ptr);
}

}  // namespace sweep_detail

using sweep_detail::exact;

std::uint64_t fnv1a64(const std::string& text, std::uint64_t h) {
  for (const unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string hex64(std::uint64_t v) {
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(v));
  return b;
}

namespace {

void put(std::ostringstream& o, const Vec2& v) { o << exact(v[0]) << ' ' << exact(v[1]) << ' '; }

/// A law by what it does: kind, description and its values over a range of
/// coordinates wide enough for every DOF (±0.3 m or rad) and two rates.
void put_law(std::ostringstream& o, const ForceLaw* law) {
  if (!law) {
    o << "law none\n";
    return;
  }
  o << "law " << law->kind() << " [" << law->describe(false) << "]";
  static const double qs[] = {-0.3, -0.1,  -0.03, -0.01, -0.003, -0.001, -1e-4, 0.0,
                              1e-4, 0.001, 0.003, 0.01,  0.03,   0.1,    0.3};
  for (const double q : qs)
    for (const double qd : {0.0, 0.1}) {
      const LawEval e = law->evaluate(q, qd);
      o << ' ' << exact(e.force) << ' ' << exact(e.elastic) << ' ' << exact(e.stiffness) << ' '
        << exact(e.damping);
    }
  for (const double q : qs) o << ' ' << exact(law->energy(q));
  o << '\n';
}

}  // namespace

std::string model_fingerprint(const Model& m) {
  const ModelSpec& s = m.spec();
  std::ostringstream o;
  o << "model " << s.name << " v" << s.version << '\n';
  for (const auto& b : s.bodies) {
    o << "body " << b.name << ' ' << exact(b.mass) << ' ' << exact(b.inertia[0]) << ' ' << exact(b.inertia[1])
      << ' ' << exact(b.inertia[2]) << ' ';
    put(o, b.com_ref);
    o << exact(b.x_ref) << ' ' << b.is_base << '\n';
  }
  for (const auto& j : s.joints) {
    o << "joint " << j.name << ' ' << j.parent << ' ' << j.child << ' ' << j.kind << ' ' << j.group << ' ';
    put(o, j.anchor_ref);
    o << '\n';
    for (const Dof d : kAllDofs) {
      const DofSpec& ds = j.dof(d);
      o << " dof " << dof_name(d) << ' ' << dof_mode_name(ds.mode) << ' ';
      put_law(o, ds.law.get());
      o << " rom ";
      put_law(o, ds.rom ? &*ds.rom : nullptr);
    }
  }
  for (const auto& l : s.ligaments) {
    o << "ligament " << l.name << ' ' << l.body_a << ' ' << l.body_b << ' ';
    put(o, l.point_a_ref);
    put(o, l.point_b_ref);
    o << exact(l.stiffness) << ' ' << exact(l.damping) << ' '
      << (l.slack_length ? exact(*l.slack_length) : "ref") << '\n';
  }
  for (const auto& x : s.sensors) {
    o << "sensor " << x.name << ' ' << x.upper << ' ' << x.lower << ' ';
    put(o, x.ai_ref);
    put(o, x.pi_ref);
    put(o, x.as_ref);
    put(o, x.ps_ref);
    o << '\n';
  }
  for (const auto& c : s.contacts) {
    o << "contact " << c.name << ' ' << c.body << ' ' << c.plane << ' ';
    put(o, c.point_ref);
    o << '\n';
  }
  const HalterSpec& h = s.halter;
  o << "halter " << h.body << ' ';
  put(o, h.chin_ref);
  put(o, h.occiput_ref);
  put(o, h.apex_ref);
  o << (h.mode == HalterMode::split ? "split" : "sling") << ' ' << exact(h.chin_fraction) << ' '
    << exact(h.pretension) << '\n';
  for (const auto& mu : s.muscles) {
    o << "muscle " << mu.name << ' ' << exact(mu.preload) << ' ' << exact(mu.gain);
    for (const auto& v : mu.via) {
      o << ' ' << v.body << ' ';
      put(o, v.point_ref);
    }
    o << '\n';
  }
  for (const auto& t : s.tones)
    o << "tone " << t.name << ' ' << t.body << ' ' << t.reference << ' ' << exact(t.stiffness) << ' '
      << exact(t.damping) << ' ' << exact(t.rest) << ' ' << tone_side_name(t.resists) << '\n';
  for (const auto& p : s.parameters)
    o << "parameter " << p.name << ' ' << exact(p.value) << ' ' << p.unit << '\n';
  return hex64(fnv1a64(o.str()));
}

std::string device_fingerprint(const DeviceSpec& d) {
  std::ostringstream o;
  o << "device " << d.name << ' ' << d.recline_by_angle << ' ' << exact(d.extra_recline) << ' '
    << (d.pull == PullMode::vertical ? "vertical" : "rotated_forward") << ' ' << exact(d.pull_extra_rotation)
    << ' ';
  put(o, d.vertex_ref);
  o << exact(d.pulley_distance) << ' ' << exact(d.angle_min) << ' ' << exact(d.angle_max) << ' '
    << exact(d.force_min) << ' ' << exact(d.force_max) << '\n';
  for (const auto& p : d.planes) {
    o << "plane " << p.name << ' ';
    put(o, p.point);
    put(o, p.normal);
    o << exact(p.stiffness) << ' ' << exact(p.damping) << ' ' << exact(p.friction) << '\n';
  }
  return hex64(fnv1a64(o.str()));
}

namespace {
/// A grid shares one compiled model among many trials: print it once. The
/// cache holds the models, so an address cannot be reused by another model.
const std::string& cached_model_fingerprint(const ModelPtr& m) {
  thread_local std::vector<std::pair<ModelPtr, std::string>> cache;
  for (const auto& [model, print] : cache)
    if (model == m) return print;
  if (cache.size() >= 32) cache.erase(cache.begin());
  cache.emplace_back(m, model_fingerprint(*m));
  return cache.back().second;
}
}  // namespace

std::vector<std::pair<std::string, std::string>> sweep_inputs(const SweepTrial& t) {
  const TrialSpec& s = t.spec;
  if (!s.model) throw std::invalid_argument("sweep trial without a model");
  const Protocol& p = s.protocol;
  const LoadProfile& f = p.profile;
  std::vector<std::pair<std::string, std::string>> in{
      {"model", s.model->name()},
      {"model_fingerprint", cached_model_fingerprint(s.model)},
      {"device", s.device.name},
      {"device_fingerprint", device_fingerprint(s.device)},
      {"angle_rad", exact(s.angle)},
      {"force_N", exact(s.force)},
      {"engine", s.engine},
      {"substeps", std::to_string(s.substeps)},
      {"allow_out_of_range", s.allow_out_of_range ? "true" : "false"},
      {"protocol", p.name},
      {"dt_s", exact(p.dt)},
      {"settle_s", exact(p.settle_s)},
      {"settle_max_s", exact(p.settle_max_s)},
      {"rest_speed_m_s", exact(p.rest_speed)},
      {"start_at_rest", start_at_rest_name(p.start_at_rest)},
      {"settle_at_rest_s", exact(p.settle_at_rest_s)},
      {"baseline_window_s", exact(p.baseline_window_s)},
      {"measure_window_s", exact(p.measure_window_s)},
      {"profile", f.kind == LoadProfile::Kind::ramp_hold ? "ramp_hold" : "intermittent"},
      {"ramp_s", exact(f.ramp_s)},
      {"hold_s", exact(f.hold_s)},
      {"on_s", exact(f.on_s)},
      {"period_s", exact(f.period_s)},
      {"cycles", std::to_string(f.cycles)},
  };
  for (const auto& [k, v] : t.tags) in.emplace_back("tag." + k, v);
  return in;
}

std::string sweep_key(const SweepTrial& t) {
  std::string text = "traction-sweep/1\n";
  for (const auto& [k, v] : sweep_inputs(t)) text += k + '=' + v + '\n';
  return hex64(fnv1a64(text));
}

}  // namespace traction
