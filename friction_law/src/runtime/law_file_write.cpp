// Law -> law file text (schema "static-friction-law", version 1). Numbers are written as the
// shortest text that reads back to the same double, so write -> read evaluates identically.
#include "friction_law/runtime/law.hpp"

#include "friction_law/runtime/atomic_file.hpp"

#include <nlohmann/json.hpp>

namespace friction_law::runtime {
namespace {

using Json = nlohmann::ordered_json;

Json interval_json(const Interval& r) { return Json{{"min", r.min}, {"max", r.max}}; }

Json term_json(const PowerLawTerm& t) {
  return Json{{"coefficient", t.coefficient}, {"exponents", Json{{"p_n", t.p_n}, {"R_a", t.R_a}, {"E", t.E}}}};
}

void write_form(Json& doc, const CoulombLaw& c) {
  doc["mu_s"] = c.mu_s();
  if (c.delta_l() > 0.0) doc["delta_l"] = c.delta_l();
}

void write_form(Json& doc, const PowerLaw& p) {
  doc["tau_s"] = term_json(p.tau_s());
  if (p.delta_l()) doc["delta_l"] = term_json(*p.delta_l());
}

void write_form(Json& doc, const TableLaw& t) {
  doc["grid"] = Json{{"p_n", t.grid().p_n}, {"R_a", t.grid().R_a}, {"E", t.grid().E}};
  doc["tau_s"] = t.tau_s();
  if (!t.delta_l().empty()) doc["delta_l"] = t.delta_l();
}

} // namespace

std::string Law::to_json() const {
  Json doc;
  doc["schema"] = "static-friction-law";
  doc["version"] = 1;
  if (!header_.name.empty()) doc["name"] = header_.name;
  if (!header_.description.empty()) doc["description"] = header_.description;
  doc["kind"] = std::string(kind_name(kind()));
  doc["box"] = Json{{"p_n", interval_json(header_.box.p_n)},
                    {"R_a", interval_json(header_.box.R_a)},
                    {"E", interval_json(header_.box.E)}};
  doc["out_of_range"] = std::string(policy_name(header_.out_of_range));
  if (header_.p_n_regularisation) doc["p_n_regularisation"] = *header_.p_n_regularisation;
  std::visit([&](const auto& f) { write_form(doc, f); }, form_);
  if (!header_.fit_json.empty()) doc["fit"] = Json::parse(header_.fit_json);
  if (!header_.provenance_json.empty()) doc["provenance"] = Json::parse(header_.provenance_json);
  return doc.dump(2) + "\n";
}

void Law::write_file(const std::filesystem::path& path) const {
  try {
    write_file_atomically(path, to_json());
  } catch (const std::runtime_error& e) {
    throw LawError("", std::string("law file: ") + e.what());
  }
}

} // namespace friction_law::runtime
