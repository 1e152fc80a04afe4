// Diagnostics: every problem found in a model, with the element, file and line.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace traction {

/// Where an element came from. `line` is 0 when the element was built in code.
struct SourceLoc {
  std::string file;
  int line = 0;
  std::string str() const;  // "file:line" or "<code>"
};

enum class Severity { warning, error };

struct Diagnostic {
  Severity severity = Severity::error;
  SourceLoc loc;
  std::string element;  // e.g. "joint 'C45'"
  std::string message;  // e.g. "compression stiffness must be > 0, got -637.5 N/mm"
  /// "models/model2.urdf:57: error: joint 'C45': compression stiffness ..."
  std::string str() const;
};

/// A list of diagnostics, collected so that all problems are reported at once.
class Diagnostics {
 public:
  void error(const SourceLoc& loc, std::string element, std::string message);
  void warning(const SourceLoc& loc, std::string element, std::string message);
  void add(Diagnostic d) { items_.push_back(std::move(d)); }
  void append(const Diagnostics& other);
  bool has_errors() const;
  std::size_t error_count() const;
  const std::vector<Diagnostic>& items() const { return items_; }
  std::string str() const;  // one line per diagnostic
  /// Throws ModelError with all diagnostics if there is any error.
  void throw_if_errors(const std::string& what) const;

 private:
  std::vector<Diagnostic> items_;
};

/// Thrown when a model (or a trial's input) is invalid. what() holds every
/// diagnostic, one per line.
class ModelError : public std::runtime_error {
 public:
  ModelError(const std::string& what, Diagnostics d);
  const Diagnostics& diagnostics() const { return diags_; }

 private:
  Diagnostics diags_;
};

}  // namespace traction
