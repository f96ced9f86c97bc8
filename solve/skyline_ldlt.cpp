#include "solve/skyline_ldlt.h"

#include <algorithm>
#include <cassert>

#include "core/wide_simd.h"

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

namespace {

// Right-looking: eliminating column j subtracts u_k u_i / d_j from every (i, k), j < k ≤ i,
// u = the column before division. Each update is an axpy over contiguous rows (no reduction,
// so the compiler vectorizes it, and DEFVOL_WIDE_SIMD widens it without changing a bit); columns
// k go two at a time so each u_i is loaded once.
DEFVOL_WIDE_SIMD bool eliminate(std::vector<double>& values_, const std::vector<size_t>& start_,
                                const std::vector<int>& last_, std::vector<double>& d_,
                                Eigen::Index n_) {
  for (Eigen::Index j = 0; j < n_; ++j) {
    const double dj = d_[j];
    if (!(dj > 0.0))
      return false;
    const double* uj = values_.data() + start_[j] - (j + 1);  // uj[i], j < i ≤ last_[j]
    const int last = last_[j];
    int k = static_cast<int>(j) + 1;
    for (; k + 1 <= last; k += 2) {
      const double l0 = uj[k] / dj, l1 = uj[k + 1] / dj;
      d_[k] -= l0 * uj[k];
      d_[k + 1] -= l1 * uj[k + 1];
      double* u0 = values_.data() + start_[k] - (k + 1);
      double* u1 = values_.data() + start_[k + 1] - (k + 2);
      u0[k + 1] -= l0 * uj[k + 1];
      for (int i = k + 2; i <= last; ++i) {
        const double u = uj[i];
        u0[i] -= l0 * u;
        u1[i] -= l1 * u;
      }
    }
    if (k <= last) {
      const double l0 = uj[k] / dj;
      d_[k] -= l0 * uj[k];
    }
    double* lj = values_.data() + start_[j] - (j + 1);
    for (int i = static_cast<int>(j) + 1; i <= last; ++i)
      lj[i] /= dj;
  }
  return true;
}

}  // namespace

bool SkylineLdlt::factorize(const Eigen::SparseMatrix<double>& A, double shift) {
  assert(A.rows() == n_);
  for (Eigen::Index j = 0; j < n_; ++j) {  // copy A's lower columns, zeros in the gaps
    double* col = values_.data() + start_[j] - (j + 1);  // col[i] = entry (i, j), i > j
    d_[j] = shift;
    Eigen::Index next = j + 1;
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it) {
      const Eigen::Index i = it.row();
      if (i == j)
        d_[j] += it.value();
      if (i <= j)
        continue;
      while (next < i)
        col[next++] = 0.0;
      col[i] = it.value();
      next = i + 1;
    }
    while (next <= last_[j])
      col[next++] = 0.0;
  }
  return eliminate(values_, start_, last_, d_, n_);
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
