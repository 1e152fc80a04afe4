// Helpers shared by the sweep's pieces (not installed).
#pragma once
#include <string>

namespace traction::sweep_detail {

/// Shortest text that reads back as exactly `v` ("null" if not finite).
std::string exact(double v);

}  // namespace traction::sweep_detail
