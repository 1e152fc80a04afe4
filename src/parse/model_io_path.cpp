// Finding models and devices by name: $TRACTION_MODEL_PATH, then the models
// of the running program's own prefix (<exe dir>/../share/traction/models, so
// an installed tree works wherever it is moved: then nothing else is searched),
// else the source tree's models/ (so a build tree works without installing)
// and the configure-time install directory.
#include <tinyxml2.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "model_io_xml.hpp"

#ifndef TRACTION_SOURCE_MODELS_DIR
#define TRACTION_SOURCE_MODELS_DIR ""
#endif
#ifndef TRACTION_INSTALL_MODELS_DIR
#define TRACTION_INSTALL_MODELS_DIR ""
#endif

namespace fs = std::filesystem;

namespace traction {
namespace {

bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

bool is_dir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

/// A name given as a path (has a directory part or an extension) is not searched for.
bool looks_like_path(const std::string& s) {
  return s.find('/') != std::string::npos || fs::path(s).has_extension();
}

/// The root element's name, "" if the file is not XML.
std::string root_name(const fs::path& p) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(p.string().c_str()) != tinyxml2::XML_SUCCESS || !doc.RootElement()) return "";
  return doc.RootElement()->Name();
}

std::string resolve(const std::string& name, const std::vector<std::string>& subdirs,
                    const std::vector<std::string>& roots, const char* what) {
  if (is_file(name)) return name;
  std::vector<std::string> tried;
  if (!looks_like_path(name))
    for (const auto& dir : model_search_path())
      for (const auto& sub : subdirs)
        for (const char* ext : {".urdf", ".xml"}) {
          const fs::path p = fs::path(dir) / sub / (name + ext);
          tried.push_back(p.string());
          if (is_file(p) && std::count(roots.begin(), roots.end(), root_name(p))) return p.string();
        }
  std::string msg = std::string(what) + " '" + name + "' not found";
  msg += tried.empty() ? " (no such file)" : "; looked for " + io::join(tried);
  throw std::runtime_error(msg);
}

std::vector<std::string> list_in(const std::string& sub, const std::vector<std::string>& roots) {
  std::set<std::string> names;
  for (const auto& dir : model_search_path()) {
    const fs::path d = fs::path(dir) / sub;
    if (!is_dir(d)) continue;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(d, ec)) {
      const auto ext = e.path().extension();
      if ((ext == ".urdf" || ext == ".xml") && is_file(e.path()) &&
          std::count(roots.begin(), roots.end(), root_name(e.path())))
        names.insert(e.path().stem().string());
    }
  }
  return {names.begin(), names.end()};
}

/// <dir of the running executable>/../share/traction/models, "" if it does not exist.
std::string prefix_models_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  const fs::path d = exe.parent_path().parent_path() / "share" / "traction" / "models";
  return is_dir(d) ? d.lexically_normal().string() : "";
}

}  // namespace

std::vector<std::string> model_search_path() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("TRACTION_MODEL_PATH")) {
    std::string s = env;
    for (std::size_t start = 0; start <= s.size();) {
      const std::size_t end = std::min(s.find(':', start), s.size());
      if (end > start) dirs.push_back(s.substr(start, end - start));
      start = end + 1;
    }
  }
  static const std::string own = prefix_models_dir();
  if (!own.empty()) {  // an installed program: its own prefix only
    if (std::find(dirs.begin(), dirs.end(), own) == dirs.end()) dirs.push_back(own);
    return dirs;
  }
  for (const char* d : {TRACTION_SOURCE_MODELS_DIR, TRACTION_INSTALL_MODELS_DIR})
    if (*d && is_dir(d) && std::find(dirs.begin(), dirs.end(), d) == dirs.end()) dirs.push_back(d);
  return dirs;
}

std::string resolve_model_path(const std::string& path_or_name) {
  return resolve(path_or_name, {""}, {"robot", "traction"}, "model");
}

std::string resolve_device_path(const std::string& path_or_name) {
  return resolve(path_or_name, {"devices", ""}, {"device"}, "device");
}

FileKind file_kind(const std::string& path) {
  const std::string r = root_name(path);
  if (r == "robot" || r == "traction") return FileKind::model;
  if (r == "device") return FileKind::device;
  return FileKind::unknown;
}

std::vector<std::string> list_models() { return list_in("", {"robot", "traction"}); }
std::vector<std::string> list_devices() { return list_in("devices", {"device"}); }

namespace io {

std::optional<std::string> resolve_extends(const std::string& name, const std::string& from_file) {
  const fs::path here = fs::path(from_file).parent_path();
  for (const char* ext : {"", ".urdf", ".xml"}) {
    const fs::path p = here / (name + ext);
    if (is_file(p)) return p.string();
  }
  try {
    return resolve_model_path(name);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace io
}  // namespace traction
