#include "planning/planner_algorithms.h"

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/informed/RejectionInfSampler.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <array>
#include <cassert>

namespace defvol {

namespace og = ompl::geometric;

namespace {

struct Named {
  PlannerAlgorithm algorithm;
  const char* name;
};
constexpr std::array<Named, 6> kAlgorithms = {{{PlannerAlgorithm::kPRM, "prm"},
                                               {PlannerAlgorithm::kLazyPRM, "lazy_prm"},
                                               {PlannerAlgorithm::kRRTConnect, "rrt_connect"},
                                               {PlannerAlgorithm::kKPIECE, "kpiece"},
                                               {PlannerAlgorithm::kBiEST, "biest"},
                                               {PlannerAlgorithm::kBITstar, "bit_star"}}};

// OMPL's planners draw from an RNG member seeded from a process-wide sequence; reseeding it
// makes a run a function of its own seed, whatever ran before in the process.
class SeededRRTConnect : public og::RRTConnect {
 public:
  SeededRRTConnect(const ompl::base::SpaceInformationPtr& si, std::uint32_t seed)
      : og::RRTConnect(si) {
    rng_.setLocalSeed(seed);
  }
};

class SeededKPIECE : public og::KPIECE1 {
 public:
  SeededKPIECE(const ompl::base::SpaceInformationPtr& si, std::uint32_t seed) : og::KPIECE1(si) {
    rng_.setLocalSeed(seed);
  }
};

class SeededBiEST : public og::BiEST {
 public:
  SeededBiEST(const ompl::base::SpaceInformationPtr& si, std::uint32_t seed) : og::BiEST(si) {
    rng_.setLocalSeed(seed);
  }
};

// Path length, any path good enough (the planners stop at their first solution; smoothing
// follows), with rejection sampling for informed planners: OMPL's direct informed sampler knows
// only R^n, SE(2) and SE(3), not our compound space.
class FirstSolutionPathLength : public ompl::base::PathLengthOptimizationObjective {
 public:
  explicit FirstSolutionPathLength(const ompl::base::SpaceInformationPtr& si)
      : ompl::base::PathLengthOptimizationObjective(si) {
    setCostThreshold(infiniteCost());
  }
  ompl::base::InformedSamplerPtr allocInformedStateSampler(
      const ompl::base::ProblemDefinitionPtr& problem, unsigned int max_calls) const override {
    return std::make_shared<ompl::base::RejectionInfSampler>(problem, max_calls);
  }
};

}  // namespace

ompl::base::OptimizationObjectivePtr firstSolutionObjective(
    const ompl::base::SpaceInformationPtr& si) {
  return std::make_shared<FirstSolutionPathLength>(si);
}

const char* toString(PlannerAlgorithm a) {
  for (const Named& n : kAlgorithms)
    if (n.algorithm == a)
      return n.name;
  return "?";
}

std::optional<PlannerAlgorithm> plannerAlgorithm(const std::string& s) {
  for (const Named& n : kAlgorithms)
    if (s == n.name)
      return n.algorithm;
  return std::nullopt;
}

std::string plannerAlgorithmNames() {
  std::string out;
  for (const Named& n : kAlgorithms)
    out += (out.empty() ? "" : ", ") + std::string(n.name);
  return out;
}

ompl::base::PlannerPtr makeOmplPlanner(PlannerAlgorithm a,
                                       const ompl::base::SpaceInformationPtr& si,
                                       std::uint32_t seed, double range) {
  switch (a) {
    case PlannerAlgorithm::kLazyPRM: {
      auto p = std::make_shared<og::LazyPRM>(si);
      p->setRange(range);
      return p;
    }
    case PlannerAlgorithm::kRRTConnect: {
      auto p = std::make_shared<SeededRRTConnect>(si, seed);
      p->setRange(range);
      return p;
    }
    case PlannerAlgorithm::kKPIECE: {
      auto p = std::make_shared<SeededKPIECE>(si, seed);
      p->setRange(range);
      return p;
    }
    case PlannerAlgorithm::kBiEST: {
      auto p = std::make_shared<SeededBiEST>(si, seed);
      p->setRange(range);
      return p;
    }
    case PlannerAlgorithm::kBITstar: {
      // OMPL names its default k-nearest BIT* "kBITstar" (and warns at setup when it is not).
      auto p = std::make_shared<og::BITstar>(si, "kBITstar");
      p->setStopOnSolnImprovement(true);  // the first solution: smoothing follows
      return p;
    }
    case PlannerAlgorithm::kPRM:
      break;
  }
  assert(false && "prm is driven by QuasiStaticPRM, not made here");
  return nullptr;
}

}  // namespace defvol
