#pragma once
// UMFPACK for the unsymmetric Newton system, keeping the symbolic analysis (fill-reducing
// ordering) of a sparsity pattern across iterations: only the numeric factorisation is redone
// while the pattern stays the same, which it does for most of a run (the pattern grows only when
// a new slave-master pairing of faces appears). deal.II's SparseDirectUMFPACK redoes both on
// every call. UMFPACK's default control (AMD ordering): METIS nested dissection was measured no
// faster on the strip-bending mesh (docs/fe-demo-tuning-log.md).
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <cstdint>
#include <vector>

namespace fe_demo::solver {

class DirectSolver {
public:
  DirectSolver();
  ~DirectSolver();
  DirectSolver(const DirectSolver&) = delete;
  DirectSolver& operator=(const DirectSolver&) = delete;

  // Factorises A. Throws std::runtime_error when UMFPACK reports a singular matrix or an error.
  void factorize(const dealii::SparseMatrix<double>& A);
  // Overwrites b with the solution of A x = b for the last factorised A.
  void solve(dealii::Vector<double>& b) const;

  unsigned symbolic_analyses() const { return symbolic_analyses_; }

private:
  bool same_pattern(const dealii::SparsityPattern& p) const;
  void analyse(const dealii::SparsityPattern& p);
  void free_numeric();
  void free_symbolic();

  // A in compressed rows with ascending columns, which UMFPACK reads as the columns of A^T.
  std::vector<std::int64_t> row_start_, column_;
  std::vector<double> value_;
  std::vector<std::size_t> source_; // value_[k] = the k-th stored entry of A in deal.II's order
  std::vector<double> control_;
  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
  unsigned symbolic_analyses_ = 0;
};

} // namespace fe_demo::solver
