// The candidate-effect library: registry and the built-in effects.
#include "traction/analysis/effects.hpp"
#include "traction/model/units.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

namespace traction {

std::vector<double> neutral_values(const Effect& e) {
  std::vector<double> v;
  for (const auto& p : e.parameters()) v.push_back(p.neutral);
  return v;
}

void apply_effect(ModelSpec& spec, const Effect& e, const std::vector<double>& values) {
  const auto ps = e.parameters();
  if (values.size() != ps.size())
    throw std::invalid_argument("effect '" + e.name() + "' has " + std::to_string(ps.size()) +
                                " parameter(s), got " + std::to_string(values.size()) + " value(s)");
  bool neutral = true;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!(values[i] >= ps[i].lower - 1e-12 && values[i] <= ps[i].upper + 1e-12)) {
      std::ostringstream m;
      m << "effect '" << e.name() << "': " << ps[i].name << " = " << values[i] << " is outside ["
        << ps[i].lower << ", " << ps[i].upper << "]";
      throw std::invalid_argument(m.str());
    }
    neutral = neutral && values[i] == ps[i].neutral;
  }
  if (neutral) return;  // exact nesting: the neutral value is the base, bit for bit
  const std::string why = e.applicable(spec);
  if (!why.empty()) throw std::invalid_argument("effect '" + e.name() + "' does not apply: " + why);
  e.apply(spec, values);
}

void EffectRegistry::add(EffectPtr e) {
  if (!e) throw std::invalid_argument("null effect");
  std::lock_guard lock(mu_);
  for (auto& x : effects_)
    if (x->name() == e->name()) {
      x = std::move(e);
      return;
    }
  effects_.push_back(std::move(e));
}

std::vector<EffectPtr> EffectRegistry::all() const {
  std::lock_guard lock(mu_);
  auto v = effects_;
  std::sort(v.begin(), v.end(), [](const EffectPtr& a, const EffectPtr& b) { return a->name() < b->name(); });
  return v;
}

EffectPtr EffectRegistry::find(const std::string& name) const {
  std::lock_guard lock(mu_);
  for (const auto& e : effects_)
    if (e->name() == name) return e;
  return nullptr;
}

EffectPtr EffectRegistry::get(const std::string& name) const {
  if (auto e = find(name)) return e;
  std::string known;
  for (const auto& n : names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown effect '" + name + "' (known: " + known + ")");
}

std::vector<std::string> EffectRegistry::names() const {
  std::vector<std::string> n;
  for (const auto& e : all()) n.push_back(e->name());
  return n;
}

EffectRegistry& effect_registry() {
  static EffectRegistry* r = [] {
    auto* reg = new EffectRegistry;
    for (auto& e : builtin_effects()) reg->add(e);
    return reg;
  }();
  return *r;
}

// ---- built-in effects ---------------------------------------------------------

namespace {

constexpr double kDeg = deg2rad(1.0);

/// The intervertebral joints: spine joints named like a sensor segment (C23 ...).
std::vector<JointSpec*> disc_joints(ModelSpec& s) {
  std::vector<JointSpec*> out;
  for (const auto& sen : s.sensors)
    if (JointSpec* j = s.find_joint(sen.name); j && j->group == "spine") out.push_back(j);
  return out;
}
std::vector<const JointSpec*> disc_joints(const ModelSpec& s) {
  std::vector<const JointSpec*> out;
  for (const auto& sen : s.sensors)
    for (const auto& j : s.joints)
      if (j.name == sen.name && j.group == "spine") out.push_back(&j);
  return out;
}
/// The disc joints top to bottom, by their reference heights (z); empty when
/// there are fewer than two (no gradient down the neck).
std::vector<JointSpec*> disc_joints_top_down(ModelSpec& s) {
  std::vector<JointSpec*> js = disc_joints(s);
  if (js.size() < 2) return {};
  std::stable_sort(js.begin(), js.end(), [](const JointSpec* a, const JointSpec* b) {
    return a->anchor_ref[1] > b->anchor_ref[1];
  });
  return js;
}

class SimpleEffect : public Effect {
 public:
  SimpleEffect(std::string name, std::string summary, std::string source, std::vector<EffectParameter> ps,
               bool smooth = true)
      : name_(std::move(name)),
        summary_(std::move(summary)),
        source_(std::move(source)),
        ps_(std::move(ps)),
        smooth_(smooth) {}
  std::string name() const override { return name_; }
  std::string summary() const override { return summary_; }
  std::string source() const override { return source_; }
  std::vector<EffectParameter> parameters() const override { return ps_; }
  bool smooth() const override { return smooth_; }

 private:
  std::string name_, summary_, source_;
  std::vector<EffectParameter> ps_;
  bool smooth_;
};

// Spinous-process tip offsets (y from the vertebral body centre, m) [docs/model-spec.md §3]
// and the combined posterior-ligament stiffness per segment [seed T12].
const std::map<std::string, double>& tip_offset() {
  static const std::map<std::string, double> t = {{"C2", -0.046}, {"C3", -0.054}, {"C4", -0.054},
                                                  {"C5", -0.064}, {"C6", -0.077}, {"C7", -0.075}};
  return t;
}
double t12_stiffness(const std::string& seg) { return (seg == "C56" || seg == "C67") ? 84.86e3 : 91.74e3; }

class PosteriorLigaments final : public SimpleEffect {
 public:
  PosteriorLigaments()
      : SimpleEffect("posterior_ligaments",
                     "adds (or strengthens) a tension-only posterior ligament line per segment between the "
                     "spinous-process tips (docs/model-spec.md §3), stiffness = strength x the combined "
                     "total of seed T12",
                     "seed §5.2.1, T12 (91.74 / 84.86 N/mm combined), in-vivo scale 0.75 (§5.2.3); tips: "
                     "docs/model-spec.md §3 "
                     "(cspinemodel / Panjabi 1991)",
                     {{"strength", "", "added ligament stiffness as a fraction of the T12 combined total",
                       0.0, 1.5, 0.0, 0.1}}) {}
  std::string applicable(const ModelSpec& s) const override {
    for (const auto& sen : s.sensors) {
      bool has = false;
      for (const auto& l : s.ligaments) has = has || l.name == sen.name;
      if (has) continue;
      const ModelSpec& cs = s;
      auto body = [&](const std::string& n) {
        for (const auto& b : cs.bodies)
          if (b.name == n) return true;
        return false;
      };
      if (!tip_offset().count(sen.upper) || !tip_offset().count(sen.lower) || !body(sen.upper) ||
          !body(sen.lower))
        return "no spinous-process geometry for segment " + sen.name;
    }
    return {};
  }
  void apply(ModelSpec& s, const std::vector<double>& v) const override {
    const double f = v[0];
    for (const auto& sen : s.sensors) {
      const double k = f * t12_stiffness(sen.name);
      if (LigamentSpec* l = s.find_ligament(sen.name)) {
        l->stiffness += k;
        continue;
      }
      LigamentSpec l;
      l.name = sen.name;
      l.body_a = sen.upper;
      l.body_b = sen.lower;
      l.point_a_ref = s.find_body(sen.upper)->com_ref + Vec2(tip_offset().at(sen.upper), 0.0);
      l.point_b_ref = s.find_body(sen.lower)->com_ref + Vec2(tip_offset().at(sen.lower), 0.0);
      l.stiffness = k;
      l.damping = 1000.0 * f;  // 1.0 N·s/mm at strength 1 [chosen, as Model 2]; 0 at neutral
      s.ligaments.push_back(l);
    }
  }
};

class ShearFreedom final : public SimpleEffect {
 public:
  ShearFreedom()
      : SimpleEffect(
            "shear_freedom",
            "unlocks intervertebral shear (anterior-posterior translation) as a linear spring of "
            "compliance c (stiffness 1/c), ROM +-1.5 mm; on a model with shear springs it adds c in "
            "series (softens shear)",
            "seed §5.2, T11 (shear 62 / 50 N/mm = 0.016-0.020 mm/N); ROM docs/model-spec.md §4 [chosen]",
            {{"compliance", "mm/N", "shear compliance added per segment (0 = locked / unchanged)", 0.0, 0.05,
              0.0, 0.005}}) {}
  void apply(ModelSpec& s, const std::vector<double>& v) const override {
    const double cm = v[0] / kMmPerM;  // m/N
    for (JointSpec* j : disc_joints(s)) {
      DofSpec& d = j->dof(Dof::shear);
      if (d.mode == DofMode::locked || d.mode == DofMode::free || !d.law) {
        const double k = 1.0 / cm;
        d.mode = DofMode::spring;
        d.law = std::make_shared<LinearLaw>(k, 1000.0);
        d.rom = RangeLimit(-1.5 / kMmPerM, 1.5 / kMmPerM, 100 * k, 100 * k, 1000.0, 1000.0);
        continue;
      }
      auto series = [&](double k) { return k > 0 ? 1.0 / (1.0 / k + cm) : 0.0; };
      double f_lo = 1, f_hi = 1;
      if (auto* l = dynamic_cast<const LinearLaw*>(d.law.get())) {
        f_lo = f_hi = series(l->k) / l->k;
        d.law = std::make_shared<LinearLaw>(series(l->k), l->c, l->q0);
      } else if (auto* b = dynamic_cast<const BilinearLaw*>(d.law.get())) {
        f_hi = series(b->k_pos) / b->k_pos;
        f_lo = series(b->k_neg) / b->k_neg;
        d.law = std::make_shared<BilinearLaw>(series(b->k_pos), series(b->k_neg), b->c, b->q0);
      } else {
        d.law = d.law->scaled(0.5, 1.0);  // not reached for shipped models
      }
      if (d.rom) {
        d.rom->k_lo *= f_lo;
        d.rom->k_hi *= f_hi;
      }
    }
  }
};

class NonlinearRotation final : public SimpleEffect {
 public:
  NonlinearRotation()
      : SimpleEffect(
            "nonlinear_rotation",
            "blends each linear intervertebral theta spring toward the exponential stiffening curve of "
            "docs/model-spec.md §4 (beta = 2, over the level's ROM), normalised so the curve's secant "
            "stiffness at the "
            "mean ROM equals the linear k: softer near neutral, as stiff at the range",
            "docs/model-spec.md §4 nonlinear moment curves (Voo et al. 1998; stands in for de Jager 1996, "
            "seed §5.2.3, "
            "Fig. 58/59)",
            {{"blend", "", "0 = the linear law, 0.95 = nearly all curve (the linear part keeps k > 0)", 0.0,
              0.95, 0.0, 0.2}}) {}
  std::string applicable(const ModelSpec& s) const override {
    for (const JointSpec* j : disc_joints(s)) {
      const DofSpec& d = j->dof(Dof::theta);
      if (d.mode != DofMode::spring || !d.law) return "joint " + j->name + " has no theta spring";
      if (!dynamic_cast<const LinearLaw*>(d.law.get()) && !dynamic_cast<const BilinearLaw*>(d.law.get()))
        return "the theta laws are already nonlinear ('" + d.law->kind() + "')";
    }
    return {};
  }
  void apply(ModelSpec& s, const std::vector<double>& v) const override {
    const double b = v[0];
    for (JointSpec* j : disc_joints(s)) {
      DofSpec& d = j->dof(Dof::theta);
      double k, c, q0 = 0;
      if (auto* l = dynamic_cast<const LinearLaw*>(d.law.get())) {
        k = l->k, c = l->c, q0 = l->q0;
      } else {
        auto* bl = dynamic_cast<const BilinearLaw*>(d.law.get());
        k = 0.5 * (bl->k_pos + bl->k_neg), c = bl->c, q0 = bl->q0;
      }
      // The flexion and extension ranges from the rest angle q0.
      const double fl = d.rom ? std::max(q0 - d.rom->q_min, 1 * kDeg) : 10 * kDeg;
      const double ex = d.rom ? std::max(d.rom->q_max - q0, 1 * kDeg) : 10 * kDeg;
      const double beta = 2.0, mr = 6.0;  // M_R = 6 Nm [docs/model-spec.md §4]
      auto m_of = [&](double q) {
        const double r = q < 0 ? fl : ex;
        const double m = mr * (std::exp(beta * std::abs(q) / r) - 1.0) / (std::exp(beta) - 1.0);
        return q < 0 ? -m : m;
      };
      std::vector<double> qs, ms;
      const double step = 0.5 * kDeg;
      // Every step inside the range, then its end; a step that the sum's
      // rounding puts within 1e-9 step of the end is the end (two points an
      // ulp apart would give the extrapolation beyond it a meaningless slope).
      const double tol = 1e-9 * step;
      std::vector<double> neg;
      for (double q = -step; q > -fl + tol; q -= step) neg.push_back(q);
      neg.push_back(-fl);
      for (auto it = neg.rbegin(); it != neg.rend(); ++it) qs.push_back(*it);
      qs.push_back(0.0);
      for (double q = step; q < ex - tol; q += step) qs.push_back(q);
      qs.push_back(ex);
      // The table is relative to the rest angle: the curve is centred on q0, as the linear part.
      for (double q : qs) ms.push_back(m_of(q));
      const double scale = k * 0.5 * (fl + ex) / mr;
      std::vector<ForceLawPtr> parts;
      parts.push_back(std::make_shared<LinearLaw>(k * (1.0 - b), c, q0));
      parts.push_back(std::make_shared<CurveLaw>(qs, ms, 0.0, b * scale, q0));
      d.law = std::make_shared<SumLaw>(parts);
    }
  }
};

class GroupScale final : public SimpleEffect {
 public:
  GroupScale(std::string name, std::string group, std::string summary, std::string source, double lo,
             double hi, double step, std::string doc)
      : SimpleEffect(std::move(name), std::move(summary), std::move(source),
                     {{"factor", "", doc, lo, hi, 1.0, step}}),
        group_(std::move(group)) {}
  std::string applicable(const ModelSpec& s) const override {
    if (group_ == "hip") {
      for (const auto& j : s.joints)
        if (j.group == "hip") return {};
      return "the model has no hip joint";
    }
    return {};
  }
  void apply(ModelSpec& s, const std::vector<double>& v) const override { scale_group(s, group_, v[0]); }

 private:
  std::string group_;
};

class RomScale final : public SimpleEffect {
 public:
  RomScale()
      : SimpleEffect(
            "rom_scale",
            "scales every intervertebral range-of-motion limit (flexion/extension, tension/compression, "
            "shear) by a factor; > 1 relaxes the limits as the seed's Chapter 4 did",
            "seed T3/T10 ranges, relaxed in §4.4.3 and §4.4.5",
            {{"factor", "", "multiplier on q_min and q_max of every disc DOF's ROM", 0.5, 3.0, 1.0, 0.25}},
            /*smooth=*/false) {}
  void apply(ModelSpec& s, const std::vector<double>& v) const override {
    for (JointSpec* j : disc_joints(s))
      for (Dof d : kAllDofs)
        if (auto& rom = j->dof(d).rom) {
          rom->q_min *= v[0];
          rom->q_max *= v[0];
        }
  }
};

class HalterSplit final : public SimpleEffect {
 public:
  HalterSplit()
      : SimpleEffect(
            "halter_split",
            "moves share of the pull between chin and occiput in the split halter (+ = more at the chin) "
            "over its whole range: chin fraction = clamp(base + shift, 0, 1); - = occiput-dominant, the "
            "resultant behind the spine line, a flexing couple",
            "seed §3.2.2 (split halter, 50/50 default [chosen]); docs/model-spec.md §6; the chin share is a "
            "fraction: "
            "[0, 1] by definition (was +-0.3)",
            {{"chin_shift", "", "added to the chin fraction of the pull (clamped to [0, 1])", -1.0, 1.0, 0.0,
              0.05}}) {}
  std::string applicable(const ModelSpec& s) const override {
    return s.halter.mode == HalterMode::split ? std::string{}
                                              : std::string("the halter is not the split model");
  }
  void apply(ModelSpec& s, const std::vector<double>& v) const override {
    s.halter.chin_fraction = std::clamp(s.halter.chin_fraction + v[0], 0.0, 1.0);
  }
};

class CorShift final : public SimpleEffect {
 public:
  CorShift()
      : SimpleEffect(
            "cor_shift",
            "moves every intervertebral centre of rotation along the column (- = down, toward the disc "
            "centre / the lower vertebra)",
            "seed §3.2.4 (Model 1: COR at the upper vertebra's centre of mass) vs §5.2.3 (Model 2: disc "
            "centre, 9-10 mm lower); docs/model-spec.md §3",
            {{"shift", "mm", "vertical shift of the COR", -12.0, 6.0, 0.0, -2.0}}) {}
  void apply(ModelSpec& s, const std::vector<double>& v) const override {
    for (JointSpec* j : disc_joints(s)) j->anchor_ref[1] += v[0] / kMmPerM;
  }
};

// ---- physiology -----------------------------------------------------

/// The spine chain from the halter's body down: each body with the anchor
/// (centre of rotation) of the joint below it, ending with the first body
/// whose joint below is not a spine joint (C7 on the trunk).
std::vector<std::pair<std::string, Vec2>> spine_path(const ModelSpec& s) {
  std::vector<std::pair<std::string, Vec2>> out;
  std::string b = s.halter.body;
  for (std::size_t guard = 0; guard <= s.joints.size(); ++guard) {
    const JointSpec* below = nullptr;
    for (const auto& j : s.joints)
      if (j.child == b) below = &j;
    if (!below) break;
    out.emplace_back(b, below->anchor_ref);
    if (below->group != "spine") break;
    b = below->parent;
  }
  return out;
}

constexpr const char* kFollower = "follower";
constexpr const char* kExtensor = "extensor";
constexpr double kExtensorOffset = 0.030;  // m behind each centre of rotation [chosen]

/// The effects' muscle line `name`: the model's muscle of that name, else a new
/// one through guide points `posterior` m behind (-x at the reference pose)
/// each centre of rotation of the spine chain, halter body to C7. At 0 it is
/// the follower: every piece runs from one joint's centre to the next, so at
/// the reference pose it loads each joint along the line through its centre
/// (a follower load). Behind the centres every piece also extends its joint
/// by T x posterior (the extensor line).
MuscleSpec& spine_muscle(ModelSpec& s, const char* name, double posterior) {
  if (MuscleSpec* m = s.find_muscle(name)) return *m;
  MuscleSpec m;
  m.name = name;
  for (const auto& [body, p] : spine_path(s)) m.via.push_back({body, p - Vec2(posterior, 0.0), {}});
  s.muscles.push_back(std::move(m));
  return s.muscles.back();
}
MuscleSpec& follower(ModelSpec& s) { return spine_muscle(s, kFollower, 0.0); }
MuscleSpec& extensor(ModelSpec& s) { return spine_muscle(s, kExtensor, kExtensorOffset); }

/// Why the muscle line `name` cannot be added to s (empty: it can).
std::string spine_muscle_applicable(const ModelSpec& s, const char* name) {
  for (const auto& m : s.muscles)
    if (m.name == name) return {};
  if (spine_path(s).size() < 2) return "no spine chain below the halter's body '" + s.halter.body + "'";
  return {};
}

class FollowerPreload final : public SimpleEffect {
 public:
  FollowerPreload()
      : SimpleEffect(
            "follower_preload",
            "a constant compressive follower load along the column (a muscle line through every "
            "intervertebral centre of rotation, halter body to C7), as neck-muscle co-activation that "
            "does not depend on the pull",
            "Patwardhan et al. 2000, Spine 25:1548-1554 (cervical follower loads up to 250 N carried "
            "without buckling; 0-250 N is the range used in cervical specimen testing)",
            {{"preload", "N", "follower tension (compression of every disc)", 0.0, 250.0, 0.0, 25.0}}) {}
  std::string applicable(const ModelSpec& s) const override { return spine_muscle_applicable(s, kFollower); }
  void apply(ModelSpec& s, const std::vector<double>& v) const override { follower(s).preload += v[0]; }
};

class CoContraction final : public SimpleEffect {
 public:
  CoContraction()
      : SimpleEffect(
            "co_contraction",
            "neck-muscle co-contraction that follows the pull: a follower line through every "
            "intervertebral centre of rotation with tension = gain x the halter's pull",
            "follower path as Patwardhan et al. 2000 (Spine 25:1548); bound [chosen]: up to 1.5 x the pull, "
            "i.e. <= 240 N at the seed's 160 N, inside the 0-250 N follower range of that study; muscle "
            "activity during traction: the seed assumes none (§4.2.1, §5.2), the data's ~0 axial opening "
            "(docs/validation.md §1) asks for it",
            {{"gain", "", "muscle tension per newton of halter pull", 0.0, 1.5, 0.0, 0.1}}) {}
  std::string applicable(const ModelSpec& s) const override { return spine_muscle_applicable(s, kFollower); }
  void apply(ModelSpec& s, const std::vector<double>& v) const override { follower(s).gain += v[0]; }
};

class ExtensorCoContraction final : public SimpleEffect {
 public:
  ExtensorCoContraction()
      : SimpleEffect(
            "extensor_co_contraction",
            "guarding of the neck extensors that follows the pull: a muscle line 30 mm behind every "
            "intervertebral centre of rotation, halter body to C7, with tension = gain x the halter's pull, "
            "so each segment carries an extension moment gain x pull x 30 mm on top of the compression "
            "(the follower line of co_contraction passes through the centres and only compresses)",
            "Vasavada, Li & Delp 1998, Spine 23:412-422 (semispinalis capitis and splenius capitis, behind "
            "the column, have the largest extension moment arms of the neck muscles); offset 30 mm and bound "
            "[chosen]: 0-1 x the pull, at most 200 N x 30 mm = 6 Nm, well inside the neck's isometric "
            "extension strength; muscle guarding during traction: the seed assumes none (§4.2.1, §5.2)",
            {{"gain", "", "extensor tension per newton of halter pull", 0.0, 1.0, 0.0, 0.1}}) {}
  std::string applicable(const ModelSpec& s) const override { return spine_muscle_applicable(s, kExtensor); }
  void apply(ModelSpec& s, const std::vector<double>& v) const override {
    if (v[0] == 0.0) return;  // neutral: the base, bit for bit (no muscle added)
    extensor(s).gain += v[0];
  }
};

constexpr const char* kHeadTone = "head_tone";

/// Adds k (Nm/rad) of postural tone named `name` to `s`, damping 0.2 s x k
/// [chosen: docs/chosen-values.md]: to the tone of that name if there is one
/// (its body, reference and side stay), else as a new one-sided tone of
/// `body` held to `reference`.
void add_postural_tone(ModelSpec& s, const char* name, const std::string& body, const std::string& reference,
                       ToneSide side, double k) {
  constexpr double kTimeConstant = 0.2;  // s
  if (ToneSpec* t = s.find_tone(name)) {
    t->stiffness += k;
    t->damping += kTimeConstant * k;
    return;
  }
  ToneSpec t;
  t.name = name;
  t.body = body;
  t.reference = reference;
  t.stiffness = k;
  t.damping = kTimeConstant * k;
  t.resists = side;
  s.tones.push_back(t);
}

class HeadSupport final : public SimpleEffect {
 public:
  HeadSupport()
      : SimpleEffect(
            "head_support",
            "postural tone holding the head against extension relative to the trunk beyond the reference "
            "(upright) pose: a one-sided rotational spring-damper head-trunk of stiffness k (damping 0.2 s "
            "x k) that resists extension only, so the reclined head does not sag back while settling and "
            "the pull still flexes the neck freely (the neck flexors' tone, or a head support, holds a "
            "reclined head; neither resists a forward pull)",
            "bound [chosen]: 0-5 Nm/deg, from the head's gravity moment (4.5-5 kg at ~5 cm, 2-2.5 Nm) per "
            "degree of sag it must prevent (1-0.5 deg); neck muscles hold the head in vivo (seed §2.1.4)",
            {{"stiffness", "Nm/deg", "head-trunk postural stiffness", 0.0, 5.0, 0.0, 0.25}}) {}
  std::string applicable(const ModelSpec& s) const override {
    if (!const_cast<ModelSpec&>(s).find_body(s.halter.body)) return "no halter body";
    if (!const_cast<ModelSpec&>(s).find_body("trunk")) return "no body 'trunk'";
    return {};
  }
  void apply(ModelSpec& s, const std::vector<double>& v) const override {
    add_postural_tone(s, kHeadTone, s.halter.body, "trunk", ToneSide::extension, v[0] / kDeg);
  }
};

class HalterPretension final : public SimpleEffect {
 public:
  HalterPretension()
      : SimpleEffect("halter_pretension",
                     "the halter's pull before the ramp (held during settling and the baseline radiograph); "
                     "the traction force never falls below it",
                     "bound [chosen]: 0-40 N (up to a quarter of the seed's 100-160 N; seed §3.2, Tables 7/8 "
                     "'before' radiographs taken with the halter on)",
                     {{"pretension", "N", "halter pull before the ramp", 0.0, 40.0, 0.0, 5.0}}) {}
  void apply(ModelSpec& s, const std::vector<double>& v) const override { s.halter.pretension += v[0]; }
};

class OcciputPosition final : public SimpleEffect {
 public:
  OcciputPosition()
      : SimpleEffect("occiput_position",
                     "moves the halter's occiput strap point (anterior y, up z): where the occipital pad "
                     "bears on the skull",
                     "bound [chosen]: +-25 mm, about the half-width of the occipital pad / the spread of the "
                     "inion-to-opisthion region; docs/model-spec.md §6 point (-0.220, 1.280) m",
                     {{"dy", "mm", "anterior shift of the occiput point", -25.0, 25.0, 0.0, 5.0},
                      {"dz", "mm", "upward shift of the occiput point", -25.0, 25.0, 0.0, 5.0}}) {}
  void apply(ModelSpec& s, const std::vector<double>& v) const override {
    s.halter.occiput_ref += Vec2(v[0] / kMmPerM, v[1] / kMmPerM);
  }
};

class LigamentSlack final : public SimpleEffect {
 public:
  LigamentSlack()
      : SimpleEffect("ligament_slack",
                     "a toe region: every ligament line is slack for this much stretch beyond its reference "
                     "length (+) before it pulls",
                     "Yoganandan, Kumaresan & Pintar 2001, Clin Biomech 16:1-27 (cervical ligaments' "
                     "toe region before the linear part); bound [chosen] 0-3 mm",
                     {{"toe", "mm", "slack added to every ligament's rest length", 0.0, 3.0, 0.0, 0.5}},
                     /*smooth=*/false) {}
  std::string applicable(const ModelSpec& s) const override {
    return s.ligaments.empty() ? std::string("the model has no ligaments") : std::string{};
  }
  void apply(ModelSpec& s, const std::vector<double>& v) const override {
    for (auto& l : s.ligaments) {
      const double L0 = l.slack_length ? *l.slack_length : (l.point_b_ref - l.point_a_ref).norm();
      l.slack_length = L0 + v[0] / kMmPerM;
    }
  }
};

class HipRange final : public SimpleEffect {
 public:
  HipRange()
      : SimpleEffect("hip_range",
                     "scales the hip's flexion range (how far the sitting trunk may lean forward off the "
                     "backrest before the range limit holds it); the seed's 10 Nm/rad is kept",
                     "seed §4.5.1 / §5.4.1 (forward lean of the sitting subject); bound [chosen] 0.25-1.5 x "
                     "the base's range (5-30 deg for the shipped 20 deg)",
                     {{"factor", "", "hip rom_min / the base's", 0.25, 1.5, 1.0, -0.1}}, /*smooth=*/false) {}
  std::string applicable(const ModelSpec& s) const override {
    for (const auto& j : s.joints)
      if (j.group == "hip" && j.dof(Dof::theta).rom && j.dof(Dof::theta).rom->q_min < 0) return {};
    return "the model has no hip flexion range";
  }
  void apply(ModelSpec& s, const std::vector<double>& v) const override {
    for (auto& j : s.joints)
      if (j.group == "hip" && j.dof(Dof::theta).rom) j.dof(Dof::theta).rom->q_min *= v[0];
  }
};

constexpr const char* kTrunkTone = "trunk_tone";

/// The hip joint (group "hip"), or null.
const JointSpec* hip_joint(const ModelSpec& s) {
  for (const auto& j : s.joints)
    if (j.group == "hip") return &j;
  return nullptr;
}

class TrunkTone final : public SimpleEffect {
 public:
  TrunkTone()
      : SimpleEffect(
            "trunk_tone",
            "postural tone of the trunk muscles holding the seated trunk against forward lean: a one-sided "
            "rotational spring-damper across the hip (trunk to lower body) of stiffness k (damping 0.2 s x "
            "k) that resists flexion past the reference pose only, in addition to the seed's passive 10 "
            "Nm/rad hip; the backrest still takes any backward lean",
            "Gardner-Morse & Stokes 2001, J Biomech 34:457-463 (trunk driving-point stiffness 14.5-19.8 "
            "N/mm at 20-40% of maximal extension effort, pelvis fixed; about 1-3 kNm/rad, 20-50 Nm/deg, "
            "at a 0.3-0.4 m lever); seed §5.4.1 (the sitting subject spends effort to keep balance, the "
            "hip stiffness depends on muscle resistance); bound [chosen] 0-10 Nm/deg (up to about a third "
            "of the 20%-effort figure: a relaxed patient)",
            {{"stiffness", "Nm/deg", "trunk-lower body postural stiffness against forward lean", 0.0, 10.0,
              0.0, 0.5}}) {}
  std::string applicable(const ModelSpec& s) const override {
    return hip_joint(s) ? std::string{} : std::string("the model has no hip joint");
  }
  void apply(ModelSpec& s, const std::vector<double>& v) const override {
    const JointSpec* hip = hip_joint(s);
    add_postural_tone(s, kTrunkTone, hip->child, hip->parent, ToneSide::flexion, v[0] / kDeg);
  }
};

class ApCorShift final : public SimpleEffect {
 public:
  ApCorShift()
      : SimpleEffect("ap_cor_shift",
                     "moves every intervertebral centre of rotation anteriorly (+) or posteriorly (-)",
                     "Amevo, Worth & Bogduk 1991, Clin Biomech 6:111-117 (instantaneous axes of rotation of "
                     "the cervical segments scatter a few mm about the mean); bound [chosen] +-5 mm",
                     {{"shift", "mm", "anterior shift of the COR", -5.0, 5.0, 0.0, 1.0}}) {}
  void apply(ModelSpec& s, const std::vector<double>& v) const override {
    for (JointSpec* j : disc_joints(s)) j->anchor_ref[0] += v[0] / kMmPerM;
  }
};

/// A theta law centred `a` (rad) beyond its own rest: linear and bilinear
/// laws move q0, a curve moves its table, a sum moves each of its parts; null
/// for any other law.
ForceLawPtr recentred(const ForceLawPtr& law, double a) {
  if (auto* l = dynamic_cast<const LinearLaw*>(law.get()))
    return std::make_shared<LinearLaw>(l->k, l->c, l->q0 + a);
  if (auto* b = dynamic_cast<const BilinearLaw*>(law.get()))
    return std::make_shared<BilinearLaw>(b->k_pos, b->k_neg, b->c, b->q0 + a);
  if (auto* c = dynamic_cast<const CurveLaw*>(law.get())) {
    return std::make_shared<CurveLaw>(c->q_table(), c->m_table(), c->c, c->scale, c->q0 + a);
  }
  if (auto* sum = dynamic_cast<const SumLaw*>(law.get())) {  // e.g. nonlinear_rotation's blend
    std::vector<ForceLawPtr> parts;
    for (const auto& part : sum->parts()) {
      parts.push_back(recentred(part, a));
      if (!parts.back()) return nullptr;
    }
    return std::make_shared<SumLaw>(parts);
  }
  return nullptr;
}

/// Why an effect on the disc joints' theta laws cannot act on `s` (empty: it
/// can): at least `min_joints` C2-C7 disc joints, each with a spring theta law
/// that `can` accepts; `lacks` ends the message for one that has none.
std::string disc_theta_inapplicable(const ModelSpec& s, std::size_t min_joints,
                                    const std::function<bool(const ForceLawPtr&)>& can,
                                    const std::string& lacks) {
  const auto js = disc_joints(s);
  if (js.empty()) return "the model has no disc joints with sensors";
  if (js.size() < min_joints)
    return "the model has " + std::to_string(js.size()) + " disc joints with sensors, the effect needs " +
           std::to_string(min_joints);
  for (const JointSpec* j : js) {
    const DofSpec& d = j->dof(Dof::theta);
    if (d.mode != DofMode::spring || !d.law || !can(d.law)) return "joint '" + j->name + "' " + lacks;
  }
  return {};
}

/// Why the rest-angle effects cannot act on `s` (empty: they can): every
/// C2-C7 disc joint needs a theta law recentred() can move.
std::string rest_angle_inapplicable(const ModelSpec& s) {
  return disc_theta_inapplicable(
      s, 1, [](const ForceLawPtr& l) { return recentred(l, 0.0) != nullptr; },
      "has no linear, bilinear, curve or sum-of-those theta law");
}

/// Centres joint j's theta law and range of motion `a` (rad, + = extension,
/// theta's k_pos side) beyond their present rest.
void add_rest_angle(JointSpec& j, double a) {
  DofSpec& d = j.dof(Dof::theta);
  d.law = recentred(d.law, a);
  if (d.rom) d.rom->q_min += a, d.rom->q_max += a;
}

class Lordosis final : public SimpleEffect {
 public:
  Lordosis()
      : SimpleEffect(
            "lordosis",
            "a lordotic rest posture: the flexion/extension law and range of motion of every C2-C7 disc "
            "joint "
            "are centred on an extension rest angle, so the column settles into a lordosis instead of the "
            "model files' straight column (the pull then first straightens it)",
            "Gore, Sepic & Gardner 1986, Spine 11:521-524 (C2-C7 lordosis of 200 asymptomatic adults on "
            "lateral radiographs, group means of about 15-25 deg, i.e. 3-5 deg per segment); bound [chosen] "
            "0-5 deg per segment",
            {{"angle", "deg", "extension rest angle of each C2-C7 disc joint", 0.0, 5.0, 0.0, 0.5}}) {}
  std::string applicable(const ModelSpec& s) const override { return rest_angle_inapplicable(s); }
  void apply(ModelSpec& s, const std::vector<double>& v) const override {
    for (JointSpec* j : disc_joints(s)) add_rest_angle(*j, v[0] * kDeg);
  }
};

class LordosisShape final : public SimpleEffect {
 public:
  LordosisShape()
      : SimpleEffect(
            "lordosis_shape",
            "where along C2-C7 the lordosis lies, its total unchanged: the disc joints' extension rest "
            "angles tilted linearly from the top disc (+gradient) to the bottom one (-gradient), so + "
            "puts the curve in the upper neck and straightens the lower (towards an S-shaped column), - "
            "the reverse",
            "Guo et al. 2018, J Orthop Surg Res 13:147 (meta-analysis, 15 364 asymptomatic adults: C2-C7 "
            "Cobb lordosis 12.7 deg [6.6, 18.8], and 36% not lordotic: straight, kyphotic or S-shaped "
            "columns), i.e. the curve's shape, not only its size, varies among healthy adults; bound "
            "[chosen] +-3 deg at the ends (6 deg between the top and bottom discs)",
            {{"gradient", "deg",
              "extra extension rest angle of the top C2-C7 disc joint (the bottom gets minus it)", -3.0, 3.0,
              0.0, 0.5}}) {}
  std::string applicable(const ModelSpec& s) const override {
    if (std::string why = rest_angle_inapplicable(s); !why.empty()) return why;
    if (disc_joints(s).size() < 2) return "the model has fewer than two disc joints";
    return {};
  }
  void apply(ModelSpec& s, const std::vector<double>& v) const override {
    // Top to bottom, weights +1 ... -1.
    const std::vector<JointSpec*> js = disc_joints_top_down(s);
    if (js.empty()) return;  // not applicable()
    const double n = static_cast<double>(js.size() - 1);
    for (std::size_t i = 0; i < js.size(); ++i) add_rest_angle(*js[i], v[0] * kDeg * (1.0 - 2.0 * i / n));
  }
};

/// A theta law with a lax neutral zone of `w` (rad) each side of its rest: a
/// curve's table angles q are moved away from the rest by w (1 - q/q_end)
/// (q_end the table's end on that side), so the moment the curve had at q is
/// reached w later near the rest and at the same angle at the ends; the range
/// of motion is unchanged. A sum stretches its curve parts. Null for a law
/// without a curve, or when w is not below both table ends.
ForceLawPtr with_neutral_zone(const ForceLawPtr& law, double w) {
  if (auto* c = dynamic_cast<const CurveLaw*>(law.get())) {
    const auto& q = c->q_table();
    const double lo = q.front(), hi = q.back();
    if (!(lo < 0.0 && hi > 0.0) || w >= hi || w >= -lo) return nullptr;
    std::vector<double> moved(q.size());
    for (std::size_t i = 0; i < q.size(); ++i) {
      const double x = q[i];
      moved[i] = x > 0.0 ? x + w * (1.0 - x / hi) : x < 0.0 ? x - w * (1.0 - x / lo) : 0.0;
    }
    return std::make_shared<CurveLaw>(moved, c->m_table(), c->c, c->scale, c->q0);
  }
  if (auto* sum = dynamic_cast<const SumLaw*>(law.get())) {
    std::vector<ForceLawPtr> parts;
    bool curve = false;
    for (const auto& part : sum->parts()) {
      if (ForceLawPtr p = with_neutral_zone(part, w)) {
        parts.push_back(p);
        curve = true;
      } else if (dynamic_cast<const CurveLaw*>(part.get()) || dynamic_cast<const SumLaw*>(part.get())) {
        return nullptr;
      } else {
        parts.push_back(part);
      }
    }
    return curve ? std::make_shared<SumLaw>(parts) : nullptr;
  }
  return nullptr;
}

constexpr double kMaxNeutralZoneDeg = 3.0;

class NeutralZone final : public SimpleEffect {
 public:
  NeutralZone()
      : SimpleEffect(
            "neutral_zone",
            "a lax neutral zone about each C2-C7 disc joint's rest angle, its width graded linearly from the "
            "top disc (upper) to the bottom one (lower): the flexion/extension curve's angles are moved away "
            "from the rest by w (1 - q/q_end), so near the rest the same moment needs w more rotation and "
            "at the curve's ends none; the range of motion is unchanged",
            "Panjabi 1992, J Spinal Disord 5:383-389 (the neutral zone: the lax part of a segment's "
            "load-displacement curve about neutral); Anderst, Donaldson, Lee & Kang 2013, Spine 38:E533-E539 "
            "(in vivo, C2-C3 to C4-C5 contribute most to flexion-extension in its mid-range, C5-C6 and C6-C7 "
            "near its ends: the lax region differs down the neck); bound [chosen] 0-3 deg each side, under "
            "half of the shortest curve end of the shipped models (6.7 deg)",
            {{"upper", "deg", "neutral-zone width of the top C2-C7 disc joint, each side", 0.0,
              kMaxNeutralZoneDeg, 0.0, 0.5},
             {"lower", "deg", "neutral-zone width of the bottom C2-C7 disc joint, each side", 0.0,
              kMaxNeutralZoneDeg, 0.0, 0.5}}) {}
  std::string applicable(const ModelSpec& s) const override {
    return disc_theta_inapplicable(
        s, 2, [](const ForceLawPtr& l) { return with_neutral_zone(l, kMaxNeutralZoneDeg * kDeg) != nullptr; },
        "has no theta curve reaching beyond " + std::to_string(static_cast<int>(kMaxNeutralZoneDeg)) +
            " deg each side");
  }
  void apply(ModelSpec& s, const std::vector<double>& v) const override {
    const std::vector<JointSpec*> js = disc_joints_top_down(s);
    if (js.empty()) return;  // not applicable()
    const double n = static_cast<double>(js.size() - 1);
    for (std::size_t i = 0; i < js.size(); ++i) {
      const double w = (v[0] + (v[1] - v[0]) * static_cast<double>(i) / n) * kDeg;
      if (w == 0.0) continue;  // neutral: the base's law, bit for bit
      DofSpec& d = js[i]->dof(Dof::theta);
      d.law = with_neutral_zone(d.law, w);
    }
  }
};

/// A theta curve with k (Nm/rad) added on its extension side (q > its rest):
/// each table moment at q > 0 gains k q / scale (a point at the rest is added
/// if the table has none), so the law is the curve's plus a one-sided linear
/// spring, exactly, extrapolation included. A sum adds it to its first curve.
/// Null for a law without a curve.
ForceLawPtr with_extension_spring(const ForceLawPtr& law, double k) {
  if (auto* c = dynamic_cast<const CurveLaw*>(law.get())) {
    if (!(c->scale > 0.0)) return nullptr;
    std::vector<double> q = c->q_table(), m = c->m_table();
    if (!std::binary_search(q.begin(), q.end(), 0.0)) {
      if (!(q.front() < 0.0 && q.back() > 0.0)) return nullptr;
      const auto it = std::upper_bound(q.begin(), q.end(), 0.0);
      const std::size_t i = static_cast<std::size_t>(it - q.begin());
      const double m0 = c->moment(0.0);
      q.insert(q.begin() + static_cast<std::ptrdiff_t>(i), 0.0);
      m.insert(m.begin() + static_cast<std::ptrdiff_t>(i), m0);
    }
    for (std::size_t i = 0; i < q.size(); ++i)
      if (q[i] > 0.0) m[i] += k * q[i] / c->scale;
    return std::make_shared<CurveLaw>(q, m, c->c, c->scale, c->q0);
  }
  if (auto* sum = dynamic_cast<const SumLaw*>(law.get())) {
    std::vector<ForceLawPtr> parts = sum->parts();
    for (auto& part : parts)
      if (ForceLawPtr p = with_extension_spring(part, k)) {
        part = p;
        return std::make_shared<SumLaw>(parts);
      }
  }
  return nullptr;
}

class ExtensionTone final : public SimpleEffect {
 public:
  ExtensionTone()
      : SimpleEffect(
            "extension_tone",
            "segmental postural tone of the deep neck flexors holding each C2-C7 segment against "
            "extension: a one-sided rotational spring of stiffness k added on the extension side of every "
            "disc joint's flexion/extension curve (none on the flexion side), so the reclined neck does not "
            "sag segment by segment into extension while the subject settles, and the pull still flexes it "
            "freely",
            "Mayoux-Benhamou et al. 1994, Surg Radiol Anat 16:367-371 (the longus colli, segment by segment "
            "in front of the vertebral bodies, has a postural function on the cervical curvature); bound "
            "[chosen] 0-5 Nm/deg per segment, from the moment the reclined head and neck put on a lower "
            "segment at 30-40 deg of recline (about 50 N x sin 30-40 deg at ~0.1 m, 2.5-3 Nm) held within "
            "0.5-1 deg",
            {{"stiffness", "Nm/deg", "added extension stiffness of each C2-C7 disc joint", 0.0, 5.0, 0.0,
              0.25}}) {}
  std::string applicable(const ModelSpec& s) const override {
    return disc_theta_inapplicable(
        s, 1, [](const ForceLawPtr& l) { return with_extension_spring(l, 1.0) != nullptr; },
        "has no theta curve");
  }
  void apply(ModelSpec& s, const std::vector<double>& v) const override {
    if (v[0] == 0.0) return;  // neutral: the base's laws, bit for bit
    for (JointSpec* j : disc_joints(s)) {
      DofSpec& d = j->dof(Dof::theta);
      d.law = with_extension_spring(d.law, v[0] / kDeg);
    }
  }
};
}  // namespace

std::vector<EffectPtr> builtin_effects() {
  return {
      std::make_shared<PosteriorLigaments>(),
      std::make_shared<ShearFreedom>(),
      std::make_shared<NonlinearRotation>(),
      std::make_shared<GroupScale>(
          "compression_stiffness", "compression",
          "scales the compression side of every intervertebral axial spring (a linear law becomes bilinear: "
          "tension unchanged)",
          "seed T11: compression 637.5-829.7 N/mm = 10-12x tension (Model 2); Model 1 uses tension for both",
          0.5, 15.0, 0.5, "compression stiffness / the base's"),
      std::make_shared<GroupScale>(
          "disc_stiffness_scale", "all_disc",
          "scales all disc stiffness (shear, axial, theta and their ROM stiffness): the in-vivo vs in-vitro "
          "factor",
          "seed §5.2.3 in-vivo scales (x10 rotational, x0.75 ligaments), §5.4.2 (+-30% groups)", 0.3, 3.0,
          0.1, "all disc stiffness / the base's"),
      std::make_shared<GroupScale>(
          "hip_stiffness", "hip",
          "scales the hip's rotational stiffness (the trunk's compliance on the chair)",
          "seed §5.4.1 (10 Nm/rad; 30/50/100% studied)", 0.3, 3.0, 0.2, "hip stiffness / the base's"),
      std::make_shared<RomScale>(),
      std::make_shared<HalterSplit>(),
      std::make_shared<CorShift>(),
  };
}

std::vector<EffectPtr> physiology_effects() {
  return {
      std::make_shared<GroupScale>(
          "rotational_scale", "rotational",
          "scales the intervertebral flexion/extension (theta) stiffness alone, ROM stiffness with it",
          "seed §5.2.3 (in-vivo x10 of de Jager's curves); bound 0.1-3 x the base's (model2-calibrated "
          "sits at 0.14 x model2)",
          0.1, 3.0, -0.1, "theta stiffness / the base's"),
      std::make_shared<FollowerPreload>(),
      std::make_shared<CoContraction>(),
      std::make_shared<ExtensorCoContraction>(),
      std::make_shared<HeadSupport>(),
      std::make_shared<HalterPretension>(),
      std::make_shared<OcciputPosition>(),
      std::make_shared<LigamentSlack>(),
      std::make_shared<HipRange>(),
      std::make_shared<TrunkTone>(),
      std::make_shared<ApCorShift>(),
      std::make_shared<Lordosis>(),
      std::make_shared<LordosisShape>(),
      std::make_shared<NeutralZone>(),
      std::make_shared<ExtensionTone>(),
  };
}

}  // namespace traction
