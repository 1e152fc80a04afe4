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
};
std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}
std::map<std::string, Entry>& registry() {
  static std::map<std::string, Entry> r;
  return r;
}
}  // namespace

void register_backend(const std::string& name, BackendFactory factory) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  registry()[name] = {std::move(factory), {}};
}

void register_unavailable_backend(const std::string& name, const std::string& message) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  registry()[name] = {nullptr, message};
}

std::unique_ptr<Backend> make_backend(const std::string& name) {
  BackendFactory f;
  {
    std::lock_guard<std::mutex> lock(registry_mutex());
    auto it = registry().find(name);
    if (it == registry().end()) {
      std::string known;
      for (const auto& [n, e] : registry()) known += (known.empty() ? "" : ", ") + n;
      throw std::runtime_error("unknown engine '" + name +
                               "' (known: " + (known.empty() ? "none registered" : known) + ")");
    }
    if (!it->second.factory) throw std::runtime_error(it->second.unavailable);
    f = it->second.factory;
  }
  return f();
}

std::vector<std::string> available_backends() {
  std::lock_guard<std::mutex> lock(registry_mutex());
  std::vector<std::string> v;
  for (const auto& [n, e] : registry())
    if (e.factory) v.push_back(n);
  return v;
}

std::vector<std::string> registered_backends() {
  std::lock_guard<std::mutex> lock(registry_mutex());
  std::vector<std::string> v;
  for (const auto& [n, e] : registry()) v.push_back(n);
  return v;
}

}  // namespace traction
