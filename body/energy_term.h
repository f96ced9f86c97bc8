#pragma once
// One additive part of the body's energy E(X) = Σ terms: the elastic model (springs or finite
// elements, elastic_model.h) today; gravity or a contact barrier next, each one more type and one
// more line where Lattice::create assembles the terms. A term is immutable and thread-safe: its
// functions are pure in the positions.
#include <functional>
#include <memory>
#include <vector>

#include "geometry/points.h"

namespace defvol {

/// Which second-derivative matrix to assemble. The two modified ones make every term's pieces
/// (a spring, an element) positive semidefinite before summing, so their sum is a descent model
/// for Newton's method.
enum class HessianModel {
  kExact,
  /// Each spring's Hessian with its negative eigenvalues clamped to zero (the closest
  /// semidefinite matrix).
  kEigenClamped,
  /// Straight springs clamped as above (one scalar: their transverse stiffness under
  /// compression); angular springs as g''(c)∇c∇cᵀ, the Gauss–Newton part of
  /// g''∇c∇cᵀ + g'∇²c with the indefinite curvature of cos θ dropped. Semidefinite because
  /// g'' > 0 everywhere in the domain, and no eigensolver per spring (measured on the benchmark:
  /// the same Newton iteration counts as kEigenClamped, a fraction of the assembly time).
  kGaussNewton,
};
const char* toString(HessianModel model);

/// Where the 3×3 block (p, q) of a Hessian starts in a column-major sparse value array, and the
/// distance between its columns; start −1 when the block is not stored (a fixed mass).
struct BlockSlot {
  int start = -1;
  int column_stride = 0;
};

/// Adds a 3×3 block into the values at slot (nothing for an unstored slot).
template <typename M>
inline void addBlock(double* values, const BlockSlot& slot, const M& block) {
  if (slot.start < 0)
    return;
  for (int c = 0; c < 3; ++c) {
    double* col = values + slot.start + c * slot.column_stride;
    for (int r = 0; r < 3; ++r)
      col[r] += block(r, c);
  }
}

/// A term's Hessian assembly into one sparsity pattern, made once per pattern so that the slot of
/// every block is looked up once (libigl's *_precomputation split), not per assembly.
class HessianAssembly {
 public:
  virtual ~HessianAssembly() = default;
  /// Adds the term's ∂²E/∂X² restricted to the pattern's free masses into values.
  ///   X  #N by 3 positions inside the energy's domain
  virtual void add(const Points& X, HessianModel model, double* values) const = 0;
};

class EnergyTerm {
 public:
  virtual ~EnergyTerm() = default;

  /// The term's energy [J]; +∞ outside its domain.
  ///   X  #N by 3 positions
  virtual double energy(const Points& X) const = 0;
  /// Adds ∂E/∂X (#N by 3) into G and returns the energy; when that is +∞, G is unspecified.
  virtual double addEnergyAndGradient(const Points& X, Points& G) const = 0;

  /// Calls couple(p, q) for every ordered pair of masses (p = q included) whose 3×3 block of
  /// the Hessian the term can make non-zero: the sparsity pattern's share of this term.
  virtual void couplings(const std::function<void(int p, int q)>& couple) const = 0;
  /// The term's Hessian assembly into a pattern holding its couplings.
  ///   slot   where block (p, q) lands in the pattern's value array
  ///   fixed  #N flags, true for a mass whose position is prescribed (its blocks are unstored)
  virtual std::unique_ptr<HessianAssembly> hessianAssembly(
      const std::function<BlockSlot(int p, int q)>& slot, const std::vector<bool>& fixed) const = 0;
};

}  // namespace defvol
