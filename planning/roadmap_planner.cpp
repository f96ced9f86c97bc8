#include "planning/roadmap_planner.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include <limits>
#include <set>

namespace defvol {

namespace ob = ompl::base;

QuasiStaticPRM::QuasiStaticPRM(const ob::SpaceInformationPtr& si, std::uint32_t seed)
    : ompl::geometric::PRM(si, false) {
  setName("QuasiStaticPRM");
  rng_.setLocalSeed(seed);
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
