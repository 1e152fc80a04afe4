// Escaping text written into XML (model files, SVG figures).
#pragma once
#include <string>

namespace traction {

/// `s` with &, < and > escaped, and " too when `attribute` (a value written
/// between double quotes); for character data the quote may stay.
inline std::string xml_escape(const std::string& s, bool attribute = true) {
  std::string o;
  o.reserve(s.size());
  for (char c : s) {
    if (c == '&')
      o += "&amp;";
    else if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '"' && attribute)
      o += "&quot;";
    else
      o += c;
  }
  return o;
}

}  // namespace traction
