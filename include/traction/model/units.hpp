// Quantities with units in model files: "63.5 N/mm", "1.5 Nm/deg", "4.69 kg".
#pragma once
#include <optional>
#include <string>

namespace traction {

/// Millimetres per metre: SI lengths times this are the reports' mm.
inline constexpr double kMmPerM = 1000.0;

/// The dimension a value must have.
enum class Dimension {
  length,
  angle,
  mass,
  inertia,
  force,
  moment,
  time,
  lin_stiffness,
  rot_stiffness,
  lin_damping,
  rot_damping,
  dimensionless
};
const char* dimension_name(Dimension d);
/// The SI unit of a dimension, e.g. "N/m".
const char* si_unit(Dimension d);

struct ParsedQuantity {
  double si = 0.0;    ///< value in SI units
  std::string error;  ///< non-empty when the text could not be parsed
};
/// Parses "value unit" (unit required unless dimensionless) into SI, checking
/// the unit has dimension `dim`. Accepts m, mm, cm; rad, deg; kg, g; kg.m2,
/// kg.cm2 (also kg*m^2, kg·cm²); N; N.m or Nm; s; N/m, N/mm; Nm/rad, Nm/deg;
/// N.s/m, N.s/mm; Nm.s/rad, Nm.s/deg.
ParsedQuantity parse_quantity(const std::string& text, Dimension dim);

/// The unit the model files and messages show for a dimension (the seed's:
/// mm, deg, N/mm, Nm/deg, kg.cm2, ...).
const char* display_unit(Dimension d);
/// An SI value in the display unit, e.g. format_quantity(-637500,
/// lin_stiffness) == "-637.5 N/mm" (6 significant digits).
std::string format_quantity(double si, Dimension d);
/// The dimension of a unit text ("N/mm" -> lin_stiffness, "" ->
/// dimensionless); nullopt for an unknown unit.
std::optional<Dimension> unit_dimension(const std::string& unit);

}  // namespace traction
