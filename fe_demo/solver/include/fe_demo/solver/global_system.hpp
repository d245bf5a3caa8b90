#pragma once
// The assembled Newton system of the whole problem: the tangent in its sparsity pattern, the
// residual R = f_int - f_contact, and the internal and contact forces alone (for the
// convergence reference and the reactions). Cells and contact points add into it with the
// Dirichlet dofs eliminated.
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <vector>

namespace fe_demo::solver {

class GlobalSystem {
public:
  // `constraints` is kept by reference: the release adds lines to it.
  GlobalSystem(unsigned n_dofs, const dealii::AffineConstraints<double>& constraints);

  // A new sparsity pattern; the matrix is reinitialised on it.
  void reinit(const dealii::DynamicSparsityPattern& pattern);
  // Zeroes the residual and the forces, and the matrix when it is to be assembled.
  void clear(bool with_matrix);
  // A cell's or contact point's residual (and tangent) into the global system.
  void add_local(const dealii::FullMatrix<double>& k, const dealii::Vector<double>& r,
                 const std::vector<dealii::types::global_dof_index>& dofs, bool with_matrix);
  dealii::Vector<double>& internal_force() { return internal_force_; }
  dealii::Vector<double>& contact_force() { return contact_force_; }

  const dealii::SparseMatrix<double>& matrix() const { return matrix_; }
  const dealii::Vector<double>& residual() const { return residual_; }
  const dealii::Vector<double>& internal_force() const { return internal_force_; }
  // The force norm the residual is measured against: the larger of the internal and contact force norms.
  double force_reference() const;

private:
  const dealii::AffineConstraints<double>& constraints_;
  dealii::SparsityPattern sparsity_;
  dealii::SparseMatrix<double> matrix_;
  dealii::Vector<double> residual_, internal_force_, contact_force_;
};

} // namespace fe_demo::solver
