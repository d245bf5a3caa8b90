#include "friction_law/model/contact_validity.hpp"

#include "friction_law/model/input_error.hpp"

#include <sstream>

namespace friction_law::model {
namespace {

std::string percent(double fraction) {
  std::ostringstream s;
  s.precision(3);
  s << 100.0 * fraction << " %";
  return s.str();
}

} // namespace

ContactValidity assess_validity(const ValidityInputs& in) {
  require_positive("nominal area", in.nominal_area);
  ContactValidity v;
  v.sliding_area_fraction = in.sliding_area / in.nominal_area;
  v.largest_spot_fraction = in.largest_spot_area / in.nominal_area;
  if (v.sliding_area_fraction > 1.0) { // the spots' description itself fails: both quantities
    v.friction_force = v.limiting_displacement = false;
    v.limits.push_back("the spots' areas at sliding sum to " + percent(v.sliding_area_fraction) +
                       " of the nominal area (> 100 %: full contact, F_s overestimated)");
  }
  if (in.past_load_maximum) {
    v.friction_force = v.limiting_displacement = false;
    v.limits.push_back("past the deterministic model's load maximum: one percolated spot carries any load");
  }
  if (v.largest_spot_fraction > spanning_spot_fraction) {
    v.limiting_displacement = false;
    v.limits.push_back("the largest spot covers " + percent(v.largest_spot_fraction) +
                       " of the map (> 20 %): delta_l is set by the map size");
  }
  return v;
}

} // namespace friction_law::model
