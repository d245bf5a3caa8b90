// Newton-Raphson for one load step: consistent tangent of bulk and contact, UMFPACK for the
// unsymmetric system, backtracking line search on the residual norm. A step that fails (no
// convergence, an inverted element, a refused friction update) reports why and leaves the
// committed state untouched, so the caller can cut the step and redo it.
#include "fe_demo/solver/problem.hpp"

#include <chrono>
#include <cmath>
#include <iostream>

namespace fe_demo::solver {

void ContactProblem::assemble(const dealii::Vector<double>& u, const LoadState& load, bool with_matrix) {
  const auto t0 = std::chrono::steady_clock::now();
  if (with_matrix) matrix_ = 0;
  residual_ = 0;
  internal_force_ = 0;
  contact_force_ = 0;
  contact_on_body_.setZero();
  assemble_bulk(u, with_matrix);
  const auto t1 = std::chrono::steady_clock::now();
  assemble_contact(u, load, with_matrix);
  if (with_matrix && couple_missing_pairs()) { // a new slave-master pairing: assemble again into the wider pattern
    assemble(u, load, with_matrix);
    return;
  }
  if (verbose_)
    std::fprintf(stderr, "  [bulk %.3f s, contact %.3f s]", std::chrono::duration<double>(t1 - t0).count(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count());
}

// A cell's or contact point's residual (and tangent) into the global system, with the Dirichlet
// dofs eliminated.
void ContactProblem::add_local(const dealii::FullMatrix<double>& k, const dealii::Vector<double>& r,
                               const std::vector<dealii::types::global_dof_index>& dofs, bool with_matrix) {
  if (with_matrix)
    constraints_.distribute_local_to_global(k, r, dofs, matrix_, residual_);
  else
    constraints_.distribute_local_to_global(r, dofs, residual_);
}

double ContactProblem::residual_norm() const { return residual_.l2_norm(); }

void ContactProblem::apply_prescribed(dealii::Vector<double>& u, const LoadState& load) const {
  // kind 0: fixed at zero; 1 + c: driven in component c.
  for (const auto& [dof, kind] : fixed_dofs_) u(dof) = kind == 0 ? 0.0 : load.boundary_displacement(kind - 1);
}

// Stores the residual norm in the report and says whether it is within the tolerance, relative
// to the larger of the internal and the contact force norms.
bool ContactProblem::within_tolerance(StepReport& rep) const {
  note_residual(rep, residual_norm());
  const double reference = std::max(internal_force_.l2_norm(), contact_force_.l2_norm());
  rep.reference = std::max(reference, 1e-9);
  if (verbose_) {
    std::fprintf(stderr, "\n  Newton %u%s: |R| = %.3e (reference %.3e)", rep.iterations,
                 contact_set_held_ ? " (set held)" : "", rep.residual, reference);
    if (rep.iterations >= 6) {
      unsigned worst = 0;
      for (unsigned i = 0; i < residual_.size(); ++i)
        if (std::abs(residual_(i)) > std::abs(residual_(worst))) worst = i;
      std::fprintf(stderr, "  worst dof %u at (%.5g, %.5g): %.3e", worst, support_points_[worst][0],
                   support_points_[worst][1], residual_(worst));
    }
  }
  return rep.residual <= scene_.newton.residual_tolerance * rep.reference;
}

void ContactProblem::hold_contact_set(bool hold) {
  contact_set_held_ = hold;
  if (!hold) return;
  for (auto* points : {&rigid_points_, &slave_points_})
    for (auto& p : *points) p.held_closed = p.active;
}

unsigned ContactProblem::flip_violating_points() {
  unsigned flipped = 0;
  for (auto* points : {&rigid_points_, &slave_points_})
    for (auto& p : *points) {
      const double tolerance = scene_.newton.contact_set_tolerance * p.element_size;
      const bool flip = p.held_closed ? p.gap > tolerance : p.has_partner && p.gap < -tolerance;
      if (!flip) continue;
      p.held_closed = !p.held_closed;
      ++flipped;
    }
  if (verbose_) std::fprintf(stderr, "  %u contact points flipped", flipped);
  return flipped;
}

contact::Activity ContactProblem::activity_of(const ContactPoint& p) const {
  if (!contact_set_held_) return contact::Activity::by_gap;
  return p.held_closed ? contact::Activity::held_closed : contact::Activity::held_open;
}

StepReport ContactProblem::solve_step(const LoadState& load, unsigned hold_after) {
  StepReport rep;
  hold_contact_set(false);
  // Predictor: the last converged increment, scaled to this step, when the step continues in
  // the same direction; it starts Newton near the new contact set instead of at the old one.
  solution_ = committed_solution_;
  solution_.add(predictor_scale_, last_increment_);
  apply_prescribed(solution_, load);
  dealii::Vector<double> du(solution_.size()), trial(solution_.size()), previous_du(solution_.size());
  double damping = 1.0;
  try {
    try {
      assemble(solution_, load, true);
    } catch (const std::exception&) { // the predictor overshot (an inverted element): start without it
      solution_ = committed_solution_;
      apply_prescribed(solution_, load);
      assemble(solution_, load, true);
    }
    for (rep.iterations = 0; rep.iterations <= scene_.newton.max_iterations; ++rep.iterations) {
      if (!std::isfinite(residual_norm())) {
        rep.failure = "the residual is not finite";
        return rep;
      }
      if (within_tolerance(rep)) {
        // With the contact set held the state stands unless some point's gap contradicts its
        // held state by more than the contact set tolerance; those points flip and Newton goes on.
        if (!contact_set_held_ || flip_violating_points() == 0) {
          rep.converged = true;
          return rep;
        }
        assemble(solution_, load, true);
        restart_residual_history(rep, residual_norm());          // the line search compares with the flipped set's
      } else if (stalled_within_tolerance(rep, scene_.newton)) { // run.json counts these steps
        rep.converged = rep.stalled = true;
        return rep;
      } else if (without_progress(rep, scene_.newton)) {
        rep.failure = "no progress in " + std::to_string(rep.iterations) + " Newton iterations (residual " +
                      std::to_string(rep.residual) + ", " + std::to_string(rep.residual / rep.reference) +
                      " of the force norm)";
        return rep;
      } else if (cycling(rep, scene_.newton)) {
        rep.failure = "no new lowest residual in " + std::to_string(rep.iterations - rep.best_iteration) +
                      " Newton iterations (residual " + std::to_string(rep.residual) + ", lowest " +
                      std::to_string(rep.best_residual) + ")";
        return rep;
      } else if (!contact_set_held_ && hold_after > 0 && rep.iterations >= hold_after) {
        hold_contact_set(true);
      }
      if (rep.iterations == scene_.newton.max_iterations) break;
      const auto t_solve = std::chrono::steady_clock::now();
      direct_solver_.factorize(matrix_);
      du = residual_;
      direct_solver_.solve(du);
      if (verbose_)
        std::fprintf(stderr, "  (solve %.3f s, %u analyses)",
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - t_solve).count(),
                     direct_solver_.symbolic_analyses());
      du *= -1.0;
      constraints_.distribute(du);
      damping = reversal_damping(du, previous_du, damping, scene_.newton.reversal_damping);
      previous_du = du;
      // Full step first, with the tangent (usually accepted, then reused); halve on failure.
      const double r0 = rep.residual;
      double alpha = damping;
      bool have_matrix = true;
      for (unsigned ls = 0;; ++ls) {
        trial = solution_;
        trial.add(alpha, du);
        try {
          assemble(trial, load, have_matrix);
        } catch (const std::exception&) {
          if (!scene_.newton.line_search || ls >= 5) throw;
          alpha *= 0.5;
          have_matrix = false;
          continue;
        }
        // Contact edges that open or close make the residual jump while Newton is still on
        // track, so a full step may raise it moderately; only a blow-up is backtracked.
        const double r = residual_norm();
        if (!scene_.newton.line_search || r < (alpha == damping ? 3.0 : 1.0) * r0 || ls >= 5) break;
        alpha *= 0.5;
        have_matrix = false;
      }
      if (verbose_ && alpha < 1.0) std::fprintf(stderr, "  line search alpha = %g", alpha);
      if (verbose_) {
        dealii::Vector<double> increment = trial;
        increment -= committed_solution_;
        std::fprintf(stderr, "  |du|max %.3e of increment %.3e", alpha * du.linfty_norm(), increment.linfty_norm());
      }
      solution_ = trial;
      if (!have_matrix) assemble(solution_, load, true);
    }
    rep.failure = "no convergence in " + std::to_string(scene_.newton.max_iterations) +
                  " Newton iterations (residual " + std::to_string(rep.residual) + ")";
  } catch (const std::exception& e) {
    rep.failure = e.what();
  }
  return rep;
}

void ContactProblem::commit_step() {
  last_increment_ = solution_;
  last_increment_ -= committed_solution_;
  committed_solution_ = solution_;
  j2_committed_ = j2_trial_;
  unsigned index = 0;
  for (auto* points : {&rigid_points_, &slave_points_})
    for (auto& p : *points) {
      p.committed = p.trial;
      if (p.active && (p.law_status == FRICTION_LAW_CLAMPED || p.law_status == FRICTION_LAW_EXTRAPOLATED))
        point_was_out_of_range_[index] = 1;
      ++index;
    }
}

} // namespace fe_demo::solver
