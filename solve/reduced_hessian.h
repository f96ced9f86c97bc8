#pragma once
// The Hessian restricted to the free masses, assembled into a sparsity pattern that is computed
// once per lattice and set of fixed masses (libigl's *_precomputation / *_solve split): the
// solvers reuse the pattern, and with it the symbolic factorization, across iterations and solves.

#include <Eigen/SparseCore>
#include <memory>
#include <vector>

#include "body/energy_term.h"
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

  /// Fills H (which must have pattern()'s structure) with ∂²E/∂x_free², both triangles: every
  /// energy term's share, assembled in the order of the lattice's terms.
  ///   X  #N by 3 positions inside the energy's domain
  ///   model  exact, or one of the semidefinite models (see HessianModel)
  void assemble(const Positions& X, HessianModel model, Eigen::SparseMatrix<double>& H) const;

  /// Gathers the free rows of G (#N by 3) into a vector of size().
  Eigen::VectorXd gather(const Positions& G) const;
  /// Adds step (size()) to the free rows of X (#N by 3).
  void scatterAdd(const Eigen::VectorXd& step, double alpha, Positions& X) const;

 private:
  std::vector<bool> fixed_;
  std::vector<int> free_index_;
  std::vector<int> free_masses_;
  Eigen::SparseMatrix<double> pattern_;
  // One per energy term, in the lattice's order; shared by copies (immutable).
  std::vector<std::shared_ptr<const HessianAssembly>> assemblies_;
};

/// Sparse 3N by 3N Hessian ∂²E/∂X², DOF 3·mass + axis, both triangles stored.
///   X  #N by 3 positions, inside the domain
Eigen::SparseMatrix<double> hessian(const Lattice& lattice, const Positions& X,
                                    HessianModel model = HessianModel::kExact);

}  // namespace defvol
