#include "simbody_simulation.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "simbody_backend.hpp"
#include "simbody_chain.hpp"

namespace traction::simbody_detail {

using namespace SimTK;

double resolve_accuracy(const BackendOptions& opt) {
  double a = opt.accuracy;
  std::string from = "BackendOptions::accuracy";
  if (!(a > 0.0)) {
    if (const char* env = std::getenv("TRACTION_SIMBODY_ACCURACY"); env && *env) {
      char* end = nullptr;
      a = std::strtod(env, &end);
      from = "TRACTION_SIMBODY_ACCURACY";
      if (end == env || *end != '\0')
        throw std::invalid_argument(std::string("Simbody backend: TRACTION_SIMBODY_ACCURACY='") + env +
                                    "' is not a number (expected e.g. 1e-6, in (0, 0.1])");
    } else {
      a = kSimbodyDefaultAccuracy;
      from = "default";
    }
  }
  if (!(a > 0.0 && a <= 0.1))
    throw std::invalid_argument("Simbody backend: accuracy " + std::to_string(a) + " (" + from +
                                ") is outside (0, 0.1]");
  return a;
}

namespace {

/// The core's loads as one Simbody force element: every DOF law as the
/// mobility force of its own coordinate, ligaments, contacts and the halter as
/// body wrenches at the CoM (LoadSet::wrenches, the core's conversion).
class CoreForces final : public Force::Custom::Implementation {
 public:
  explicit CoreForces(SimbodySimulation::Impl* owner) : owner_(owner) {}
  void calcForce(const State& s, Vector_<SpatialVec>& body_forces, Vector_<Vec3>& particle_forces,
                 Vector& mobility_forces) const override;
  Real calcPotentialEnergy(const State&) const override { return 0; }

 private:
  SimbodySimulation::Impl* owner_;
};

}  // namespace

struct SimbodySimulation::Impl {
  ModelPtr model;
  Scene scene;
  double dt = 0.0, accuracy = 0.0;
  std::unique_ptr<SimbodyChain> chain;
  std::unique_ptr<RungeKuttaMersonIntegrator> integ;
  const ForceModel* forces = nullptr;  ///< the one being stepped (evaluate only)
  SimState state;
  long long trial_steps = 0, internal_steps = 0, reinitialisations = 0;
  double last_force = 0.0;  ///< the pull when the derivative was last evaluated
  traction::Vec2 last_dir{0, 0};
  mutable long long evaluations = 0;
  mutable SimState scratch;

  void apply(const State& s, Vector_<SpatialVec>& body_forces, Vector& mobility_forces) const {
    const Model& m = *model;
    read_state(m, scene, *chain, s, scratch);
    scratch.t = s.getTime();
    LoadSet loads = forces->evaluate(scratch);
    ++evaluations;
    for (const DofLoad& d : loads.dofs) {
      const DofSlot& slot = chain->dof_slot[d.joint][static_cast<int>(d.dof)];
      if (!slot.free()) continue;  // a locked DOF: the mobiliser holds it
      chain->matter.getMobilizedBody(slot.mobod)
          .applyOneMobilityForce(s, slot.which, d.eval.force, mobility_forces);
    }
    loads.dofs.clear();  // the rest as body wrenches, world, about each CoM
    const std::vector<Wrench> w = loads.wrenches(m, scratch);
    for (int b = 0; b < m.body_count(); ++b) {
      if (b == m.base_body()) continue;  // welded: the chair takes it
      body_forces[chain->body_mobod[b]] +=
          SpatialVec(Vec3(0, 0, w[b].torque), Vec3(w[b].force[0], w[b].force[1], 0));
    }
  }
};

void CoreForces::calcForce(const State& s, Vector_<SpatialVec>& body_forces, Vector_<Vec3>&,
                           Vector& mobility_forces) const {
  owner_->apply(s, body_forces, mobility_forces);
}

SimbodySimulation::SimbodySimulation(ModelPtr model, const Scene& scene, const ForceModel& forces,
                                     const BackendOptions& opt)
    : impl_(std::make_unique<Impl>()) {
  if (!model) throw std::invalid_argument("Simbody backend: no model");
  if (!(opt.dt > 0.0)) throw std::invalid_argument("Simbody backend: dt must be > 0");
  Impl& I = *impl_;
  I.model = std::move(model);
  I.scene = scene;
  I.dt = opt.dt;
  I.accuracy = resolve_accuracy(opt);
  I.forces = &forces;
  I.chain = make_chain(*I.model, scene);
  Force::Custom(I.chain->forces, new CoreForces(impl_.get()));
  State s = I.chain->system.realizeTopology();
  set_initial_state(*I.model, scene, *I.chain, s);
  I.integ = std::make_unique<RungeKuttaMersonIntegrator>(I.chain->system);
  I.integ->setAccuracy(I.accuracy);
  // Every accepted internal step comes back here (the friction state is
  // committed after each), and the trial step's end is reached exactly, never
  // interpolated: the reported states are on the trial's t grid.
  I.integ->setReturnEveryInternalStep(true);
  I.integ->setAllowInterpolation(false);
  I.integ->initialize(s);
  I.last_force = forces.traction_force();
  I.state.t = 0.0;
  read_state(*I.model, scene, *I.chain, I.integ->getState(), I.state);
  I.last_dir = forces.pull_direction_W(I.state);
}

SimbodySimulation::~SimbodySimulation() = default;

const SimState& SimbodySimulation::state() const { return impl_->state; }

void SimbodySimulation::step(ForceModel& forces) {
  Impl& I = *impl_;
  // The caller may have changed the loads since the last step (the pull's
  // force, the pulley, the ForceModel): Runge-Kutta-Merson reuses the last
  // derivative (first same as last), so it is told that the dynamics changed.
  const traction::Vec2 dir = forces.pull_direction_W(I.state);
  if (I.forces != &forces || forces.traction_force() != I.last_force || dir != I.last_dir) {
    I.integ->reinitialize(Stage::Dynamics, false);
    ++I.reinitialisations;
  }
  I.forces = &forces;
  I.last_force = forces.traction_force();
  I.last_dir = dir;
  ++I.trial_steps;
  const double t_end = static_cast<double>(I.trial_steps) * I.dt;
  double t_prev = I.integ->getTime();
  for (;;) {
    const Integrator::SuccessfulStepStatus st = I.integ->stepTo(t_end);
    const State& s = I.integ->getState();
    read_state(*I.model, I.scene, *I.chain, s, I.state);
    const bool done = st == Integrator::ReachedReportTime || s.getTime() >= t_end;
    I.state.t = done ? t_end : s.getTime();
    forces.commit(I.state, s.getTime() - t_prev);
    t_prev = s.getTime();
    ++I.internal_steps;
    if (done) break;
    if (st == Integrator::EndOfSimulation)
      throw std::runtime_error("Simbody backend: the integrator ended the simulation at t = " +
                               std::to_string(s.getTime()));
  }
}

std::string SimbodySimulation::describe() const {
  const Impl& I = *impl_;
  const Model& m = *I.model;
  std::ostringstream os;
  os << "Simbody " << TRACTION_SIMBODY_VERSION << "; RungeKuttaMerson, accuracy " << I.accuracy
     << " (error-controlled; reports at every trial step, never interpolated)\n"
     << "bodies: " << (m.body_count() - 1) << " moving + base welded to ground; " << I.chain->planar
     << " Planar mobilisers (q = theta, shear, axial), " << I.chain->chains << " Slider/Pin chains through "
     << I.chain->intermediates << " massless bodies, " << I.chain->welds << " welds\n"
     << "loads: the core's, one Force::Custom (DOF laws as mobility forces on their own coordinate; "
        "ligaments, contacts, halter as body wrenches); gravity Force::UniformGravity\n"
     << "friction state committed after every accepted internal step\n"
     << "internal steps so far: " << I.internal_steps << " in " << I.trial_steps << " trial steps ("
     << I.reinitialisations << " restarts after a change of the pull)";
  if (I.trial_steps > 0)
    os << " (" << static_cast<double>(I.internal_steps) / static_cast<double>(I.trial_steps) << " per step, "
       << static_cast<double>(I.evaluations) / static_cast<double>(I.trial_steps)
       << " force evaluations per step)";
  return os.str();
}

}  // namespace traction::simbody_detail
