#pragma once
// Thin OMPL adapters, one job each, over PlanningContext:
// - DeformationSampler (ValidStateSampler): the paper's sampling — a random constraint is
//   minimized once; when its shape is valid, N random rigid placements of it are tried, a
//   fraction of them by the bridge test (narrow passages). For a free object with a workspace
//   corridor, a fraction of the deformations are instead laid along the corridor
//   (workspace_corridor.h) and placed where they were laid, with a little noise.
// - ConfigurationValidityChecker (StateValidityChecker): a configuration's node shape is valid
//   and clear of the obstacles.
// - ContinuationMotionValidator (MotionValidator): the local planner; it records every motion it
//   accepts (its steps), so the path can be recomputed exactly, and registers the shapes of the
//   states it ends on as node shapes.
#include <ompl/base/MotionValidator.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/ValidStateSampler.h>
#include <ompl/util/RandomNumbers.h>

#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "planning/configuration_space.h"
#include "planning/local_planner.h"
#include "planning/workspace_corridor.h"

namespace defvol {

class DeformationSampler : public ompl::base::ValidStateSampler {
 public:
  DeformationSampler(const ompl::base::SpaceInformation* si, const ConfigurationSpace& space,
                     PlanningContext& ctx, std::uint32_t seed,
                     const CorridorGuide* guide = nullptr);
  /// One collision-free placement of a valid deformation, or false after a few failed tries
  /// (PRM then checks its termination condition and asks again).
  bool sample(ompl::base::State* state) override;
  /// Not used by PRM; samples near by pulling a sample towards `near`.
  bool sampleNear(ompl::base::State* state, const ompl::base::State* near,
                  double distance) override;

 private:
  bool newDeformation();
  /// A constraint and pose laid along the corridor, or nullopt outside the bounds.
  std::optional<Configuration> alongCorridor();
  Eigen::Isometry3d uniformPose(ompl::base::State* scratch);
  /// pose moved by N(0, σ²) per axis and turned by N(0, σ_angle²) about a random axis.
  Eigen::Isometry3d poseNear(const Eigen::Isometry3d& pose, double sigma, double sigma_angle);
  const ConfigurationSpace& space_;
  PlanningContext& ctx_;
  ompl::base::StateSamplerPtr uniform_;
  PipeConstraint current_;
  Positions current_shape_;  ///< the deformation's shape, placed N times
  int placements_left_ = 0;
  const CorridorGuide* guide_;
  std::optional<Eigen::Isometry3d> laid_pose_;  ///< set while the deformation was laid
  ompl::RNG rng_;
};

class ConfigurationValidityChecker : public ompl::base::StateValidityChecker {
 public:
  ConfigurationValidityChecker(const ompl::base::SpaceInformationPtr& si,
                               const ConfigurationSpace& space, PlanningContext& ctx);
  bool isValid(const ompl::base::State* state) const override;

 private:
  const ConfigurationSpace& space_;
  PlanningContext& ctx_;
};

/// What is kept of an accepted motion: enough to recompute it.
struct MotionRecord {
  Configuration to;           ///< the configuration planned towards (beyond the end when cut short)
  std::vector<double> steps;  ///< accepted interpolation parameters
  double length = 0.0;        ///< state-space distance actually travelled
  double max_energy = 0.0;
};

class ContinuationMotionValidator : public ompl::base::MotionValidator {
 public:
  ContinuationMotionValidator(const ompl::base::SpaceInformationPtr& si,
                              const ConfigurationSpace& space, PlanningContext& ctx);
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override;

  /// The record of the motion from a to b as accepted (forward), or nullptr.
  const MotionRecord* record(const std::vector<double>& a, const std::vector<double>& b) const;

 private:
  bool check(const ompl::base::State* s1, const ompl::base::State* s2,
             std::pair<ompl::base::State*, double>* last_valid) const;
  const ConfigurationSpace& space_;
  PlanningContext& ctx_;
  mutable std::map<std::pair<std::vector<double>, std::vector<double>>, MotionRecord> records_;
};

}  // namespace defvol
