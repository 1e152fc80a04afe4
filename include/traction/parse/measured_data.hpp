// Measured disc-space changes in the experiment CSV layout
// (models/data/segment_changes.csv: position, side, segment, angle_deg, change_mm).
#pragma once
#include <istream>
#include <optional>
#include <string>
#include <vector>

namespace traction {

struct MeasuredValue {
  std::string position;  ///< device: "inclined", "sitting"
  std::string side;      ///< "anterior", "posterior"
  std::string segment;   ///< "C23" ... "C67", or "C27" for the C2–C7 total
  double angle_deg = 0;
  double change = 0;  ///< m (the file is in mm)
  int line = 0;       ///< line in the file
};

struct MeasuredData {
  std::string file;
  std::vector<MeasuredValue> values;
  /// The value for a device/side/segment/angle, if the data has it.
  std::optional<double> find(const std::string& position, const std::string& side, const std::string& segment,
                             double angle_deg) const;
};

/// Reads the CSV. Throws ModelError naming the file and line of every bad row
/// (wrong column count, unknown side, non-numeric value).
/// Also rejected: a row given twice (same position, side, segment, angle),
/// an unknown segment, |change| > 100 mm, an implausible angle, invalid UTF-8,
/// and a file with no data rows (nothing to compare). A UTF-8 BOM is skipped.
MeasuredData read_measured_csv(const std::string& path);
/// The same from a stream (`path` names it in messages).
MeasuredData parse_measured_csv(std::istream& in, const std::string& path);

/// Resolves a data file by name on the model search path ("segment_changes.csv"
/// -> ".../models/data/segment_changes.csv"), or returns an existing path as is.
std::string resolve_data_path(const std::string& path_or_name);

}  // namespace traction
