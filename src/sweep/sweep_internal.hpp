// Helpers shared by the sweep's pieces (not installed).
#pragma once
#include <string>

namespace traction::sweep_detail {

/// Shortest text that reads back as exactly `v` ("null" if not finite).
std::string exact(double v);
/// JSON string literal, quotes included.
std::string json_quote(const std::string& s);

}  // namespace traction::sweep_detail
