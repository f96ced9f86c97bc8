#pragma once
// The paper's spring energy (§2.2, Eq. 7, 10, 11; docs/model.md "The lattice") as the body's
// elastic model: straight springs along the lattice's axes and angular springs between them,
// with the variants SpringSettings names. Strain is the springs' (l − l0)/l0.
#include <memory>

#include "body/elastic_model.h"
#include "body/lattice.h"

namespace defvol {

class SpringModel final : public ElasticModel {
 public:
  ///   springs   the lattice's, shared (immutable)
  ///   settings  validated (SpringSettings::validate)
  SpringModel(std::shared_ptr<const LatticeSprings> springs, const SpringSettings& settings,
              int mass_count);

  double energy(const Points& X) const override;
  double addEnergyAndGradient(const Points& X, Points& G) const override;
  void couplings(const std::function<void(int p, int q)>& couple) const override;
  std::unique_ptr<HessianAssembly> hessianAssembly(
      const std::function<BlockSlot(int p, int q)>& slot,
      const std::vector<bool>& fixed) const override;

  /// Of the straight springs at each mass, the one with the largest |l − l0| / l0, signed.
  Eigen::VectorXd massStrain(const Points& X) const override;
  /// max |l − l0| / l0 over the straight springs.
  double maxStrain(const Points& X) const override;
  const char* strainName() const override { return "strain (l - l0) / l0"; }
  std::string summary() const override;

 private:
  std::shared_ptr<const LatticeSprings> springs_;
  SpringSettings settings_;
  int mass_count_;
};

}  // namespace defvol
