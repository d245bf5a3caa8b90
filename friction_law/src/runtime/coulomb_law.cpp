#include "friction_law/runtime/coulomb_law.hpp"

#include "friction_law/runtime/law_error.hpp"

#include <cmath>

namespace friction_law::runtime {

CoulombLaw::CoulombLaw(double mu_s, double delta_l) : mu_s_(mu_s), delta_l_(delta_l) {
  if (!(std::isfinite(mu_s) && mu_s >= 0.0))
    throw LawError("mu_s", "field 'mu_s' must be a finite number >= 0" + got(mu_s));
  if (!(std::isfinite(delta_l) && delta_l >= 0.0))
    throw LawError("delta_l", "field 'delta_l' must be a finite number >= 0 (m)" + got(delta_l));
}

} // namespace friction_law::runtime
