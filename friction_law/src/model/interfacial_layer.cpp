#include "friction_law/model/interfacial_layer.hpp"

#include "friction_law/model/input_error.hpp"

namespace friction_law::model {

void validate(const InterfacialLayer& layer) {
  require_positive("h", layer.thickness);
  require_positive("g3", layer.shear_modulus);
  require_positive("eta2", layer.viscosity);
}

double layer_shear_stress_at_velocity(const InterfacialLayer& layer, double slip, double velocity) {
  validate(layer);
  require_non_negative("s", slip);
  require_positive("v", velocity);
  return slip * velocity / (layer.thickness * (velocity / layer.shear_modulus + slip / layer.viscosity)); // eq. 4.54
}

double layer_compliance(const InterfacialLayer& layer, double t) {
  return layer.thickness * (1.0 / layer.shear_modulus + t / layer.viscosity);
}

double layer_shear_stress_at_time(const InterfacialLayer& layer, double slip, double t) {
  validate(layer);
  require_non_negative("s", slip);
  require_non_negative("t", t);
  return slip / layer_compliance(layer, t); // eq. 4.56
}

} // namespace friction_law::model
