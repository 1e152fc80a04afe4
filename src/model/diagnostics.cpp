// Diagnostics (diagnostics.hpp): the compiler-style lines that tests and
// users read, "file:line: error: element: message".
#include "traction/model/diagnostics.hpp"

namespace traction {

std::string SourceLoc::str() const {
  if (file.empty()) return line > 0 ? "<code>:" + std::to_string(line) : "<code>";
  return line > 0 ? file + ":" + std::to_string(line) : file;
}

std::string Diagnostic::str() const {
  std::string s = loc.str();
  s += severity == Severity::error ? ": error: " : ": warning: ";
  if (!element.empty()) s += element + ": ";
  s += message;
  return s;
}

void Diagnostics::error(const SourceLoc& loc, std::string element, std::string message) {
  items_.push_back({Severity::error, loc, std::move(element), std::move(message)});
}

void Diagnostics::warning(const SourceLoc& loc, std::string element, std::string message) {
  items_.push_back({Severity::warning, loc, std::move(element), std::move(message)});
}

void Diagnostics::append(const Diagnostics& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

bool Diagnostics::has_errors() const { return error_count() > 0; }

std::size_t Diagnostics::error_count() const {
  std::size_t n = 0;
  for (const auto& d : items_)
    if (d.severity == Severity::error) ++n;
  return n;
}

std::string Diagnostics::str() const {
  std::string s;
  for (const auto& d : items_) {
    if (!s.empty()) s += '\n';
    s += d.str();
  }
  return s;
}

void Diagnostics::throw_if_errors(const std::string& what) const {
  if (has_errors()) throw ModelError(what, *this);
}

ModelError::ModelError(const std::string& what, Diagnostics d)
    : std::runtime_error(d.items().empty() ? what : what + ":\n" + d.str()), diags_(std::move(d)) {}

}  // namespace traction
