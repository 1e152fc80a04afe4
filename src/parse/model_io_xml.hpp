// Internal to the model readers: reading tinyxml2 elements with units, line
// numbers and unknown-attribute checks. Not installed.
#pragma once
#include <tinyxml2.h>

#include <initializer_list>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "traction/model/diagnostics.hpp"
#include "traction/model/geometry.hpp"
#include "traction/model/model.hpp"
#include "traction/model/units.hpp"
#include "traction/parse/model_io.hpp"

namespace traction::io {

/// Versions of the <traction> and <device> formats this build reads.
inline constexpr int kFormatVersion = 1;

// Limits of what one read accepts (docs/model-file-reference.md, "Limits").
inline constexpr std::size_t kMaxFileBytes = 64u << 20;  ///< 64 MiB per file
inline constexpr std::size_t kMaxElements = 1000000;     ///< XML elements per file
inline constexpr std::size_t kMaxNameBytes = 256;        ///< a 'name' attribute
inline constexpr std::size_t kMaxAttributeBytes = 4096;  ///< any other attribute
inline constexpr std::size_t kMaxExtendsDepth = 64;      ///< <extends> levels
inline constexpr std::size_t kMaxLinks = 10000;          ///< URDF links (bodies) of one model

/// What every reader of one file shares: where messages go and how strict to be.
struct XmlContext {
  std::string file;
  Diagnostics* diags = nullptr;
  bool strict = false;
  SourceLoc loc(const tinyxml2::XMLElement* e) const { return {file, e ? e->GetLineNum() : 0}; }
  /// Unknown elements and attributes: warnings, or errors in strict mode.
  void unknown(const SourceLoc& l, const std::string& element, const std::string& msg) const;
};

/// Reads one element's attributes. Every attribute asked for is remembered so
/// that finish() (or the destructor) can report the others as unknown.
class Attrs {
 public:
  Attrs(const XmlContext& ctx, const tinyxml2::XMLElement* e, std::string label);
  ~Attrs() { finish(); }
  Attrs(const Attrs&) = delete;
  Attrs& operator=(const Attrs&) = delete;

  const std::string& label() const { return label_; }
  SourceLoc loc() const { return ctx_.loc(e_); }
  bool has(const char* name) const { return e_->Attribute(name) != nullptr; }
  std::optional<std::string> text(const char* name, bool required);
  /// A value with a unit of dimension `dim` (a plain number if dimensionless), in SI.
  std::optional<double> quantity(const char* name, Dimension dim, bool required);
  /// A value with any known unit, in SI, and its dimension.
  std::optional<std::pair<double, Dimension>> any_quantity(const char* name, bool required);
  /// A planar point "y z unit" (a length unit), in m.
  std::optional<Vec2> point(const char* name, bool required);
  /// A planar direction "y z" (plain numbers, not zero), normalised.
  std::optional<Vec2> direction(const char* name, bool required);
  /// One of `choices`; reports the allowed ones otherwise.
  std::optional<std::string> choice(const char* name, std::initializer_list<const char*> choices,
                                    bool required);

  void error(const std::string& msg);
  void warning(const std::string& msg);
  /// True if no error was reported through this reader.
  bool ok() const { return errors_ == 0; }
  void finish();

 private:
  const char* raw(const char* name, bool required);
  const XmlContext& ctx_;
  const tinyxml2::XMLElement* e_;
  std::string label_;
  std::set<std::string> asked_;
  int errors_ = 0;
  bool finished_ = false;
};

/// Reports child elements of `e` not in `allowed`.
void check_children(const XmlContext& ctx, const tinyxml2::XMLElement* e, const std::string& label,
                    std::initializer_list<const char*> allowed);

/// Checks the `version` attribute of a format's root element.
void check_version(Attrs& a);

/// Loads `path` into `doc`; reports a malformed file (with its line) and returns false.
/// The file is read once: `text`, if given, receives its bytes (the URDF part
/// is parsed again from them by urdfdom, without reading the file again).
bool load_xml(const XmlContext& ctx, tinyxml2::XMLDocument& doc, const std::string& path,
              std::string* text = nullptr);

// ---- the model reader's pieces ---------------------------------------------

/// A moment curve table as read, with the line of each point.
struct CurveTable {
  std::vector<double> q, m;  // rad, N·m
  SourceLoc loc;
  bool ok = false;
};

/// State carried through one read, including the files a model extends.
struct ReadState {
  std::map<std::string, CurveTable> curves;
  std::vector<std::string> extends_stack;  // canonical paths being read, to catch cycles
};

/// Reads the URDF part (links and joints) of a <robot> document into `spec`.
void read_urdf_part(const XmlContext& ctx, const tinyxml2::XMLElement* robot, const std::string& xml_text,
                    ModelSpec& spec);

/// Reads a <traction> element into `spec` (which already holds the bodies and
/// joints, from the URDF part or from the model it extends).
void read_traction_element(const XmlContext& ctx, const tinyxml2::XMLElement* t, bool derived,
                           ModelSpec& spec, ReadState& st, const LoadOptions& opt);

/// Reads a model file (either kind) into `spec`; used for <extends> too.
ModelSpec read_model_with_state(const std::string& path, Diagnostics& diags, const LoadOptions& opt,
                                ReadState& st);

/// Finds the file an <extends model="..."> names: next to `from_file`, then on
/// the search path.
std::optional<std::string> resolve_extends(const std::string& name, const std::string& from_file);

/// Checks a device's values (the device counterpart of Model::validate).
void validate_device(const DeviceSpec& d, Diagnostics& out);

/// "a, b, c" of names, for "allowed: ..." messages.
std::string join(const std::vector<std::string>& v);

}  // namespace traction::io
