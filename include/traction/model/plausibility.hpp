// Plausibility ranges: the physical range of every quantity a model file, a
// device file, a protocol or the command line gives. A value beyond the range
// is an error; a value inside it but beyond the "usual" band is a warning.
// One table for the whole library (plausibility.cpp), shown in
// docs/model-file-reference.md ("Plausibility ranges"). Checked when a model
// or device is loaded or compiled and when a trial or sweep is set up, so no
// engine ever sees such a value and no output file is opened for it.
#pragma once
#include <string>
#include <vector>

#include "traction/model/diagnostics.hpp"
#include "traction/model/units.hpp"

namespace traction {

enum class Quantity {
  position,         ///< |coordinate| of a point, CoM, anchor, joint origin, plane point
  anchor_shift,     ///< |shift| of a joint's centre of rotation
  body_mass,        ///< mass of a moving body
  body_inertia,     ///< principal moment of inertia of a moving body
  segment_size,     ///< sensor depth and endplate heights
  ligament_length,  ///< ligament slack length
  lin_stiffness,    ///< disc, ligament, contact and range-of-motion stiffness
  rot_stiffness,
  lin_damping,
  rot_damping,
  lin_offset,      ///< |rest position q0| and |range-of-motion bound| of an axial/shear DOF
  rot_offset,      ///< |rest position q0| and |range-of-motion bound| of a rotation
  curve_moment,    ///< |moment| of a curve point
  time_step,       ///< protocol time step
  protocol_time,   ///< settle, ramp, hold, on, period and window times
  rest_speed,      ///< the settling threshold
  cycles,          ///< intermittent protocol cycles
  traction_force,  ///< the pull, and a device's force limits
  traction_angle,  ///< the traction angle, and a device's angle limits
  friction,        ///< friction coefficient of a contact plane
  scale_factor,    ///< a --scale / <scale> factor, a curve's scale
};

struct PlausibleRange {
  Quantity quantity;
  const char* name;           ///< "body mass"
  Dimension dim;              ///< for the unit of messages
  bool magnitude;             ///< the range applies to |value|
  double min, max;            ///< SI; outside [min, max]: error
  double warn_min, warn_max;  ///< SI; outside [warn_min, warn_max] (inside [min, max]): warning
  const char* why;            ///< where the range comes from
};

/// The whole table, in the order of the enum.
const std::vector<PlausibleRange>& plausibility_table();
const PlausibleRange& plausible_range(Quantity q);

/// "" when `si` is finite and inside the range; otherwise the message, e.g.
/// "anchor shift 1e+300 mm is outside the accepted range [0, 100] mm (|value|)".
/// `what` names the value ("attribute 'depth'"); empty: the table's name.
std::string plausibility_error(Quantity q, double si, const std::string& what = "");
/// "" when inside the usual band; otherwise a warning message.
std::string plausibility_warning(Quantity q, double si, const std::string& what = "");

/// Reports an error or a warning for `si` in `out`; returns false on an error.
bool check_plausible(Quantity q, double si, const SourceLoc& loc, const std::string& element,
                     const std::string& what, Diagnostics& out);

/// The accepted range in display units, "[0.001, 500] kg" (with "|value| in"
/// when it applies to the magnitude).
std::string plausible_range_text(Quantity q);

}  // namespace traction
