#pragma once
// Runs a sweep (thesis ch. 7): every task of the configuration not yet in the results file, on all
// cores, appending each finished task at once. Killed or interrupted, it resumes from the file.
#include "friction_law/fit/sweep_config.hpp"
#include "friction_law/fit/sweep_results.hpp"

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace friction_law::fit {

// One task: random surface of the family at R_a, the contact model at p_n and E. Deterministic
// for the task's seed.
SweepRow run_sweep_task(const SweepConfig& config, const SweepTask& task);

// Names accepted in the configuration's "model" key.
std::vector<std::string> sweep_model_names();

struct SweepOptions {
  std::string results_path;
  int threads = 0;                                  // 0: all hardware threads
  int rank = 0, ranks = 1;                          // this process runs the tasks with index % ranks == rank
  std::size_t stop_after = 0;                       // run at most this many new tasks (0: all)
  const std::atomic<bool>* stop = nullptr;          // set to finish the running tasks and return
  std::function<void(const std::string&)> progress; // progress lines (with ETA); may be empty
};

struct SweepSummary {
  std::size_t tasks;        // tasks of this rank
  std::size_t already_done; // found in the results file
  std::size_t ran;          // finished in this call
  std::size_t remaining;    // still to do (interrupted or stop_after)
};

SweepSummary run_sweep(const SweepConfig& config, const SweepOptions& options);

// The results file of a rank: the path itself for one rank, "path.rankK" for several.
std::string rank_results_path(const std::string& path, int rank, int ranks);

} // namespace friction_law::fit
