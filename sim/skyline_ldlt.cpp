#include "sim/skyline_ldlt.h"

#include <algorithm>
#include <cassert>

namespace defvol {

namespace {
// Eigen's dot is vectorized (the compiler may not reorder a plain loop's sum); its order is fixed
// by length and alignment, so results stay bit-identical run to run.
inline double dot(const double* a, const double* b, int n) {
  if (n <= 0)
    return 0.0;
  return Eigen::Map<const Eigen::VectorXd>(a, n).dot(Eigen::Map<const Eigen::VectorXd>(b, n));
}
}  // namespace

void SkylineLdlt::analyzePattern(const Eigen::SparseMatrix<double>& A) {
  assert(A.rows() == A.cols() && A.isCompressed());
  n_ = A.rows();
  first_.assign(n_, 0);
  start_.assign(n_ + 1, 0);
  // Column i of the symmetric A holds row i's lower entries (rows j ≤ i of column i).
  for (Eigen::Index i = 0; i < n_; ++i) {
    int first = static_cast<int>(i);
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, i); it; ++it) {
      if (it.row() <= i)
        first = std::min(first, static_cast<int>(it.row()));
    }
    first_[i] = first;
    start_[i + 1] = start_[i] + static_cast<size_t>(i - first);
  }
  values_.assign(start_[n_], 0.0);
  d_.assign(n_, 0.0);
  work_.assign(n_, 0.0);
}

bool SkylineLdlt::factorize(const Eigen::SparseMatrix<double>& A, double shift) {
  assert(A.rows() == n_);
  for (Eigen::Index i = 0; i < n_; ++i) {
    const int fi = first_[i];
    double* li = values_.data() + start_[i];  // L(i, fi .. i−1)
    std::fill(li, li + (i - fi), 0.0);
    double diag = shift;
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, i); it; ++it) {
      if (it.row() < i)
        li[it.row() - fi] = it.value();
      if (it.row() == i)
        diag += it.value();
    }
    // u_j = L(i,j)·D_j accumulates in li in place of L(i,j) until row i is done.
    for (int j = fi; j < i; ++j) {
      const int fj = first_[j];
      const int k0 = std::max(fi, fj);
      const double* lj = values_.data() + start_[j] - fj;  // lj[k] = L(j, k)
      const double* ui = li - fi;                          // ui[k] = u_k of row i
      li[j - fi] -= dot(ui + k0, lj + k0, j - k0);
    }
    for (int j = fi; j < i; ++j) {
      const double u = li[j - fi];
      const double l = u / d_[j];
      diag -= u * l;
      li[j - fi] = l;
    }
    if (!(diag > 0.0))
      return false;
    d_[i] = diag;
  }
  return true;
}

Eigen::VectorXd SkylineLdlt::solve(const Eigen::VectorXd& b) const {
  assert(b.size() == n_);
  Eigen::VectorXd x = b;
  for (Eigen::Index i = 0; i < n_; ++i) {  // L y = b
    const int fi = first_[i];
    const double* li = values_.data() + start_[i] - fi;
    x[i] -= dot(li + fi, x.data() + fi, static_cast<int>(i) - fi);
  }
  for (Eigen::Index i = 0; i < n_; ++i)
    x[i] /= d_[i];
  for (Eigen::Index i = n_ - 1; i >= 0; --i) {  // Lᵀ x = z
    const int fi = first_[i];
    const double* li = values_.data() + start_[i] - fi;
    const double xi = x[i];
    for (int k = fi; k < i; ++k)
      x[k] -= li[k] * xi;
  }
  return x;
}

}  // namespace defvol
