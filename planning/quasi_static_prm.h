#pragma once
// OMPL's PRM, driven so that the same seed gives the same roadmap: PRM::solve grows the roadmap
// in one thread while another looks for a solution, so when it stops depends on timing. Here the
// roadmap grows in rounds to milestone counts (sampled milestones, then the paper's enhancement
// around poorly connected nodes, as PRM's growRoadmap and expandRoadmap do), and the query runs
// between rounds. A new milestone's edges may be checked on several threads (planning_workers.h)
// with the roadmap of one thread: that needs our own milestone insertion, since PRM's is not
// virtual, and so our own grow and enhance steps that call it.
#include <ompl/geometric/planners/prm/PRM.h>

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <vector>

#include "planning/continuation_motion_validator.h"

namespace defvol {

class PlanningWorkers;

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
  /// Bounces towards samples of the bounce's start's own shape (`keep(from, sample)` gives a
  /// uniform sample from's shape): rigid motions, checked for collision only, where a bounce
  /// towards a random shape costs a continuation of minimizations and rarely gets far.
  void bounceRigidly(std::function<void(const ompl::base::State*, ompl::base::State*)> keep) {
    keep_shape_ = std::move(keep);
  }
  /// Checks new milestones' edges and bounce motions on these workers (nullptr, the default: on
  /// this thread). The roadmap is the same either way.
  void setWorkers(PlanningWorkers* workers) { workers_ = workers; }
  /// Adds a milestone (connecting it to its K nearest neighbours); returns its vertex.
  Vertex addNode(const ompl::base::State* state);
  /// Grows by `milestones` sampled milestones, or until stop() is true; their edges are tried
  /// until enough() is true (e.g. start and goal connected).
  void grow(unsigned milestones, const std::function<bool()>& stop,
            const std::function<bool()>& enough);
  /// Adds `nodes` random bounce motions' milestones (with the states along them) around poorly
  /// connected milestones, as PRM's expansion does, or fewer when stop() or enough() turns true.
  void enhance(unsigned nodes, const std::function<bool()>& stop,
               const std::function<bool()>& enough);
  /// Grows a's component as RRT-Connect grows its trees, by up to `nodes` milestones: each
  /// extends the component's milestone nearest to a uniform sample (of that milestone's shape
  /// when bounces keep it) towards the sample as far as the motion is valid. PRM's enhancement
  /// bounces from milestones in proportion to their failures, so a query end boxed into a pocket
  /// with few milestones is rarely chosen; the nearest-to-a-sample choice draws it out through
  /// the pocket's largest free region first (RRT's Voronoi bias).
  void extendComponent(Vertex a, unsigned nodes, const std::function<bool()>& stop,
                       const std::function<bool()>& enough);
  /// A row of states a small motion apart (passages/passage_sampler.h), and the states between:
  /// between(k, f) is a new valid state (or nullptr) a fraction f of the way from state k to
  /// state k + 1 along the row's own curve, not along the straight interpolation.
  struct Chain {
    std::vector<ompl::base::State*> states;
    std::function<ompl::base::State*(std::size_t k, double f)> between;
    /// Its consecutive states' motions were checked and kept in the plan's records already (a
    /// threading row's, each state reached by the roadmap's own check): joined unchecked.
    bool checked = false;
  };
  /// Adds chains of milestones, taking ownership of the states: each chain's states in order,
  /// consecutive ones joined by their motion where it is valid, else through states between
  /// them (halves, then quarters) whose motions are; a chain breaks where neither is. Each
  /// chain's first and last milestone is then connected like a sampled one (its candidates
  /// found before the chain's own milestones are neighbours, so they reach beyond the chain),
  /// until enough() is true; only the chains' ends become neighbours of later milestones.
  void addChains(std::vector<Chain>& chains, const std::function<bool()>& enough);
  bool connected(Vertex a, Vertex b) { return sameComponent(a, b); }
  /// How many milestones are in a's component.
  unsigned long componentSize(Vertex a);
  /// The shortest roadmap path from a to b (they must be connected): copies of its states.
  std::vector<ompl::base::State*> path(Vertex a, Vertex b);
  unsigned long components();
  /// The vertex of a's component nearest to b, and its distance.
  double closestInComponent(Vertex a, const ompl::base::State* b);

 private:
  /// PRM::addMilestone's contract (the candidates from the connection strategy, in order, each
  /// tried if the connection filter lets it, components united as edges are accepted), with the
  /// checks on the edge workers when there are some. Takes ownership of state.
  Vertex insertMilestone(ompl::base::State* state);
  /// A new vertex (owning state) with no edges yet; appends its candidate edges (neighbour,
  /// vertex) from the connection strategy to `edges`.
  Vertex addVertex(ompl::base::State* state, std::vector<std::pair<Vertex, Vertex>>& edges);
  /// Tries the candidate edges in order, each if the connection filter lets it once the ones
  /// before are in, until enough() is true; on the edge workers when there are some.
  void connectInOrder(const std::vector<std::pair<Vertex, Vertex>>& edges,
                      const std::function<bool()>& enough);
  /// Adds the motion's intermediate states of a random bounce from v to last as a chain of
  /// vertices (their motions were checked by the bounce), as PRM's expansion does.
  struct Bounce {
    Vertex from = 0;
    std::vector<ompl::base::State*> states;  ///< the samples, then the states kept
    unsigned kept = 0;
    std::vector<MotionRecord> records;  ///< of the kept motions, when run on a worker
  };
  /// A vertex owning state, in a component of its own, not yet a neighbour candidate.
  Vertex newVertex(ompl::base::State* state);
  /// Are a and b the same coordinates, bit for bit?
  bool sameCoordinates(const ompl::base::State* a, const ompl::base::State* b) const;
  /// An edge a–b weighted by its motion cost, uniting their components.
  void addEdge(Vertex a, Vertex b);
  /// The batch's bounce motions, on the workers when there are some.
  void runBounces(std::vector<Bounce>& batch);
  /// Adds the batch's milestones in order (the ones that moved), until stop() or enough().
  /// Returns how many were added.
  unsigned addBounces(std::vector<Bounce>& batch, const std::function<bool()>& stop,
                      const std::function<bool()>& enough);
  /// The milestone of a's component nearest to `state`.
  Vertex nearestInComponent(Vertex a, const ompl::base::State* state);
  /// States between `from` and `to` (fractions f0 and f1 of chain step k) through which every
  /// motion is valid, appended to `out` in order; false (and nothing appended) when there are
  /// none within `depth` more halvings.
  bool bridge(const Chain& chain, std::size_t k, const ompl::base::State* from,
              const ompl::base::State* to, double f0, double f1, int depth,
              std::vector<ompl::base::State*>& out);
  void addBounceChain(Vertex v, Vertex last, const std::vector<ompl::base::State*>& states,
                      unsigned count);

  std::map<std::array<double, 5>, std::vector<Vertex>> by_shape_;
  std::vector<Vertex> neighbours_;
  double max_deforming_edge_ = 0.0;
  std::function<void(const ompl::base::State*, ompl::base::State*)> keep_shape_;
  PlanningWorkers* workers_ = nullptr;
};

}  // namespace defvol
