#include "body/elastic_model.h"

#include "body/fem_model.h"
#include "body/spring_model.h"

namespace defvol {

std::shared_ptr<const ElasticModel> makeElasticModel(
    const LatticeSettings& settings, std::shared_ptr<const LatticeSprings> springs) {
  switch (settings.energy_model) {
    case EnergyModel::kFem:
      return std::make_shared<const FemModel>(settings.dims, settings.spacing, settings.material,
                                              settings.fem);
    case EnergyModel::kSprings:
      break;
  }
  const int masses = settings.dims[0] * settings.dims[1] * settings.dims[2];
  return std::make_shared<const SpringModel>(std::move(springs), settings.springs, masses);
}

std::vector<std::pair<std::string, std::string>> modelParameters(const LatticeSettings& settings) {
  if (settings.energy_model == EnergyModel::kFem)
    return {{"law", toString(settings.fem.law)}};
  return {};
}

}  // namespace defvol
