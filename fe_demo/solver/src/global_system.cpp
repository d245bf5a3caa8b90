// The global Newton system: sparsity, matrix, residual and force vectors.
#include "fe_demo/solver/global_system.hpp"

#include <algorithm>

namespace fe_demo::solver {

GlobalSystem::GlobalSystem(unsigned n_dofs, const dealii::AffineConstraints<double>& constraints)
    : constraints_(constraints), residual_(n_dofs), internal_force_(n_dofs), contact_force_(n_dofs) {}

void GlobalSystem::reinit(const dealii::DynamicSparsityPattern& pattern) {
  sparsity_.copy_from(pattern);
  matrix_.reinit(sparsity_);
}

void GlobalSystem::clear(bool with_matrix) {
  if (with_matrix) matrix_ = 0;
  residual_ = 0;
  internal_force_ = 0;
  contact_force_ = 0;
}

void GlobalSystem::add_local(const dealii::FullMatrix<double>& k, const dealii::Vector<double>& r,
                             const std::vector<dealii::types::global_dof_index>& dofs, bool with_matrix) {
  if (with_matrix)
    constraints_.distribute_local_to_global(k, r, dofs, matrix_, residual_);
  else
    constraints_.distribute_local_to_global(r, dofs, residual_);
}

double GlobalSystem::force_reference() const { return std::max(internal_force_.l2_norm(), contact_force_.l2_norm()); }

} // namespace fe_demo::solver
