// The core's loads -> Bullet forces for the next internal step.
//
// Joint laws go in as generalised forces on their own DOF (addJointTorque):
// the multibody's coordinates are the core's joint coordinates, so this is the
// law's force exactly, without the large equal-and-opposite body wrenches
// (up to ~1 kN on 0.2 kg vertebrae) whose difference would carry the result.
// The rest (ligaments, contacts, halter) is turned into body wrenches by the
// core (LoadSet::wrenches) and applied at the centres of mass, in world.
// Bullet clears multibody forces after every internal step.
#include "bullet_internal.hpp"

namespace traction::bullet {

void apply_loads(btMultiBody& mb, const Model& m, const LinkMap& map, const SimState& s, LoadSet loads) {
  for (const DofLoad& d : loads.dofs) {
    const int link = map.dof_link[d.joint][static_cast<int>(d.dof)];
    // A load on a locked DOF does no work on the jointed model: nothing to apply.
    if (link >= 0) mb.addJointTorque(link, d.eval.force);
  }
  loads.dofs.clear();
  if (loads.lines.empty() && loads.points.empty()) return;
  const std::vector<Wrench> w = loads.wrenches(m, s);
  for (int b = 0; b < m.body_count(); ++b) {
    const int link = map.body_link[b];
    if (link < 0) continue;  // the base is fixed
    mb.addLinkForce(link, to_bt(w[b].force));
    mb.addLinkTorque(link, btVector3(w[b].torque, 0.0, 0.0));
  }
}

}  // namespace traction::bullet
