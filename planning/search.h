#pragma once
// The search for a sequence of waypoints from start to goal, by the chosen algorithm
// (planner_algorithms.h): either our deterministic PRM rounds or one of OMPL's planners. Every
// consecutive pair of waypoints is a motion the validator accepted (and recorded).
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "planning/configuration.h"
#include "planning/passages/passage_run.h"

namespace defvol {
class ConfigurationSpace;
class PlanningWorkers;
}  // namespace defvol

namespace defvol {

struct SearchProgress {
  unsigned long nodes = 0, edges = 0, components = 0;
  double closest = 0.0;  ///< distance from the goal to the start's component (0 once solved)
};

struct SearchResult {
  std::vector<ompl::base::State*> states;  ///< start to goal, owned by the caller; empty: none
  unsigned long nodes = 0, edges = 0, components = 0;
};

using StopCondition = std::function<bool()>;
using SearchProgressCallback = std::function<void(const SearchProgress&)>;
/// Passages' runs of free configurations in order, and the free configuration a fraction of the
/// way between two consecutive ones of a run along its row (passages/passage_sampler.h).
struct PassageSource {
  std::function<std::vector<PassageRun>()> next;
  std::function<std::optional<Configuration>(const PassageRun&, std::size_t, double)> between;
  /// The milestones the roadmap holds before passages are asked for: sampling has its chance
  /// first, so that the scenes a nearly rigid object passes pay nothing for them.
  unsigned long after = 100;
  explicit operator bool() const { return static_cast<bool>(next); }
};

/// PRM in rounds: 10 sampled milestones, settings.passages passages added as chains (once the
/// roadmap holds 100 milestones without a path), then
/// settings.enhancement_nodes enhancement nodes, until start and goal are connected (asked
/// after every accepted edge) or stop() is true.
///   workers  checks the edges on several threads (nullptr: on this one); same roadmap
///   passages  the passages' source, or empty for none
SearchResult searchRoadmap(const ompl::base::SpaceInformationPtr& si,
                           const ompl::base::ProblemDefinitionPtr& pdef,
                           const PlannerSettings& settings, std::uint32_t seed,
                           const ConfigurationSpace& space, PlanningWorkers* workers,
                           const PassageSource& passages, const StopCondition& stop,
                           const SearchProgressCallback& progress);

/// One of OMPL's planners, run until it finds an exact solution or stop() is true.
///   length  the pipe's rest length [m] (the range is settings.range × length)
SearchResult searchOmpl(const ompl::base::SpaceInformationPtr& si,
                        const ompl::base::ProblemDefinitionPtr& pdef,
                        const PlannerSettings& settings, std::uint32_t seed, double length,
                        const StopCondition& stop, const SearchProgressCallback& progress);

}  // namespace defvol
