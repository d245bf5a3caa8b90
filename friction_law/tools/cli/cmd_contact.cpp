// friction-law contact: static friction of a rough rubber surface on a rigid flat (thesis ch. 5).
#include "cli/command.hpp"
#include "cli/contact_surface.hpp"

#include "friction_law/model/statistical_friction.hpp"

#include <chrono>
#include <cmath>
#include <numbers>

namespace friction_law::cli {
namespace {

using namespace friction_law::model;

void declare(Arguments& a) {
  const auto pos = NumberRange::positive();
  a.add_choice("model",
               "contact model: statistical (summits; Table 5.1 parameters, or of --surface), "
               "deterministic (equivalent asperities) or bem (bulk deformation) on --surface",
               {"statistical", "deterministic", "bem"}, "statistical");
  a.add_number("beta", "m", "mean summit radius (Table 5.1)", pos, 343.4e-6);
  a.add_number("eta", "1/m^2", "summit density", pos, 1.41e10);
  a.add_number("sigma-s", "m", "standard deviation of the summit heights", pos, 0.016e-6);
  a.add_number("nominal-area", "m^2", "nominal contact area A_n [default: 6e-4, or the map area with --surface]", pos);
  a.add_number("load", "N", "total normal load F_nt (or give --nominal-pressure)", pos);
  a.add_number("nominal-pressure", "Pa", "nominal pressure p_n = F_nt / A_n", pos);
  a.add_number("time", "s", "time since the normal load was applied", NumberRange::non_negative(), 2.0);
  a.add_number("nu", "-", "Poisson's ratio of the rubber", NumberRange::closed(0.0, 0.5), 0.5);
  a.add_number("g1", "Pa", "SLS spring in series", pos, 6.4e7);
  a.add_number("g2", "Pa", "SLS spring of the Kelvin element", pos, 2.3e8);
  a.add_number("eta1", "Pa s", "SLS dashpot viscosity", pos, 1.5e9);
  a.add_choice("local-friction",
               "local mu_l(F_n): the chapter 4 model per summit, its fitted power law, "
               "or a given power law",
               {"direct", "fitted", "power-law"}, "power-law");
  a.add_number("mu-c", "N^-k", "coefficient c of a given mu_l = c F_n^k (Table 5.2)", pos, 6.1e-4);
  a.add_number("mu-k", "-", "exponent k of a given mu_l = c F_n^k", NumberRange::closed(-5.0, 5.0), -0.61);
  a.add_number("h", "m", "interfacial layer thickness (direct/fitted local friction, --surface models)", pos, 5e-8);
  a.add_number("g3", "Pa", "Maxwell layer spring", pos, 1e7);
  a.add_number("eta2", "Pa s", "Maxwell layer dashpot viscosity", pos, 1e6);
  a.add_number("c1", "N/s^c2", "single-asperity tangential loading F_t = c1 t^c2", pos, 1e-5);
  a.add_number("c2", "-", "exponent of the tangential loading", pos, 1.0);
  a.add_flag("compare", "also solve with the other local law (direct vs fitted) and report both and their times");
  a.add_number("curve-points", "-", "points of the F_t(delta_t) curve in the JSON output",
               NumberRange::closed(0.0, 100000.0), 60.0);
  declare_surface_contact(a);
}

// Table 5.1's nominal area unless one is given.
double nominal_area(const Arguments& a) { return a.has("nominal-area") ? a.number("nominal-area") : 6e-4; }

double total_load(const Arguments& a) {
  if (a.has("load") == a.has("nominal-pressure")) throw UsageError("give exactly one of --load and --nominal-pressure");
  return a.has("load") ? a.number("load") : a.number("nominal-pressure") * nominal_area(a);
}

AsperityInputs summit_inputs(const Arguments& a, const ViscoelasticMaterial& material) {
  AsperityInputs s = table_4_6_inputs(1.0);
  s.radius = a.number("beta");
  s.poisson_ratio = a.number("nu");
  s.material = material;
  s.layer = {a.number("h"), a.number("g3"), a.number("eta2")};
  s.loading = {a.number("c1"), a.number("c2")};
  return s;
}

StatisticalFrictionInputs inputs_from(const Arguments& a) {
  const auto material = ViscoelasticMaterial::standard_linear_solid(a.number("g1"), a.number("g2"), a.number("eta1"));
  const auto surface = gaussian_surface(a.number("beta"), a.number("eta"), a.number("sigma-s"), nominal_area(a));
  const auto local = a.text("local-friction") == "power-law"
                         ? LocalFriction::power_law({a.number("mu-c"), a.number("mu-k")})
                         : LocalFriction::direct(summit_inputs(a, material));
  return {surface, material, a.number("time"), total_load(a), a.number("nu"), local};
}

struct TimedResult {
  StatisticalFriction result;
  double seconds;
};

TimedResult timed_solve(const StatisticalFrictionInputs& in, int points) {
  const auto start = std::chrono::steady_clock::now();
  auto r = solve_statistical_friction(in, points);
  return {std::move(r), std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

nlohmann::json curve_json(const StatisticalFriction& r) {
  nlohmann::json d = nlohmann::json::array(), stick = d, slip = d, sc = d;
  for (const auto& p : r.curve) {
    d.push_back(p.tangential_displacement);
    stick.push_back(p.stick_force);
    slip.push_back(p.slip_force);
    sc.push_back(std::isfinite(p.critical_height) ? nlohmann::json(p.critical_height) : nlohmann::json(nullptr));
  }
  return {{"delta_t", d}, {"F_stick", stick}, {"F_slip", slip}, {"s_c", sc}};
}

// Hertz peak pressure of the highest summit, 4 sqrt(d/β) / (π φ) (eq. B.4 with a² = β d).
double highest_summit_pressure(const StatisticalFrictionInputs& in, double separation) {
  const double d = in.surface.heights.highest() - separation;
  if (!(d > 0.0)) return 0.0;
  return 4.0 * std::sqrt(d / in.surface.summit_radius) / (std::numbers::pi * in.material.creep_compliance(in.time));
}

void add_result(Report& out, const StatisticalFriction& r, double load, double area) {
  out.add("separation", r.contact.separation, "m", "separation from the mean summit height (eq. 5.1-5.4)");
  out.add("n_contacts", r.contact.n_contacts, "-", "expected number of summits in contact (eq. 5.1)");
  out.add("A_r", r.contact.real_area, "m^2", "real contact area (eq. 5.3)");
  out.add("area_fraction", r.contact.area_fraction, "-", "A_r / A_n");
  out.add("F_nt", load, "N", "total normal load");
  out.add("p_n", load / area, "Pa", "nominal pressure");
  out.add("F_s", r.static_friction_force, "N", "maximum static friction force F_st,max (eq. 5.13)");
  out.add("mu_s", r.static_friction_coefficient, "-", "global static friction coefficient");
  out.add("delta_l", r.limiting_displacement, "m", "global limiting displacement delta_lg");
  out.add("n_spots", r.contact.n_contacts, "-", "same as n_contacts (key shared with the other models)");
  out.add("mean_pressure", r.contact.real_area > 0.0 ? load / r.contact.real_area : 0.0, "Pa",
          "mean real contact pressure F_nt / A_r");
}

Report compute(const Arguments& a) {
  if (a.has("surface")) return compute_surface_contact(a);
  if (a.text("model") != "statistical") throw UsageError("--model " + a.text("model") + " needs --surface FILE");
  StatisticalFrictionInputs in = inputs_from(a);
  const int points = static_cast<int>(a.number("curve-points"));
  const std::string local = a.text("local-friction");
  PowerLawFit fit{};
  if (local == "fitted") {
    fit = fit_local_power_law(in);
    in.local_friction = LocalFriction::power_law(fit.law);
  }
  const TimedResult main = timed_solve(in, points);
  Report out;
  out.add("model", std::string("statistical"), "Greenwood-Williamson summits, thesis section 5.1");
  out.add("local_friction", local, "how mu_l(F_n) of a summit is obtained");
  add_result(out, main.result, in.total_load, in.surface.nominal_area);
  out.add("p_max", highest_summit_pressure(in, main.result.contact.separation), "Pa",
          "Hertz peak pressure of the highest summit");
  out.add("summit_nodes", static_cast<double>(main.result.summit_nodes), "-", "summit classes integrated");
  out.add("solve_time", main.seconds, "s", "wall time of the solve");
  if (local == "fitted") {
    out.add("mu_l_c", fit.law.coefficient, "N^-k", "fitted local law mu_l = c F_n^k");
    out.add("mu_l_k", fit.law.exponent, "-", "exponent of the fitted local law");
    out.add("mu_l_fit_error", fit.max_relative_error, "-", "largest relative deviation of the fit from chapter 4");
  }
  if (a.flag("compare") && local != "power-law") {
    StatisticalFrictionInputs other = inputs_from(a);
    if (local == "direct") other.local_friction = LocalFriction::power_law(fit_local_power_law(other).law);
    const TimedResult alt = timed_solve(other, points);
    const std::string name = local == "direct" ? "fitted" : "direct";
    out.add(name + "_mu_s", alt.result.static_friction_coefficient, "-", "mu_s with the " + name + " local law");
    out.add(name + "_delta_l", alt.result.limiting_displacement, "m", "delta_lg with the " + name + " local law");
    out.add(name + "_solve_time", alt.seconds, "s", "wall time with the " + name + " local law");
    out.add("mu_s_relative_difference",
            alt.result.static_friction_coefficient / main.result.static_friction_coefficient - 1.0, "-",
            name + " relative to " + local);
  }
  if (points >= 2)
    out.add_series("curve", curve_json(main.result), "F_t = F_stick + F_slip against delta_t (Fig. 5.6)");
  return out;
}

} // namespace

int run_contact(std::span<const std::string> args) {
  Arguments a("contact", "Static friction of a rough viscoelastic surface on a rigid flat (thesis ch. 5).\n"
                         "Defaults: Table 5.1 (polyurethane on a rigid flat, t = 2 s). SI units.\n"
                         "With --surface FILE: --model statistical|deterministic|bem on the height map,\n"
                         "static friction by eq. 5.16-5.17 under delta_t = c t (Table 5.5 defaults).");
  declare(a);
  return execute(a, args, compute);
}

} // namespace friction_law::cli
