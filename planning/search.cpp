#include "planning/search.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>

#include <cstdlib>

#include "core/stopwatch.h"
#include "planning/configuration_space.h"
#include "planning/planner_algorithms.h"
#include "planning/quasi_static_prm.h"

namespace defvol {

namespace ob = ompl::base;

namespace {

/// A query end whose component holds under this share of the roadmap's milestones, once the
/// roadmap has kMinMilestones, is grown on its own (PlannerSettings::extend_query_ends): by then
/// sampling has had its chance around it, and most milestones are elsewhere.
constexpr unsigned long kMinMilestones = 100;
constexpr unsigned long kLeftBehindShare = 20;

bool leftBehind(QuasiStaticPRM& prm, QuasiStaticPRM::Vertex end) {
  const unsigned long n = prm.milestoneCount();
  return n >= kMinMilestones && prm.componentSize(end) * kLeftBehindShare < n;
}

}  // namespace

SearchResult searchRoadmap(const ob::SpaceInformationPtr& si, const ob::ProblemDefinitionPtr& pdef,
                           const PlannerSettings& settings, std::uint32_t seed,
                           const ConfigurationSpace& space, PlanningWorkers* workers,
                           const PassageSource& passages, const StopCondition& stop,
                           const SearchProgressCallback& progress) {
  QuasiStaticPRM prm(si, seed);
  prm.setWorkers(workers);
  prm.setProblemDefinition(pdef);
  prm.setMaxNearestNeighbors(static_cast<unsigned>(settings.neighbours));
  prm.setup();
  if (!settings.connect_within_components)
    prm.skipSameComponent();
  prm.setMaxDeformingEdge(settings.max_deforming_edge * space.length());
  if (settings.rigid_neighbours > 0) {
    prm.connectSameShape(static_cast<unsigned>(settings.rigid_neighbours),
                         [&space](const ob::State* s) {
                           const PipeConstraint c = space.configuration(s).constraint;
                           return std::array<double, 5>{c.x, c.y, c.z, c.theta, c.phi};
                         });
  }

  // A free object's bounces keep their start's shape, with rigid edges on: a random pose costs
  // collision checks only, where a random shape costs a continuation that rarely gets far.
  if (!space.anchored() && settings.rigid_neighbours > 0) {
    prm.bounceRigidly([&space](const ob::State* from, ob::State* sample) {
      Configuration c = space.configuration(sample);
      c.constraint = space.configuration(from).constraint;
      space.setState(c, sample);
    });
  }

  const ob::State* goal = pdef->getGoal()->as<ob::GoalState>()->getState();
  const auto startV = prm.addNode(pdef->getStartState(0));
  const auto goalV = prm.addNode(goal);
  const auto report = [&](bool solved) {
    if (progress)
      progress({prm.milestoneCount(), prm.edgeCount(), prm.components(),
                solved ? 0.0 : prm.closestInComponent(startV, goal)});
  };

  const auto stateOf = [&](const Configuration& c) {
    ob::State* s = si->allocState();
    space.setState(c, s);
    return s;
  };
  constexpr int kRoundMilestones = 10;
  bool solved = prm.connected(startV, goalV);
  while (!solved && !stop()) {
    prm.grow(kRoundMilestones, stop, [&] { return prm.connected(startV, goalV); });
    solved = prm.connected(startV, goalV);
    // Passages where the query is stuck: once sampling has had its chance.
    const bool stuck = prm.milestoneCount() >= passages.after;
    for (int k = 0; passages && stuck && k < settings.passages && !solved && !stop(); ++k) {
      const std::vector<PassageRun> runs = passages.next();
      std::vector<QuasiStaticPRM::Chain> chains;
      for (const PassageRun& run : runs) {
        QuasiStaticPRM::Chain& chain = chains.emplace_back();
        chain.checked = run.edges_checked;
        for (const Configuration& c : run.states)
          chain.states.push_back(stateOf(c));
        chain.between = [&, &run = run](std::size_t i, double f) -> ob::State* {
          const std::optional<Configuration> c = passages.between(run, i, f);
          return c ? stateOf(*c) : nullptr;
        };
      }
      prm.addChains(chains, [&] { return prm.connected(startV, goalV); });
      solved = prm.connected(startV, goalV);
    }
    if (!solved && settings.enhancement_nodes > 0) {
      prm.enhance(static_cast<unsigned>(settings.enhancement_nodes), stop,
                  [&] { return prm.connected(startV, goalV); });
      solved = prm.connected(startV, goalV);
    }
    if (!solved && settings.extend_query_ends && settings.enhancement_nodes > 0) {
      for (const auto end : {startV, goalV}) {
        if (!solved && leftBehind(prm, end)) {
          prm.extendComponent(end, static_cast<unsigned>(settings.enhancement_nodes), stop,
                              [&] { return prm.connected(startV, goalV); });
          solved = prm.connected(startV, goalV);
        }
      }
    }
    report(solved);
  }
  SearchResult result;
  result.nodes = prm.milestoneCount();
  result.edges = prm.edgeCount();
  result.components = prm.components();
  if (solved) {
    report(true);
    result.states = prm.path(startV, goalV);
  }
  return result;
}

SearchResult searchOmpl(const ob::SpaceInformationPtr& si, const ob::ProblemDefinitionPtr& pdef,
                        const PlannerSettings& settings, std::uint32_t seed, double length,
                        const StopCondition& stop, const SearchProgressCallback& progress) {
  const ob::PlannerPtr planner =
      makeOmplPlanner(settings.algorithm, si, seed, settings.range * length);
  pdef->setOptimizationObjective(firstSolutionObjective(si));
  planner->setProblemDefinition(pdef);
  planner->setup();
  // A progress line once a second, from the termination condition OMPL polls.
  Stopwatch since_progress;
  const ob::PlannerTerminationCondition ptc([&] {
    if (progress && since_progress.seconds() > 1.0) {
      since_progress.restart();
      progress({0, 0, 0, 0.0});
    }
    return stop();
  });
  const ob::PlannerStatus status = planner->solve(ptc);
  SearchResult result;
  ob::PlannerData data(si);
  planner->getPlannerData(data);
  result.nodes = data.numVertices();
  result.edges = data.numEdges();
  if (status == ob::PlannerStatus::EXACT_SOLUTION && pdef->hasExactSolution()) {
    auto& path = static_cast<ompl::geometric::PathGeometric&>(*pdef->getSolutionPath());
    for (const ob::State* s : path.getStates())
      result.states.push_back(si->cloneState(s));
  }
  // LazyPRM's destructor leaves its roadmap's states allocated (OMPL 1.5.2); clear() frees them.
  planner->clear();
  pdef->clearSolutionPaths();
  if (result.states.empty())
    return result;
  if (progress)
    progress({result.nodes, result.edges, 0, 0.0});
  return result;
}

}  // namespace defvol
