// friction-law asperity: static friction of one viscoelastic asperity (thesis §4.6, Table 4.6 defaults).
#include "cli/command.hpp"

#include "friction_law/model/asperity.hpp"
#include "friction_law/model/viscoelastic_adhesion.hpp"
#include "friction_law/model/viscoelastic_contact.hpp"
#include "friction_law/model/wlf.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace friction_law::cli {
namespace {

using namespace friction_law::model;

void declare(Arguments& a) {
  const auto pos = NumberRange::positive();
  const auto d = table_4_6_inputs(1.0);
  a.add_number("R", "m", "asperity radius", pos, d.radius);
  a.add_number("Fn", "N", "normal load (held after the optional ramp)", pos, 1.0);
  a.add_number("nu", "-", "Poisson's ratio of the rubber", NumberRange::closed(0.0, 0.5), 0.5);
  a.add_number("g1", "Pa", "SLS spring in series (instantaneous modulus, eq. 4.13)", pos, 6.4e7);
  a.add_number("g2", "Pa", "SLS spring of the Kelvin element", pos, 2.3e8);
  a.add_number("eta1", "Pa s", "SLS dashpot viscosity", pos, 1.5e9);
  a.add_text("prony",
             "generalised Kelvin creep series 'J0,J1:lambda1,J2:lambda2,...' (1/Pa, s); replaces g1, g2, eta1");
  a.add_number("h", "m", "interfacial layer thickness", pos, d.layer.thickness);
  a.add_number("g3", "Pa", "Maxwell layer spring", pos, d.layer.shear_modulus);
  a.add_number("eta2", "Pa s", "Maxwell layer dashpot viscosity", pos, d.layer.viscosity);
  a.add_number("c1", "N/s^c2", "tangential loading F_t = c1 t^c2", pos, d.loading.c1);
  a.add_number("c2", "-", "exponent of the tangential loading", pos, d.loading.c2);
  a.add_choice("adhesion", "adhesion model: none or the modified JKR of app. B.2", {"none", "jkr"}, "none");
  a.add_number("W12", "J/m^2", "thermodynamic work of adhesion (with --adhesion jkr)", NumberRange::non_negative(),
               0.071);
  a.add_number("Wv", "J/m^2", "loading work of adhesion W_v; default W12/k_v (eq. 4.25)", NumberRange::non_negative());
  a.add_number("ramp-time", "s", "normal load rises linearly over this time, then holds (0 = step)",
               NumberRange::non_negative(), 0.0);
  a.add_number("temperature", "K", "use temperature: shifts the bulk's retardation times by WLF (eq. 3.2-3.5)",
               NumberRange::positive());
  a.add_number("T0", "K", "temperature at which the SLS parameters were measured", NumberRange::positive(), 293.15);
  a.add_choice("wlf-material", "Table 3.1 polyurethane giving Tg and Tr for the WLF shift", {"pu80", "pu90", "pu95"},
               "pu95");
  a.add_number("tolerance", "-", "relative tolerance of the eq. 4.61 root", NumberRange::open(0.0, 1.0), 1e-12);
  a.add_number("curve-points", "-", "points of the F_t-delta_t pre-sliding curve in the JSON output",
               NumberRange::closed(0.0, 100000.0), 50.0);
  a.add_number("contact-history", "s",
               "end time of a contact radius series a(t), t from 0, in the JSON output (0 = none)",
               NumberRange::non_negative(), 0.0);
  a.add_number("history-points", "-", "points of the --contact-history series", NumberRange::closed(2.0, 100000.0),
               50.0);
}

double parse_prony_number(const std::string& text, const std::string& whole) {
  const auto v = parse_whole_number(text);
  if (!v || !NumberRange::positive().contains(*v))
    throw UsageError("invalid --prony = '" + whole + "': '" + text + "' is not a finite number > 0");
  return *v;
}

// "J0,J1:lambda1,J2:lambda2" -> creep series φ(t) = J0 + Σ J_i (1 − exp(−t/λ_i)).
ViscoelasticMaterial parse_prony(const std::string& text) {
  std::vector<std::string> items;
  std::size_t start = 0;
  for (std::size_t comma; (comma = text.find(',', start)) != std::string::npos; start = comma + 1)
    items.push_back(text.substr(start, comma - start));
  items.push_back(text.substr(start));
  const double j0 = parse_prony_number(items.front(), text);
  std::vector<KelvinBranch> branches;
  for (std::size_t i = 1; i < items.size(); ++i) {
    const auto colon = items[i].find(':');
    if (colon == std::string::npos)
      throw UsageError("invalid --prony = '" + text + "': branch '" + items[i] + "' must be J:lambda");
    branches.push_back(
        {parse_prony_number(items[i].substr(0, colon), text), parse_prony_number(items[i].substr(colon + 1), text)});
  }
  return ViscoelasticMaterial::prony(j0, branches);
}

// The WLF shift from the measurement temperature T0 to the use temperature (bulk only: the thesis
// applies time-temperature superposition to the rubber, not to the interfacial layer).
WlfShift temperature_shift(const Arguments& a) {
  const WlfPreset& preset = wlf_preset(a.text("wlf-material"));
  return wlf_shift(a.number("temperature"), a.number("T0"), preset.reference_temperature,
                   preset.glass_transition_temperature);
}

AsperityInputs inputs_from(const Arguments& a) {
  AsperityInputs in = table_4_6_inputs(a.number("Fn"));
  in.radius = a.number("R");
  in.poisson_ratio = a.number("nu");
  in.material = a.has("prony")
                    ? parse_prony(a.text("prony"))
                    : ViscoelasticMaterial::standard_linear_solid(a.number("g1"), a.number("g2"), a.number("eta1"));
  in.layer = {a.number("h"), a.number("g3"), a.number("eta2")};
  in.loading = {a.number("c1"), a.number("c2")};
  if (a.has("temperature")) in.material = shift_to_temperature(in.material, temperature_shift(a));
  in.normal.ramp_time = a.number("ramp-time");
  if (a.text("adhesion") == "jkr") in.adhesion = Adhesion{a.number("W12"), a.has("Wv") ? a.number("Wv") : -1.0};
  return in;
}

nlohmann::json curve_json(const std::vector<PreSlidingPoint>& curve) {
  nlohmann::json t = nlohmann::json::array(), ft = t, dt = t, c = t;
  for (const auto& p : curve) {
    t.push_back(p.t);
    ft.push_back(p.tangential_load);
    dt.push_back(p.tangential_displacement);
    c.push_back(p.stick_radius);
  }
  return {{"t", t}, {"F_t", ft}, {"delta_t", dt}, {"c", c}};
}

// Normal contact at evenly spaced times 0..end (Fig. 4.15): the Hertzian a_v (eq. B.3) and, with
// adhesion, the modified JKR a_1v (eq. B.9) and compressive a_cv (eq. B.12). φ is the creep
// compliance at t (the ramp's effective compliance for a ramped load).
nlohmann::json contact_history_json(const AsperityInputs& in, double end, int points) {
  nlohmann::json t = nlohmann::json::array(), phi = t, av = t, a1v = t, acv = t, fn1 = t;
  for (int i = 0; i < points; ++i) {
    const double ti = end * i / (points - 1);
    const double compliance = effective_compliance(in.material, in.normal.ramp_time, ti);
    t.push_back(ti);
    phi.push_back(compliance);
    av.push_back(viscoelastic_contact_under_load(in.radius, in.normal, in.material, ti).contact_radius);
    if (in.adhesion) {
      const auto c =
          viscoelastic_jkr_contact(in.radius, in.normal.normal_load, compliance, in.adhesion->work_of_adhesion,
                                   loading_work_of_adhesion(*in.adhesion, in.material));
      a1v.push_back(c.contact_radius);
      acv.push_back(c.compressive_radius);
      fn1.push_back(c.apparent_load);
    }
  }
  nlohmann::json out = {{"t", t}, {"phi", phi}, {"a_v", av}};
  if (in.adhesion) out.update({{"a_1v", a1v}, {"a_cv", acv}, {"F_n1", fn1}});
  return out;
}

Report compute(const Arguments& a) {
  const AsperityInputs in = inputs_from(a);
  const StaticFriction r = solve_static_friction(in, {.relative_tolerance = a.number("tolerance")});
  Report out;
  out.add("t_max", r.t_max, "s", "time of gross sliding (eq. 4.61)");
  out.add("F_s", r.static_friction_force, "N", "static friction force (eq. 4.58)");
  out.add("mu_s", r.static_friction_coefficient, "-", "static friction coefficient F_s/(F_n + F_a) (eq. 4.49)");
  out.add("delta_l", r.limiting_displacement, "m", "limiting displacement (eq. 4.59)");
  out.add("a", r.contact_radius, "m",
          in.adhesion ? "compressive contact radius a_cv (eq. B.12)" : "contact radius a_v (eq. B.3)");
  out.add("p_max", r.peak_pressure, "Pa", "peak contact pressure at t_max");
  out.add("tau_mean", r.mean_shear_strength, "Pa", "mean shear strength F_s/(pi a^2)");
  out.add("F_total", r.total_normal_load, "N", "normal load including adhesion, F_n + F_a");
  out.add("F_a", r.adhesion_force, "N", "adhesion force F_n1 - F_n (eq. B.10)");
  out.add("sliding_at_start", r.sliding_at_start, "eq. 4.61 has no positive root: the layer yields at once");
  out.add("residual", r.relative_residual, "-", "relative residual of eq. 4.61 at t_max");
  const int points = static_cast<int>(a.number("curve-points"));
  if (points >= 2)
    out.add_series("curve", curve_json(pre_sliding_curve(in, r, points)), "pre-sliding F_t(delta_t), Fig. 4.22");
  if (const double end = a.number("contact-history"); end > 0.0)
    out.add_series("contact_history", contact_history_json(in, end, static_cast<int>(a.number("history-points"))),
                   "contact radius vs time: t, phi, a_v and, with adhesion, a_1v, a_cv, F_n1 (Fig. 4.15)");
  if (r.sliding_at_start) out.add_warning("the interfacial layer yields at once: F_s = 0");
  if (a.has("temperature")) {
    const WlfShift shift = temperature_shift(a);
    out.add("wlf_shift_factor", shift.shift_factor, "-", "retardation times at T divided by those at T0 (a_T/a_T0)");
    if (!shift.temperature_in_range || !shift.measurement_temperature_in_range)
      out.add_warning("temperature outside Tg < T < Tg + 100 K, where the WLF law was fitted");
  }
  return out;
}

} // namespace

int run_asperity(std::span<const std::string> args) {
  Arguments a("asperity", "Static friction force, coefficient and limiting displacement of one viscoelastic\n"
                          "asperity on a rigid flat (thesis ch. 4). Defaults: Table 4.6 with F_n = 1 N. SI units.");
  declare(a);
  return execute(a, args, compute);
}

} // namespace friction_law::cli
