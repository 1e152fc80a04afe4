// The registry of physics backends, chosen by name at run time.
#include <map>
#include <mutex>
#include <stdexcept>

#include "traction/sim/backend.hpp"

namespace traction {

namespace {
struct Entry {
  BackendFactory factory;
  std::string unavailable;  // non-empty for a stub
  BackendTraits traits;
};
std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}
std::map<std::string, Entry>& registry() {
  static std::map<std::string, Entry> r;
  return r;
}

/// The entry called `name` (the registry locked by the caller); throws naming the known ones.
const Entry& entry(const std::string& name) {
  const auto it = registry().find(name);
  if (it == registry().end()) {
    std::string known;
    for (const auto& [n, e] : registry()) known += (known.empty() ? "" : ", ") + n;
    throw std::runtime_error("unknown engine '" + name +
                             "' (known: " + (known.empty() ? "none registered" : known) + ")");
  }
  return it->second;
}

/// The built backends whose entry passes `keep`.
template <class Keep>
std::vector<std::string> backends_where(Keep keep) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  std::vector<std::string> v;
  for (const auto& [n, e] : registry())
    if (keep(e)) v.push_back(n);
  return v;
}

}  // namespace

void register_backend(const std::string& name, BackendFactory factory, BackendTraits traits) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  registry()[name] = {std::move(factory), {}, traits};
}

void register_unavailable_backend(const std::string& name, const std::string& message) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  registry()[name] = {nullptr, message, {}};
}

std::unique_ptr<Backend> make_backend(const std::string& name) {
  BackendFactory f;
  {
    std::lock_guard<std::mutex> lock(registry_mutex());
    const Entry& e = entry(name);
    if (!e.factory) throw std::runtime_error(e.unavailable);
    f = e.factory;
  }
  return f();
}

BackendTraits backend_traits(const std::string& name) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  return entry(name).traits;
}

std::vector<std::string> available_backends() {
  return backends_where([](const Entry& e) { return bool(e.factory); });
}

std::vector<std::string> fixed_step_backends() {
  return backends_where([](const Entry& e) { return e.factory && e.traits.fixed_step; });
}

std::vector<std::string> registered_backends() {
  return backends_where([](const Entry&) { return true; });
}

}  // namespace traction
