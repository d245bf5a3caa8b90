#pragma once
// Subsections "Strip" and "Pad" of a scene: the constitutive parameters of the two deformable
// bodies, told apart by the mesh's material ids (strip 1, pad 2; fe_demo/solver/mesh.hpp).
namespace dealii {
class ParameterHandler;
}

namespace fe_demo::solver {

// The strip: finite-strain J2 plasticity with Voce hardening (docs/fe-demo-materials.md);
// Alclad 2024 by default.
struct StripParameters {
  double youngs_modulus = 72e9;          // [Pa]
  double poisson_ratio = 0.33;           // [-]
  double yield_stress = 270e6;           // sigma_0 [Pa]
  double hardening_saturation = 235.3e6; // Voce Q [Pa]
  double hardening_rate = 13.34;         // Voce b [-]
  bool plasticity = true;                // false: Hencky elasticity only

  static void declare_parameters(dealii::ParameterHandler& prm);
  void parse_parameters(dealii::ParameterHandler& prm);
};

// The pad: compressible neo-Hookean rubber.
struct PadParameters {
  double shear_modulus = 4.52e6; // G [Pa]
  double poisson_ratio = 0.49;   // small-strain nu [-]
  bool mean_dilatation = true;   // volumetric term on the element mean of J (locking-free)

  static void declare_parameters(dealii::ParameterHandler& prm);
  void parse_parameters(dealii::ParameterHandler& prm);
};

} // namespace fe_demo::solver
