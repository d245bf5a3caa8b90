#pragma once
// One entry point for the three contact models of thesis ch. 5 on the same height map and loads,
// so that sweeps and fits can call any of them by name:
//   statistical    summits of the map (find_summits/summit_statistics: β, η, σ_s) with Gaussian or
//                  the empirical summit heights, eq. 5.1–5.4 (§5.1.1);
//   deterministic  equivalent asperities without bulk deformation, app. A (§5.2.1);
//   bem            spots of a boundary-element solution with bulk deformation (§5.2.1, second
//                  part), only in builds that contain the BEM solver.
// Static friction is the same in all three: every summit class, equivalent asperity or BEM spot
// is a single asperity of chapter 4 under the imposed displacement δ_t = c t (eq. 5.16–5.17,
// deterministic_friction.hpp), so the models differ only in how they describe the contact, as in
// the comparisons of Fig. 5.16–5.24.
#include "friction_law/model/contact_spots.hpp"
#include "friction_law/model/contact_validity.hpp"
#include "friction_law/model/deterministic_friction.hpp"
#include "friction_law/model/height_map.hpp"

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace friction_law::model {

enum class ContactModelKind { statistical, deterministic, bem };

std::string_view contact_model_name(ContactModelKind kind);
// "statistical", "deterministic", "bem"; nullopt for anything else.
std::optional<ContactModelKind> contact_model_from_name(std::string_view name);

enum class SummitHeightModel { gaussian, empirical };

struct ContactInputs {
  double total_load = 0.0;              // F_nt [N], > 0
  std::optional<double> nominal_area;   // A_n [m²]; default the map area nx dx · ny dy
  double time = 2.0;                    // t [s] since the normal load was applied (Table 5.4)
  MultiAsperityFrictionInputs friction; // bulk material, ν, layer, δ_t = c t (Table 5.4–5.5)
  SpotOptions spots;                    // connectivity and periodic wrap (also the BEM periodicity)
  SummitHeightModel summit_heights = SummitHeightModel::gaussian; // statistical model only
  double relative_tolerance = 1e-10;                              // separation root (statistical, deterministic)
  double bem_relative_tolerance = 1e-8;                           // BEM solver
  int bem_max_iterations = 10000;
  bool keep_fields = false; // fill pressure_field and spot_map
};

void validate(const ContactInputs& inputs);

// One spot of the per-spot table: an equivalent asperity, a BEM spot, or (statistical) one of the
// map's summits above the flat.
struct ContactSpot {
  double contact_area;           // real contact area of the spot [m²]
  double centroid_x, centroid_y; // [m]
  double peak_pressure;          // [Pa]
  SpotFriction friction;         // radius, load, t_max, F_s, δ_l
};

struct ContactResult {
  ContactModelKind model;
  double total_load;                       // F_nt [N]
  double nominal_area;                     // A_n [m²]
  double nominal_pressure;                 // F_nt / A_n [Pa]
  double n_spots;                          // summits in contact (expected number) or contact spots
  double real_area;                        // A_r [m²]
  double area_fraction;                    // A_r / A_n
  double mean_pressure;                    // mean real contact pressure F_nt / A_r [Pa]
  double peak_pressure;                    // p_max [Pa]
  double separation;                       // rigid-flat position from the mean plane of the map [m] (bem: the mean gap)
  double compliance;                       // φ(t) used for the normal contact [1/Pa]
  int iterations;                          // root-finder load evaluations, or BEM iterations
  double residual;                         // BEM relative residual (0 otherwise)
  MultiAsperityFriction friction;          // F_s, μ_s, δ_l, the F_t(t) curve, per-spot results
  std::vector<ContactSpot> spots;          // per-spot table; statistical: the map's summits above the flat
  std::optional<HeightMap> pressure_field; // keep_fields: pressure [Pa] stored as "heights"
  std::optional<HeightMap> spot_map;       // keep_fields: spot index + 1 per cell, 0 outside
  std::vector<std::string> warnings;       // results outside a model's range, in words
  ContactValidity validity;                // whether F_s and δ_l lie within the model's assumptions
  // The statistical model's summit parameters of the map.
  double summit_radius = 0.0, summit_density = 0.0, summit_sigma = 0.0;
};

// Throws InputError for bad inputs, NumericalError when a solve fails (a BEM solve that does not
// converge, with its residual).
ContactResult solve_contact(ContactModelKind kind, const HeightMap& surface, const ContactInputs& inputs);

} // namespace friction_law::model
