#include "friction_law/fit/power_law_fit.hpp"

#include "friction_law/model/input_error.hpp"

#include <Eigen/Dense>

#include <cmath>

namespace friction_law::fit {

double value_of(const SweepRow& r, FittedQuantity q) {
  switch (q) {
  case FittedQuantity::friction_force: return r.friction_force;
  case FittedQuantity::limiting_displacement: return r.limiting_displacement;
  case FittedQuantity::shear_strength: return r.shear_strength;
  }
  return NAN;
}

std::string name_of(FittedQuantity q) {
  switch (q) {
  case FittedQuantity::friction_force: return "F_s";
  case FittedQuantity::limiting_displacement: return "delta_l";
  case FittedQuantity::shear_strength: return "tau_s";
  }
  return "?";
}

namespace {
std::array<double, 3> variables_of(const SweepRow& r) { return {r.pressure, r.roughness, r.modulus}; }
} // namespace

std::vector<SweepRow> rows_at(const std::vector<SweepRow>& rows, int variable, double value) {
  std::vector<SweepRow> out;
  for (const auto& r : rows)
    if (std::abs(variables_of(r)[static_cast<std::size_t>(variable)] / value - 1.0) < 1e-9) out.push_back(r);
  return out;
}

PowerLawFitResult fit_power_law(const std::vector<SweepRow>& rows, FittedQuantity quantity,
                                std::array<bool, 3> free_variables) {
  PowerLawFitResult result;
  result.fitted = free_variables;
  std::vector<const SweepRow*> usable;
  for (const auto& r : rows) {
    if (value_of(r, quantity) > 0.0 && std::isfinite(value_of(r, quantity)))
      usable.push_back(&r);
    else
      ++result.excluded;
  }
  int columns = 1;
  for (bool f : free_variables) columns += f ? 1 : 0;
  if (usable.size() < static_cast<std::size_t>(columns) + 1)
    throw InputError("rows with " + name_of(quantity) + " > 0", static_cast<double>(usable.size()),
                     ">= " + std::to_string(columns + 1) + " (free parameters + 1)");
  // log y = log C + Σ a_k log x_k: an ordinary linear least-squares problem.
  Eigen::MatrixXd a(static_cast<Eigen::Index>(usable.size()), columns);
  Eigen::VectorXd b(static_cast<Eigen::Index>(usable.size()));
  for (std::size_t i = 0; i < usable.size(); ++i) {
    const auto row = static_cast<Eigen::Index>(i);
    const auto x = variables_of(*usable[i]);
    a(row, 0) = 1.0;
    int col = 1;
    for (std::size_t k = 0; k < 3; ++k)
      if (free_variables[k]) a(row, col++) = std::log(x[k]);
    b(row) = std::log(value_of(*usable[i], quantity));
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  if (qr.rank() < columns)
    throw InputError("sweep variables", static_cast<double>(qr.rank()),
                     "varied enough to fit " + std::to_string(columns) +
                         " parameters (each free variable needs >= 2 values)");
  const Eigen::VectorXd coeffs = qr.solve(b);
  result.coefficient = std::exp(coeffs(0));
  int col = 1;
  for (std::size_t k = 0; k < 3; ++k) result.exponents[k] = free_variables[k] ? coeffs(col++) : 0.0;
  const Eigen::VectorXd residual = a * coeffs - b;
  const double mean = b.mean();
  const double total = (b.array() - mean).square().sum();
  result.r_squared = total > 0.0 ? 1.0 - residual.squaredNorm() / total : 1.0;
  double sq = 0.0;
  for (Eigen::Index i = 0; i < residual.size(); ++i) {
    const double rel = std::expm1(residual(i));
    sq += rel * rel;
    result.max_relative_error = std::max(result.max_relative_error, std::abs(rel));
  }
  result.rms_relative_error = std::sqrt(sq / static_cast<double>(residual.size()));
  result.points = usable.size();
  return result;
}

} // namespace friction_law::fit
