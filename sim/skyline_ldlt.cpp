#include "sim/skyline_ldlt.h"

#include <algorithm>
#include <cassert>

namespace defvol {

void SkylineLdlt::analyzePattern(const Eigen::SparseMatrix<double>& A) {
  assert(A.rows() == A.cols() && A.isCompressed());
  n_ = A.rows();
  last_.assign(n_, 0);
  start_.assign(n_ + 1, 0);
  // Column j of L spans rows j+1 .. last_[j]. Elimination of column j fills rows up to its last
  // entry in every later column it touches, so the envelope is made non-decreasing: then it
  // holds all the fill.
  int running = 0;
  for (Eigen::Index j = 0; j < n_; ++j) {
    int last = static_cast<int>(j);
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it) {
      last = std::max(last, static_cast<int>(it.row()));
    }
    running = std::max(running, last);
    last_[j] = running;
    start_[j + 1] = start_[j] + static_cast<size_t>(running - j);
  }
  values_.assign(start_[n_], 0.0);
  d_.assign(n_, 0.0);
}

bool SkylineLdlt::factorize(const Eigen::SparseMatrix<double>& A, double shift) {
  assert(A.rows() == n_);
  std::fill(values_.begin(), values_.end(), 0.0);
  for (Eigen::Index j = 0; j < n_; ++j) {
    double* col = values_.data() + start_[j] - (j + 1);  // col[i] = entry (i, j), i > j
    d_[j] = shift;
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it) {
      if (it.row() > j)
        col[it.row()] = it.value();
      if (it.row() == j)
        d_[j] += it.value();
    }
  }
  // Right-looking: eliminating column j subtracts u_k u_i / d_j from every (i, k), j < k ≤ i,
  // u = the column before division. Each update is an axpy over contiguous rows (no reduction),
  // which the compiler vectorizes as it stands.
  for (Eigen::Index j = 0; j < n_; ++j) {
    const double dj = d_[j];
    if (!(dj > 0.0))
      return false;
    double* uj = values_.data() + start_[j] - (j + 1);  // uj[i], j < i ≤ last_[j]
    const int last = last_[j];
    for (int k = static_cast<int>(j) + 1; k <= last; ++k) {
      const double lkj = uj[k] / dj;
      d_[k] -= lkj * uj[k];
      double* uk = values_.data() + start_[k] - (k + 1);
      for (int i = k + 1; i <= last; ++i)
        uk[i] -= lkj * uj[i];
    }
    for (int i = static_cast<int>(j) + 1; i <= last; ++i)
      uj[i] /= dj;
  }
  return true;
}

Eigen::VectorXd SkylineLdlt::solve(const Eigen::VectorXd& b) const {
  assert(b.size() == n_);
  Eigen::VectorXd x = b;
  for (Eigen::Index j = 0; j < n_; ++j) {  // L y = b, column by column
    const double* lj = values_.data() + start_[j] - (j + 1);
    const double xj = x[j];
    for (int i = static_cast<int>(j) + 1; i <= last_[j]; ++i)
      x[i] -= lj[i] * xj;
  }
  for (Eigen::Index i = 0; i < n_; ++i)
    x[i] /= d_[i];
  for (Eigen::Index j = n_ - 1; j >= 0; --j) {  // Lᵀ x = z
    const double* lj = values_.data() + start_[j] - (j + 1);
    double t = x[j];
    for (int i = static_cast<int>(j) + 1; i <= last_[j]; ++i)
      t -= lj[i] * x[i];
    x[j] = t;
  }
  return x;
}

}  // namespace defvol
