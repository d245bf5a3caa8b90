#pragma once
// What a sweep computes (thesis ch. 7): a log-spaced grid over nominal pressure p_n, roughness R_a
// and rubber modulus E, N random surfaces per grid point, one contact model, the other inputs fixed.
// Read from a JSON file; every key is SI. See docs/sweep.md.
#include "friction_law/model/asperity.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace friction_law::fit {

struct LogAxis {
  double min; // [SI]
  double max;
  int count; // >= 1; one point means min (max must equal min)
  std::vector<double> values() const;
};

// Gaussian heights with exponential autocorrelation on a square grid (Hu & Tonder). The correlation
// length is fixed in grid spacings, so the fitted law does not depend on the pixel size
// (with an exponential ACF the spectrum falls only as q^-3, so slopes, summit curvatures and
// summit density depend on β/Δx).
struct SurfaceFamily {
  int grid_points;                 // n, the map is n × n
  double spacing;                  // Δx [m]
  double correlation_over_spacing; // β/Δx
};

// The E → SLS map (Table 7.1 pairs E = 13.6 MPa with g1 = 9 MPa): E = 1.5 g1 with g1 and g2 scaled together so that the
// ratio g2/g1 and the retardation time η1/g2 stay as in the reference material.
struct MaterialMap {
  double g1, g2, eta1; // reference SLS [Pa, Pa, Pa s]
  model::ViscoelasticMaterial at_modulus(double youngs_modulus) const;
  std::string describe() const;
};

struct SweepConfig {
  std::string model = "statistical";    // contact model by name: statistical, deterministic or bem
  LogAxis pressure{1e3, 1e6, 4};        // p_n [Pa]
  LogAxis roughness{0.3e-6, 1.2e-6, 3}; // R_a [m]
  LogAxis modulus{13.5e6, 13.5e6, 1};   // E [Pa]
  int surfaces_per_point = 2;
  std::uint64_t seed = 1;
  bool independent_surfaces = false; // false: sample k has the same random shape at every point
  SurfaceFamily surface{128, 2e-6, 4.0};
  double nominal_area = 6.6e-8; // A_n [m²] (Table 7.1)
  double time = 2.0;            // t [s] since the normal load was applied
  double poisson_ratio = 0.5;
  MaterialMap material{9e6, 1e8, 1e9};           // Table 7.1
  model::InterfacialLayer layer{3e-7, 1e7, 1e6}; // Table 7.1
  model::TangentialLoading loading{1e-5, 1.0};   // statistical: single-asperity F_t = c1 t^c2 per summit
  double displacement_rate = 5e-8;               // deterministic, bem: δ_t = c t [m/s] (Table 5.5)

  std::size_t point_count() const;
  std::size_t task_count() const { return point_count() * static_cast<std::size_t>(surfaces_per_point); }
};

// Reads a JSON sweep configuration; missing keys keep the defaults above. Throws InputError naming
// the key (e.g. "pressure.count") for a wrong type or value.
SweepConfig read_sweep_config(const std::string& path);
SweepConfig parse_sweep_config(const std::string& json_text, const std::string& origin);

// One grid point and surface sample.
struct SweepTask {
  std::size_t index; // point · surfaces_per_point + sample
  std::size_t point;
  int sample;
  double pressure, roughness, modulus;
  std::uint64_t seed; // from config seed and index only: every task is reproducible on its own
};
std::vector<SweepTask> sweep_tasks(const SweepConfig& config);

} // namespace friction_law::fit
