#include "ode_backend.hpp"

#include "ode_simulation.hpp"

namespace traction {

namespace {
class OdeBackend final : public Backend {
 public:
  std::string name() const override { return "ode"; }
  std::unique_ptr<Simulation> create(ModelPtr model, const Scene& scene, const ForceModel& forces,
                                     const BackendOptions& opt) const override {
    return std::make_unique<ode_detail::OdeSimulation>(std::move(model), scene, forces, opt);
  }
};
}  // namespace

std::unique_ptr<Backend> make_ode_backend() { return std::make_unique<OdeBackend>(); }

}  // namespace traction
