#include "planning/roadmap_planner.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/prm/ConnectionStrategy.h>

#include <algorithm>
#include <cassert>
#include <limits>
#include <set>

namespace defvol {

namespace ob = ompl::base;

QuasiStaticPRM::QuasiStaticPRM(const ob::SpaceInformationPtr& si, std::uint32_t seed)
    : ompl::geometric::PRM(si, false) {
  setName("QuasiStaticPRM");
  rng_.setLocalSeed(seed);
}

void QuasiStaticPRM::connectSameShape(
    unsigned rigid, std::function<std::array<double, 5>(const ob::State*)> shape) {
  assert(isSetup() && nn_);
  auto nearest =
      std::make_shared<ompl::geometric::KStrategy<Vertex>>(getMaxNearestNeighbors(), nn_);
  setConnectionStrategy(
      [this, nearest, rigid, shape](const Vertex v) -> const std::vector<Vertex>& {
        std::vector<Vertex>& same = by_shape_[shape(stateProperty_[v])];
        // The `rigid` nearest of the same shape, by the space's distance (a linear scan: a shape
        // has at most N placements, plus the states continuations reach with it), first: they are
        // the cheap edges, and when edges within a component are skipped they spare the dear ones.
        std::vector<std::pair<double, Vertex>> candidates;
        for (Vertex u : same)
          candidates.emplace_back(si_->distance(stateProperty_[u], stateProperty_[v]), u);
        const size_t n = std::min<size_t>(rigid, candidates.size());
        std::partial_sort(candidates.begin(), candidates.begin() + static_cast<long>(n),
                          candidates.end());
        neighbours_.clear();
        for (size_t i = 0; i < n; ++i)
          neighbours_.push_back(candidates[i].second);
        for (Vertex u : (*nearest)(v))
          if (std::find(neighbours_.begin(), neighbours_.end(), u) == neighbours_.end() &&
              (max_deforming_edge_ <= 0.0 ||
               si_->distance(stateProperty_[u], stateProperty_[v]) <= max_deforming_edge_))
            neighbours_.push_back(u);
        same.push_back(v);
        return neighbours_;
      });
}

void QuasiStaticPRM::skipSameComponent() {
  // addMilestone unites components after each accepted edge, so a later neighbour already
  // joined through an earlier one is skipped too.
  setConnectionFilter([this](const Vertex& n, const Vertex& m) { return !sameComponent(n, m); });
}

QuasiStaticPRM::Vertex QuasiStaticPRM::addNode(const ob::State* state) {
  if (!isSetup())
    setup();
  return addMilestone(si_->cloneState(state));
}

void QuasiStaticPRM::grow(unsigned milestones, const std::function<bool()>& stop) {
  const unsigned long target = milestoneCount() + milestones;
  growRoadmap(
      ob::PlannerTerminationCondition([&] { return milestoneCount() >= target || stop(); }));
}

void QuasiStaticPRM::enhance(unsigned nodes, const std::function<bool()>& stop) {
  const unsigned long target = milestoneCount() + nodes;
  expandRoadmap(
      ob::PlannerTerminationCondition([&] { return milestoneCount() >= target || stop(); }));
}

std::vector<ob::State*> QuasiStaticPRM::path(Vertex a, Vertex b) {
  const ob::PathPtr p = constructSolution(a, b);
  auto& geometric = static_cast<ompl::geometric::PathGeometric&>(*p);
  std::vector<ob::State*> out;
  for (ob::State* s : geometric.getStates())
    out.push_back(si_->cloneState(s));
  return out;
}

unsigned long QuasiStaticPRM::components() {
  std::set<Vertex> roots;
  for (auto [it, end] = boost::vertices(g_); it != end; ++it)
    roots.insert(disjointSets_.find_set(*it));
  return roots.size();
}

double QuasiStaticPRM::closestInComponent(Vertex a, const ob::State* b) {
  double best = std::numeric_limits<double>::infinity();
  const Vertex root = disjointSets_.find_set(a);
  for (auto [it, end] = boost::vertices(g_); it != end; ++it) {
    if (disjointSets_.find_set(*it) == root)
      best = std::min(best, si_->distance(stateProperty_[*it], b));
  }
  return best;
}

}  // namespace defvol
