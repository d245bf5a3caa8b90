#pragma once
// Least-squares power laws y = C · p_n^a · R_a^b · E^c (thesis eq. 7.1–7.4), fitted as a linear
// problem in log space over the sweep's rows. Variables left out keep exponent 0, which gives the
// thesis's two-variable forms.
#include "friction_law/fit/sweep_results.hpp"

#include <array>
#include <string>
#include <vector>

namespace friction_law::fit {

enum class FittedQuantity { friction_force, limiting_displacement, shear_strength };

struct PowerLawFitResult {
  double coefficient = 0.0;          // C in SI units
  std::array<double, 3> exponents{}; // a (p_n), b (R_a), c (E)
  std::array<bool, 3> fitted{};      // which exponents were free
  double r_squared = 0.0;            // of log y
  double rms_relative_error = 0.0;   // of y_fit/y − 1
  double max_relative_error = 0.0;
  std::size_t points = 0;   // rows used
  std::size_t excluded = 0; // rows with y <= 0 (immediate sliding), left out
};

// Throws InputError when fewer usable rows than free parameters + 1 remain or the variables do
// not vary (singular normal equations).
PowerLawFitResult fit_power_law(const std::vector<SweepRow>& rows, FittedQuantity quantity,
                                std::array<bool, 3> free_variables = {true, true, true});

// Rows whose value of one variable (0 p_n, 1 R_a, 2 E) lies within a relative 1e-9 of value.
std::vector<SweepRow> rows_at(const std::vector<SweepRow>& rows, int variable, double value);

double value_of(const SweepRow& row, FittedQuantity quantity);
std::string name_of(FittedQuantity quantity);

} // namespace friction_law::fit
