#include "friction_law/model/gw_integrals.hpp"

#include "friction_law/model/input_error.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_gamma.h>
#include <gsl/gsl_sf_hyperg.h>

#include <cmath>
#include <numbers>

namespace friction_law::model {
namespace {

double gaussian_density(double s) { return std::exp(-0.5 * s * s) / std::sqrt(2.0 * std::numbers::pi); }
double upper_tail(double h) { return 0.5 * std::erfc(h / std::numbers::sqrt2); }

struct QuadratureParams {
  double n, h;
};

double integrand(double s, void* p) {
  const auto* q = static_cast<const QuadratureParams*>(p);
  return std::pow(s - q->h, q->n) * gaussian_density(s);
}

double by_quadrature(double n, double h) {
  gsl_set_error_handler_off(); // report through the status, never abort the caller
  gsl_integration_workspace* w = gsl_integration_workspace_alloc(200);
  QuadratureParams params{n, h};
  gsl_function f{&integrand, &params};
  double result = 0.0, error = 0.0;
  const int status = gsl_integration_qagiu(&f, h, 0.0, 1e-11, 200, w, &result, &error);
  gsl_integration_workspace_free(w);
  if (status != GSL_SUCCESS && std::abs(error) > 1e-8 * std::abs(result))
    throw NumericalError("Greenwood-Williamson integral did not converge: " + std::string(gsl_strerror(status)));
  return result;
}

double by_hypergeometric(double n, double h) {
  gsl_set_error_handler_off();
  gsl_sf_result u;
  if (gsl_sf_hyperg_U_e((n + 1.0) / 2.0, 0.5, 0.5 * h * h, &u) != GSL_SUCCESS) return by_quadrature(n, h);
  return std::exp(gsl_sf_lngamma(n + 1.0) - 0.5 * h * h) / std::sqrt(2.0 * std::numbers::pi) *
         std::pow(2.0, -(n + 1.0) / 2.0) * u.val;
}

} // namespace

double gw_integral(double n, double h) {
  require_non_negative("n", n);
  if (!std::isfinite(h)) throw InputError("h", h, "finite");
  const double f0 = upper_tail(h), phi = gaussian_density(h);
  if (n == 0.0) return f0;
  if (n == 1.0) return phi - h * f0;
  if (n == 2.0) return (1.0 + h * h) * f0 - h * phi;
  if (h > 0.0) return by_hypergeometric(n, h);
  return by_quadrature(n, h);
}

} // namespace friction_law::model
