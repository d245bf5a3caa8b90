#include "friction_law/errors/input_error.hpp"

#include <cmath>
#include <sstream>

namespace friction_law {
namespace {

std::string format_message(std::string_view parameter, double value, std::string_view range) {
  std::ostringstream out;
  out << "invalid " << parameter << " = " << format_number(value) << ": valid range is " << range;
  return out.str();
}

} // namespace

std::string format_number(double value) {
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

InputError::InputError(std::string_view parameter, double value, std::string_view valid_range)
    : std::invalid_argument(format_message(parameter, value, valid_range)), parameter_(parameter), value_(value),
      valid_range_(valid_range) {}

void require_positive(std::string_view parameter, double value) {
  if (!(std::isfinite(value) && value > 0.0)) throw InputError(parameter, value, "finite and > 0");
}

void require_non_negative(std::string_view parameter, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) throw InputError(parameter, value, "finite and >= 0");
}

void require_in_range(std::string_view parameter, double value, double lo, double hi) {
  if (!(std::isfinite(value) && value >= lo && value <= hi))
    throw InputError(parameter, value, "[" + format_number(lo) + ", " + format_number(hi) + "]");
}

void require_open_range(std::string_view parameter, double value, double lo, double hi) {
  if (!(std::isfinite(value) && value > lo && value < hi))
    throw InputError(parameter, value, "(" + format_number(lo) + ", " + format_number(hi) + ")");
}

double require_finite_result(std::string_view quantity, double value) {
  if (!std::isfinite(value))
    throw NumericalError("computed " + std::string(quantity) + " is not finite (" + format_number(value) + ")");
  return value;
}

} // namespace friction_law
