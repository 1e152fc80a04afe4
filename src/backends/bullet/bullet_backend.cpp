// The "bullet" backend: creates BulletSimulations.
#include "bullet_backend.hpp"

#include "bullet_simulation.hpp"

namespace traction {

namespace {

class BulletBackend final : public Backend {
 public:
  std::string name() const override { return "bullet"; }
  std::unique_ptr<Simulation> create(ModelPtr model, const Scene& scene, const ForceModel& forces,
                                     const BackendOptions& opt) const override {
    return std::make_unique<bullet::BulletSimulation>(std::move(model), scene, forces, opt);
  }
};

}  // namespace

std::unique_ptr<Backend> make_bullet_backend() { return std::make_unique<BulletBackend>(); }

}  // namespace traction
