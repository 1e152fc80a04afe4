// Candidate effects for the discrepancy workflow (docs/discovery.md,
// docs/discovery.md): named, documented transformations of a
// ModelSpec with one or a few parameters, their bounds, a literature source and
// a neutral value that reproduces the base model exactly (nesting).
//
// Adding an effect needs no change to the workflow: derive from Effect and
// register it once, e.g. in any linked source file
//
//   static traction::EffectRegistrar reg(std::make_shared<MyEffect>());
//
// or call effect_registry().add(...) before running the workflow.
#pragma once
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "traction/model/model.hpp"

namespace traction {

/// One parameter of an effect, in the unit shown to the user (`unit`; the
/// effect converts to SI itself).
struct EffectParameter {
  std::string name;                 ///< "strength"
  std::string unit;                 ///< "" (plain), "mm/N", "mm"
  std::string doc;                  ///< what the value means
  double lower = 0.0, upper = 1.0;  ///< bounds (literature range)
  double neutral = 0.0;             ///< value that reproduces the base exactly
  /// Finite-difference step of the signature (signed: a one-sided step from the
  /// neutral value into the bounds).
  double step = 0.1;
  bool neutral_on_bound() const { return neutral <= lower || neutral >= upper; }
};

class Effect {
 public:
  virtual ~Effect() = default;
  virtual std::string name() const = 0;     ///< "posterior_ligaments"
  virtual std::string summary() const = 0;  ///< one sentence: what it does to the model
  virtual std::string source() const = 0;   ///< literature / seed reference for the bounds
  virtual std::vector<EffectParameter> parameters() const = 0;
  /// False when limits make the model's response non-smooth in the parameter
  /// (the fit then relies on secant steps, never on derivatives).
  virtual bool smooth() const { return true; }
  /// Empty when the effect can act on `spec`; otherwise why not (e.g. "the
  /// theta laws are already curves"). Inapplicable effects are skipped.
  virtual std::string applicable(const ModelSpec& spec) const {
    (void)spec;
    return {};
  }
  /// Changes `spec` in place. Called only with values inside the bounds and not
  /// all neutral (apply_effect() handles the neutral case); must tend to the
  /// base continuously as the values tend to neutral.
  virtual void apply(ModelSpec& spec, const std::vector<double>& values) const = 0;
};
using EffectPtr = std::shared_ptr<const Effect>;

/// The neutral values of an effect's parameters.
std::vector<double> neutral_values(const Effect& e);

/// Applies `values` of effect `e` to `spec`; returns `spec` unchanged (bit for
/// bit) when every value equals its neutral value. Throws std::invalid_argument
/// for a wrong number of values, a value outside the bounds, or an effect not
/// applicable to `spec`.
void apply_effect(ModelSpec& spec, const Effect& e, const std::vector<double>& values);

/// The effect library. Thread-safe; the built-in effects are registered on
/// first use.
class EffectRegistry {
 public:
  /// Adds (or replaces, by name) an effect.
  void add(EffectPtr e);
  /// All effects, sorted by name.
  std::vector<EffectPtr> all() const;
  /// Null when there is none of that name.
  EffectPtr find(const std::string& name) const;
  /// As find, but throws std::invalid_argument listing the known names.
  EffectPtr get(const std::string& name) const;
  std::vector<std::string> names() const;

 private:
  mutable std::mutex mu_;
  std::vector<EffectPtr> effects_;
};
EffectRegistry& effect_registry();

struct EffectRegistrar {
  explicit EffectRegistrar(EffectPtr e) { effect_registry().add(std::move(e)); }
};

/// The built-in effects (what effect_registry() starts with):
///   posterior_ligaments, shear_freedom, nonlinear_rotation, compression_stiffness,
///   disc_stiffness_scale, hip_stiffness, rom_scale, halter_split, cor_shift.
std::vector<EffectPtr> builtin_effects();

/// The physiology candidates: rotational_scale, follower_preload,
/// co_contraction, head_support, halter_pretension, occiput_position,
/// ligament_slack, hip_range, trunk_tone, ap_cor_shift, lordosis,
/// lordosis_shape, neutral_zone, extension_tone. Not in the default
/// registry: screened together with the built-in ones, the hidden-effect
/// tests of posterior_ligaments, nonlinear_rotation and hip_stiffness stop
/// naming the truth (near-collinear pairs: ligament_slack, rotational_scale,
/// hip_range; docs/discovery.md). Screen them with
/// `discover --library physiology|all`, or add them with
/// effect_registry().add(e).
std::vector<EffectPtr> physiology_effects();

}  // namespace traction
