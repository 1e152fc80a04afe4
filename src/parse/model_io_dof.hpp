// Internal: reading <joint>/<dof>/<rom> elements of the <traction> part.
#pragma once
#include <unordered_map>

#include "model_io_xml.hpp"

namespace traction::io {

/// Reads one <dof> into joint `j` (replacing that DOF).
void read_dof(const XmlContext& ctx, const tinyxml2::XMLElement* e, JointSpec& j, const ReadState& st);

/// Reads a <joint> of the <traction> part: group, anchor shift and its DOFs.
/// `complete`: the element should describe every DOF the joint has (a base
/// model file), so a DOF it leaves out is reported as free.
/// `index`: the joints' names to their index in spec.joints (null: searched).
void read_joint(const XmlContext& ctx, const tinyxml2::XMLElement* e, ModelSpec& spec, const ReadState& st,
                bool complete, const std::unordered_map<std::string, std::size_t>* index = nullptr);

}  // namespace traction::io
