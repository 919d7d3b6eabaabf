#pragma once
// Values that are valid but most likely not what the user meant: each gives a warning to print (stderr,
// or Python's warnings), never an error, and never a change of the exit code.
#include <cmath>
#include <optional>
#include <string>

#include "core/number_format.hpp"

namespace vac {

inline constexpr double one_atmosphere_MPa = 0.101325;

// A vacuum pressure (the difference between the air outside and the air left inside) cannot exceed the
// atmosphere outside: above one atmosphere only an outside overpressure (a pressure vessel, water) gives it.
inline std::optional<std::string> vacuum_pressure_warning(double pressure_MPa, const std::string& name) {
  if (!(pressure_MPa > one_atmosphere_MPa) || !std::isfinite(pressure_MPa)) return std::nullopt;
  return name + " = " + format_number(pressure_MPa) + " MPa is above one atmosphere (" +
         format_number(one_atmosphere_MPa) +
         " MPa): a vacuum inside the skin cannot be deeper than the atmosphere outside, so this needs an outside "
         "overpressure";
}

// An angle in degrees below pi/2 looks like one given in radians (pi/3 = 1.0472 for 60 degrees).
inline std::optional<std::string> degrees_look_like_radians_warning(double angle_deg, const std::string& name) {
  if (!(angle_deg > 0) || !(angle_deg < 1.5707963267948966)) return std::nullopt;
  return name + " = " + format_number(angle_deg) + " deg looks like radians (" + significant(angle_deg, 4) +
         " rad = " + significant(angle_deg * 180 / 3.14159265358979323846, 4) + " deg): " + name + " is in degrees";
}

}  // namespace vac
