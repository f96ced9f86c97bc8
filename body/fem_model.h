#pragma once
// Finite elements over the lattice's hull with a hyperelastic law (docs/model.md "Finite
// elements") as the body's elastic model: the energy of the solid the lattice draws. Strain is
// the signed principal Green–Lagrange strain at each mass.
#include <memory>

#include "body/elastic_model.h"
#include "body/fem_mesh.h"
#include "body/hyperelastic_law.h"
#include "body/lattice.h"
#include "body/material.h"

namespace defvol {

class FemModel final : public ElasticModel {
 public:
  /// The elements FemSettings names over a lattice of these dims and spacing.
  FemModel(const std::array<int, 3>& dims, const std::array<double, 3>& spacing,
           const Material& material, const FemSettings& settings);

  const FemMesh& mesh() const { return *mesh_; }

  double energy(const Points& X) const override;
  double addEnergyAndGradient(const Points& X, Points& G) const override;
  void couplings(const std::function<void(int p, int q)>& couple) const override;
  std::unique_ptr<HessianAssembly> hessianAssembly(
      const std::function<BlockSlot(int p, int q)>& slot,
      const std::vector<bool>& fixed) const override;

  /// The principal Green–Lagrange strain of largest magnitude at each mass (femMassStrain).
  Eigen::VectorXd massStrain(const Points& X) const override;
  double maxStrain(const Points& X) const override;
  const char* strainName() const override { return "Green-Lagrange strain"; }
  std::string summary() const override;

 private:
  std::shared_ptr<const FemMesh> mesh_;
  Material material_;
  FemSettings settings_;
};

}  // namespace defvol
