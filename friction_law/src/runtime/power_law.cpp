#include "friction_law/runtime/power_law.hpp"

#include "friction_law/runtime/law_error.hpp"

#include <cmath>
#include <string>

namespace friction_law::runtime {
PowerLaw::Scaled PowerLaw::scale(const PowerLawTerm& t, const char* field) {
  const std::string f = field;
  if (!(std::isfinite(t.coefficient) && t.coefficient > 0.0))
    throw LawError(f + ".coefficient",
                   "field '" + f + ".coefficient' must be a finite number > 0" + got(t.coefficient));
  const char* names[] = {"p_n", "R_a", "E"};
  const double exps[] = {t.p_n, t.R_a, t.E};
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(exps[i]))
      throw LawError(f + ".exponents." + names[i],
                     "field '" + f + ".exponents." + names[i] + "' must be a finite number" + got(exps[i]));
  const double y_ref = t.coefficient * std::pow(p_ref, t.p_n) * std::pow(R_ref, t.R_a) * std::pow(E_ref, t.E);
  if (!(std::isfinite(y_ref) && y_ref > 0.0))
    throw LawError(f + ".coefficient",
                   "field '" + f + "' over- or underflows at p_n = 1e5 Pa, R_a = 1e-6 m, E = 1e7 Pa");
  return {t, y_ref};
}

PowerLaw::PowerLaw(PowerLawTerm tau_s, std::optional<PowerLawTerm> delta_l)
    : tau_(scale(tau_s, "tau_s")), delta_{PowerLawTerm{}, 0.0}, delta_term_(delta_l) {
  if (delta_l) delta_ = scale(*delta_l, "delta_l");
  uses_R_a_ = tau_s.R_a != 0.0 || (delta_l && delta_l->R_a != 0.0);
  uses_E_ = tau_s.E != 0.0 || (delta_l && delta_l->E != 0.0);
}

} // namespace friction_law::runtime
