#pragma once
// LDLᵀ of a symmetric positive definite sparse matrix stored by its envelope: column j of L
// holds the dense segment from the diagonal down to its last non-zero row.
//
// Why not Eigen's SimplicialLDLT: the lattice Hessian in the lattice's index order (docs/model.md)
// is banded (half-bandwidth 3·ny·nz + 2 unknowns: 29 for the 3×3 pipe), so the envelope has no fill
// worth tracking, and the dense column segments make every update a contiguous axpy. Measured on
// the 21×3×3 pipe: see defvol_microbench BM_Factorization. It also stops at the first non-positive
// pivot, which is all the Newton solver needs to know about an indefinite Hessian.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

namespace defvol {

class SkylineLdlt {
 public:
  /// The envelope of A's pattern (both triangles stored, symmetric). Once per pattern.
  void analyzePattern(const Eigen::SparseMatrix<double>& A);
  /// Factorizes A + shift·I (A with the analyzed pattern). Returns false at the first pivot
  /// ≤ 0 (A + shift·I is not positive definite); the factorization is then unusable.
  bool factorize(const Eigen::SparseMatrix<double>& A, double shift = 0.0);
  /// x = A⁻¹ b, after a successful factorize.
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  Eigen::Index rows() const { return n_; }
  /// Stored entries of L (the envelope), for reports and benchmarks.
  size_t envelopeSize() const { return values_.size(); }

 private:
  Eigen::Index n_ = 0;
  std::vector<int> last_;       // last row of column j's segment (non-decreasing)
  std::vector<size_t> start_;   // offset of L(j+1, j) in values_
  std::vector<double> values_;  // strictly lower columns, dense segments
  std::vector<double> d_;
};

}  // namespace defvol
