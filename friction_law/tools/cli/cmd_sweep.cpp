// friction-law sweep: the chapter 7 sweep over p_n, R_a and E with random surfaces; resumable.
#include "cli/command.hpp"

#include "friction_law/fit/sweep.hpp"

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <iostream>

namespace friction_law::cli {
namespace {

std::atomic<bool> stop_requested{false};
extern "C" void request_stop(int) { stop_requested.store(true); }

// Rank and size under mpirun (Open MPI or MPICH/Hydra set these), else a single process.
int environment_number(const char* a, const char* b, int fallback) {
  for (const char* name : {a, b})
    if (const char* v = std::getenv(name)) return std::atoi(v);
  return fallback;
}

void declare(Arguments& a) {
  a.use_config_as_input("JSON sweep configuration (grid, surfaces, model, material; see docs/sweep.md)");
  a.add_text("results", "CSV file the finished tasks are appended to (and resumed from)", "sweep_results.csv");
  std::vector<std::string> models{"config"};
  for (const auto& name : fit::sweep_model_names()) models.push_back(name);
  a.add_choice("model", "contact model, overriding the configuration's \"model\"", models, "config");
  a.add_number("threads", "", "worker threads (0 = all cores)", NumberRange::closed(0, 1024), 0);
  a.add_number("stop-after", "", "run at most this many new tasks, then stop (0 = all)", NumberRange::closed(0, 1e12),
               0);
  a.add_flag("quiet", "no progress lines on stderr");
}

Report compute(const Arguments& a) {
  if (!a.has("config")) throw UsageError("option --config is required (a JSON sweep configuration, see docs/sweep.md)");
  fit::SweepConfig config = fit::read_sweep_config(a.text("config"));
  if (a.text("model") != "config") config.model = a.text("model");
  fit::SweepOptions o;
  o.results_path = a.text("results");
  o.threads = static_cast<int>(a.number("threads"));
  o.stop_after = static_cast<std::size_t>(a.number("stop-after"));
  o.rank = environment_number("OMPI_COMM_WORLD_RANK", "PMI_RANK", 0);
  o.ranks = environment_number("OMPI_COMM_WORLD_SIZE", "PMI_SIZE", 1);
  o.stop = &stop_requested;
  if (!a.flag("quiet")) o.progress = [](const std::string& line) { std::cerr << "sweep: " << line << "\n"; };
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  const fit::SweepSummary s = fit::run_sweep(config, o);
  Report out;
  out.add("results", fit::rank_results_path(o.results_path, o.rank, o.ranks), "raw results, one row per task");
  out.add("model", config.model, "contact model");
  out.add("material_map", config.material.describe(), "how E sets the SLS");
  out.add("rank", static_cast<double>(o.rank), "", "this process among the ranks");
  out.add("ranks", static_cast<double>(o.ranks), "", "processes sharing the grid");
  out.add("tasks", static_cast<double>(s.tasks), "", "grid points x surfaces of this rank");
  out.add("already_done", static_cast<double>(s.already_done), "", "found in the results file");
  out.add("ran", static_cast<double>(s.ran), "", "finished now");
  out.add("remaining", static_cast<double>(s.remaining), "", "left for a later run");
  if (s.remaining > 0) out.add_warning("sweep not finished: run the same command again to resume");
  return out;
}

} // namespace

int run_sweep(std::span<const std::string> args) {
  Arguments a("sweep", "Sweep of the static friction model over nominal pressure, roughness and rubber modulus\n"
                       "(thesis ch. 7) with random surfaces. Every finished task is appended to --results at once;\n"
                       "a killed or interrupted sweep resumes from it. Under mpirun each rank takes every K-th task\n"
                       "and writes RESULTS.rankK. The configuration (--config) is described in docs/sweep.md.");
  declare(a);
  return execute(a, args, compute);
}

} // namespace friction_law::cli
