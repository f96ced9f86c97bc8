#pragma once
// OMPL's PRM, driven so that the same seed gives the same roadmap: PRM::solve grows the roadmap
// in one thread while another looks for a solution, so when it stops depends on timing. Here the
// roadmap grows in rounds to milestone counts (growRoadmap, then the paper's enhancement with
// expandRoadmap around poorly connected nodes), and the query runs between rounds.
#include <ompl/geometric/planners/prm/PRM.h>

#include <cstdint>
#include <vector>

namespace defvol {

class QuasiStaticPRM : public ompl::geometric::PRM {
 public:
  QuasiStaticPRM(const ompl::base::SpaceInformationPtr& si, std::uint32_t seed);

  /// Adds a milestone (connecting it to its K nearest neighbours); returns its vertex.
  Vertex addNode(const ompl::base::State* state);
  /// Grows by `milestones` sampled milestones, or until stop() is true.
  void grow(unsigned milestones, const std::function<bool()>& stop);
  /// Adds about `nodes` vertices around poorly connected milestones (random bounce motions).
  void enhance(unsigned nodes, const std::function<bool()>& stop);
  bool connected(Vertex a, Vertex b) { return sameComponent(a, b); }
  /// The shortest roadmap path from a to b (they must be connected): copies of its states.
  std::vector<ompl::base::State*> path(Vertex a, Vertex b);
  unsigned long components();
  /// The vertex of a's component nearest to b, and its distance.
  double closestInComponent(Vertex a, const ompl::base::State* b);
};

}  // namespace defvol
