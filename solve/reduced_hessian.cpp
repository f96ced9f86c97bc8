#include "solve/reduced_hessian.h"

#include <algorithm>
#include <cassert>

#include "body/fem_energy.h"
#include "body/spring_terms.h"

namespace defvol {

using Eigen::Matrix3d;
using Eigen::Vector3d;

ReducedHessian::ReducedHessian(const Lattice& lattice, const std::vector<bool>& fixed)
    : fixed_(fixed), free_index_(lattice.massCount(), -1) {
  assert(static_cast<int>(fixed.size()) == lattice.massCount());
  for (int m = 0; m < lattice.massCount(); ++m) {
    if (fixed[m])
      continue;
    free_index_[m] = static_cast<int>(free_masses_.size());
    free_masses_.push_back(m);
  }

  // Block structure: a 3×3 block for every pair of free masses that share a spring, built
  // straight into CSC arrays (a triplet list of the same pattern took 15 ms for the 21×3×3 pipe).
  const int F = static_cast<int>(free_masses_.size());
  std::vector<std::vector<int>> rows_of(F);  // block rows I of block column J
  auto couple = [&](int p, int q) {
    const int I = free_index_[p], J = free_index_[q];
    if (I >= 0 && J >= 0)
      rows_of[J].push_back(I);
  };
  const FemMesh* fem = lattice.fem();
  if (fem) {
    for (int e = 0; e < fem->elementCount(); ++e) {
      const int* nodes = fem->nodesOf(e);
      const int n = fem->typeOf(e).node_count;
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b)
          couple(nodes[a], nodes[b]);
    }
  } else {
    for (const auto& s : lattice.straightSprings()) {
      couple(s.p, s.p), couple(s.p, s.q), couple(s.q, s.p), couple(s.q, s.q);
    }
    for (const auto& s : lattice.angularSprings()) {
      const int m[3] = {s.p, s.a, s.b};
      for (int x : m)
        for (int y : m)
          couple(x, y);
    }
  }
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

  auto slot = [&](int p, int q) {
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
  if (fem) {
    element_slot_offset_.push_back(0);
    for (int e = 0; e < fem->elementCount(); ++e) {
      const int* nodes = fem->nodesOf(e);
      const int n = fem->typeOf(e).node_count;
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b)
          element_slots_.push_back(slot(nodes[a], nodes[b]));
      element_slot_offset_.push_back(static_cast<int>(element_slots_.size()));
    }
    return;
  }
  for (const auto& s : lattice.straightSprings()) {
    straight_slots_.push_back(slot(s.p, s.p));
    straight_slots_.push_back(slot(s.p, s.q));
    straight_slots_.push_back(slot(s.q, s.p));
    straight_slots_.push_back(slot(s.q, s.q));
  }
  for (const auto& s : lattice.angularSprings()) {
    const int m[3] = {s.p, s.a, s.b};
    for (int x : m)
      for (int y : m)
        angular_slots_.push_back(slot(x, y));
  }
}

namespace {
template <typename Slot, typename M>
inline void addBlock(double* values, const Slot& slot, const M& block) {
  if (slot.start < 0)
    return;
  for (int c = 0; c < 3; ++c) {
    double* col = values + slot.start + c * slot.column_stride;
    for (int r = 0; r < 3; ++r)
      col[r] += block(r, c);
  }
}
}  // namespace

void ReducedHessian::assemble(const Lattice& lattice, const Positions& X, HessianModel model,
                              Eigen::SparseMatrix<double>& H) const {
  assert(H.nonZeros() == pattern_.nonZeros());
  double* values = H.valuePtr();
  std::fill(values, values + H.nonZeros(), 0.0);
  if (lattice.fem())
    assembleElements(lattice, X, model, values);
  else
    assembleSprings(lattice, X, model, values);
}

void ReducedHessian::assembleElements(const Lattice& lattice, const Positions& X,
                                      HessianModel model, double* values) const {
  const FemMesh& fem = *lattice.fem();
  FemElementMatrix K;
  for (int e = 0; e < fem.elementCount(); ++e) {
    const int* nodes = fem.nodesOf(e);
    const int n = fem.typeOf(e).node_count;
    bool any_free = false;
    for (int a = 0; a < n && !any_free; ++a)
      any_free = !fixed_[nodes[a]];
    if (!any_free)
      continue;
    femElementHessian(lattice, e, X, model, K);
    const BlockSlot* slots = &element_slots_[element_slot_offset_[e]];
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {
        const BlockSlot& slot = slots[a * n + b];
        if (slot.start < 0)
          continue;
        for (int k = 0; k < 3; ++k) {
          double* col = values + slot.start + k * slot.column_stride;
          for (int i = 0; i < 3; ++i)
            col[i] += K.at(a, i, b, k);
        }
      }
  }
}

void ReducedHessian::assembleSprings(const Lattice& lattice, const Positions& X, HessianModel model,
                                     double* values) const {
  Matrix3d h;
  const auto& straight = lattice.straightSprings();
  for (size_t i = 0; i < straight.size(); ++i) {
    const auto& s = straight[i];
    const BlockSlot* slots = &straight_slots_[4 * i];
    if (slots[0].start < 0 && slots[3].start < 0)
      continue;
    const Vector3d d = X.row(s.q) - X.row(s.p);
    detail::straightTerm(d, s.rest, s.k, nullptr, &h, model != HessianModel::kExact);
    addBlock(values, slots[0], h);
    addBlock(values, slots[1], -h);
    addBlock(values, slots[2], -h);
    addBlock(values, slots[3], h);
  }

  const double zeta = lattice.zeta();
  const bool smooth = lattice.smoothExtraBending();
  const auto& angular = lattice.angularSprings();
  detail::Matrix6d h6;
  for (size_t i = 0; i < angular.size(); ++i) {
    const auto& s = angular[i];
    const BlockSlot* slots = &angular_slots_[9 * i];
    if (fixed_[s.p] && fixed_[s.a] && fixed_[s.b])
      continue;
    const Vector3d u = X.row(s.a) - X.row(s.p);
    const Vector3d v = X.row(s.b) - X.row(s.p);
    detail::angularTerm(u, v, s.k, s.k_extra, zeta, smooth, nullptr, &h6, model);
    const auto huu = h6.topLeftCorner<3, 3>();
    const auto huv = h6.topRightCorner<3, 3>();
    const auto hvu = h6.bottomLeftCorner<3, 3>();
    const auto hvv = h6.bottomRightCorner<3, 3>();
    // Masses (p, a, b) with u = x_a − x_p, v = x_b − x_p: the 9×9 Hessian is Bᵀ H6 B.
    const Matrix3d hpa = -(huu + hvu), hpb = -(huv + hvv);
    addBlock(values, slots[0], huu + huv + hvu + hvv);  // (p, p)
    addBlock(values, slots[1], hpa);                    // (p, a)
    addBlock(values, slots[2], hpb);                    // (p, b)
    addBlock(values, slots[3], hpa.transpose());        // (a, p)
    addBlock(values, slots[4], huu);                    // (a, a)
    addBlock(values, slots[5], huv);                    // (a, b)
    addBlock(values, slots[6], hpb.transpose());        // (b, p)
    addBlock(values, slots[7], hvu);                    // (b, a)
    addBlock(values, slots[8], hvv);                    // (b, b)
  }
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
  h.assemble(lattice, X, model, out);
  return out;
}

}  // namespace defvol
