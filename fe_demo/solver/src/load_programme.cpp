// The load programme of a scene: stages of equal steps with automatic cut-back, the release of
// the strip for springback, progress with an ETA on stderr, and what each step reports.
#include "fe_demo/solver/mesh.hpp"
#include "fe_demo/solver/problem.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>

namespace fe_demo::solver {
namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

LoadState interpolate(const LoadState& a, const LoadState& b, double s) {
  LoadState l = b;
  l.tool_displacement = a.tool_displacement + s * (b.tool_displacement - a.tool_displacement);
  l.boundary_displacement = a.boundary_displacement + s * (b.boundary_displacement - a.boundary_displacement);
  l.release_fraction = a.release_fraction + s * (b.release_fraction - a.release_fraction);
  return l;
}

} // namespace

void ContactProblem::report_progress(unsigned stage, double fraction, unsigned iterations) const {
  // Progress through the whole programme (stages and release count equally): the ETA follows
  // the load reached, not the step count, which cut-backs change.
  const double parts = static_cast<double>(scene_.loading.stages.size() + (scene_.loading.release ? 1 : 0));
  const double done = std::min(1.0, (stage - 1 + fraction) / parts);
  const double elapsed = now() - start_time_;
  const double eta = done > 0 ? elapsed * (1.0 - done) / done : 0.0;
  std::fprintf(stderr, "\r[%s] stage %u %5.1f %%  step %u  Newton %2u  elapsed %5.0f s  ETA %5.0f s ",
               scene_.name.c_str(), stage, 100.0 * fraction, step_count_, iterations, elapsed, eta);
}

// One attempt at a step; at the last cut-back a failed attempt is tried once more with the contact
// set held, which ends a contact point's flipping between open and closed. A held-closed point
// may pull with up to the penalty times the flip tolerance, so run.json counts such steps.
StepReport ContactProblem::solve_step_or_last_resort(const LoadState& target, bool last_cutback) {
  const StepReport rep = solve_step(target, scene_.newton.hold_contact_set_after);
  if (rep.converged || !last_cutback || scene_.newton.last_resort_hold_after == 0) return rep;
  std::fprintf(stderr, "\n[%s] last resort: %s; again with the contact set held\n", scene_.name.c_str(),
               rep.failure.c_str());
  solution_ = committed_solution_;
  const StepReport again = solve_step(target, scene_.newton.last_resort_hold_after);
  if (again.converged) ++last_resort_steps_;
  return again;
}

// Steps from `from` to `to` in `steps` equal parts; a step that fails is halved (up to
// max_cutbacks times) and the step size grows back after two successes.
bool ContactProblem::advance(LoadState from, LoadState to, unsigned steps, unsigned stage) {
  // By value: `from` is often committed_load_ itself, which every converged step moves.
  const double nominal = 1.0 / steps;
  double done = 0.0, h = nominal, previous_step = 0.0;
  unsigned level = 0, successes = 0;
  // The very first step starts from bodies that touch everywhere at zero gap; Newton has to
  // find where they separate, which a small step does in a few iterations. It grows back
  // to the nominal size after pairs of converged steps.
  if (step_count_ == 0) {
    h = nominal / 8;
    level = 3;
  }
  while (done < 1.0 - 1e-12) {
    const double step = std::min(h, 1.0 - done);
    predictor_scale_ = previous_step > 0 ? step / previous_step : 0.0; // none at a stage's first step
    const LoadState target = interpolate(from, to, done + step);
    const StepReport rep = solve_step_or_last_resort(target, level == scene_.newton.max_cutbacks);
    if (!rep.converged) {
      solution_ = committed_solution_;
      if (++level > scene_.newton.max_cutbacks) {
        last_failure_ = "stage " + std::to_string(stage) + " at " + std::to_string(100.0 * done) +
                        " %: step failed after " + std::to_string(scene_.newton.max_cutbacks) +
                        " cut-backs: " + rep.failure;
        return false;
      }
      std::fprintf(stderr, "\n[%s] cut-back %u: %s\n", scene_.name.c_str(), level, rep.failure.c_str());
      h *= 0.5;
      successes = 0;
      previous_step = 0.0; // a failed step: no predictor for its retry
      continue;
    }
    commit_step();
    committed_load_ = target;
    done += step;
    previous_step = step;
    total_iterations_ += rep.iterations;
    if (rep.stalled) ++stalled_steps_;
    worst_accepted_residual_ = std::max(worst_accepted_residual_, rep.residual / rep.reference);
    summarise_step(stage, stage - 1 + done, target, rep.iterations);
    if (scene_.output.every > 0 && step_count_ % scene_.output.every == 0) {
      write_vtu("step_" + std::to_string(step_count_));
      write_contact_points("step_" + std::to_string(step_count_));
    }
    report_progress(stage, done, rep.iterations);
    if (level > 0 && ++successes >= 2) {
      h = std::min(nominal, 2.0 * h);
      --level;
      successes = 0;
    }
  }
  return true;
}

void ContactProblem::summarise_step(unsigned stage, double time, const LoadState& load, unsigned iterations) {
  StepSummary s;
  s.step = ++step_count_;
  s.stage = stage;
  s.time = time;
  s.load = load;
  s.iterations = iterations;
  s.tool_force = -contact_on_body_;
  for (const auto& [dof, kind] : fixed_dofs_)
    if (kind > 0) s.drive_force(kind - 1) += internal_force_(dof);
  for (const auto* points : {&rigid_points_, &slave_points_})
    for (const auto& p : *points) {
      if (!p.active) continue;
      ++s.active_points;
      if (p.trial.slip.sliding) ++s.sliding_points;
      s.p_max = std::max(s.p_max, p.pressure);
      s.max_penetration_ratio = std::max(s.max_penetration_ratio, -p.gap / p.element_size);
    }
  history_.push_back(s);
}

// The loaded state's numbers: radius of the strip mid-line and the strip-pad pressures (the
// rigid pair's when the scene has no deformable pair).
void ContactProblem::measure_loaded_state() {
  loaded_summary_ = history_.back();
  springback_.measure_loaded(strip_midline());
  const auto& points = slave_points_.empty() ? rigid_points_ : slave_points_;
  double area = 0.0, force = 0.0, mu_sum = 0.0;
  unsigned mu_count = 0;
  for (const auto& p : points) {
    if (!p.active) continue;
    area += p.current_weight;
    force += p.pressure * p.current_weight;
    if (p.mu > 0) {
      mu_sum += p.mu;
      ++mu_count;
    }
  }
  loaded_p_mean_ = area > 0 ? force / area : 0.0;
  loaded_mu_mean_ = mu_count > 0 ? mu_sum / mu_count : 0.0;
}

// For springback the pad is frozen (all its dofs held) and the strip's vertical rigid motion is
// held at one mid-line node on the symmetry axis; the release steps then take both contact
// penalties down to zero (penalty_scale()).
void ContactProblem::freeze_for_release() {
  std::vector<dealii::types::global_dof_index> dofs(fe_.n_dofs_per_cell());
  dealii::types::global_dof_index pin = dealii::numbers::invalid_dof_index;
  double best = 1e300;
  const double y_mid = 0.5 * (strip_bottom_y_ + strip_top_y_);
  for (const auto& cell : dof_handler_.active_cell_iterators()) {
    cell->get_dof_indices(dofs);
    for (unsigned i = 0; i < dofs.size(); ++i) {
      if (cell->material_id() == pad_material) {
        if (!constraints_.is_constrained(dofs[i])) constraints_.add_line(dofs[i]); // dofs shared by cells come once
        continue;
      }
      const auto& X = support_points_[dofs[i]];
      const double d = std::abs(X[0]) + std::abs(X[1] - y_mid);
      if (fe_.system_to_component_index(i).first == 1 && d < best) {
        best = d;
        pin = dofs[i];
      }
    }
  }
  if (!constraints_.is_constrained(pin)) constraints_.add_line(pin);
  constraints_.close();
}

// The contact penalties' factor: 1 while loading; while releasing it falls from 1 to 0 as the
// release progress s = release_fraction goes from 1 to 0, geometrically over `release decades`:
//   f(s) = (10^(D s) - 1) / (10^D - 1).
// The contacts stay in place, without friction, and soften, so the strip springs back on a
// yielding foundation that holds it throughout. Replacing the contact forces by loads (dead or turning with the faces)
// was tried and fails: the strip carries axial forces of about 1e5 N/m from friction, far above
// its Euler load as a free 50 mm cantilever (about 500 N/m), and without the contacts' stiffness
// that equilibrium is unstable, so Newton cannot converge (docs/fe-demo-tuning-log.md). The strip leaves
// the tools once the foundation, f times the penalty, is much softer than its bending stiffness
// (EI/L^4, about 3e5 Pa/m), which 8 decades below 5e12 Pa/m reach.
double ContactProblem::penalty_scale(const LoadState& load) const {
  if (!load.releasing) return 1.0;
  const double D = scene_.loading.release_decades;
  return (std::pow(10.0, D * load.release_fraction) - 1.0) / (std::pow(10.0, D) - 1.0);
}

bool ContactProblem::release_strip() {
  freeze_for_release();
  LoadState from = committed_load_, to = committed_load_;
  from.releasing = to.releasing = true;
  from.release_fraction = 1.0;
  to.release_fraction = 0.0;
  return advance(from, to, scene_.loading.release_steps, static_cast<unsigned>(scene_.loading.stages.size()) + 1);
}

int ContactProblem::run() {
  start_time_ = now();
  std::filesystem::create_directories(scene_.output_directory + "/vtu");
  for (const auto& s : scene_.loading.stages) total_steps_ += s.steps;
  if (scene_.loading.release) total_steps_ += scene_.loading.release_steps;
  committed_load_ = LoadState{};
  write_vtu("initial");
  unsigned index = 0;
  for (const auto& stage : scene_.loading.stages) {
    ++index;
    LoadState to = committed_load_;
    to.tool_displacement = Eigen::Vector2d(stage.tool_displacement[0], stage.tool_displacement[1]);
    to.boundary_displacement = Eigen::Vector2d(stage.boundary_displacement[0], stage.boundary_displacement[1]);
    if (!advance(committed_load_, to, stage.steps, index)) return stop_with_failure(now() - start_time_);
    write_vtu("stage_" + std::to_string(index));
    write_contact_points("stage_" + std::to_string(index));
  }
  measure_loaded_state();
  if (scene_.loading.release) {
    if (!release_strip()) return stop_with_failure(now() - start_time_);
    // Over the nodes the loaded arc was formed on: the sprung-back strip's curvature varies
    // along them (by about 12 % in the default scene; fe_demo/measure/springback.hpp).
    springback_.measure_released(strip_midline());
    write_vtu("springback");
  }
  std::fprintf(stderr, "\n");
  write_history();
  write_run_summary(true, now() - start_time_, "");
  return 0;
}

// The last converged state is written (VTU, history, run.json with completed = false) before
// the run stops, so the user can see where and why.
int ContactProblem::stop_with_failure(double wall_time) {
  solution_ = committed_solution_;
  write_vtu("last_converged");
  write_history();
  write_run_summary(false, wall_time, last_failure_);
  std::fprintf(stderr, "\n[%s] stopped: %s; last converged state written to %s\n", scene_.name.c_str(),
               last_failure_.c_str(), scene_.output_directory.c_str());
  return 3;
}

} // namespace fe_demo::solver
