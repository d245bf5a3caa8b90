#include "fe_demo/solver/direct_solver.hpp"

#include <suitesparse/umfpack.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace fe_demo::solver {
namespace {

void check(long status, const char* what) {
  if (status == UMFPACK_OK) return;
  if (status == UMFPACK_WARNING_singular_matrix)
    throw std::runtime_error(std::string(what) + ": the tangent is singular");
  throw std::runtime_error(std::string(what) + ": UMFPACK status " + std::to_string(status));
}

} // namespace

DirectSolver::DirectSolver() : control_(UMFPACK_CONTROL) { umfpack_dl_defaults(control_.data()); }

DirectSolver::~DirectSolver() {
  free_numeric();
  free_symbolic();
}

void DirectSolver::free_numeric() {
  if (numeric_) umfpack_dl_free_numeric(&numeric_);
  numeric_ = nullptr;
}

void DirectSolver::free_symbolic() {
  if (symbolic_) umfpack_dl_free_symbolic(&symbolic_);
  symbolic_ = nullptr;
}

bool DirectSolver::same_pattern(const dealii::SparsityPattern& p) const {
  if (symbolic_ == nullptr || row_start_.size() != p.n_rows() + 1 || value_.size() != p.n_nonzero_elements())
    return false;
  for (unsigned r = 0; r < p.n_rows(); ++r) {
    if (static_cast<std::size_t>(row_start_[r + 1] - row_start_[r]) != p.row_length(r)) return false;
    for (auto it = p.begin(r); it != p.end(r); ++it)
      if (!std::binary_search(column_.begin() + row_start_[r], column_.begin() + row_start_[r + 1],
                              static_cast<std::int64_t>(it->column())))
        return false;
  }
  return true;
}

// Ascending columns per row and the map from deal.II's storage order (diagonal first) to them.
void DirectSolver::analyse(const dealii::SparsityPattern& p) {
  free_numeric();
  free_symbolic();
  const auto n = static_cast<std::int64_t>(p.n_rows());
  row_start_.assign(1, 0);
  column_.clear();
  source_.clear();
  std::vector<std::pair<std::int64_t, std::size_t>> row;
  std::size_t position = 0;
  for (std::int64_t r = 0; r < n; ++r) {
    row.clear();
    for (auto it = p.begin(r); it != p.end(r); ++it) row.emplace_back(it->column(), position++);
    std::sort(row.begin(), row.end());
    for (const auto& [c, k] : row) {
      column_.push_back(c);
      source_.push_back(k);
    }
    row_start_.push_back(static_cast<std::int64_t>(column_.size()));
  }
  value_.assign(column_.size(), 0.0);
}

void DirectSolver::factorize(const dealii::SparseMatrix<double>& A) {
  const auto& p = A.get_sparsity_pattern();
  const bool new_pattern = !same_pattern(p);
  if (new_pattern) analyse(p);
  std::vector<double> stored(value_.size());
  std::size_t k = 0;
  for (unsigned r = 0; r < A.m(); ++r)
    for (auto it = A.begin(r); it != A.end(r); ++it) stored[k++] = it->value();
  for (std::size_t i = 0; i < value_.size(); ++i) value_[i] = stored[source_[i]];
  if (new_pattern) { // with the values, so that the strategy can see which diagonal entries are zero
    const auto n = static_cast<std::int64_t>(p.n_rows());
    check(umfpack_dl_symbolic(n, n, row_start_.data(), column_.data(), value_.data(), &symbolic_, control_.data(),
                              nullptr),
          "UMFPACK symbolic analysis");
    ++symbolic_analyses_;
  }
  free_numeric();
  check(umfpack_dl_numeric(row_start_.data(), column_.data(), value_.data(), symbolic_, &numeric_, control_.data(),
                           nullptr),
        "UMFPACK factorisation");
}

// The arrays hold A^T in UMFPACK's compressed columns, so A x = b is the transposed solve.
void DirectSolver::solve(dealii::Vector<double>& b) const {
  if (numeric_ == nullptr) throw std::logic_error("DirectSolver::solve before factorize");
  dealii::Vector<double> rhs = b;
  check(umfpack_dl_solve(UMFPACK_At, row_start_.data(), column_.data(), value_.data(), b.begin(), rhs.begin(), numeric_,
                         control_.data(), nullptr),
        "UMFPACK solve");
}

} // namespace fe_demo::solver
