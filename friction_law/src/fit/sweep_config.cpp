#include "friction_law/fit/sweep_config.hpp"

#include "friction_law/model/input_error.hpp"
#include "friction_law/runtime/json_limits.hpp"
#include "friction_law/runtime/table_law.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

namespace friction_law::fit {

using nlohmann::json;

std::vector<double> LogAxis::values() const {
  return runtime::log_spaced(min, max, static_cast<std::size_t>(count)); // decades hit exactly
}

model::ViscoelasticMaterial MaterialMap::at_modulus(double youngs_modulus) const {
  const double scale = youngs_modulus / (1.5 * g1);
  return model::ViscoelasticMaterial::standard_linear_solid(g1 * scale, g2 * scale, eta1 * scale);
}

std::string MaterialMap::describe() const {
  std::ostringstream out;
  out << "E = 1.5 g1; g1, g2 and eta1 scaled together from g1 = " << g1 << " Pa, g2 = " << g2 << " Pa, eta1 = " << eta1
      << " Pa s (g2/g1 and the retardation time eta1/g2 fixed)";
  return out.str();
}

std::size_t SweepConfig::point_count() const {
  return static_cast<std::size_t>(pressure.count) * static_cast<std::size_t>(roughness.count) *
         static_cast<std::size_t>(modulus.count);
}

namespace {

double number_at(const json& j, const std::string& key, const std::string& path, double fallback) {
  if (!j.contains(key)) return fallback;
  if (!j[key].is_number()) throw InputError(path + key, NAN, "a number");
  return j[key].get<double>();
}

// A whole number in [lo, hi], checked before the conversion (a double outside the integer's range
// has no defined conversion).
template <class Integer>
Integer integer_at(const json& j, const std::string& key, const std::string& path, Integer fallback, double lo,
                   double hi) {
  const double v = number_at(j, key, path, static_cast<double>(fallback));
  require_in_range(path + key, v, lo, hi);
  if (v != std::floor(v)) throw InputError(path + key, v, "a whole number");
  return static_cast<Integer>(v);
}

void read_axis(const json& j, const std::string& key, LogAxis& axis) {
  if (!j.contains(key)) return;
  const json& a = j[key];
  const std::string path = key + ".";
  axis.min = number_at(a, "min", path, axis.min);
  axis.max = number_at(a, "max", path, axis.max);
  axis.count = integer_at(a, "count", path, axis.count, 1, 1000);
  require_positive(path + "min", axis.min);
  require_positive(path + "max", axis.max); // finite: JSON reads 1e400 as inf
  if (axis.count == 1 ? axis.max != axis.min : !(axis.max > axis.min))
    throw InputError(path + "max", axis.max, axis.count == 1 ? "equal to min for one point" : "> min");
}

void read_model_inputs(const json& j, SweepConfig& c) {
  if (j.contains("surface")) {
    const json& s = j["surface"];
    c.surface.grid_points = integer_at(s, "grid_points", "surface.", c.surface.grid_points, 16, 4096);
    c.surface.spacing = number_at(s, "spacing", "surface.", c.surface.spacing);
    c.surface.correlation_over_spacing =
        number_at(s, "correlation_over_spacing", "surface.", c.surface.correlation_over_spacing);
    require_positive("surface.spacing", c.surface.spacing);
    require_in_range("surface.correlation_over_spacing", c.surface.correlation_over_spacing, 0.5,
                     c.surface.grid_points / 4.0);
  }
  if (j.contains("material")) {
    const json& m = j["material"];
    c.material = {number_at(m, "g1", "material.", c.material.g1), number_at(m, "g2", "material.", c.material.g2),
                  number_at(m, "eta1", "material.", c.material.eta1)};
    c.material.at_modulus(1.5 * c.material.g1); // validates
  }
  if (j.contains("layer")) {
    const json& l = j["layer"];
    c.layer = {number_at(l, "h", "layer.", c.layer.thickness), number_at(l, "g3", "layer.", c.layer.shear_modulus),
               number_at(l, "eta2", "layer.", c.layer.viscosity)};
    model::validate(c.layer);
  }
  if (j.contains("loading")) {
    const json& l = j["loading"];
    c.loading = {number_at(l, "c1", "loading.", c.loading.c1), number_at(l, "c2", "loading.", c.loading.c2)};
    require_positive("loading.c1", c.loading.c1);
    require_positive("loading.c2", c.loading.c2);
  }
}

} // namespace

SweepConfig parse_sweep_config(const std::string& json_text, const std::string& origin) {
  if (const std::string why = runtime::json_limits_violation(json_text); !why.empty())
    throw InputError("sweep config '" + origin + "' (refused: the text " + why + ")", NAN, "a JSON object");
  json j;
  try {
    j = json::parse(json_text);
  } catch (const json::exception& e) {
    throw InputError("sweep config '" + origin + "' (malformed JSON: " + e.what() + ")", NAN, "a JSON object");
  }
  if (!j.is_object()) throw InputError("sweep config '" + origin + "'", NAN, "a JSON object");
  SweepConfig c;
  if (j.contains("model")) {
    if (!j["model"].is_string()) throw InputError("model", NAN, "a model name");
    c.model = j["model"].get<std::string>();
  }
  read_axis(j, "pressure", c.pressure);
  read_axis(j, "roughness", c.roughness);
  read_axis(j, "modulus", c.modulus);
  c.surfaces_per_point = integer_at(j, "surfaces_per_point", "", c.surfaces_per_point, 1, 100000);
  c.seed = integer_at(j, "seed", "", c.seed, 0, 0x1p53); // doubles hold every integer up to 2^53
  if (j.contains("independent_surfaces")) {
    if (!j["independent_surfaces"].is_boolean()) throw InputError("independent_surfaces", NAN, "true or false");
    c.independent_surfaces = j["independent_surfaces"].get<bool>();
  }
  c.nominal_area = number_at(j, "nominal_area", "", c.nominal_area);
  require_positive("nominal_area", c.nominal_area);
  c.time = number_at(j, "time", "", c.time);
  require_non_negative("time", c.time);
  c.displacement_rate = number_at(j, "displacement_rate", "", c.displacement_rate);
  require_positive("displacement_rate", c.displacement_rate);
  c.poisson_ratio = number_at(j, "poisson_ratio", "", c.poisson_ratio);
  require_in_range("poisson_ratio", c.poisson_ratio, 0.0, 0.5);
  read_model_inputs(j, c);
  return c;
}

SweepConfig read_sweep_config(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string text;
  if (!in || !runtime::read_json_text(in, text))
    throw InputError("sweep config '" + path + "' (cannot be read)", NAN, "a readable JSON file");
  return parse_sweep_config(text, path);
}

std::vector<SweepTask> sweep_tasks(const SweepConfig& c) {
  std::vector<SweepTask> tasks;
  const auto p = c.pressure.values(), r = c.roughness.values(), e = c.modulus.values();
  std::size_t point = 0;
  for (double ev : e)
    for (double rv : r)
      for (double pv : p) {
        for (int s = 0; s < c.surfaces_per_point; ++s) {
          const std::size_t index =
              point * static_cast<std::size_t>(c.surfaces_per_point) + static_cast<std::size_t>(s);
          // Common random numbers by default: sample s uses the same random surface shape (scaled to
          // each R_a) at every grid point, so differences between points come from the inputs, not
          // from the draw. independent_surfaces gives every task its own surface (the thesis's way).
          const std::size_t surface_id = c.independent_surfaces ? index : static_cast<std::size_t>(s);
          tasks.push_back({index, point, s, pv, rv, ev, c.seed * 1000003u + surface_id});
        }
        ++point;
      }
  return tasks;
}

} // namespace friction_law::fit
