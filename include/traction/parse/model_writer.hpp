// Writing a derived model file (root <traction>, <extends model="BASE"/>) that
// turns a base model into a changed one: the elements whose content differs
// (joints' DOF laws and range limits, curves, ligaments, contacts, the halter,
// recorded parameters), each written in full with SI values at 17 significant
// digits so that reading the file back reproduces the changed spec. Used by
// `traction discover --write-model` (docs/discovery.md); the format is in
// docs/model-file-reference.md.
#pragma once
#include <string>
#include <vector>

#include "traction/model/model.hpp"

namespace traction {

struct DerivedModelFile {
  std::string extends;  ///< what <extends model="..."/> names (a model name or a path)
  std::string name;     ///< the new model's name
  std::string description;
  std::vector<std::string> comment_lines;  ///< written as an XML comment above the root
};

/// The derived model file text. Throws std::invalid_argument listing every
/// difference a derived file cannot express (bodies, sensors, a removed
/// ligament or contact, a joint's parent, child or kind, a law without a file
/// form such as a sum of laws other than linear + curves).
std::string derived_model_xml(const ModelSpec& base, const ModelSpec& changed, const DerivedModelFile& file);

/// What derived_model_xml() would write differently (one line per element,
/// e.g. "joint C45", "ligament PL_C45"); empty when the two specs agree in
/// everything a model file holds.
std::vector<std::string> model_differences(const ModelSpec& base, const ModelSpec& changed);

}  // namespace traction
