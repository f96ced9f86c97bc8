#pragma once
// The body's elasticity: the energy term that the material itself contributes, and its measure of
// strain (the elastic limit and the renderer's colours read it). One implementation per model —
// the springs of the paper (spring_model.h) and the finite elements (fem_model.h) — made from
// the lattice's settings by makeElasticModel, the one place that looks at the model's kind.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "body/energy_term.h"

namespace defvol {

struct LatticeSettings;
struct LatticeSprings;

class ElasticModel : public EnergyTerm {
 public:
  /// Signed strain at each mass (#N; negative: compressed), in the model's own measure; the
  /// largest |value| is maxStrain. Non-finite positions give +∞ where they touch.
  ///   X  #N by 3 positions
  virtual Eigen::VectorXd massStrain(const Points& X) const = 0;
  /// The largest |strain| over the body (the elastic limit's measure); +∞ for a shape with
  /// non-finite positions.
  virtual double maxStrain(const Points& X) const = 0;
  /// What massStrain measures, for a legend: "strain (l - l0) / l0".
  virtual const char* strainName() const = 0;
  /// The model in words for a report line: "springs (default)", "finite elements (10 quadratic
  /// elements), law neo-hookean".
  virtual std::string summary() const = 0;
};

/// The elastic model the settings name, over the lattice's springs (which every model shares:
/// the curvature limit and the initial guess use their geometry).
///   settings  validated (Lattice::create)
std::shared_ptr<const ElasticModel> makeElasticModel(const LatticeSettings& settings,
                                                     std::shared_ptr<const LatticeSprings> springs);

/// The model's own parameters beyond the material, as (key, value) for a report: the finite
/// elements' law; none for the springs (their knobs are reported apart).
std::vector<std::pair<std::string, std::string>> modelParameters(const LatticeSettings& settings);

}  // namespace defvol
