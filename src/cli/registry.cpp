#include "cli/registry.hpp"

namespace traction::cli {

std::vector<std::pair<std::string, Adder>>& command_adders() {
  static std::vector<std::pair<std::string, Adder>> v;
  return v;
}

std::vector<std::pair<std::string, Adder>>& study_adders() {
  static std::vector<std::pair<std::string, Adder>> v;
  return v;
}

}  // namespace traction::cli
