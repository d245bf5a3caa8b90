#include "friction_law/model/wlf.hpp"

#include "friction_law/model/input_error.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace friction_law::model {

const WlfPreset& wlf_preset(std::string_view name) {
  std::string known;
  for (const auto& p : wlf_presets) {
    if (p.name == name) return p;
    known += (known.empty() ? "" : ", ") + std::string(p.name);
  }
  throw InputError("WLF material preset '" + std::string(name) + "'", std::numeric_limits<double>::quiet_NaN(),
                   "one of " + known);
}

double wlf_log10_shift(double temperature, double reference_temperature, const WlfConstants& c) {
  require_positive("WLF temperature T [K]", temperature);
  require_positive("WLF reference temperature Tr [K]", reference_temperature);
  require_positive("WLF constant C1", c.c1);
  require_positive("WLF constant C2 [K]", c.c2);
  const double dt = temperature - reference_temperature;
  // The denominator vanishes at T = Tr − C2; below it eq. 3.2 changes sign and would predict a
  // material relaxing faster as it cools, so that side is refused rather than flagged.
  const double pole = reference_temperature - c.c2;
  if (!(c.c2 + dt > 0.0))
    throw InputError("WLF temperature T [K]", temperature,
                     "> Tr - C2 = " + format_number(pole) + " K (pole of eq. 3.2)");
  return require_finite_result("log10 a_T (eq. 3.2)", -c.c1 * dt / (c.c2 + dt));
}

bool wlf_in_validity_range(double temperature, double glass_transition_temperature) {
  return temperature > glass_transition_temperature && temperature < glass_transition_temperature + 100.0;
}

WlfShift wlf_shift(double temperature, double measurement_temperature, double reference_temperature,
                   double glass_transition_temperature, const WlfConstants& c) {
  require_positive("WLF glass transition temperature Tg [K]", glass_transition_temperature);
  WlfShift s;
  s.log10_aT = wlf_log10_shift(temperature, reference_temperature, c);
  s.log10_aT0 = wlf_log10_shift(measurement_temperature, reference_temperature, c);
  s.q = s.log10_aT - s.log10_aT0;
  s.shift_factor = require_finite_result("WLF shift factor 10^Q", std::pow(10.0, s.q));
  if (!(s.shift_factor > 0.0))
    throw NumericalError("WLF shift factor 10^Q underflows (Q = " + format_number(s.q) + ")");
  s.temperature_in_range = wlf_in_validity_range(temperature, glass_transition_temperature);
  s.measurement_temperature_in_range = wlf_in_validity_range(measurement_temperature, glass_transition_temperature);
  return s;
}

ViscoelasticMaterial shift_to_temperature(const ViscoelasticMaterial& measured, const WlfShift& shift) {
  return measured.time_shifted(shift.shift_factor);
}

} // namespace friction_law::model
