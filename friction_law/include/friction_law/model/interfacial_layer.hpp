#pragma once
// The interfacial layer between rubber and metal as a Maxwell element (thesis §4.5): spring g3,
// dashpot η2, thickness h, sheared at a constant rate v/h (eq. 4.50–4.51).

namespace friction_law::model {

struct InterfacialLayer {
  double thickness;     // h [m]
  double shear_modulus; // g3 [Pa], spring of the Maxwell model
  double viscosity;     // η2 [Pa s], dashpot of the Maxwell model
};

void validate(const InterfacialLayer& layer);

// τ(s, v) = s v / (h (v/g3 + s/η2)) (eq. 4.54): slip s [m] at sliding velocity v [m/s].
double layer_shear_stress_at_velocity(const InterfacialLayer& layer, double slip, double velocity);

// τ(s, t) = s / (h (1/g3 + t/η2)) (eq. 4.56, v = s/t): slip s reached in time t [s].
double layer_shear_stress_at_time(const InterfacialLayer& layer, double slip, double t);

// The layer compliance h (1/g3 + t/η2) [m/Pa] that divides the slip in eq. 4.56; the left-hand
// side of eq. 4.61.
double layer_compliance(const InterfacialLayer& layer, double t);

} // namespace friction_law::model
