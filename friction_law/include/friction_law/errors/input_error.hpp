#pragma once
// The error vocabulary shared by the model, the CLI and the demo (target friction_law_errors,
// standard library only): a bad input raises InputError naming the parameter, its value and the
// valid range, so callers (CLI, C API, fe-demo) can report it verbatim.
#include <stdexcept>
#include <string>
#include <string_view>

namespace friction_law {

class InputError : public std::invalid_argument {
public:
  InputError(std::string_view parameter, double value, std::string_view valid_range);
  const std::string& parameter() const noexcept { return parameter_; }
  double value() const noexcept { return value_; }
  const std::string& valid_range() const noexcept { return valid_range_; }

private:
  std::string parameter_;
  double value_;
  std::string valid_range_;
};

// A result that came out NaN or infinite although the inputs were valid.
class NumericalError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// A number as it appears in messages: 6 significant digits ("1.5e-08", "nan").
std::string format_number(double value);

// Finite and > 0.
void require_positive(std::string_view parameter, double value);
// Finite and >= 0.
void require_non_negative(std::string_view parameter, double value);
// Finite and lo <= value <= hi (closed interval).
void require_in_range(std::string_view parameter, double value, double lo, double hi);
// Finite and lo < value < hi (open interval).
void require_open_range(std::string_view parameter, double value, double lo, double hi);
// Throws NumericalError when a computed quantity is not finite.
double require_finite_result(std::string_view quantity, double value);

} // namespace friction_law
