#include "friction_law/fit/sweep.hpp"

#include "friction_law/model/contact_model.hpp"
#include "friction_law/model/input_error.hpp"
#include "friction_law/model/statistical_friction.hpp"
#include "friction_law/model/surface_analysis.hpp"
#include "friction_law/model/surface_generation.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <map>
#include <mutex>
#include <thread>

namespace friction_law::fit {

using namespace friction_law::model;

namespace {

HeightMap task_surface(const SweepConfig& c, const SweepTask& t) {
  ExponentialSurfaceSpec spec;
  spec.nx = spec.ny = static_cast<std::size_t>(c.surface.grid_points);
  spec.dx = spec.dy = c.surface.spacing;
  spec.rq = rq_from_ra_gaussian(t.roughness);
  spec.beta_x = spec.beta_y = c.surface.correlation_over_spacing * c.surface.spacing;
  spec.seed = t.seed;
  return generate_exponential_surface(spec);
}

// Statistical model (§5.1) on the summits of the generated map, chapter 4 at every summit class.
SweepRow statistical_task(const SweepConfig& c, const SweepTask& t) {
  const HeightMap map = task_surface(c, t);
  const SummitStatistics summits = summit_statistics(map);
  const ViscoelasticMaterial material = c.material.at_modulus(t.modulus);
  AsperityInputs summit = table_4_6_inputs(1.0);
  summit.radius = summits.radius;
  summit.poisson_ratio = c.poisson_ratio;
  summit.material = material;
  summit.layer = c.layer;
  summit.loading = c.loading;
  const StatisticalFrictionInputs in{gaussian_surface(summits.radius, summits.density, summits.sigma, c.nominal_area),
                                     material,
                                     c.time,
                                     t.pressure * c.nominal_area,
                                     c.poisson_ratio,
                                     LocalFriction::direct(summit)};
  const StatisticalFriction r = solve_statistical_friction(in, 0);
  SweepRow row{};
  row.friction_force = r.static_friction_force;
  row.limiting_displacement = r.limiting_displacement;
  row.real_area = r.contact.real_area;
  row.area_fraction = r.contact.area_fraction;
  // This model reports no spot sizes at sliding: its summits must at least fit in A_n.
  row.friction_force_valid = row.limiting_displacement_valid = r.contact.area_fraction <= 1.0;
  return row;
}

// The map-based models of contact_model.hpp: equivalent asperities (deterministic) or the spots of
// a boundary-element solution (bem) on the periodic generated map, under δ_t = c t (eq. 5.16–5.17).
// They work on the map's own area; F_s is scaled to the configured A_n through τ_s = F_s/A_map.
SweepRow map_model_task(const SweepConfig& c, const SweepTask& t, ContactModelKind kind) {
  const HeightMap map = task_surface(c, t);
  const double map_area = map.length_x() * map.length_y();
  ContactInputs in;
  in.total_load = t.pressure * map_area;
  in.time = c.time;
  in.spots.periodic = true;
  in.friction.material = c.material.at_modulus(t.modulus);
  in.friction.poisson_ratio = c.poisson_ratio;
  in.friction.layer = c.layer;
  in.friction.displacement_rate = c.displacement_rate;
  in.friction.curve_points = 0;
  const ContactResult r = solve_contact(kind, map, in);
  const double scale = c.nominal_area / map_area;
  SweepRow row{};
  row.friction_force = r.friction.static_friction_force * scale;
  row.limiting_displacement = r.friction.limiting_displacement;
  row.real_area = r.real_area * scale;
  row.area_fraction = r.area_fraction;
  row.friction_force_valid = r.validity.friction_force;
  row.limiting_displacement_valid = r.validity.limiting_displacement;
  return row;
}

SweepRow deterministic_task(const SweepConfig& c, const SweepTask& t) {
  return map_model_task(c, t, ContactModelKind::deterministic);
}
SweepRow bem_task(const SweepConfig& c, const SweepTask& t) { return map_model_task(c, t, ContactModelKind::bem); }

using TaskModel = SweepRow (*)(const SweepConfig&, const SweepTask&);

struct NamedModel {
  const char* name;
  TaskModel run;
};
constexpr NamedModel models[] = {
    {"statistical", statistical_task}, {"deterministic", deterministic_task}, {"bem", bem_task}};

TaskModel model_named(const std::string& name) {
  for (const auto& m : models)
    if (name == m.name) return m.run;
  throw InputError("model '" + name + "'", NAN, "one of: statistical, deterministic, bem");
}

std::string format_duration(double seconds) {
  char buf[64];
  if (seconds < 120)
    std::snprintf(buf, sizeof buf, "%.0f s", seconds);
  else if (seconds < 7200)
    std::snprintf(buf, sizeof buf, "%.1f min", seconds / 60);
  else
    std::snprintf(buf, sizeof buf, "%.1f h", seconds / 3600);
  return buf;
}

} // namespace

std::vector<std::string> sweep_model_names() {
  std::vector<std::string> names;
  for (const auto& m : models) names.emplace_back(m.name);
  return names;
}

SweepRow run_sweep_task(const SweepConfig& c, const SweepTask& t) {
  const auto start = std::chrono::steady_clock::now();
  SweepRow row = model_named(c.model)(c, t);
  row.index = t.index;
  row.point = t.point;
  row.sample = t.sample;
  row.seed = t.seed;
  row.pressure = t.pressure;
  row.roughness = t.roughness;
  row.modulus = t.modulus;
  row.shear_strength = row.friction_force / c.nominal_area;
  row.coefficient = row.shear_strength / t.pressure;
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return row;
}

std::string rank_results_path(const std::string& path, int rank, int ranks) {
  return ranks > 1 ? path + ".rank" + std::to_string(rank) : path;
}

namespace {

bool same_value(double a, double b) { return std::abs(a - b) <= 1e-6 * std::max(std::abs(a), std::abs(b)); }

// A results file resumed by a different configuration would mix stale rows into the fit: a
// finished row must have its task's inputs, or the sweep stops and says which file to replace.
void require_same_inputs(const SweepRow& row, const SweepTask& t, const std::string& path) {
  const auto check = [&](const char* name, double found, double expected) {
    if (!same_value(found, expected))
      throw InputError("results file '" + path + "', task " + std::to_string(t.index) + ": " + name, found,
                       "the configuration's " + format_number(expected) +
                           " (the file was made by another sweep configuration; delete it or give a new --results)");
  };
  check("p_n (Pa)", row.pressure, t.pressure);
  check("R_a (m)", row.roughness, t.roughness);
  check("E (Pa)", row.modulus, t.modulus);
  if (row.seed != t.seed)
    throw InputError("results file '" + path + "', task " + std::to_string(t.index) + ": seed",
                     static_cast<double>(row.seed),
                     "the configuration's seed " + std::to_string(t.seed) +
                         " (the file was made by another sweep configuration; delete it or give a new --results)");
}

} // namespace

SweepSummary run_sweep(const SweepConfig& c, const SweepOptions& o) {
  model_named(c.model); // unknown names fail before any work
  require_in_range("rank", o.rank, 0, o.ranks - 1);
  const std::string path = rank_results_path(o.results_path, o.rank, o.ranks);
  repair_sweep_results(path);
  std::map<std::size_t, SweepRow> done;
  for (auto& row : read_sweep_results(path)) done[row.index] = row;
  std::vector<SweepTask> pending;
  SweepSummary summary{0, 0, 0, 0};
  for (const auto& t : sweep_tasks(c)) {
    if (t.index % static_cast<std::size_t>(o.ranks) != static_cast<std::size_t>(o.rank)) continue;
    ++summary.tasks;
    const auto found = done.find(t.index);
    if (found == done.end()) {
      pending.push_back(t);
      continue;
    }
    require_same_inputs(found->second, t, path);
    ++summary.already_done;
  }
  std::size_t limit = o.stop_after ? std::min(o.stop_after, pending.size()) : pending.size();
  SweepResultsWriter writer(path);
  std::mutex write_mutex;
  std::atomic<std::size_t> next{0}, finished{0};
  const auto start = std::chrono::steady_clock::now();
  // The first failure of any worker (a results file that cannot be written, a disk that fills)
  // stops the others and is rethrown after the join: an exception must not leave a std::thread.
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
  auto work = [&] {
    for (;;) {
      if ((o.stop && o.stop->load()) || failed.load()) return;
      const std::size_t k = next.fetch_add(1);
      if (k >= limit) return;
      const SweepRow row = run_sweep_task(c, pending[k]);
      std::lock_guard<std::mutex> lock(write_mutex);
      writer.append(row);
      const std::size_t n = ++finished;
      if (o.progress) {
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double eta = elapsed / static_cast<double>(n) * static_cast<double>(limit - n);
        o.progress(std::to_string(summary.already_done + n) + "/" + std::to_string(summary.tasks) + " tasks, " +
                   format_duration(elapsed) + " elapsed, ETA " + format_duration(eta));
      }
    }
  };
  auto worker = [&] {
    try {
      work();
    } catch (...) {
      std::lock_guard<std::mutex> lock(write_mutex);
      if (!failed.exchange(true)) failure = std::current_exception();
    }
  };
  const int threads = o.threads > 0 ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> pool;
  for (int i = 0; i < threads; ++i) pool.emplace_back(worker);
  for (auto& th : pool) th.join();
  if (failure) std::rethrow_exception(failure);
  summary.ran = finished.load();
  summary.remaining = pending.size() - summary.ran;
  return summary;
}

} // namespace friction_law::fit
