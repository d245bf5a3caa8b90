#pragma once
// Isotropic hardening of the Al 2024 strip: Voce's saturation law
//   sigma_y(eps_p) = sigma_0 + Q (1 - exp(-b eps_p)),
// eps_p the accumulated equivalent (von Mises) plastic strain, stresses in Pa (true, i.e.
// Kirchhoff stress in the finite-strain model). A saturating law suits precipitation-hardened
// aluminium better than a power law and keeps the flow stress bounded at large strain, which
// the return mapping appreciates.
namespace fe_demo::materials {

struct VoceHardening {
  double sigma_0; // initial yield stress [Pa], > 0
  double Q;       // saturation increase of the yield stress [Pa], >= 0
  double b;       // saturation rate [-], >= 0

  double flow_stress(double eps_p) const; // sigma_y(eps_p) [Pa]
  double slope(double eps_p) const;       // d sigma_y / d eps_p [Pa]
};

// Throws friction_law::InputError naming the bad parameter.
void validate(const VoceHardening& h);

// The fit of Q and b to a tensile test (docs/fe-demo-materials.md): in uniaxial tension with
// log strain eps = eps_p + sigma/E, the engineering stress sigma exp(-eps) (plastic volume
// constancy) peaks where Considere's condition d sigma / d eps = sigma holds. Given the
// engineering UTS and the engineering uniform elongation e_u at which it is reached, Q and b
// follow from two conditions at eps_u = ln(1 + e_u), sigma_u = UTS (1 + e_u):
//   sigma_y(eps_pu) = sigma_u,   H / (1 + H/E) = sigma_u,   H = sigma_y'(eps_pu),
// with eps_pu = eps_u - sigma_u / E.
struct TensileData {
  double youngs_modulus;     // E [Pa]
  double yield_stress;       // sigma_0 [Pa]
  double ultimate_strength;  // engineering UTS [Pa]
  double uniform_elongation; // engineering strain at the UTS, e_u [-]
};

VoceHardening fit_voce_to_tensile_test(const TensileData& data);

// The uniaxial engineering stress sigma exp(-eps) of the model at total log strain eps, with
// sigma solved from eps = eps_p + sigma/E on the hardening curve (sigma >= sigma_0).
double engineering_stress(const VoceHardening& h, double youngs_modulus, double eps);

} // namespace fe_demo::materials
