#pragma once
// The Hessian restricted to the free masses, assembled into a sparsity pattern that is computed
// once per lattice and set of fixed masses (libigl's *_precomputation / *_solve split): the
// solvers reuse the pattern, and with it the symbolic factorization, across iterations and solves.

#include <Eigen/SparseCore>
#include <vector>

#include "body/energy.h"
#include "body/lattice.h"

namespace defvol {

class ReducedHessian {
 public:
  ///   fixed  #N flags, true for a mass whose position is prescribed
  ReducedHessian(const Lattice& lattice, const std::vector<bool>& fixed);

  /// Number of free degrees of freedom, 3 × free masses.
  int size() const { return 3 * static_cast<int>(free_masses_.size()); }
  /// Free DOF of (mass, axis) is 3·freeIndex(mass) + axis; −1 for a fixed mass.
  int freeIndex(int mass) const { return free_index_[mass]; }
  const std::vector<int>& freeMasses() const { return free_masses_; }
  const std::vector<bool>& fixed() const { return fixed_; }

  /// The pattern, values zero: copy it once, then assemble into the copy repeatedly.
  const Eigen::SparseMatrix<double>& pattern() const { return pattern_; }

  /// Fills H (which must have pattern()'s structure) with ∂²E/∂x_free², both triangles.
  ///   X  #N by 3 positions inside the energy's domain
  ///   model  exact, or one of the semidefinite models (see HessianModel)
  void assemble(const Lattice& lattice, const Positions& X, HessianModel model,
                Eigen::SparseMatrix<double>& H) const;

  /// Gathers the free rows of G (#N by 3) into a vector of size().
  Eigen::VectorXd gather(const Positions& G) const;
  /// Adds step (size()) to the free rows of X (#N by 3).
  void scatterAdd(const Eigen::VectorXd& step, double alpha, Positions& X) const;

 private:
  // Where the 3×3 block (I, J) of two free masses starts in the CSC value array, and the
  // distance between its columns. Fixed or absent pairs have start −1.
  struct BlockSlot {
    int start = -1;
    int column_stride = 0;
  };
  std::vector<bool> fixed_;
  std::vector<int> free_index_;
  std::vector<int> free_masses_;
  Eigen::SparseMatrix<double> pattern_;
  std::vector<BlockSlot> straight_slots_;  // 4 per straight spring: (p,p) (p,q) (q,p) (q,q)
  std::vector<BlockSlot> angular_slots_;   // 9 per angular spring over (p, a, b)²
  std::vector<BlockSlot> element_slots_;   // n² per finite element over its nodes², row-major
  std::vector<int> element_slot_offset_;   // #E + 1 into element_slots_

  void assembleSprings(const Lattice& lattice, const Positions& X, HessianModel model,
                       double* values) const;
  void assembleElements(const Lattice& lattice, const Positions& X, HessianModel model,
                        double* values) const;
};

/// Sparse 3N by 3N Hessian ∂²E/∂X², DOF 3·mass + axis, both triangles stored.
///   X  #N by 3 positions, inside the domain
Eigen::SparseMatrix<double> hessian(const Lattice& lattice, const Positions& X,
                                    HessianModel model = HessianModel::kExact);

}  // namespace defvol
