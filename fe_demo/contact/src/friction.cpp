#include "fe_demo/contact/friction.hpp"

#include "friction_law/errors/input_error.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace fe_demo::contact {
namespace {

// A negative status of friction_law_stick_slip as the exception the rest of the project uses.
[[noreturn]] void throw_status(int status, double pressure, double slip_increment) {
  const std::string name = friction_law_status_name(status);
  const std::string where = " (friction_law_stick_slip returned '" + name + "', slip increment " +
                            friction_law::format_number(slip_increment) + " m)";
  switch (status) {
  case FRICTION_LAW_OUT_OF_RANGE:
    throw friction_law::InputError("contact pressure p (Pa)", pressure,
                                   "the law's validity box under the error policy" + where);
  case FRICTION_LAW_INVALID_INPUT:
    throw friction_law::InputError("contact pressure p (Pa)", pressure,
                                   "a point where the law is defined, with a valid committed state"
                                   " and R_a, E > 0" +
                                       where);
  case FRICTION_LAW_INVALID_ARGUMENT:
    throw friction_law::InputError("contact pressure p (Pa)", pressure,
                                   "any, with valid contact settings (policy, dynamic ratio, delta_min)" + where);
  case FRICTION_LAW_NUMERICAL_ERROR:
    throw friction_law::NumericalError("friction at p = " + friction_law::format_number(pressure) + " Pa overflowed" +
                                       where);
  default: throw std::runtime_error("friction at p = " + friction_law::format_number(pressure) + " Pa failed" + where);
  }
}

// No law: the tangential stress is zero and every closed increment slides freely.
FrictionResponse frictionless(double pressure, double slip_increment, const friction_law_slip_state& committed) {
  FrictionResponse r{};
  r.state = committed;
  r.state.elastic_slip[0] = r.state.elastic_slip[1] = 0.0;
  const bool closed = pressure > 0.0;
  r.state.sliding = closed ? 1 : 0;
  if (closed) r.state.accumulated_slip += std::abs(slip_increment);
  r.branch = closed ? FRICTION_LAW_BRANCH_SLIP : FRICTION_LAW_BRANCH_OPEN;
  r.law_status = FRICTION_LAW_OK;
  return r;
}

} // namespace

FrictionSettings make_friction_settings(const friction_law_law* law, double R_a, double E) {
  FrictionSettings s;
  s.law = law;
  friction_law_contact_init(&s.contact, R_a, E);
  return s;
}

FrictionResponse update_friction(const FrictionSettings& settings, double pressure, double slip_increment,
                                 const friction_law_slip_state& committed) {
  if (!std::isfinite(pressure)) throw friction_law::InputError("contact pressure p (Pa)", pressure, "finite");
  if (!std::isfinite(slip_increment)) throw friction_law::InputError("slip increment (m)", slip_increment, "finite");
  if (settings.law == nullptr) return frictionless(pressure, slip_increment, committed);

  const friction_law_stick_slip_input in{pressure, {slip_increment, 0.0}, 0};
  friction_law_stick_slip_result out{};
  const int status = friction_law_stick_slip(settings.law, 1, &settings.contact, &in, &committed, &out, nullptr);
  if (status < 0) throw_status(status, pressure, slip_increment);

  FrictionResponse r{};
  r.traction = out.traction[0];
  r.dtraction_dslip = out.dtau_dgamma[0];
  r.dtraction_dpressure = out.dtau_dp[0];
  r.state = out.state;
  r.branch = out.branch;
  r.law_status = out.law_status;
  r.mu = out.mu_s; // the law at p, from the same call (0 when open)
  r.dissipation_increment = out.dissipation_increment;
  return r;
}

} // namespace fe_demo::contact
