#pragma once
// A table law (docs/law-file.md, kind "table") straight from a sweep's rows: one node per grid value
// of p_n, R_a and E, and at each node the mean of τ_s and δ_l over its surfaces, the same mean the
// direct tier takes (law_accuracy.hpp). Nodes are the sweep's own points, so the table reproduces
// the sweep there exactly and interpolates log-linearly in between.
#include "friction_law/fit/sweep_results.hpp"
#include "friction_law/runtime/table_law.hpp"

#include <cstddef>
#include <vector>

namespace friction_law::fit {

struct SweepTable {
  runtime::TableGrid grid;
  std::vector<double> tau_s, delta_l; // p_n fastest (TableGrid::index)
  // Nodes without a row valid for δ_l (valid_only): their δ_l is that of the nearest lower pressure
  // node of the same (R_a, E) that has one, so δ_l stays at its last valid value instead of
  // following the map size (docs/theory/full-contact.md).
  std::size_t delta_l_held_nodes = 0;
  // Nodes where every row has F_s = 0 (each contact slid at once) hold 1e-12 of the largest node
  // value instead, since log-space interpolation admits no zero (docs/law-file.md).
  std::size_t tau_s_floored_nodes = 0, delta_l_floored_nodes = 0;
  // Scatter of the rows about their node's mean: RMS and largest |row/mean − 1| of τ_s and δ_l.
  double tau_s_rms_scatter = 0.0, tau_s_max_scatter = 0.0;
  double delta_l_rms_scatter = 0.0, delta_l_max_scatter = 0.0;
};

// valid_only: each quantity from the rows valid for it (sweep_results.hpp), else from every row.
// Throws InputError when a node has no row (the sweep is incomplete), no row valid for τ_s, a
// negative mean, or no valid δ_l at or below its pressure.
SweepTable table_from_rows(const std::vector<SweepRow>& rows, bool valid_only);

} // namespace friction_law::fit
