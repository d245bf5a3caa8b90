#include "friction_law/model/statistical_contact.hpp"

#include "friction_law/model/input_error.hpp"
#include "friction_law/model/root_finding.hpp"

#include <cmath>
#include <numbers>

namespace friction_law::model {

StatisticalSurface gaussian_surface(double summit_radius, double summit_density, double sigma_s, double nominal_area) {
  require_positive("summit radius beta", summit_radius);
  require_positive("summit density eta", summit_density);
  require_positive("nominal area A_n", nominal_area);
  const double highest = expected_highest_summit(summit_density * nominal_area);
  return {summit_radius, summit_density, SummitHeights::gaussian(sigma_s, std::max(highest, 1.0)), nominal_area};
}

void validate(const StatisticalSurface& s) {
  require_positive("summit radius beta", s.summit_radius);
  require_positive("summit density eta", s.summit_density);
  require_positive("nominal area A_n", s.nominal_area);
}

double summit_load(double summit_radius, double indentation, double compliance) {
  return 8.0 / 3.0 * std::sqrt(summit_radius) * std::pow(indentation, 1.5) / compliance;
}

StatisticalNormalContact statistical_contact_at_separation(const StatisticalSurface& s,
                                                           const ViscoelasticMaterial& material, double t,
                                                           double separation) {
  validate(s);
  require_non_negative("t", t);
  const double phi = material.creep_compliance(t);
  double count = 0.0, area = 0.0, load = 0.0;
  for (const auto& node : s.heights.nodes_above(separation)) {
    count += node.weight;                                                        // eq. 5.1
    area += node.weight * std::numbers::pi * s.summit_radius * node.indentation; // eq. 5.3
    load += node.weight * summit_load(s.summit_radius, node.indentation, phi);   // eq. 5.4
  }
  const double per_area = s.nominal_area * s.summit_density;
  return {separation, per_area * count, per_area * area, per_area * load, s.summit_density * area};
}

StatisticalNormalContact statistical_contact_under_load(const StatisticalSurface& s,
                                                        const ViscoelasticMaterial& material, double t, double load,
                                                        double relative_tolerance) {
  validate(s);
  require_positive("F_nt", load);
  const double top = s.heights.highest(), sigma = s.heights.standard_deviation();
  // x = log(top − h): the load rises monotonically with x, from 0 (x → −∞) to ∞.
  auto log_load_error = [&](double x) {
    const double f = statistical_contact_at_separation(s, material, t, top - std::exp(x)).load;
    return f > 0.0 ? std::log(f / load) : -1e300;
  };
  double lo = std::log(1e-6 * sigma), hi = std::log(2.0 * sigma + (top - s.heights.lowest()));
  double f_lo = log_load_error(lo), f_hi = log_load_error(hi);
  for (int k = 0; k < 200 && f_lo >= 0.0; ++k) f_lo = log_load_error(lo -= 5.0);
  for (int k = 0; k < 200 && f_hi < 0.0; ++k) f_hi = log_load_error(hi += 1.0);
  if (f_lo >= 0.0 || f_hi < 0.0) throw NumericalError("no separation found for F_nt = " + std::to_string(load) + " N");
  const RootResult root = find_bracketed_root(log_load_error, lo, hi, f_lo, f_hi, 1e-14, relative_tolerance, 400);
  return statistical_contact_at_separation(s, material, t, top - std::exp(root.x));
}

} // namespace friction_law::model
