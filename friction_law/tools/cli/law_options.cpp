#include "cli/law_options.hpp"

#include <sstream>

namespace friction_law::cli {
namespace {

std::string interval_text(const runtime::Interval& r, const char* unit) {
  std::ostringstream out;
  out.precision(6);
  out << "[" << r.min << ", " << r.max << "] " << unit;
  return out.str();
}

std::string number_text(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

} // namespace

void declare_law_options(Arguments& a) {
  a.add_text("law", "law file (JSON, docs/law-file.md), e.g. friction_law/laws/deladi2006_mu.json");
  a.add_text("policy", "outside the validity box: clamp|extrapolate|error [default: the law file's out_of_range]");
}

runtime::Law load_law_file(const std::string& path) {
  try {
    return runtime::Law::from_file(path);
  } catch (const runtime::LawError& e) {
    throw UsageError(e.what());
  }
}

runtime::Law load_law(const Arguments& a) { return load_law_file(a.text("law")); }

runtime::OutOfRangePolicy policy_of(const Arguments& a, const runtime::Law& law) {
  if (!a.has("policy")) return law.default_policy();
  const auto p = runtime::parse_policy(a.text("policy"));
  if (!p) throw UsageError("invalid --policy = '" + a.text("policy") + "': valid values are clamp|extrapolate|error");
  return *p;
}

std::string evaluation_failure(const runtime::Law& law, const runtime::Evaluation& e, double p, double ra, double E) {
  const runtime::ValidityBox& b = law.box();
  const std::string where = law.header().name.empty() ? std::string() : " of law '" + law.header().name + "'";
  if (e.status == runtime::Status::out_of_range) {
    if (!b.p_n.contains(p))
      return "invalid --p = " + number_text(p) + ": outside the validity box" + where + ", p_n in " +
             interval_text(b.p_n, "Pa") + " (policy error)";
    if (!b.R_a.contains(ra))
      return "invalid --Ra = " + number_text(ra) + ": outside the validity box" + where + ", R_a in " +
             interval_text(b.R_a, "m") + " (policy error)";
    return "invalid --E = " + number_text(E) + ": outside the validity box" + where + ", E in " +
           interval_text(b.E, "Pa") + " (policy error)";
  }
  return "the law gave no finite value at p_n = " + number_text(p) + " Pa, R_a = " + number_text(ra) +
         " m, E = " + number_text(E) + " Pa (" + runtime::status_name(e.status) + ")";
}

} // namespace friction_law::cli
