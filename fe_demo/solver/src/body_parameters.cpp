#include "fe_demo/solver/body_parameters.hpp"
#include "fe_demo/solver/parameter_bounds.hpp"

#include <deal.II/base/parameter_handler.h>

namespace fe_demo::solver {

using namespace bounds;

using dealii::Patterns::Bool;
using dealii::Patterns::Double;

void StripParameters::declare_parameters(dealii::ParameterHandler& prm) {
  prm.enter_subsection("Strip");
  prm.declare_entry("Young's modulus", "72e9", Double(1e3, max_modulus), "[Pa]");
  prm.declare_entry("Poisson's ratio", "0.33", Double(-0.99, 0.4999), "[-]");
  prm.declare_entry("yield stress", "270e6", Double(1.0, max_modulus), "initial yield stress sigma_0 [Pa]");
  prm.declare_entry("hardening saturation", "235.3e6", Double(0.0, max_modulus), "Voce Q [Pa]");
  prm.declare_entry("hardening rate", "13.34", Double(0.0, 1e6), "Voce b [-]");
  prm.declare_entry("plasticity", "true", Bool(), "false: Hencky elasticity only");
  prm.leave_subsection();
}

void StripParameters::parse_parameters(dealii::ParameterHandler& prm) {
  prm.enter_subsection("Strip");
  youngs_modulus = prm.get_double("Young's modulus");
  poisson_ratio = prm.get_double("Poisson's ratio");
  yield_stress = prm.get_double("yield stress");
  hardening_saturation = prm.get_double("hardening saturation");
  hardening_rate = prm.get_double("hardening rate");
  plasticity = prm.get_bool("plasticity");
  prm.leave_subsection();
}

void PadParameters::declare_parameters(dealii::ParameterHandler& prm) {
  prm.enter_subsection("Pad");
  prm.declare_entry("shear modulus", "4.52e6", Double(1.0, max_modulus), "G [Pa]");
  prm.declare_entry("Poisson's ratio", "0.49", Double(-0.99, 0.49999), "small-strain nu [-]");
  prm.declare_entry("mean dilatation", "true", Bool(), "volumetric term on the element mean of J (locking-free)");
  prm.leave_subsection();
}

void PadParameters::parse_parameters(dealii::ParameterHandler& prm) {
  prm.enter_subsection("Pad");
  shear_modulus = prm.get_double("shear modulus");
  poisson_ratio = prm.get_double("Poisson's ratio");
  mean_dilatation = prm.get_bool("mean dilatation");
  prm.leave_subsection();
}

} // namespace fe_demo::solver
