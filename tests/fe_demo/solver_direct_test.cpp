// DirectSolver: UMFPACK with the symbolic analysis kept while the sparsity pattern stays.
#include "fe_demo/solver/direct_solver.hpp"

#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_pattern.h>

#include <gtest/gtest.h>

#include <stdexcept>

namespace {

using fe_demo::solver::DirectSolver;

// An unsymmetric tridiagonal matrix plus a corner entry (deal.II stores the diagonal first in
// each row, so the solver's reordering to ascending columns is exercised).
void make_pattern(dealii::SparsityPattern& sp, unsigned n, bool with_corner) {
  dealii::DynamicSparsityPattern dsp(n, n);
  for (unsigned i = 0; i < n; ++i) {
    dsp.add(i, i);
    if (i > 0) dsp.add(i, i - 1);
    if (i + 1 < n) dsp.add(i, i + 1);
  }
  if (with_corner) dsp.add(0, n - 1);
  sp.copy_from(dsp);
}

void fill(dealii::SparseMatrix<double>& A, unsigned n, bool with_corner) {
  for (unsigned i = 0; i < n; ++i) {
    A.set(i, i, 4.0 + i);
    if (i > 0) A.set(i, i - 1, -1.0);
    if (i + 1 < n) A.set(i, i + 1, -2.0);
  }
  if (with_corner) A.set(0, n - 1, 0.5);
}

double max_residual(const dealii::SparseMatrix<double>& A, const dealii::Vector<double>& x,
                    const dealii::Vector<double>& b) {
  dealii::Vector<double> r(b.size());
  A.vmult(r, x);
  r -= b;
  return r.linfty_norm();
}

// Solves A x = b with the solver's last factorisation and returns max |A x - b|.
double residual_of_solve(const DirectSolver& solver, const dealii::SparseMatrix<double>& A,
                         const dealii::Vector<double>& b) {
  dealii::Vector<double> x = b;
  solver.solve(x);
  return max_residual(A, x, b);
}

TEST(FeDirectSolver, SolvesAnUnsymmetricSystem) {
  const unsigned n = 50;
  dealii::SparsityPattern sp;
  make_pattern(sp, n, true);
  dealii::SparseMatrix<double> A(sp);
  fill(A, n, true);
  dealii::Vector<double> b(n);
  for (unsigned i = 0; i < n; ++i) b(i) = 1.0 + 0.1 * i;
  DirectSolver solver;
  solver.factorize(A);
  EXPECT_LT(residual_of_solve(solver, A, b), 1e-12);
}

TEST(FeDirectSolver, KeepsTheAnalysisUntilThePatternChanges) {
  const unsigned n = 20;
  dealii::SparsityPattern sp;
  make_pattern(sp, n, false);
  dealii::SparseMatrix<double> A(sp);
  fill(A, n, false);
  DirectSolver solver;
  solver.factorize(A);
  A *= 3.0; // new values, same pattern
  solver.factorize(A);
  EXPECT_EQ(solver.symbolic_analyses(), 1u);
  dealii::Vector<double> b(n);
  b = 1.0;
  EXPECT_LT(residual_of_solve(solver, A, b), 1e-12);

  dealii::SparsityPattern wider; // the pattern grows, as when a new contact pairing appears
  make_pattern(wider, n, true);
  dealii::SparseMatrix<double> B(wider);
  fill(B, n, true);
  solver.factorize(B);
  EXPECT_EQ(solver.symbolic_analyses(), 2u);
  EXPECT_LT(residual_of_solve(solver, B, b), 1e-12);
}

TEST(FeDirectSolver, ASingularMatrixThrows) {
  const unsigned n = 10;
  dealii::SparsityPattern sp;
  make_pattern(sp, n, false);
  dealii::SparseMatrix<double> A(sp);
  fill(A, n, false);
  for (unsigned j = 0; j < n; ++j) // a zero row
    if (sp.exists(3, j)) A.set(3, j, 0.0);
  DirectSolver solver;
  EXPECT_THROW(solver.factorize(A), std::runtime_error);
}

TEST(FeDirectSolver, SolveBeforeFactorizeThrows) {
  DirectSolver solver;
  dealii::Vector<double> b(3);
  EXPECT_THROW(solver.solve(b), std::logic_error);
}

} // namespace
