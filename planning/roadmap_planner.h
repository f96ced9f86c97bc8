#pragma once
// OMPL's PRM, driven so that the same seed gives the same roadmap: PRM::solve grows the roadmap
// in one thread while another looks for a solution, so when it stops depends on timing. Here the
// roadmap grows in rounds to milestone counts (growRoadmap, then the paper's enhancement with
// expandRoadmap around poorly connected nodes), and the query runs between rounds.
#include <ompl/geometric/planners/prm/PRM.h>

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <vector>

namespace defvol {

class QuasiStaticPRM : public ompl::geometric::PRM {
 public:
  QuasiStaticPRM(const ompl::base::SpaceInformationPtr& si, std::uint32_t seed);

  /// Connects every new milestone to its K nearest neighbours (setMaxNearestNeighbors) and also
  /// to the `rigid` nearest milestones of the same shape (`shape` gives a state's constraint):
  /// an edge between two placements of one equilibrium is a rigid motion, checked for collision
  /// only, so these are cheap and make each shape's placements a rigid-body roadmap of their own.
  /// Call after setup().
  void connectSameShape(unsigned rigid,
                        std::function<std::array<double, 5>(const ompl::base::State*)> shape);
  /// With connectSameShape: the K nearest are tried only within this state-space distance
  /// (0: no limit); a long deforming edge costs many minimizations and mostly fails.
  void setMaxDeformingEdge(double d) { max_deforming_edge_ = d; }
  /// Tries no edge between two milestones already in one component: such an edge adds a cycle,
  /// not connectivity, and each costs a continuation of minimizations.
  void skipSameComponent();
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

 private:
  std::map<std::array<double, 5>, std::vector<Vertex>> by_shape_;
  std::vector<Vertex> neighbours_;
  double max_deforming_edge_ = 0.0;
};

}  // namespace defvol
