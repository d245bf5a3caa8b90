#include "cli/contact_surface.hpp"

#include "friction_law/model/contact_model.hpp"
#include "friction_law/model/height_map_io.hpp"

#include <chrono>

namespace friction_law::cli {
namespace {

using namespace friction_law::model;

ViscoelasticMaterial material_from(const Arguments& a) {
  // --E-star: an elastic body, φ = 2/E* (Johnson's convention, viscoelastic.hpp), i.e. g1 = E*/2.
  if (a.has("E-star")) return ViscoelasticMaterial::elastic(0.5 * a.number("E-star"));
  return ViscoelasticMaterial::standard_linear_solid(a.number("g1"), a.number("g2"), a.number("eta1"));
}

double load_from(const Arguments& a, const HeightMap& map) {
  if (a.has("load") == a.has("nominal-pressure")) throw UsageError("give exactly one of --load and --nominal-pressure");
  if (a.has("load")) return a.number("load");
  const double area = a.has("nominal-area") ? a.number("nominal-area") : map.length_x() * map.length_y();
  return a.number("nominal-pressure") * area;
}

ContactInputs inputs_from(const Arguments& a, const HeightMap& map) {
  ContactInputs in;
  in.total_load = load_from(a, map);
  if (a.has("nominal-area")) in.nominal_area = a.number("nominal-area");
  in.time = a.number("time");
  in.friction.material = material_from(a);
  in.friction.poisson_ratio = a.number("nu");
  in.friction.layer = {a.number("h"), a.number("g3"), a.number("eta2")};
  in.friction.displacement_rate = a.number("delta-rate");
  in.friction.sliding =
      a.text("sliding") == "held" ? SlidingSpotLoad::held_at_sliding : SlidingSpotLoad::current_displacement;
  in.friction.curve_points = static_cast<int>(a.number("curve-points"));
  in.spots = {a.text("connectivity") == "8" ? Connectivity::eight : Connectivity::four, a.flag("periodic")};
  in.summit_heights =
      a.text("summit-heights") == "empirical" ? SummitHeightModel::empirical : SummitHeightModel::gaussian;
  in.bem_relative_tolerance = a.number("bem-tolerance");
  in.bem_max_iterations = static_cast<int>(a.number("max-iterations"));
  in.keep_fields = a.has("write-pressure") || a.has("write-spots");
  return in;
}

nlohmann::json curve_json(const MultiAsperityFriction& f) {
  nlohmann::json t = nlohmann::json::array(), d = t, stick = t, slip = t, n = t;
  for (const auto& p : f.curve) {
    t.push_back(p.t), d.push_back(p.tangential_displacement), stick.push_back(p.stick_force);
    slip.push_back(p.slip_force), n.push_back(p.sliding_spots);
  }
  return {{"t", t}, {"delta_t", d}, {"F_stick", stick}, {"F_slip", slip}, {"n_sliding", n}};
}

// Per-spot table, columns of equal length (Fig. 5.18–5.19: local area against local load).
nlohmann::json spot_table(const ContactResult& r) {
  nlohmann::json cols = nlohmann::json::object();
  for (const char* k : {"area", "load", "radius", "t_max", "F_s", "delta_l", "x", "y"})
    cols[k] = nlohmann::json::array();
  for (const auto& s : r.spots) {
    cols["area"].push_back(s.contact_area), cols["load"].push_back(s.friction.normal_load);
    cols["radius"].push_back(s.friction.radius), cols["t_max"].push_back(s.friction.t_max);
    cols["F_s"].push_back(s.friction.static_friction_force),
        cols["delta_l"].push_back(s.friction.limiting_displacement);
    cols["x"].push_back(s.centroid_x), cols["y"].push_back(s.centroid_y);
  }
  return cols;
}

void write_fields(const Arguments& a, ContactResult& r, Report& out) {
  auto write = [&](const std::string& option, std::optional<HeightMap>& map, const char* quantity, const char* unit) {
    if (!a.has(option)) return;
    if (!map) {
      out.add_warning("--" + option + ": the " + std::string(contact_model_name(r.model)) + " model has no such field");
      return;
    }
    map->set_metadata("quantity", quantity);
    map->set_metadata("unit", unit); // stored as "heights": the file's z unit label does not apply
    write_height_map(*map, a.text(option));
    out.add(option, a.text(option), std::string("written: ") + quantity);
  };
  write("write-pressure", r.pressure_field, "contact_pressure", "Pa");
  write("write-spots", r.spot_map, "spot_index_plus_one", "1");
}

// The validity field: booleans in the table, the whole record in the JSON (contact_validity.hpp).
void add_validity(Report& out, const ContactValidity& v) {
  out.add("valid_F_s", v.friction_force, "F_s, mu_s within the model's assumptions (docs/theory/full-contact.md)");
  out.add("valid_delta_l", v.limiting_displacement, "delta_l within the model's assumptions");
  out.add_series("validity",
                 {{"valid", v.valid()},
                  {"F_s", v.friction_force},
                  {"delta_l", v.limiting_displacement},
                  {"sliding_area_fraction", v.sliding_area_fraction},
                  {"largest_spot_fraction", v.largest_spot_fraction},
                  {"creep_area_cap", v.creep_area_cap},
                  {"limits", v.limits}},
                 "whether the result lies within the contact model's assumptions, and which it left");
  for (const auto& limit : v.limits) out.add_warning("outside the model's validity: " + limit);
}

void add_result(Report& out, const ContactResult& r) {
  const auto& f = r.friction;
  out.add("n_spots", r.n_spots, "-", "contact spots (statistical: expected summits in contact, eq. 5.1)");
  out.add("A_r", r.real_area, "m^2", "real contact area");
  out.add("area_fraction", r.area_fraction, "-", "A_r / A_n");
  out.add("mean_pressure", r.mean_pressure, "Pa", "mean real contact pressure F_nt / A_r");
  out.add("p_max", r.peak_pressure, "Pa", "largest contact pressure");
  out.add("iterations", static_cast<double>(r.iterations), "-",
          "load evaluations of the separation root (BEM: iterations)");
  out.add("residual", r.residual, "-", "BEM relative residual (0 for the other models)");
  out.add("separation", r.separation, "m", "flat from the mean plane of the map (bem: mean gap)");
  out.add("F_nt", r.total_load, "N", "total normal load");
  out.add("A_n", r.nominal_area, "m^2", "nominal area");
  out.add("p_n", r.nominal_pressure, "Pa", "nominal pressure");
  out.add("phi", r.compliance, "1/Pa", "creep compliance phi(t) of the normal contact");
  out.add("F_s", f.static_friction_force, "N", "maximum static friction force F_st,max (all spots sliding)");
  out.add("mu_s", f.static_friction_coefficient, "-", "coefficient of static friction F_s / F_nt");
  out.add("delta_l", f.limiting_displacement, "m", "global limiting displacement delta_lg = c t_lg");
  out.add("t_lg", f.sliding_time, "s", "time at which the last spot slides (eq. 4.61)");
  out.add("F_t_peak", f.peak_tangential_load, "N", "largest tangential load on the way");
  if (r.model == ContactModelKind::statistical) {
    out.add("beta", r.summit_radius, "m", "mean summit radius of the map");
    out.add("eta", r.summit_density, "1/m^2", "summit density of the map");
    out.add("sigma_s", r.summit_sigma, "m", "standard deviation of the summit heights");
  }
}

// An unreadable or malformed file is bad input (exit 2), like every other bad option.
HeightMap read_surface(const std::string& path) {
  try {
    return read_height_map(path);
  } catch (const HeightMapFileError& e) {
    throw UsageError(e.what());
  }
}

} // namespace

void declare_surface_contact(Arguments& a) {
  a.add_text("surface", "height map (.gsf, .xyz, .txt): runs --model on it (required for deterministic, bem)");
  a.add_number("E-star", "Pa", "elastic reduced modulus E* instead of the SLS (phi = 2/E*)", NumberRange::positive());
  a.add_flag("periodic", "the map is periodic: spots wrap round its edges; periodic BEM");
  a.add_choice("connectivity", "neighbours that join cells into one spot", {"4", "8"}, "4");
  a.add_choice("summit-heights", "statistical model on a map: Gaussian or the measured summit heights",
               {"gaussian", "empirical"}, "gaussian");
  a.add_number("delta-rate", "m/s", "imposed tangential displacement delta_t = c t (Table 5.5)",
               NumberRange::positive(), 5e-8);
  a.add_choice("sliding", "force of a spot after it slid: held at F_s, or eq. 5.16 with the current delta_t",
               {"held", "current"}, "held");
  a.add_number("bem-tolerance", "-", "BEM relative tolerance", NumberRange::open(0.0, 1.0), 1e-8);
  a.add_number("max-iterations", "-", "BEM iteration limit", NumberRange::closed(1.0, 1e9), 10000);
  a.add_text("write-pressure", "write the contact pressure field [Pa] to this .gsf (or other height-map) file");
  a.add_text("write-spots", "write the spot map (spot index + 1, 0 outside) to this file");
  a.add_flag("spots", "include the per-spot table (area, load, radius, t_max, F_s, delta_l, x, y) in the JSON");
}

Report compute_surface_contact(const Arguments& a) {
  const auto kind = contact_model_from_name(a.text("model"));
  const HeightMap map = read_surface(a.text("surface"));
  const ContactInputs in = inputs_from(a, map);
  const auto start = std::chrono::steady_clock::now();
  ContactResult r = solve_contact(*kind, map, in);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Report out;
  out.add("model", std::string(contact_model_name(r.model)), "contact model on the height map");
  out.add("surface", a.text("surface"), "height map");
  add_result(out, r);
  add_validity(out, r.validity);
  out.add("solve_time", seconds, "s", "wall time of the solve");
  for (const auto& w : r.warnings) out.add_warning(w);
  write_fields(a, r, out);
  if (!r.friction.curve.empty())
    out.add_series("curve", curve_json(r.friction), "F_t = F_stick + F_slip against t and delta_t");
  if (a.flag("spots") && !r.spots.empty())
    out.add_series("spot_table", spot_table(r), "per-spot results (Fig. 5.18-5.19)");
  return out;
}

} // namespace friction_law::cli
