// Assembling the whole problem: the bodies, then the contact pairs; a pairing met outside the
// sparsity pattern widens the pattern and the system is assembled again.
#include "fe_demo/solver/equilibrium.hpp"

#include <deal.II/dofs/dof_tools.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace fe_demo::solver {

Equilibrium::Equilibrium(const Discretisation& discretisation, const BoundaryConditions& boundary, Bodies& bodies,
                         ContactPairs& contacts)
    : discretisation_(discretisation), boundary_(boundary), bodies_(bodies), contacts_(contacts),
      system_(discretisation.dof_handler().n_dofs(), boundary.constraints()),
      verbose_(std::getenv("FE_DEMO_VERBOSE") != nullptr) {
  build_sparsity();
}

// The cell couplings plus, for each slave face, the master faces it may touch.
void Equilibrium::build_sparsity() {
  const auto& dof_handler = discretisation_.dof_handler();
  dealii::DynamicSparsityPattern dsp(dof_handler.n_dofs());
  dealii::DoFTools::make_sparsity_pattern(dof_handler, dsp, boundary_.constraints(), false);
  contacts_.add_couplings(dsp);
  system_.reinit(dsp);
}

void Equilibrium::assemble(const dealii::Vector<double>& u, const LoadState& load, bool with_matrix) {
  const auto t0 = std::chrono::steady_clock::now();
  system_.clear(with_matrix);
  bodies_.assemble(u, system_, with_matrix);
  const auto t1 = std::chrono::steady_clock::now();
  contacts_.assemble(u, load, system_, with_matrix);
  if (with_matrix &&
      contacts_.couple_missing_pairs()) { // a new slave-master pairing: assemble again into the wider pattern
    build_sparsity();
    assemble(u, load, with_matrix);
    return;
  }
  if (verbose_)
    std::fprintf(stderr, "  [bulk %.3f s, contact %.3f s]", std::chrono::duration<double>(t1 - t0).count(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count());
}

} // namespace fe_demo::solver
