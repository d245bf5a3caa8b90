#include "friction_law/fit/sweep_table.hpp"

#include "friction_law/model/input_error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace friction_law::fit {
namespace {

// The distinct values of one grid variable, ascending (a sweep writes each axis value bit for bit).
std::vector<double> axis_of(const std::vector<SweepRow>& rows, double SweepRow::*member) {
  std::vector<double> v;
  for (const auto& r : rows) v.push_back(r.*member);
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

std::size_t position(const std::vector<double>& axis, double value) {
  return static_cast<std::size_t>(std::lower_bound(axis.begin(), axis.end(), value) - axis.begin());
}

struct NodeSums {
  std::vector<double> tau_sum, delta_sum;
  std::vector<std::size_t> rows, tau_count, delta_count;
};

std::string node_text(const runtime::TableGrid& g, std::size_t n) {
  const std::size_t i = n % g.p_n.size(), j = (n / g.p_n.size()) % g.R_a.size(), k = n / (g.p_n.size() * g.R_a.size());
  return "p_n = " + format_number(g.p_n[i]) + " Pa, R_a = " + format_number(g.R_a[j]) +
         " m, E = " + format_number(g.E[k]) + " Pa";
}

// δ_l at nodes without a valid row: the value of the nearest lower pressure node that has one.
std::size_t hold_missing_delta(const runtime::TableGrid& g, const std::vector<std::size_t>& count,
                               std::vector<double>& delta) {
  std::size_t held = 0;
  for (std::size_t k = 0; k < g.E.size(); ++k)
    for (std::size_t j = 0; j < g.R_a.size(); ++j)
      for (std::size_t i = 0; i < g.p_n.size(); ++i) {
        const std::size_t n = g.index(i, j, k);
        if (count[n] > 0) continue;
        if (i == 0)
          throw InputError("rows valid for delta_l at " + node_text(g, n), 0.0,
                           ">= 1 at the lowest pressure of every (R_a, E)");
        delta[n] = delta[g.index(i - 1, j, k)], ++held;
      }
  return held;
}

// Nodes where every surface slid at once (F_s = 0, eq. 4.61 without a positive root, so δ_l = 0 too)
// have no logarithm: like table_from_model (law_accuracy.hpp) they get 1e-12 of the largest node
// value, i.e. no friction to any FE code, and are counted. Nodes with count 0 are left alone.
std::size_t floor_zeros(std::vector<double>& values, const std::vector<std::size_t>& count, const std::string& what) {
  const double largest = *std::max_element(values.begin(), values.end());
  if (!(largest > 0.0)) throw InputError("largest node mean of " + what, largest, "> 0");
  std::size_t floored = 0;
  for (std::size_t n = 0; n < values.size(); ++n) {
    if (count[n] == 0) continue;
    if (!(values[n] >= 0.0)) throw InputError("node mean of " + what, values[n], ">= 0");
    if (values[n] == 0.0) values[n] = 1e-12 * largest, ++floored;
  }
  return floored;
}

struct Scatter {
  double sum_squares = 0.0, max = 0.0;
  std::size_t count = 0;
  void add(double value, double mean) {
    const double e = std::abs(value / mean - 1.0);
    sum_squares += e * e, max = std::max(max, e), ++count;
  }
  double rms() const { return count ? std::sqrt(sum_squares / static_cast<double>(count)) : 0.0; }
};

} // namespace

SweepTable table_from_rows(const std::vector<SweepRow>& rows, bool valid_only) {
  SweepTable t;
  t.grid = {axis_of(rows, &SweepRow::pressure), axis_of(rows, &SweepRow::roughness), axis_of(rows, &SweepRow::modulus)};
  const std::size_t nodes = t.grid.size();
  NodeSums s{std::vector<double>(nodes), std::vector<double>(nodes), std::vector<std::size_t>(nodes),
             std::vector<std::size_t>(nodes), std::vector<std::size_t>(nodes)};
  auto node_of = [&](const SweepRow& r) {
    return t.grid.index(position(t.grid.p_n, r.pressure), position(t.grid.R_a, r.roughness),
                        position(t.grid.E, r.modulus));
  };
  for (const auto& r : rows) {
    const std::size_t n = node_of(r);
    ++s.rows[n];
    if (!valid_only || r.friction_force_valid) s.tau_sum[n] += r.shear_strength, ++s.tau_count[n];
    if (!valid_only || r.limiting_displacement_valid) s.delta_sum[n] += r.limiting_displacement, ++s.delta_count[n];
  }
  t.tau_s.resize(nodes), t.delta_l.resize(nodes);
  for (std::size_t n = 0; n < nodes; ++n) {
    if (s.rows[n] == 0) throw InputError("sweep rows at " + node_text(t.grid, n), 0.0, ">= 1 (a complete sweep grid)");
    if (s.tau_count[n] == 0) throw InputError("rows valid for F_s at " + node_text(t.grid, n), 0.0, ">= 1");
    t.tau_s[n] = s.tau_sum[n] / static_cast<double>(s.tau_count[n]);
    if (s.delta_count[n] > 0) t.delta_l[n] = s.delta_sum[n] / static_cast<double>(s.delta_count[n]);
  }
  t.tau_s_floored_nodes = floor_zeros(t.tau_s, std::vector<std::size_t>(nodes, 1), "tau_s [Pa]");
  t.delta_l_floored_nodes = floor_zeros(t.delta_l, s.delta_count, "delta_l [m]");
  t.delta_l_held_nodes = hold_missing_delta(t.grid, s.delta_count, t.delta_l);
  Scatter tau, delta;
  for (const auto& r : rows) {
    const std::size_t n = node_of(r);
    // Floored nodes are all zeros: no scatter to measure there.
    if ((!valid_only || r.friction_force_valid) && r.shear_strength > 0.0) tau.add(r.shear_strength, t.tau_s[n]);
    if ((!valid_only || r.limiting_displacement_valid) && r.limiting_displacement > 0.0)
      delta.add(r.limiting_displacement, t.delta_l[n]);
  }
  t.tau_s_rms_scatter = tau.rms(), t.tau_s_max_scatter = tau.max;
  t.delta_l_rms_scatter = delta.rms(), t.delta_l_max_scatter = delta.max;
  return t;
}

} // namespace friction_law::fit
