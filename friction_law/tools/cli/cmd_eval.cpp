// friction-law eval: one evaluation of a law file at (p_n, R_a, E), as an FE code would call it.
#include "cli/command.hpp"
#include "cli/law_options.hpp"

#include "friction_law/errors/input_error.hpp"
#include "friction_law/fit/direct_law.hpp"

#include <optional>
#include <stdexcept>
#include <string>

namespace friction_law::cli {
namespace {

void declare(Arguments& a) {
  declare_law_options(a);
  a.add_text("direct", "instead of --law: evaluate the contact model of this sweep configuration at the point (the "
                       "direct tier; milliseconds)");
  a.add_number("p", "Pa", "nominal contact pressure p_n", NumberRange::non_negative());
  a.add_number("Ra", "m", "average roughness R_a", NumberRange::positive());
  a.add_number("E", "Pa", "rubber elasticity modulus E", NumberRange::positive());
}

void add_values(Report& out, const runtime::Evaluation& e) {
  out.add("mu_s", e.mu_s, "-", "static friction coefficient tau_s/p_n");
  out.add("tau_s", e.tau_s, "Pa", "static friction stress F_s/A_n");
  out.add("delta_l", e.delta_l, "m", "limiting displacement");
  out.add("dmu_dp", e.dmu_dp, "1/Pa", "d mu_s / d p_n");
  out.add("dtau_dp", e.dtau_dp, "-", "d tau_s / d p_n");
  out.add("ddelta_dp", e.ddelta_dp, "m/Pa", "d delta_l / d p_n");
  out.add("in_range", e.in_range, "the point lies inside the validity box");
}

// A fitted law may give δ_l a smaller box than the law's (fit.delta_l.valid_box, written by
// `fit --box-from tau_s`): the rows where the contact model's δ_l is valid. Absent: none.
std::optional<runtime::ValidityBox> delta_l_box(const runtime::Law& law) {
  if (law.header().fit_json.empty()) return std::nullopt;
  const auto fit = nlohmann::json::parse(law.header().fit_json);
  const auto* box = fit.contains("delta_l") && fit["delta_l"].is_object() && fit["delta_l"].contains("valid_box")
                        ? &fit["delta_l"]["valid_box"]
                        : nullptr;
  if (!box) return std::nullopt;
  auto interval = [&](const char* axis) {
    return runtime::Interval{(*box).at(axis).at("min").get<double>(), (*box).at(axis).at("max").get<double>()};
  };
  return runtime::ValidityBox{interval("p_n"), interval("R_a"), interval("E")};
}

void add_delta_l_validity(Report& out, const runtime::Law& law, double p, double ra, double E) {
  const auto box = delta_l_box(law);
  if (!box) return;
  const bool inside = box->contains(p, ra, E);
  out.add("delta_l_in_range", inside, "the point lies inside delta_l's own validity box (fit.delta_l.valid_box)");
  if (!inside)
    out.add_warning("delta_l: the point lies outside the box where the contact model's delta_l was valid at every "
                    "sampled point (fit.delta_l.valid_box, p_n up to " +
                    format_number(box->p_n.max) +
                    " Pa); above it the spots merge and delta_l tends to the size of the contact patch "
                    "(docs/theory/full-contact.md)");
}

// The direct tier: the model of a sweep configuration at the point (fit/direct_law.hpp).
Report compute_direct(const Arguments& a) {
  const fit::DirectLaw law(fit::read_sweep_config(a.text("direct")));
  const runtime::Evaluation e = law.evaluate(a.number("p"), a.number("Ra"), a.number("E"));
  if (!runtime::has_values(e.status))
    throw std::runtime_error(std::string("direct evaluation failed: ") + runtime::status_name(e.status));
  Report out;
  add_values(out, e);
  out.add("status", std::string(runtime::status_name(e.status)),
          "ok, or extrapolated outside the configuration's axes");
  out.add("kind", std::string("direct"), "the " + law.config().model + " contact model evaluated at the point");
  return out;
}

Report compute(const Arguments& a) {
  if (a.has("direct")) {
    if (a.has("law")) throw UsageError("give --law or --direct, not both");
    return compute_direct(a);
  }
  const runtime::Law law = load_law(a);
  const runtime::OutOfRangePolicy policy = policy_of(a, law);
  const double p = a.number("p"), ra = a.number("Ra"), E = a.number("E");
  const runtime::Evaluation e = law.evaluate(p, ra, E, policy);
  if (e.status == runtime::Status::out_of_range || e.status == runtime::Status::invalid_input)
    throw UsageError(evaluation_failure(law, e, p, ra, E));
  if (!runtime::has_values(e.status)) throw std::runtime_error(evaluation_failure(law, e, p, ra, E));
  Report out;
  add_values(out, e);
  add_delta_l_validity(out, law, p, ra, E);
  if (!law.has_limiting_displacement()) out.add_warning("the law defines no limiting displacement (delta_l = 0)");
  out.add("status", std::string(runtime::status_name(e.status)), "ok, clamped or extrapolated");
  out.add("policy", std::string(runtime::policy_name(policy)), "out-of-range policy applied");
  out.add("kind", std::string(runtime::kind_name(law.kind())), "kind of law");
  if (!e.in_range)
    out.add_warning(std::string("the point lies outside the validity box: ") + runtime::status_name(e.status));
  return out;
}

} // namespace

int run_eval(std::span<const std::string> args) {
  Arguments a("eval", "Evaluates a law file at one point: mu_s, tau_s, delta_l and their p_n-derivatives\n"
                      "(SI units; the validity box and out-of-range policy of docs/law-file.md).");
  declare(a);
  return execute(a, args, compute);
}

} // namespace friction_law::cli
