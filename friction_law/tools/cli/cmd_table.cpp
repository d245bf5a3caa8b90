// friction-law table: a law file sampled on a log-spaced pressure grid, written as CSV for solvers
// without friction hooks (tabulated mu(p) input).
#include "cli/command.hpp"
#include "cli/law_options.hpp"

#include "friction_law/runtime/atomic_file.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace friction_law::cli {
namespace {

void declare(Arguments& a) {
  declare_law_options(a);
  a.add_number("p-min", "Pa", "lowest nominal pressure of the grid", NumberRange::positive());
  a.add_number("p-max", "Pa", "highest nominal pressure of the grid", NumberRange::positive());
  a.add_number("n-p", "-", "number of log-spaced pressures", NumberRange::closed(1.0, 1e6), 50.0);
  a.add_number("Ra", "m", "average roughness R_a [default: geometric centre of the law's box]",
               NumberRange::positive());
  a.add_number("E", "Pa", "rubber elasticity modulus E [default: geometric centre of the law's box]",
               NumberRange::positive());
  a.add_text("output", "CSV file to write (written to a temporary file, then renamed)");
}

// The shortest text that reads back to the same double.
std::string csv_number(double v) {
  std::array<char, 32> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), r.ptr);
}

Report compute(const Arguments& a) {
  const runtime::Law law = load_law(a);
  const runtime::OutOfRangePolicy policy = policy_of(a, law);
  const double p_min = a.number("p-min"), p_max = a.number("p-max"), n_text = a.number("n-p");
  if (!(p_max >= p_min)) throw UsageError("invalid --p-max = " + csv_number(p_max) + ": valid range is >= --p-min");
  if (n_text != std::floor(n_text))
    throw UsageError("invalid --n-p = " + csv_number(n_text) + ": expected a whole number");
  const auto n = static_cast<std::size_t>(n_text);
  const double ra = a.has("Ra") ? a.number("Ra") : law.box().R_a.geometric_centre();
  const double E = a.has("E") ? a.number("E") : law.box().E.geometric_centre();
  const std::string output = a.text("output");
  std::ostringstream csv;
  csv << "p_n [Pa],R_a [m],E [Pa],mu_s [-],tau_s [Pa],delta_l [m],in_range\n";
  runtime::EvaluationCounters counters;
  for (double p : runtime::log_spaced(p_min, p_max, n)) {
    const runtime::Evaluation e = law.evaluate(p, ra, E, policy, &counters);
    if (e.status == runtime::Status::out_of_range) throw UsageError(evaluation_failure(law, e, p, ra, E));
    if (!runtime::has_values(e.status)) throw std::runtime_error(evaluation_failure(law, e, p, ra, E));
    csv << csv_number(p) << "," << csv_number(ra) << "," << csv_number(E) << "," << csv_number(e.mu_s) << ","
        << csv_number(e.tau_s) << "," << csv_number(e.delta_l) << "," << (e.in_range ? 1 : 0) << "\n";
  }
  try {
    runtime::write_file_atomically(output, csv.str());
  } catch (const std::runtime_error& e) {
    throw UsageError(std::string("invalid --output: ") + e.what());
  }
  Report out;
  out.add("output", output, "CSV file written");
  out.add("rows", static_cast<double>(n), "-", "pressures in the grid");
  out.add("R_a", ra, "m", "roughness used");
  out.add("E", E, "Pa", "modulus used");
  out.add("clamped", static_cast<double>(counters.clamped), "-", "rows clamped to the validity box");
  out.add("extrapolated", static_cast<double>(counters.extrapolated), "-", "rows extrapolated beyond the validity box");
  out.add("policy", std::string(runtime::policy_name(policy)), "out-of-range policy applied");
  if (counters.clamped + counters.extrapolated > 0)
    out.add_warning("some rows lie outside the law's validity box (in_range = 0)");
  return out;
}

} // namespace

int run_table(std::span<const std::string> args) {
  Arguments a("table", "Samples a law file on a log-spaced pressure grid and writes mu_s, tau_s and delta_l as CSV\n"
                       "(SI units, header with units) for solvers without friction hooks.");
  declare(a);
  return execute(a, args, compute);
}

} // namespace friction_law::cli
