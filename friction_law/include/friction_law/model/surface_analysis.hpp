#pragma once
// Roughness parameters of a height map (thesis §3.4, eq. 3.19–3.21) and summit parameters of the
// Greenwood–Williamson description (§3.5.2.1, eq. 3.22–3.25). All lengths in metres.
// Heights are taken relative to the mean height of the map as given: remove the form first
// (form_removal.hpp), as the thesis does with its regression plane (§3.4.1).
#include "friction_law/model/height_map.hpp"

#include <cstddef>
#include <optional>
#include <vector>

namespace friction_law::model {

// Eq. 3.19–3.21 in discrete form, plus the third and fourth standardised moments
// (eq. 3.24–3.25 applied to surface heights): Gaussian heights give Sk = 0, Ku = 3.
struct HeightStatistics {
  double mean;     // mean height, the reference plane [m]
  double ra;       // R_a = ⟨|z − mean|⟩ (eq. 3.19) [m]
  double rq;       // R_q = σ = sqrt⟨(z − mean)²⟩ (eq. 3.20) [m]
  double skewness; // S_k = ⟨(z − mean)³⟩/σ³
  double kurtosis; // K_u = ⟨(z − mean)⁴⟩/σ⁴ (not the excess)
};
// Throws NumericalError for a flat map (σ = 0).
HeightStatistics height_statistics(const HeightMap& map);

// Height histogram relative to the mean plane, over [min, max] of the heights.
struct HeightHistogram {
  double lower;     // lower edge of bin 0 [m]
  double bin_width; // [m]
  std::vector<std::size_t> counts;
  std::vector<double> density() const; // counts / (N · bin_width) [1/m], integrates to 1 (p(z), eq. 3.21)
};
HeightHistogram height_histogram(const HeightMap& map, std::size_t bins);

// A summit by the nine-point rule: an interior point strictly higher than its 8 neighbours.
struct Summit {
  std::size_t i, j;   // grid indices
  double height;      // s, relative to the mean height of the map [m]
  double curvature_x; // three-point curvature −(z_{i−1} − 2 z_i + z_{i+1})/Δx² [1/m]
  double curvature_y; // same along y [1/m]
  double curvature() const noexcept { return 0.5 * (curvature_x + curvature_y); }
};
std::vector<Summit> find_summits(const HeightMap& map);

struct SummitStatistics {
  std::size_t count;     // n_max
  double area;           // area over which summits are sought: (nx−2)(ny−2)·dx·dy [m²]
  double density;        // η = n/A (eq. 3.23) [1/m²]
  double mean_curvature; // ⟨(κx + κy)/2⟩ over summits [1/m]
  double radius;         // β = 1/mean_curvature: inverse of the mean curvature, §3.5.2.1 [m]
  double mean_height;    // s_a relative to the mean plane of the heights [m]
  double sigma;          // σ_s (eq. 3.22, 1/n normalisation) [m]
  double skewness;       // eq. 3.24 (0 when σ_s = 0)
  double kurtosis;       // eq. 3.25 (0 when σ_s = 0)
};
// Throws InputError when nx or ny < 3, NumericalError when there is no summit.
SummitStatistics summit_statistics(const HeightMap& map);
SummitStatistics summit_statistics(const HeightMap& map, const std::vector<Summit>& summits);

// Nayak's (1971) profile spectral moments, estimated by finite differences on the grid and
// averaged over the x and y directions (the isotropic average of an isotropic surface):
//   m0 = σ², m2 = ⟨(Δz/Δx)²⟩ (forward differences), m4 = ⟨(Δ²z/Δx²)²⟩ (three-point rule, the
//   same stencil as the summit curvature). α = m0 m4/m2² is Nayak's bandwidth parameter.
struct SpectralMoments {
  double m0;       // [m²]
  double m2;       // [-]
  double m4;       // [1/m²]
  double m2x, m2y; // per direction
  double m4x, m4y;
  double alpha; // [-]
};
SpectralMoments spectral_moments(const HeightMap& map);

enum class Direction { x, y };
// Lag at which the normalised autocorrelation along `direction` (averaged over all rows or
// columns, mean-plane heights) first falls to `threshold`, linearly interpolated between lags.
// The default 1/e makes it equal β for the exponential ACF R = σ² exp(−τ/β). nullopt when the
// ACF stays above the threshold over the whole map.
std::optional<double> correlation_length(const HeightMap& map, Direction direction,
                                         double threshold = 0.36787944117144233);

struct SurfaceAnalysis {
  HeightStatistics heights;
  SummitStatistics summits;
  SpectralMoments moments;
  std::optional<double> correlation_length_x, correlation_length_y; // 1/e definition
};
SurfaceAnalysis analyze_surface(const HeightMap& map);

} // namespace friction_law::model
