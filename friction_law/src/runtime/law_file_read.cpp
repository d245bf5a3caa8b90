// Law file -> Law: schema "static-friction-law", version 1 (docs/law-file.md).
#include "friction_law/runtime/law.hpp"

#include "friction_law/runtime/json_limits.hpp"
#include "json_fields.hpp"

#include <fstream>

namespace friction_law::runtime {
namespace {

using namespace json_fields;

constexpr std::string_view schema_name = "static-friction-law";
constexpr int schema_version = 1;

Interval read_interval(const Json& box, const std::string& axis) {
  const std::string path = "box." + axis;
  const Json& j = object(member(box, "box", axis), path, {"min", "max"});
  Interval r{number(member(j, path, "min"), path + ".min"), number(member(j, path, "max"), path + ".max")};
  if (!(r.min > 0.0)) fail(path + ".min", "must be a number > 0" + got(r.min));
  if (!(r.max >= r.min)) fail(path + ".max", "must be a number >= " + path + ".min" + got(r.max));
  return r;
}

ValidityBox read_box(const Json& doc) {
  const Json& box = object(member(doc, "", "box"), "box", {"p_n", "R_a", "E"});
  return {read_interval(box, "p_n"), read_interval(box, "R_a"), read_interval(box, "E")};
}

void check_schema(const Json& doc) {
  const Json& s = member(doc, "", "schema");
  if (!s.is_string() || s.get<std::string>() != schema_name)
    fail("schema", "must be \"" + std::string(schema_name) + "\"");
  const Json& v = member(doc, "", "version");
  if (!v.is_number_integer() || v.get<long long>() != schema_version)
    fail("version",
         "must be " + std::to_string(schema_version) + " (the version this runtime reads; got " + v.dump() + ")");
}

// Free-form objects (fit statistics, provenance) are kept as compact JSON text.
std::string free_form(const Json& doc, std::string_view key) {
  if (!has(doc, key)) return "";
  const Json& j = doc.at(std::string(key));
  if (!j.is_object()) fail(std::string(key), "must be a JSON object");
  return j.dump();
}

LawHeader read_header(const Json& doc) {
  LawHeader h;
  if (has(doc, "name")) h.name = text(doc.at("name"), "name");
  if (has(doc, "description")) h.description = text(doc.at("description"), "description");
  h.box = read_box(doc);
  const std::string policy = text(member(doc, "", "out_of_range"), "out_of_range");
  const auto parsed = parse_policy(policy);
  if (!parsed) fail("out_of_range", "must be one of clamp, extrapolate, error (got '" + policy + "')");
  h.out_of_range = *parsed;
  if (has(doc, "p_n_regularisation")) h.p_n_regularisation = number(doc.at("p_n_regularisation"), "p_n_regularisation");
  h.fit_json = free_form(doc, "fit");
  h.provenance_json = free_form(doc, "provenance");
  return h;
}

PowerLawTerm read_term(const Json& doc, const std::string& key) {
  const Json& j = object(member(doc, "", key), key, {"coefficient", "exponents"});
  const std::string ep = key + ".exponents";
  const Json& e = object(member(j, key, "exponents"), ep, {"p_n", "R_a", "E"});
  return {number(member(j, key, "coefficient"), key + ".coefficient"), number(member(e, ep, "p_n"), ep + ".p_n"),
          number(member(e, ep, "R_a"), ep + ".R_a"), number(member(e, ep, "E"), ep + ".E")};
}

Law::Form read_form(const Json& doc, const std::string& kind) {
  const auto common = {"schema", "version",   "name",         "description",
                       "kind",   "box",       "out_of_range", "p_n_regularisation",
                       "fit",    "provenance"};
  const auto allow = [&](std::initializer_list<std::string_view> extra) {
    for (const auto& [key, value] : doc.items()) {
      bool known = false;
      for (auto a : common) known = known || key == a;
      for (auto a : extra) known = known || key == a;
      if (!known) fail(key, "is not part of the schema for kind '" + kind + "'");
    }
  };
  if (kind == "coulomb") {
    allow({"mu_s", "delta_l"});
    const double delta = has(doc, "delta_l") ? number(doc.at("delta_l"), "delta_l") : 0.0;
    return CoulombLaw(number(member(doc, "", "mu_s"), "mu_s"), delta);
  }
  if (kind == "power-law") {
    allow({"tau_s", "delta_l"});
    std::optional<PowerLawTerm> delta;
    if (has(doc, "delta_l")) delta = read_term(doc, "delta_l");
    return PowerLaw(read_term(doc, "tau_s"), delta);
  }
  if (kind == "table") {
    allow({"grid", "tau_s", "delta_l"});
    const Json& g = object(member(doc, "", "grid"), "grid", {"p_n", "R_a", "E"});
    TableGrid grid{numbers(member(g, "grid", "p_n"), "grid.p_n"), numbers(member(g, "grid", "R_a"), "grid.R_a"),
                   numbers(member(g, "grid", "E"), "grid.E")};
    std::vector<double> delta;
    if (has(doc, "delta_l")) delta = numbers(doc.at("delta_l"), "delta_l");
    return TableLaw(std::move(grid), numbers(member(doc, "", "tau_s"), "tau_s"), std::move(delta));
  }
  fail("kind", "must be one of coulomb, power-law, table (got '" + kind + "')");
}

Law read_law(const Json& doc) {
  if (!doc.is_object()) throw LawError("", "the document must be a JSON object");
  check_schema(doc);
  const std::string kind = text(member(doc, "", "kind"), "kind");
  Law::Form form = read_form(doc, kind); // first, so that an unknown kind is reported before the rest
  return Law(read_header(doc), std::move(form));
}

Law parse_with_origin(std::string_view json_text, const std::string& prefix) {
  if (const std::string why = json_limits_violation(json_text); !why.empty())
    throw LawError("", prefix + "refused: the text " + why);
  Json doc;
  try {
    doc = Json::parse(json_text);
  } catch (const nlohmann::json::exception& e) {
    throw LawError("", prefix + "not valid JSON (" + e.what() + ")");
  }
  try {
    return read_law(doc);
  } catch (const LawError& e) {
    throw LawError(e.field(), prefix + e.what());
  }
}

} // namespace

Law Law::from_string(std::string_view json_text, std::string_view origin) {
  return parse_with_origin(json_text, std::string(origin) + ": ");
}

Law Law::from_file(const std::filesystem::path& path) {
  const std::string prefix = "law file '" + path.string() + "': ";
  std::ifstream in(path, std::ios::binary);
  std::string text;
  if (!in || !read_json_text(in, text)) throw LawError("", prefix + "cannot be read");
  return parse_with_origin(text, prefix);
}

} // namespace friction_law::runtime
