#include "solve/stability.h"

#include <Spectra/MatOp/SparseCholesky.h>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymEigsShiftSolver.h>
#include <Spectra/SymEigsSolver.h>
#include <Spectra/SymGEigsSolver.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace defvol {

namespace {

using Ldlt =
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>>;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Spectra's shift-invert operator backed by a factorization we already have (σ = 0).
class FactoredInverse {
 public:
  using Scalar = double;
  explicit FactoredInverse(const Ldlt& ldlt, Eigen::Index n) : ldlt_(ldlt), n_(n) {}
  Eigen::Index rows() const { return n_; }
  Eigen::Index cols() const { return n_; }
  void set_shift(const double& sigma) {
    assert(sigma == 0.0);
    (void)sigma;
  }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, n_);
    Eigen::Map<Eigen::VectorXd> y(y_out, n_);
    y = ldlt_.solve(x);
  }

 private:
  const Ldlt& ldlt_;
  Eigen::Index n_;
};

/// Runs a Spectra solver: Spectra reports most failures through info(), but its dense
/// tridiagonal step throws std::runtime_error on non-finite input; either way the eigenpair is
/// unknown, and the library throws nothing.
template <class Solver>
bool computed(Solver& eigs, Spectra::SortRule rule, Eigen::Index iterations, double tolerance) {
  try {
    eigs.init();
    eigs.compute(rule, iterations, tolerance);
  } catch (const std::exception&) {
    return false;
  }
  return eigs.info() == Spectra::CompInfo::Successful;
}

// Lanczos needs a subspace larger than the wanted count and smaller than n; below this size a
// dense eigensolver is cheaper anyway.
constexpr Eigen::Index kDenseBelow = 64;

// λ_min and its unit eigenvector by Lanczos on H itself; false when it does not converge.
bool smallestEigenpair(const Eigen::SparseMatrix<double>& H, double* value,
                       Eigen::VectorXd* vector) {
  const Eigen::Index n = H.rows();
  if (n < kDenseBelow) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig{Eigen::MatrixXd(H)};
    *value = eig.eigenvalues()(0);
    if (vector)
      *vector = eig.eigenvectors().col(0);
    return true;
  }
  Spectra::SparseSymMatProd<double> op(H);
  Spectra::SymEigsSolver<Spectra::SparseSymMatProd<double>> eigs(op, 1,
                                                                 std::min<Eigen::Index>(n, 80));
  if (!computed(eigs, Spectra::SortRule::SmallestAlge, 5000, 1e-10))
    return false;
  *value = eigs.eigenvalues()(0);
  if (vector)
    *vector = eigs.eigenvectors().col(0).normalized();
  return true;
}

}  // namespace

double smallestEigenvalue(const Eigen::SparseMatrix<double>& H) {
  if (H.rows() == 0)
    return kNaN;
  double value = kNaN;
  return smallestEigenpair(H, &value, nullptr) ? value : kNaN;
}

bool bucklingMode(const Eigen::SparseMatrix<double>& H, const Eigen::SparseMatrix<double>& K,
                  Eigen::VectorXd* mode) {
  const Eigen::Index n = H.rows();
  if (n < kDenseBelow) {
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig{Eigen::MatrixXd(H),
                                                                  Eigen::MatrixXd(K)};
    if (eig.info() != Eigen::Success || !(eig.eigenvalues()(0) < 0.0))
      return false;
    *mode = eig.eigenvectors().col(0).normalized();
    return true;
  }
  using Op = Spectra::SparseSymMatProd<double>;
  using BOp = Spectra::SparseCholesky<double>;
  Op op(H);
  BOp bop(K);
  if (bop.info() != Spectra::CompInfo::Successful)
    return false;
  Spectra::SymGEigsSolver<Op, BOp, Spectra::GEigsMode::Cholesky> eigs(
      op, bop, 1, std::min<Eigen::Index>(n, 40));
  if (!computed(eigs, Spectra::SortRule::SmallestAlge, 2000, 1e-8) ||
      !(eigs.eigenvalues()(0) < 0.0))
    return false;
  *mode = eigs.eigenvectors().col(0).normalized();
  return true;
}

StabilityReport analyzeStability(const Eigen::SparseMatrix<double>& H,
                                 bool compute_min_eigenvalue) {
  StabilityReport r;
  r.min_eigenvalue = kNaN;
  const Eigen::Index n = H.rows();
  if (n == 0) {
    r.stable = true;
    return r;
  }
  Ldlt ldlt(H);
  const Eigen::VectorXd D = ldlt.vectorD();
  for (Eigen::Index i = 0; i < D.size(); ++i) {
    if (!(D(i) > 0.0))
      ++r.negative_pivots;
  }
  r.stable = ldlt.info() == Eigen::Success && r.negative_pivots == 0;

  if (!r.stable) {
    // The factorization's own negative-curvature direction (Lᵀ y = e_i) is useless here: without
    // pivoting, an indefinite H gives pivots of 1e19 and a y dominated by round-off. Lanczos
    // gives the most negative eigenpair reliably.
    double value = kNaN;
    Eigen::VectorXd vector;
    if (smallestEigenpair(H, &value, &vector) && value < 0.0) {
      r.direction = vector;
      r.curvature = value;
      r.min_eigenvalue = value;
    }
  }
  if (compute_min_eigenvalue && std::isnan(r.min_eigenvalue)) {
    if (r.stable && n >= kDenseBelow) {
      FactoredInverse op(ldlt, n);
      Spectra::SymEigsShiftSolver<FactoredInverse> eigs(op, 1, std::min<Eigen::Index>(n, 30), 0.0);
      if (computed(eigs, Spectra::SortRule::LargestMagn, 1000, 1e-10))
        r.min_eigenvalue = eigs.eigenvalues()(0);
    } else {
      r.min_eigenvalue = smallestEigenvalue(H);
    }
  }
  return r;
}

}  // namespace defvol
