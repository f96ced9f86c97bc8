// QuasiStaticPRM's own steps on a plain OMPL space (a unit square with walls), where what a step
// adds can be checked directly: the component growth of extendComponent.
#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "planning/quasi_static_prm.h"

namespace defvol {
namespace {

namespace ob = ompl::base;

/// A pocket in the unit square: the box [0.05, 0.25] × [0.4, 0.6] walled on all sides (walls
/// 0.02 thick) but for a slot 0.04 wide in its right wall, around y = 0.5.
bool inPocketWorld(double x, double y) {
  const bool in_box = x >= 0.03 && x <= 0.27 && y >= 0.38 && y <= 0.62;
  const bool inside = x > 0.05 && x < 0.25 && y > 0.4 && y < 0.6;
  const bool slot = x >= 0.25 && std::abs(y - 0.5) < 0.02;
  return !in_box || inside || slot;
}

/// Uniform samples from a seeded generator (the default sampler's is seeded by OMPL's global
/// seed, which differs between processes).
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed) : RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

ob::SpaceInformationPtr pocketSpace(std::uint32_t seed) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, 1.0);
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* sp) { return std::make_shared<SeededSampler>(sp, seed); });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State* s) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    return inPocketWorld(v->values[0], v->values[1]);
  });
  si->setStateValidityCheckingResolution(0.002);
  si->setup();
  return si;
}

ob::State* point(const ob::SpaceInformationPtr& si, double x, double y) {
  ob::State* s = si->allocState();
  s->as<ob::RealVectorStateSpace::StateType>()->values[0] = x;
  s->as<ob::RealVectorStateSpace::StateType>()->values[1] = y;
  return s;
}

/// A PRM on si with a query from `from` to `to` (PRM completes its set-up only with one).
void setQuery(QuasiStaticPRM& prm, const ob::SpaceInformationPtr& si, const ob::State* from,
              const ob::State* to) {
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(from, to);
  prm.setProblemDefinition(pdef);
  prm.setup();
}

double xOf(const ob::State* s) {
  return s->as<ob::RealVectorStateSpace::StateType>()->values[0];
}

TEST(QuasiStaticPRM, ExtendingAComponentAddsValidMilestonesToIt) {
  const ob::SpaceInformationPtr si = pocketSpace(11);
  QuasiStaticPRM prm(si, 7);
  ob::State* start = point(si, 0.1, 0.5);
  ob::State* far = point(si, 0.9, 0.9);
  setQuery(prm, si, start, far);
  const auto s = prm.addNode(start);
  const auto g = prm.addNode(far);
  const auto never = [] { return false; };
  prm.extendComponent(s, 10, never, never);
  EXPECT_GT(prm.componentSize(s), 1u);
  EXPECT_LE(prm.milestoneCount(), 2u + 10u * 6u);  // at most a chain of states per milestone
  // Every new milestone joins the start's component (the goal may join it too, through them).
  EXPECT_EQ(prm.componentSize(s) + (prm.connected(s, g) ? 0u : 1u), prm.milestoneCount());
  ompl::base::PlannerData data(si);
  prm.getPlannerData(data);
  for (unsigned i = 0; i < data.numVertices(); ++i)
    EXPECT_TRUE(si->isValid(data.getVertex(i).getState()));
  si->freeState(start);
  si->freeState(far);
}

/// Rounds of 10 extensions of the start's component until one of its milestones is out of the
/// pocket (x > 0.3), or 0 when it is still in after max_rounds.
int roundsToLeaveThePocket(std::uint32_t seed, int max_rounds) {
  const ob::SpaceInformationPtr si = pocketSpace(seed);
  QuasiStaticPRM prm(si, seed);
  ob::State* start = point(si, 0.1, 0.5);
  ob::State* far = point(si, 0.9, 0.9);
  setQuery(prm, si, start, far);
  const auto s = prm.addNode(start);
  const auto never = [] { return false; };
  int rounds = 0;
  for (int round = 1; round <= max_rounds && rounds == 0; ++round) {
    prm.extendComponent(s, 10, never, never);
    EXPECT_EQ(prm.components(), 1u);  // every milestone joined the start's component
    ompl::base::PlannerData data(si);
    prm.getPlannerData(data);
    for (unsigned i = 0; i < data.numVertices() && rounds == 0; ++i)
      if (xOf(data.getVertex(i).getState()) > 0.3)
        rounds = round;
  }
  si->freeState(start);
  si->freeState(far);
  return rounds;
}

TEST(QuasiStaticPRM, ExtendingTheStartsComponentLeadsItOutOfAPocket) {
  // Extending the milestone nearest to a uniform sample pulls the component towards the large
  // free region, so the slot is found from inside: seeds 1-20 need 1 round of 10 extensions for
  // 11 seeds, 61 at most (deterministic for a seed). A narrow slot is a tree's weak spot too,
  // hence a tail; the bounds leave room on both counts.
  int at_once = 0;
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    const int rounds = roundsToLeaveThePocket(seed, 100);
    EXPECT_GT(rounds, 0) << "seed " << seed << ": the start's component never left the pocket";
    at_once += rounds == 1;
  }
  EXPECT_GE(at_once, 8);
}

// A chain that starts where one of the same call ends (a passage's end and the end shape
// relaxed from it) shares that milestone: the chains' ends are no neighbours of each other
// within the call, so two milestones of one state left the chains in two components.
TEST(QuasiStaticPRM, AChainStartingWhereAnotherEndsSharesItsMilestone) {
  const ob::SpaceInformationPtr si = pocketSpace(5);
  QuasiStaticPRM prm(si, 5);
  ob::State* start = point(si, 0.6, 0.2);
  ob::State* goal = point(si, 0.6, 0.9);
  setQuery(prm, si, start, goal);
  std::vector<QuasiStaticPRM::Chain> chains(2);
  chains[0].states = {point(si, 0.6, 0.2), point(si, 0.6, 0.3)};
  chains[1].states = {point(si, 0.6, 0.3), point(si, 0.6, 0.4)};
  prm.addChains(chains, [] { return false; });
  EXPECT_EQ(prm.milestoneCount(), 3u);
  EXPECT_EQ(prm.components(), 1u);
  // A round-off apart is not the same: OMPL's equalStates would say so, but the motion checked
  // from the other state is recorded under its own exact coordinates, and an edge kept from the
  // shared one had no record to replay (pole_rooms seed 2 crashed on its dense path).
  std::vector<QuasiStaticPRM::Chain> near(2);
  near[0].states = {point(si, 0.7, 0.2), point(si, 0.7, 0.3)};
  near[1].states = {point(si, 0.7, std::nextafter(0.3, 1.0)), point(si, 0.7, 0.4)};
  prm.addChains(near, [] { return false; });
  EXPECT_EQ(prm.milestoneCount(), 7u);
  si->freeState(start);
  si->freeState(goal);
}

}  // namespace
}  // namespace defvol
