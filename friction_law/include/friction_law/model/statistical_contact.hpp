#pragma once
// Normal contact of a viscoelastic rough surface on a rigid flat by the statistical
// (Greenwood–Williamson) model, thesis §5.1.1, eq. 5.1–5.4: spherical summits of one radius β and
// density η whose heights follow a distribution; each summit in contact is a viscoelastic Hertz
// contact under load control, F_i = (8/3) β^{1/2} (z − h)^{3/2} / φ(t).
#include "friction_law/model/summit_heights.hpp"
#include "friction_law/model/viscoelastic.hpp"

namespace friction_law::model {

struct StatisticalSurface {
  double summit_radius;  // β [m]
  double summit_density; // η [1/m²]
  SummitHeights heights; // relative to the mean summit height
  double nominal_area;   // A_n [m²]
};

// Gaussian summit heights truncated at the expected highest of the η A_n summits on the patch.
StatisticalSurface gaussian_surface(double summit_radius, double summit_density, double sigma_s, double nominal_area);

void validate(const StatisticalSurface& surface);

struct StatisticalNormalContact {
  double separation;    // h [m], from the mean summit height (negative below it)
  double n_contacts;    // n_c, eq. 5.1 (expected number, may be fractional)
  double real_area;     // A_r [m²], eq. 5.3
  double load;          // F_nt [N], eq. 5.4
  double area_fraction; // A_r / A_n
};

// Per-summit Hertz load of a summit indented by d at time t: (8/3) β^{1/2} d^{3/2} / φ(t).
double summit_load(double summit_radius, double indentation, double compliance);

// Eq. 5.1–5.4 at separation h and time t after the load was applied.
StatisticalNormalContact statistical_contact_at_separation(const StatisticalSurface& surface,
                                                           const ViscoelasticMaterial& material, double t,
                                                           double separation);

// The separation that carries the total load (N) at time t, from vanishing loads (h near the
// highest summit) to loads that push the flat below every summit (h < lowest). The load is a
// monotone function of h; the root is found on log F against log(highest − h).
StatisticalNormalContact statistical_contact_under_load(const StatisticalSurface& surface,
                                                        const ViscoelasticMaterial& material, double t, double load,
                                                        double relative_tolerance = 1e-10);

} // namespace friction_law::model
