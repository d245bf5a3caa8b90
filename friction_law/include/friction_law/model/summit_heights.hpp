#pragma once
// The distribution of summit heights of a rough surface for the statistical (Greenwood–Williamson)
// model, thesis §5.1: Gaussian (eq. 5.2) by default, or the empirical heights of a measured map.
//
// Integrals over the summits in contact at separation h, ∫_{z>h} g(z − h) p(z) dz, are written as
// weighted sums over nodes so that a costly g (a local friction law per summit load) is evaluated
// once per node. Heights are measured from the mean summit height [m].
#include <vector>

namespace friction_law::model {

struct SummitNode {
  double indentation; // z − h [m], > 0
  double weight;      // probability mass represented by the node [-]
};

class SummitHeights {
public:
  // Gaussian with standard deviation σ_s, truncated at ±highest_normalised·σ_s: a finite patch holds a
  // finite number N of summits, whose expected highest lies near Q⁻¹(1/N) (see expected_highest_summit).
  static SummitHeights gaussian(double sigma_s, double highest_normalised);
  // Measured summit heights [m]; shifted internally to zero mean.
  static SummitHeights empirical(std::vector<double> heights);

  double highest() const noexcept { return highest_; } // [m]
  double lowest() const noexcept { return lowest_; }   // [m]
  double standard_deviation() const noexcept { return sigma_; }
  bool is_gaussian() const noexcept { return empirical_.empty(); }

  // Nodes of the summits higher than h. Gaussian: composite Gauss–Legendre in u = √(z − h), which
  // makes the (z − h)^{3/2} end point smooth; empirical: one node per summit with weight 1/N.
  std::vector<SummitNode> nodes_above(double separation, int panels = 24) const;

private:
  SummitHeights() = default;
  double sigma_ = 0.0, highest_ = 0.0, lowest_ = 0.0;
  std::vector<double> empirical_; // sorted ascending
};

// Normalised height s̄ with N · Q(s̄) = 1: the expected highest of N Gaussian summits (at least 1).
double expected_highest_summit(double n_summits);

} // namespace friction_law::model
