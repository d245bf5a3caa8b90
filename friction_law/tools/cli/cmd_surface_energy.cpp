// friction-law surface-energy: surface free energy of a solid from contact angles (thesis §3.3).
// Angles are typed in degrees and converted to radians here, before the model sees them.
#include "cli/command.hpp"

#include "friction_law/model/surface_energy.hpp"

#include <array>
#include <numbers>
#include <sstream>

namespace friction_law::cli {
namespace {

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

std::string liquid_list() {
  std::string list;
  for (const auto& l : model::reference_liquids()) {
    if (!list.empty()) list += '|';
    list.append(l.name);
  }
  return list;
}

std::vector<std::string> liquid_names() {
  std::vector<std::string> names;
  for (const auto& l : model::reference_liquids()) names.emplace_back(l.name);
  return names;
}

const model::Liquid& liquid_option(const Arguments& a, const std::string& option) {
  const std::string& name = a.text(option);
  const model::Liquid* l = model::find_liquid(name);
  if (!l) throw UsageError("invalid --" + option + " = '" + name + "': valid values are " + liquid_list());
  return *l;
}

// Degrees from the command line, checked against the range the method needs.
double angle_option(const Arguments& a, const std::string& option, bool open_at_zero, const std::string& method) {
  const double deg = a.number(option);
  if (open_at_zero && !(deg > 0.0 && deg < 180.0)) {
    std::ostringstream out;
    out << "invalid --" << option << " = " << deg << ": valid range is (0, 180) degrees for " << method;
    throw UsageError(out.str());
  }
  return radians(deg);
}

void warn_unused(const Arguments& a, Report& report, const std::string& method,
                 std::initializer_list<const char*> options) {
  for (const char* o : options)
    if (a.has(o)) report.add_warning("--" + std::string(o) + " is not used by --method " + method);
}

Report chibowski(const Arguments& a) {
  const model::Liquid& liquid = liquid_option(a, "liquid");
  const double theta_a = a.number("theta-advancing"), theta_r = a.number("theta-receding");
  if (theta_r > theta_a) {
    std::ostringstream out;
    out << "invalid --theta-receding = " << theta_r << ": valid range is [0, " << theta_a
        << "] degrees (not above --theta-advancing)";
    throw UsageError(out.str());
  }
  Report report;
  report.add("gamma_s", model::chibowski_solid_energy(radians(theta_a), radians(theta_r), liquid.gamma), "J/m^2",
             "solid surface free energy, Chibowski (eq. 3.18)");
  report.add("gamma_l", liquid.gamma, "J/m^2", "surface tension of " + std::string(liquid.name));
  warn_unused(a, report, "chibowski", {"liquid2", "theta2", "liquid3", "theta3"});
  return report;
}

Report equation_of_state(const Arguments& a) {
  const model::Liquid& liquid = liquid_option(a, "liquid");
  const double theta = angle_option(a, "theta-advancing", true, "equation-of-state");
  const double gamma_s = model::equation_of_state_solid_energy(theta, liquid.gamma);
  Report report;
  report.add("gamma_s", gamma_s, "J/m^2", "solid surface free energy, Li-Neumann (eq. 3.13), theta = theta_a");
  report.add("gamma_sl", model::equation_of_state_interfacial_energy(gamma_s, liquid.gamma), "J/m^2",
             "solid-liquid interfacial energy (eq. 3.13)");
  report.add("W_SL", model::work_of_adhesion_young_dupre(liquid.gamma, theta), "J/m^2",
             "solid-liquid work of adhesion, Young-Dupre (eq. 3.12)");
  report.add("gamma_l", liquid.gamma, "J/m^2", "surface tension of " + std::string(liquid.name));
  warn_unused(a, report, "equation-of-state", {"theta-receding", "liquid2", "theta2", "liquid3", "theta3"});
  return report;
}

Report components(const Arguments& a) {
  const std::array<model::ContactAngleMeasurement, 3> m{{
      {liquid_option(a, "liquid"), angle_option(a, "theta-advancing", false, "components")},
      {liquid_option(a, "liquid2"), angle_option(a, "theta2", false, "components")},
      {liquid_option(a, "liquid3"), angle_option(a, "theta3", false, "components")},
  }};
  const auto s = model::solve_surface_energy_components(m);
  Report report;
  report.add("gamma_s", s.gamma_s, "J/m^2", "solid surface free energy, van Oss-Chaudhury-Good (eq. 3.14-3.17)");
  report.add("gamma_lw", s.components.gamma_lw, "J/m^2", "Lifshitz-van der Waals component");
  report.add("gamma_plus", s.components.gamma_plus, "J/m^2", "electron-acceptor (acid) parameter");
  report.add("gamma_minus", s.components.gamma_minus, "J/m^2", "electron-donor (base) parameter");
  report.add("gamma_ab", s.gamma_ab, "J/m^2", "acid-base component 2 sqrt(gamma+ gamma-)");
  report.add("condition_number", s.condition_number, "-", "2-norm condition number of the 3x3 system");
  report.add("recommended_triad", model::is_recommended_triad(m[0].liquid.name, m[1].liquid.name, m[2].liquid.name),
             "one of Table 3.2's good triads");
  for (const auto& w : s.warnings) report.add_warning(w);
  warn_unused(a, report, "components", {"theta-receding"});
  return report;
}

} // namespace

int run_surface_energy(std::span<const std::string> args) {
  Arguments arguments(
      "surface-energy",
      "Surface free energy gamma_s [J/m^2] of a solid from contact angles (thesis 3.3). Angles are given in\n"
      "DEGREES and converted to radians internally; energies are reported in J/m^2.\n"
      "  chibowski          contact angle hysteresis, eq. 3.18: --liquid, --theta-advancing, --theta-receding\n"
      "  equation-of-state  Li-Neumann, eq. 3.13: --liquid, --theta-advancing (used as the contact angle)\n"
      "  components         van Oss-Chaudhury-Good, eq. 3.17: three liquids; --theta-advancing is the angle\n"
      "                     of --liquid, --theta2 of --liquid2, --theta3 of --liquid3\n"
      "Liquids: " +
          liquid_list());
  arguments.add_choice("method", "how to compute gamma_s", {"chibowski", "equation-of-state", "components"},
                       "chibowski");
  arguments.add_choice("liquid", "probe liquid", liquid_names(), "water");
  arguments.add_number("theta-advancing", "deg", "advancing contact angle of --liquid", NumberRange::closed(0, 180));
  arguments.add_number("theta-receding", "deg", "receding contact angle of --liquid (chibowski)",
                       NumberRange::closed(0, 180));
  arguments.add_text("liquid2", "second probe liquid (components)");
  arguments.add_number("theta2", "deg", "contact angle of --liquid2 (components)", NumberRange::closed(0, 180));
  arguments.add_text("liquid3", "third probe liquid (components)");
  arguments.add_number("theta3", "deg", "contact angle of --liquid3 (components)", NumberRange::closed(0, 180));
  return execute(arguments, args, [](const Arguments& a) {
    const std::string& method = a.text("method");
    if (method == "equation-of-state") return equation_of_state(a);
    if (method == "components") return components(a);
    return chibowski(a);
  });
}

} // namespace friction_law::cli
