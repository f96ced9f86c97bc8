#include "body/fem_model.h"

#include "body/fem_energy.h"

namespace defvol {

FemModel::FemModel(const std::array<int, 3>& dims, const std::array<double, 3>& spacing,
                   const Material& material, const FemSettings& settings)
    : mesh_(std::make_shared<const FemMesh>(FemMesh::build(dims, spacing, settings.element))),
      material_(material),
      settings_(settings) {}

double FemModel::energy(const Points& X) const {
  return femEnergy(*mesh_, settings_.law, material_, X);
}

double FemModel::addEnergyAndGradient(const Points& X, Points& G) const {
  return femAddEnergyAndGradient(*mesh_, settings_.law, material_, X, G);
}

void FemModel::couplings(const std::function<void(int p, int q)>& couple) const {
  for (int e = 0; e < mesh_->elementCount(); ++e) {
    const int* nodes = mesh_->nodesOf(e);
    const int n = mesh_->typeOf(e).node_count;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        couple(nodes[a], nodes[b]);
  }
}

namespace {

/// The elements' blocks, each element's n² slots looked up once.
class FemHessian final : public HessianAssembly {
 public:
  FemHessian(std::shared_ptr<const FemMesh> mesh, const Material& material, FemLaw law,
             const std::function<BlockSlot(int, int)>& slot, const std::vector<bool>& fixed)
      : mesh_(std::move(mesh)), material_(material), law_(law), fixed_(fixed) {
    offset_.push_back(0);
    for (int e = 0; e < mesh_->elementCount(); ++e) {
      const int* nodes = mesh_->nodesOf(e);
      const int n = mesh_->typeOf(e).node_count;
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b)
          slots_.push_back(slot(nodes[a], nodes[b]));
      offset_.push_back(static_cast<int>(slots_.size()));
    }
  }

  void add(const Points& X, HessianModel model, double* values) const override {
    FemElementMatrix K;
    for (int e = 0; e < mesh_->elementCount(); ++e) {
      const int* nodes = mesh_->nodesOf(e);
      const int n = mesh_->typeOf(e).node_count;
      bool any_free = false;
      for (int a = 0; a < n && !any_free; ++a)
        any_free = !fixed_[nodes[a]];
      if (!any_free)
        continue;
      femElementHessian(*mesh_, law_, material_, e, X, model, K);
      addElement(K, &slots_[offset_[e]], values);
    }
  }

 private:
  std::shared_ptr<const FemMesh> mesh_;
  Material material_;
  FemLaw law_;
  std::vector<bool> fixed_;
  std::vector<BlockSlot> slots_;  // n² per element over its nodes², row-major
  std::vector<int> offset_;       // #E + 1 into slots_

  static void addElement(const FemElementMatrix& K, const BlockSlot* slots, double* values) {
    const int n = K.n;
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
};

}  // namespace

std::unique_ptr<HessianAssembly> FemModel::hessianAssembly(
    const std::function<BlockSlot(int p, int q)>& slot, const std::vector<bool>& fixed) const {
  return std::make_unique<FemHessian>(mesh_, material_, settings_.law, slot, fixed);
}

Eigen::VectorXd FemModel::massStrain(const Points& X) const {
  return femMassStrain(*mesh_, X);
}

double FemModel::maxStrain(const Points& X) const {
  return femMassStrain(*mesh_, X).cwiseAbs().maxCoeff();
}

std::string FemModel::summary() const {
  return "finite elements (" + std::to_string(mesh_->elementCount()) + " " +
         toString(settings_.element) + " elements), law " + toString(settings_.law);
}

}  // namespace defvol
