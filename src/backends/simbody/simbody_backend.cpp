#include "simbody_backend.hpp"

#include "simbody_simulation.hpp"

namespace traction {

namespace {
class SimbodyBackend final : public Backend {
 public:
  std::string name() const override { return "simbody"; }
  std::unique_ptr<Simulation> create(ModelPtr model, const Scene& scene, const ForceModel& forces,
                                     const BackendOptions& opt) const override {
    return std::make_unique<simbody_detail::SimbodySimulation>(std::move(model), scene, forces, opt);
  }
};
}  // namespace

std::unique_ptr<Backend> make_simbody_backend() { return std::make_unique<SimbodyBackend>(); }

}  // namespace traction
