// Registers the backends compiled into this build, and a stub for each one
// compiled out that says so when it is asked for. Simbody is a module loaded
// on demand (simbody/simbody_plugin.cpp), found when the registry is built.
#include <mutex>

#include "traction/sim/backend.hpp"

#ifdef TRACTION_HAVE_BULLET
#include "bullet/bullet_backend.hpp"
#endif
#ifdef TRACTION_HAVE_ODE
#include "ode/ode_backend.hpp"
#endif
#ifdef TRACTION_HAVE_SIMBODY
#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>
#endif

namespace traction {

#ifdef TRACTION_HAVE_SIMBODY
namespace {

/// Where the Simbody module may be: $TRACTION_SIMBODY_PLUGIN if set (then
/// only there); else, from the directory of the binary holding this code (the
/// command, a test, the Python module or libtraction_backends.so) and up to
/// three of its parents, A/lib/traction/NAME (the build tree; an install's
/// bin/) and A/traction/NAME (an install's lib/), then the configured install
/// path.
std::vector<std::filesystem::path> simbody_plugin_candidates() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("TRACTION_SIMBODY_PLUGIN"); env && *env) return {fs::path(env)};
  std::vector<fs::path> out;
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&register_builtin_backends), &info) && info.dli_fname) {
    std::error_code ec;
    fs::path dir = fs::weakly_canonical(fs::path(info.dli_fname), ec).parent_path();
    for (int up = 0; up < 4 && !dir.empty(); ++up, dir = dir.parent_path()) {
      out.push_back(dir / "lib" / "traction" / TRACTION_SIMBODY_PLUGIN_NAME);
      out.push_back(dir / "traction" / TRACTION_SIMBODY_PLUGIN_NAME);
      if (dir == dir.root_path()) break;
    }
  }
  out.emplace_back(TRACTION_SIMBODY_PLUGIN_INSTALLED);
  return out;
}

/// Loads the module at `path` once (kept for the process's life) and makes a backend.
std::unique_ptr<Backend> make_simbody_from(const std::string& path) {
  static std::mutex mu;
  static void* handle = nullptr;
  std::lock_guard lock(mu);
  if (!handle) {
    handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw std::runtime_error("cannot load the Simbody backend '" + path + "': " + dlerror());
  }
  using Create = Backend* (*)();
  auto create = reinterpret_cast<Create>(dlsym(handle, "traction_simbody_plugin_create"));
  if (!create)
    throw std::runtime_error("'" + path + "' is not the Simbody backend (no traction_simbody_plugin_create)");
  return std::unique_ptr<Backend>(create());
}

}  // namespace
#endif

void register_builtin_backends() {
  static std::once_flag once;
  std::call_once(once, [] {
#ifdef TRACTION_HAVE_BULLET
    register_backend("bullet", [] { return make_bullet_backend(); });
#else
    register_unavailable_backend(
        "bullet", "traction was built without Bullet (configure with -DTRACTION_WITH_BULLET=ON)");
#endif
#ifdef TRACTION_HAVE_ODE
    register_backend("ode", [] { return make_ode_backend(); });
#else
    register_unavailable_backend(
        "ode", "traction was built without ODE (configure with -DTRACTION_WITH_ODE=ON)");
#endif
#ifdef TRACTION_HAVE_SIMBODY
    // Error-controlled: the reference, minutes per model trial (docs/engines.md).
    std::string found, looked;
    for (const auto& c : simbody_plugin_candidates()) {
      std::error_code ec;
      if (std::filesystem::is_regular_file(c, ec)) {
        found = c.string();
        break;
      }
      looked += (looked.empty() ? "" : ", ") + c.string();
    }
    if (!found.empty())
      register_backend(
          "simbody", [found] { return make_simbody_from(found); },
          BackendTraits{.fixed_step = false, .module = found});
    else
      register_unavailable_backend("simbody", "traction was built with Simbody, but its module " +
                                                  std::string(TRACTION_SIMBODY_PLUGIN_NAME) +
                                                  " was not found (looked for: " + looked +
                                                  "); set TRACTION_SIMBODY_PLUGIN to its path (when set, "
                                                  "it is the only place looked in)");
#else
    register_unavailable_backend(
        "simbody", "traction was built without Simbody (configure with -DTRACTION_WITH_SIMBODY=ON)");
#endif
  });
}

}  // namespace traction
