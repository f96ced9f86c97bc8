#include "solve/reduced_hessian.h"

#include <algorithm>
#include <cassert>

namespace defvol {

ReducedHessian::ReducedHessian(const Lattice& lattice, const std::vector<bool>& fixed)
    : fixed_(fixed), free_index_(lattice.massCount(), -1) {
  assert(static_cast<int>(fixed.size()) == lattice.massCount());
  for (int m = 0; m < lattice.massCount(); ++m) {
    if (fixed[m])
      continue;
    free_index_[m] = static_cast<int>(free_masses_.size());
    free_masses_.push_back(m);
  }

  // Block structure: a 3×3 block for every pair of free masses that a term couples, built
  // straight into CSC arrays (a triplet list of the same pattern took 15 ms for the 21×3×3 pipe).
  const int F = static_cast<int>(free_masses_.size());
  std::vector<std::vector<int>> rows_of(F);  // block rows I of block column J
  const auto couple = [&](int p, int q) {
    const int I = free_index_[p], J = free_index_[q];
    if (I >= 0 && J >= 0)
      rows_of[J].push_back(I);
  };
  for (const auto& term : lattice.energyTerms())
    term->couplings(couple);
  std::vector<int> outer(3 * F + 1, 0);
  for (int J = 0; J < F; ++J) {
    auto& r = rows_of[J];
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
    for (int c = 0; c < 3; ++c)
      outer[3 * J + c + 1] = outer[3 * J + c] + 3 * static_cast<int>(r.size());
  }
  const int nnz = outer.back();
  std::vector<int> inner(nnz);
  for (int J = 0; J < F; ++J)
    for (int c = 0; c < 3; ++c) {
      int k = outer[3 * J + c];
      for (int I : rows_of[J])
        for (int r = 0; r < 3; ++r)
          inner[k++] = 3 * I + r;
    }
  std::vector<double> zeros(nnz, 0.0);
  pattern_ = Eigen::Map<const Eigen::SparseMatrix<double>>(size(), size(), nnz, outer.data(),
                                                           inner.data(), zeros.data());

  const auto slot = [&](int p, int q) {
    BlockSlot s;
    const int I = free_index_[p], J = free_index_[q];
    if (I < 0 || J < 0)
      return s;
    const auto& r = rows_of[J];
    const int rank = static_cast<int>(std::lower_bound(r.begin(), r.end(), I) - r.begin());
    assert(rank < static_cast<int>(r.size()) && r[rank] == I);
    s.start = outer[3 * J] + 3 * rank;
    s.column_stride = 3 * static_cast<int>(r.size());
    return s;
  };
  for (const auto& term : lattice.energyTerms())
    assemblies_.push_back(term->hessianAssembly(slot, fixed_));
}

void ReducedHessian::assemble(const Positions& X, HessianModel model,
                              Eigen::SparseMatrix<double>& H) const {
  assert(H.nonZeros() == pattern_.nonZeros());
  double* values = H.valuePtr();
  std::fill(values, values + H.nonZeros(), 0.0);
  for (const auto& a : assemblies_)
    a->add(X, model, values);
}

Eigen::VectorXd ReducedHessian::gather(const Positions& G) const {
  Eigen::VectorXd out(size());
  for (size_t i = 0; i < free_masses_.size(); ++i)
    out.segment<3>(3 * i) = G.row(free_masses_[i]);
  return out;
}

void ReducedHessian::scatterAdd(const Eigen::VectorXd& step, double alpha, Positions& X) const {
  assert(step.size() == size());
  for (size_t i = 0; i < free_masses_.size(); ++i)
    X.row(free_masses_[i]) += alpha * step.segment<3>(3 * i).transpose();
}

Eigen::SparseMatrix<double> hessian(const Lattice& lattice, const Positions& X,
                                    HessianModel model) {
  ReducedHessian h(lattice, std::vector<bool>(lattice.massCount(), false));
  Eigen::SparseMatrix<double> out = h.pattern();
  h.assemble(X, model, out);
  return out;
}

}  // namespace defvol
