// friction-law surface generate|analyze|convert: rough-surface height maps (thesis §3.4–3.5,
// ch. 7's generated surfaces). Options and JSON keys are SI; files may carry other units and are
// converted by the readers (height_map_io.hpp).
#include "cli/command.hpp"
#include "cli/program_name.hpp"

#include "friction_law/model/form_removal.hpp"
#include "friction_law/model/height_map_io.hpp"
#include "friction_law/model/input_error.hpp"
#include "friction_law/model/random_surface_theory.hpp"
#include "friction_law/model/surface_analysis.hpp"
#include "friction_law/model/surface_generation.hpp"

#include <cmath>
#include <iostream>
#include <sstream>
#include <vector>

namespace friction_law::cli {
namespace {

using namespace friction_law::model;

// The usage text after its first line (which names the program as it was started).
constexpr const char* surface_actions =
    "actions:\n"
    "  generate    random rough surface (exponential ACF or self-affine) written to --output FILE\n"
    "  analyze     roughness, summit and spectral parameters of a height map (FILE or --input FILE)\n"
    "  convert     rewrite a height map in another format (--input A --output B)\n\n"
    "formats by extension: .gsf (Gwyddion Simple Field), .xyz (x y z columns), .txt/.asc/.dat (ASCII matrix)\n";

std::string format_value(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

// An InputError from the model names a C++ parameter (beta_x); report it as the option (--beta-x).
UsageError as_usage_error(const InputError& e) {
  std::string name = e.parameter();
  for (char& c : name)
    if (c == '_') c = '-';
  return UsageError("invalid --" + name + " = " + format_value(e.value()) + ": valid range is " + e.valid_range());
}

// Runs `body`, turning model and file errors into one-line usage errors (exit status 2).
template <class F> Report guarded(F body) {
  try {
    return body();
  } catch (const InputError& e) {
    throw as_usage_error(e);
  } catch (const HeightMapFileError& e) {
    throw UsageError(e.what());
  }
}

std::size_t integer_option(const Arguments& a, const std::string& name, double lo, double hi) {
  const double v = a.number(name);
  if (v != std::floor(v) || v < lo || v > hi)
    throw UsageError("invalid --" + name + " = " + format_value(v) + ": valid range is integers in [" +
                     format_value(lo) + ", " + format_value(hi) + "]");
  return static_cast<std::size_t>(v);
}

HeightMap remove_form(const HeightMap& map, const std::string& form) {
  if (form == "plane") return remove_plane(map);
  if (form == "cylinder-x") return remove_cylinder(map, CylinderAxis::x);
  if (form == "cylinder-y") return remove_cylinder(map, CylinderAxis::y);
  if (form == "sphere") return remove_sphere(map);
  return map;
}

void add_form_option(Arguments& a, const std::string& default_form) {
  a.add_choice("form", "form removed before use (least squares, §3.4.1; cylinder axis along x or y)",
               {"none", "plane", "cylinder-x", "cylinder-y", "sphere"}, default_form);
}

void add_metadata(Report& r, const HeightMap& map) {
  for (const auto& [key, value] : map.metadata()) r.add("meta." + key, value, "height-map metadata");
}

// ---- generate -------------------------------------------------------------------------------

void declare_generate(Arguments& a) {
  a.add_choice("kind", "surface model", {"exponential", "self-affine"}, "exponential");
  a.add_number("nx", "", "grid points along x", NumberRange::closed(2, 16384), 256);
  a.add_number("ny", "", "grid points along y [default: nx]", NumberRange::closed(2, 16384));
  a.add_number("dx", "m", "grid spacing along x", NumberRange::positive(), 1e-6);
  a.add_number("dy", "m", "grid spacing along y [default: dx]", NumberRange::positive());
  a.add_number("Rq", "m", "RMS roughness (exact in the output); give --Rq or --Ra", NumberRange::positive());
  a.add_number("Ra", "m", "average roughness, converted as Rq = sqrt(pi/2) Ra (Gaussian heights)",
               NumberRange::positive());
  a.add_number("beta-x", "m", "exponential: correlation length along x (ACF = 1/e)", NumberRange::positive());
  a.add_number("beta-y", "m", "exponential: correlation length along y [default: beta-x]", NumberRange::positive());
  a.add_number("hurst", "", "self-affine: Hurst exponent H", NumberRange{0.0, 1.0, true, false}, 0.8);
  a.add_number("lambda-short", "m", "self-affine: short-wavelength cut-off (>= 2 max(dx, dy))",
               NumberRange::positive());
  a.add_number("lambda-long", "m", "self-affine: long-wavelength cut-off (<= min(nx dx, ny dy))",
               NumberRange::positive());
  a.add_number("seed", "", "random seed (same seed, same surface)", NumberRange::closed(0, 9007199254740992.0), 1);
  a.add_text("output", "output file; format from the extension (.gsf, .xyz, .txt)");
}

double requested_rq(const Arguments& a) {
  if (a.has("Rq") && a.has("Ra")) throw UsageError("give either --Rq or --Ra, not both");
  if (a.has("Ra")) return rq_from_ra_gaussian(a.number("Ra"));
  if (!a.has("Rq")) throw UsageError("option --Rq (or --Ra) is required");
  return a.number("Rq");
}

HeightMap generate(const Arguments& a) {
  const std::size_t nx = integer_option(a, "nx", 2, 16384);
  const std::size_t ny = a.has("ny") ? integer_option(a, "ny", 2, 16384) : nx;
  const double dx = a.number("dx"), dy = a.has("dy") ? a.number("dy") : dx;
  const auto seed = static_cast<std::uint64_t>(integer_option(a, "seed", 0, 9007199254740992.0));
  const double rq = requested_rq(a);
  if (a.text("kind") == "exponential") {
    if (!a.has("beta-x")) throw UsageError("option --beta-x is required for --kind exponential");
    const double bx = a.number("beta-x");
    return generate_exponential_surface({nx, ny, dx, dy, rq, bx, a.has("beta-y") ? a.number("beta-y") : bx, seed});
  }
  if (!a.has("lambda-short") || !a.has("lambda-long"))
    throw UsageError("options --lambda-short and --lambda-long are required for --kind self-affine");
  return generate_self_affine_surface(
      {nx, ny, dx, dy, rq, a.number("hurst"), a.number("lambda-short"), a.number("lambda-long"), seed});
}

Report compute_generate(const Arguments& a) {
  const std::string output = a.text("output");
  const HeightMap map = generate(a);
  write_height_map(map, output);
  const HeightStatistics h = height_statistics(map);
  Report r;
  r.add("output", output, "file written");
  r.add("nx", static_cast<double>(map.nx()), "", "grid points along x");
  r.add("ny", static_cast<double>(map.ny()), "", "grid points along y");
  r.add("dx", map.dx(), "m", "spacing along x");
  r.add("dy", map.dy(), "m", "spacing along y");
  r.add("Rq", h.rq, "m", "RMS roughness of the generated heights (eq. 3.20)");
  r.add("Ra", h.ra, "m", "average roughness (eq. 3.19)");
  add_metadata(r, map);
  if (output.size() > 4 && output.substr(output.size() - 4) == ".gsf")
    r.add_warning("GSF stores float32: heights are rounded to about 7 significant digits in the file");
  return r;
}

// ---- analyze --------------------------------------------------------------------------------

void declare_analyze(Arguments& a) {
  a.add_text("input", "height-map file (.gsf, .xyz, .txt); may also be given as the first argument");
  add_form_option(a, "plane");
  a.add_number("histogram-bins", "", "height histogram with this many bins in the JSON (0 = none)",
               NumberRange::closed(0, 100000), 0);
  a.add_flag("summits", "list every summit (x, y, height, radius) in the JSON (Fig. 3.17-3.18)");
}

void add_summit_list(Report& r, const HeightMap& map) {
  nlohmann::json x = nlohmann::json::array(), y = x, z = x, radius = x;
  for (const Summit& s : find_summits(map)) {
    x.push_back(static_cast<double>(s.i) * map.dx());
    y.push_back(static_cast<double>(s.j) * map.dy());
    z.push_back(s.height);
    radius.push_back(s.curvature() > 0.0 ? nlohmann::json(1.0 / s.curvature()) : nlohmann::json(nullptr));
  }
  r.add_series("summit_list", {{"x", x}, {"y", y}, {"z", z}, {"radius", radius}},
               "summit positions x, y [m], heights above the mean [m] and radii 1/curvature [m]");
}

void add_summit_theory(Report& r, const SpectralMoments& mo) {
  if (!(mo.alpha > 0.8968)) {
    r.add_warning("alpha <= 0.8968: Nayak's summit predictions do not apply");
    return;
  }
  const SummitPrediction p = nayak_summit_prediction(mo);
  r.add("nayak_summit_density", p.density, "1/m^2", "Nayak: m4/(6 pi sqrt3 m2)");
  r.add("nayak_summit_radius", 1.0 / p.mean_curvature, "m", "Nayak: 1/((8/3) sqrt(m4/pi))");
  r.add("nayak_sigma_s", p.sigma, "m", "Nayak: sqrt((1 - 0.8968/alpha) m0)");
  r.add("nayak_s_a", p.mean_height, "m", "Nayak: 4 sqrt(m0/(pi alpha))");
}

void add_correlation_length(Report& r, const std::optional<double>& l, const std::string& key) {
  if (l)
    r.add(key, *l, "m", "lag where the normalised ACF falls to 1/e");
  else
    r.add_warning(key + " not reported: the ACF stays above 1/e over the whole map");
}

void add_histogram(Report& r, const HeightMap& map, std::size_t bins) {
  if (bins == 0) return;
  const HeightHistogram h = height_histogram(map, bins);
  const std::vector<double> density = h.density();
  nlohmann::json series = nlohmann::json::array();
  for (std::size_t k = 0; k < bins; ++k)
    series.push_back({{"z", h.lower + (static_cast<double>(k) + 0.5) * h.bin_width}, {"density", density[k]}});
  r.add_series("histogram", std::move(series), "height density p(z) [1/m] at bin centres z [m] (eq. 3.21)");
}

Report compute_analyze(const Arguments& a) {
  const HeightMap map = remove_form(read_height_map(a.text("input")), a.text("form"));
  const SurfaceAnalysis s = analyze_surface(map);
  Report r;
  r.add("input", a.text("input"), "file analysed");
  r.add("form", a.text("form"), "form removed before the analysis");
  r.add("nx", static_cast<double>(map.nx()), "", "grid points along x");
  r.add("ny", static_cast<double>(map.ny()), "", "grid points along y");
  r.add("dx", map.dx(), "m", "spacing along x");
  r.add("dy", map.dy(), "m", "spacing along y");
  r.add("Ra", s.heights.ra, "m", "average roughness (eq. 3.19)");
  r.add("Rq", s.heights.rq, "m", "RMS roughness sigma (eq. 3.20)");
  r.add("Sk", s.heights.skewness, "", "skewness of the heights");
  r.add("Ku", s.heights.kurtosis, "", "kurtosis of the heights (3 for Gaussian)");
  r.add("n_summits", static_cast<double>(s.summits.count), "", "nine-point summits (§3.5.2.1)");
  r.add("summit_density", s.summits.density, "1/m^2", "eta = n/A (eq. 3.23)");
  r.add("summit_radius", s.summits.radius, "m", "beta = 1/mean three-point curvature");
  r.add("sigma_s", s.summits.sigma, "m", "summit height standard deviation (eq. 3.22)");
  r.add("s_a", s.summits.mean_height, "m", "mean summit height above the mean plane");
  r.add("summit_Sk", s.summits.skewness, "", "skewness of summit heights (eq. 3.24)");
  r.add("summit_Ku", s.summits.kurtosis, "", "kurtosis of summit heights (eq. 3.25)");
  r.add("m0", s.moments.m0, "m^2", "spectral moment m0 = Rq^2");
  r.add("m2", s.moments.m2, "", "spectral moment m2 (finite differences, mean of x and y)");
  r.add("m4", s.moments.m4, "1/m^2", "spectral moment m4 (finite differences, mean of x and y)");
  r.add("alpha", s.moments.alpha, "", "bandwidth m0 m4/m2^2");
  add_correlation_length(r, s.correlation_length_x, "corr_length_x");
  add_correlation_length(r, s.correlation_length_y, "corr_length_y");
  add_summit_theory(r, s.moments);
  add_histogram(r, map, integer_option(a, "histogram-bins", 0, 100000));
  if (a.flag("summits")) add_summit_list(r, map);
  add_metadata(r, map);
  return r;
}

// ---- convert --------------------------------------------------------------------------------

void declare_convert(Arguments& a) {
  a.add_text("input", "height-map file to read (.gsf, .xyz, .txt)");
  a.add_text("output", "height-map file to write; format from the extension");
  add_form_option(a, "none");
}

Report compute_convert(const Arguments& a) {
  const HeightMap map = remove_form(read_height_map(a.text("input")), a.text("form"));
  write_height_map(map, a.text("output"));
  Report r;
  r.add("input", a.text("input"), "file read");
  r.add("output", a.text("output"), "file written");
  r.add("form", a.text("form"), "form removed");
  r.add("nx", static_cast<double>(map.nx()), "", "grid points along x");
  r.add("ny", static_cast<double>(map.ny()), "", "grid points along y");
  r.add("dx", map.dx(), "m", "spacing along x");
  r.add("dy", map.dy(), "m", "spacing along y");
  return r;
}

// ---- dispatch -------------------------------------------------------------------------------

struct Action {
  const char* name;
  const char* summary;
  void (*declare)(Arguments&);
  Report (*compute)(const Arguments&);
};

constexpr Action actions[] = {
    {"generate",
     "Generate a random rough surface (Hu & Tonder Fourier filtering for the exponential ACF, "
     "random phases for self-affine) and write it; the file records beta/dx or the cut-offs.",
     declare_generate, compute_generate},
    {"analyze",
     "Roughness (eq. 3.19-3.25), nine-point summits, spectral moments and 1/e correlation lengths "
     "of a height map; the file is given as the first argument or as --input FILE.",
     declare_analyze, compute_analyze},
    {"convert", "Read a height map and write it in another format (optionally with its form removed).", declare_convert,
     compute_convert},
};

void print_surface_usage(std::ostream& out) {
  const std::string& name = program_name();
  out << "usage: " << name << " surface <action> [options]   (" << name << " surface <action> --help for details)\n\n"
      << surface_actions;
}

} // namespace

int run_surface(std::span<const std::string> args) {
  if (args.empty()) {
    print_surface_usage(std::cerr);
    return exit_bad_input;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_surface_usage(std::cout);
    return exit_ok;
  }
  for (const Action& action : actions) {
    if (args[0] != action.name) continue;
    std::vector<std::string> rest(args.begin() + 1, args.end());
    // analyze FILE: a leading word that is not an option is the input file.
    if (std::string(action.name) == "analyze" && !rest.empty() && !rest[0].empty() && rest[0][0] != '-')
      rest.insert(rest.begin(), "--input");
    Arguments arguments(std::string("surface ") + action.name, action.summary);
    action.declare(arguments);
    return execute(arguments, rest, [&](const Arguments& a) { return guarded([&] { return action.compute(a); }); });
  }
  std::cerr << program_name() << ": unknown surface action '" << args[0] << "' (valid: generate, analyze, convert)\n";
  return exit_bad_input;
}

} // namespace friction_law::cli
