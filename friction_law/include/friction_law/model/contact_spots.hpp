#pragma once
// Contact spots on a grid: the connected regions where a field exceeds a threshold (thesis §5.2.1,
// "equivalent asperities"). Shared by the deterministic model (field = heights, threshold = the
// separation d of the rigid flat, so a spot is a region of overlap z > d) and by the adapter for
// boundary-element solutions (field = pressure, threshold = 0).
//
// Connectivity: 4-neighbour by default. Two cells that touch only at a corner share no edge, so
// no contact line joins them: with 8-neighbour linking a pair of bumps whose overlaps meet at one
// diagonal point would already count as one merged asperity with the summed area, which over-merges
// on rough maps. 8-neighbour is available for comparison.
//
// Periodic wrap: a generated (FFT) map is periodic, so a spot cut by the map edge is one spot;
// a measured map is not. The option applies to both labelling and the spot moments (centroids
// and second moments are taken on coordinates unwrapped across the edge).
#include <cstddef>
#include <span>
#include <vector>

namespace friction_law::model {

enum class Connectivity { four, eight };

struct SpotOptions {
  Connectivity connectivity = Connectivity::four;
  bool periodic = false;
};

// One connected region above the threshold, with its first and second moments of area.
struct SpotMoments {
  std::size_t cells = 0;   // grid cells in the spot
  double area = 0.0;       // cells · dx · dy [m²]
  double excess = 0.0;     // Σ (field − threshold) dx dy: the overlap volume [m³] or the load [N]
  double peak = 0.0;       // largest field − threshold in the spot
  double centroid_x = 0.0; // area centroid [m], in [0, nx dx) for periodic maps
  double centroid_y = 0.0; // [m]
  double variance_x = 0.0; // ⟨(x − x̄)²⟩ over the area, including each cell's own dx²/12 [m²]
  double variance_y = 0.0; // [m²]
  bool wraps = false;      // periodic only: the spot reaches itself across the map (percolates)
};

struct SpotField {
  std::size_t nx, ny; // grid points, row-major with x fastest (HeightMap layout)
  double dx, dy;      // spacing [m]
  std::span<const double> values;
};

struct SpotLabelling {
  std::vector<SpotMoments> spots; // ordered by the first cell met in row-major order
  std::vector<int> labels;        // per cell: spot index, or −1 outside every spot
};

// Spots where values > threshold. Throws InputError for an inconsistent field (size mismatch,
// non-positive spacing, non-finite values or threshold).
SpotLabelling find_spots(const SpotField& field, double threshold, const SpotOptions& options = {});

} // namespace friction_law::model
