#include "friction_law/model/local_friction.hpp"

#include "friction_law/model/input_error.hpp"

#include <cmath>
#include <vector>

namespace friction_law::model {

double PowerLaw::operator()(double normal_load) const { return coefficient * std::pow(normal_load, exponent); }

LocalFriction LocalFriction::direct(AsperityInputs summit) {
  validate(summit);
  LocalFriction f;
  f.summit_ = std::move(summit);
  return f;
}

LocalFriction LocalFriction::power_law(PowerLaw law) {
  require_positive("local power-law coefficient c", law.coefficient);
  if (!std::isfinite(law.exponent)) throw InputError("local power-law exponent k", law.exponent, "finite");
  LocalFriction f;
  f.law_ = law;
  return f;
}

double LocalFriction::coefficient(double normal_load) const {
  if (normal_load <= 0.0) return 0.0;
  if (!summit_) return law_(normal_load);
  AsperityInputs in = *summit_;
  in.normal.normal_load = normal_load;
  return solve_static_friction(in).static_friction_coefficient;
}

PowerLawFit fit_local_power_law(const AsperityInputs& summit, double load_lo, double load_hi, int n) {
  require_positive("lowest fitted load", load_lo);
  if (!(load_hi > load_lo)) throw InputError("highest fitted load", load_hi, "> lowest fitted load");
  const LocalFriction model = LocalFriction::direct(summit);
  std::vector<double> x, y;
  for (int i = 0; i < n; ++i) {
    const double f = load_lo * std::pow(load_hi / load_lo, n > 1 ? static_cast<double>(i) / (n - 1) : 0.0);
    const double mu = model.coefficient(f);
    if (mu > 0.0) {
      x.push_back(std::log(f));
      y.push_back(std::log(mu));
    }
  }
  if (x.size() < 2) throw NumericalError("local friction power law: fewer than two loads with static friction");
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double m = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
  const double k = (m * sxy - sx * sy) / (m * sxx - sx * sx);
  const double c = std::exp((sy - k * sx) / m);
  double worst = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    worst = std::max(worst, std::abs(c * std::exp(k * x[i]) / std::exp(y[i]) - 1.0));
  return {{c, k}, worst, static_cast<int>(x.size())};
}

} // namespace friction_law::model
