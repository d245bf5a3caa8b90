// friction-law fit-relaxation: Standard Linear Solid fitted to a measured relaxation curve
// (thesis §4.2.1, eq. 4.15, Table 4.2). Reads the CSV in SI or header-declared units (see
// relaxation_curve.hpp); every reported value is SI.
#include "cli/command.hpp"

#include "friction_law/model/prony_fit.hpp"
#include "friction_law/model/relaxation_fit.hpp"

#include <cmath>

namespace friction_law::cli {
namespace {

model::RelaxationCurve read_curve(const std::string& path) {
  try {
    return model::read_relaxation_csv(std::filesystem::path(path));
  } catch (const model::DataFileError& e) {
    throw UsageError(std::string("invalid --csv file: ") + e.what()); // a bad file is bad input: exit 2
  }
}

void add_parameters(Report& r, const model::SlsFit& fit) {
  r.add("g1", fit.g1, "Pa", "SLS spring in series = instantaneous modulus psi(0)");
  r.add("g2", fit.g2, "Pa", "SLS spring parallel to the dashpot");
  r.add("eta1", fit.eta1, "Pa s", "SLS dashpot viscosity");
  r.add("E", fit.instantaneous_youngs_modulus(), "Pa", "instantaneous Young's modulus 1.5 g1 (nu = 0.5)");
  r.add("relaxed_modulus", fit.g1 * fit.g2 / (fit.g1 + fit.g2), "Pa", "psi(inf) = g1 g2/(g1+g2)");
  r.add("relaxation_time", fit.relaxation_time(), "s", "eta1/(g1+g2), eq. 4.15");
  r.add("retardation_time", fit.retardation_time(), "s", "T2 = eta1/g2, eq. 4.14");
  r.add("g1_relative_std_error", fit.relative_std_error[0], "", "first-order standard error of ln g1");
  r.add("g2_relative_std_error", fit.relative_std_error[1], "", "first-order standard error of ln g2");
  r.add("eta1_relative_std_error", fit.relative_std_error[2], "", "first-order standard error of ln eta1");
}

void add_quality(Report& r, const model::SlsFit& fit) {
  r.add("rms_residual", fit.rms_residual, "Pa", "RMS of psi_fit - psi_data (weighted)");
  r.add("relative_rms", fit.relative_rms, "", "rms_residual / mean psi_data");
  r.add("r_squared", fit.r_squared, "", "coefficient of determination");
  r.add("points_used", static_cast<double>(fit.points_used), "", "samples inside the window");
  r.add("t_first", fit.t_first, "s", "first sample in the window");
  r.add("t_last", fit.t_last, "s", "last sample in the window");
  r.add("iterations", static_cast<double>(fit.iterations), "", "Levenberg-Marquardt iterations");
  r.add("converged", fit.converged, "solver met its tolerances");
  r.add("status", fit.status, "solver status");
  if (!fit.converged) r.add_warning("the fit did not converge (" + fit.status + "); parameters are the last iterate");
}

// Optional multi-branch fit on a fixed log grid (prony_fit.hpp), reported beside the SLS.
void add_prony(Report& r, const model::RelaxationCurve& curve, const Arguments& a,
               const model::RelaxationFitOptions& sls) {
  const double n = a.number("prony-branches");
  if (n != std::floor(n))
    throw UsageError("invalid --prony-branches = " + std::to_string(n) + ": valid range is an integer in [1, " +
                     std::to_string(model::max_kelvin_branches) + "]");
  model::PronyFitOptions o;
  o.branches = static_cast<std::size_t>(n);
  o.t_max = sls.t_max;
  o.weighting = sls.weighting;
  const model::PronyFit fit = model::fit_prony_series(curve, o);
  nlohmann::json series = nlohmann::json::array();
  for (const auto& b : fit.branches) series.push_back({{"modulus", b.modulus}, {"relaxation_time", b.relaxation_time}});
  r.add("prony_relaxed_modulus", fit.relaxed_modulus, "Pa", "Prony series E_inf");
  r.add("prony_instantaneous_modulus", fit.relaxation_modulus(0.0), "Pa", "Prony series psi(0)");
  r.add_series("prony_branches", series, "Maxwell branches {modulus [Pa], relaxation_time [s]} with E_k > 0");
  r.add("prony_rms_residual", fit.rms_residual, "Pa", "RMS residual of the Prony fit");
  r.add("prony_relative_rms", fit.relative_rms, "", "prony_rms_residual / mean psi_data");
  r.add("prony_r_squared", fit.r_squared, "", "coefficient of determination of the Prony fit");
}

Report compute(const Arguments& a) {
  const model::RelaxationCurve curve = read_curve(a.text("csv"));
  model::RelaxationFitOptions options;
  if (a.has("t-max")) options.t_max = a.number("t-max");
  options.weighting = a.text("weighting") == "relative" ? model::FitWeighting::relative : model::FitWeighting::uniform;
  const model::SlsFit fit = model::fit_standard_linear_solid(curve, options);
  Report r;
  add_parameters(r, fit);
  add_quality(r, fit);
  if (a.has("prony-branches")) add_prony(r, curve, a, options);
  return r;
}

} // namespace

int run_fit_relaxation(std::span<const std::string> args) {
  Arguments a("fit-relaxation", "Fit the Standard Linear Solid (thesis eq. 4.15) to a measured relaxation curve.\n"
                                "CSV: time, modulus; '#' comments; optional header with units, e.g. time_s,psi_MPa\n"
                                "(time: s, ms, min, h; modulus: Pa, kPa, MPa, GPa, N/m^2, N/mm^2; default SI).");
  a.add_text("csv", "relaxation curve file (required)");
  a.add_number("t-max", "s", "fit only the samples with t <= t-max (the thesis used 30 s and 180 s)",
               NumberRange::positive());
  a.add_choice("weighting", "uniform: least squares in Pa; relative: in relative error", {"uniform", "relative"},
               "uniform");
  a.add_number("prony-branches", "", "also fit a Prony series with this many log-spaced relaxation times (optional)",
               NumberRange::closed(1, static_cast<double>(model::max_kelvin_branches)));
  return execute(a, args, compute);
}

} // namespace friction_law::cli
