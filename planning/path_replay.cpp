#include "planning/path_replay.h"

#include <algorithm>
#include <cassert>

namespace defvol {

namespace ob = ompl::base;

namespace {

/// Two states that are the same configuration in the same shape: replaying an edge to its end
/// and starting the next edge at its node give the same waypoint, up to the round-off of a
/// pose stored as a quaternion.
bool sameState(const PathState& p, const PathState& q) {
  constexpr double kRoundOff = 1e-12;  // [m] of mass motion
  return p.shape.rows() == q.shape.rows() &&
         maxMassMotion(p.shape, p.configuration.pose, q.shape, q.configuration.pose) <= kRoundOff;
}

}  // namespace

void appendSegment(std::vector<PathState>& path, std::vector<PathState> segment) {
  for (PathState& s : segment) {
    if (!path.empty() && sameState(path.back(), s))
      continue;
    path.push_back(std::move(s));
  }
}

/// The states of the accepted motion between two consecutive waypoints, recomputed from its
/// record (checked in either direction), from s1 to s2.
std::vector<PathState> replayEdge(PlanningContext& ctx, const ConfigurationSpace& space,
                                  const ContinuationMotionValidator& validator, const ob::State* s1,
                                  const ob::State* s2) {
  const auto k1 = space.key(s1), k2 = space.key(s2);
  if (const MotionRecord* r = validator.records().find(k1, k2)) {
    const Configuration a = space.configuration(s1);
    return replayLocally(ctx, a, ctx.deformation(a.constraint), r->to, r->steps);
  }
  const MotionRecord* r = validator.records().find(k2, k1);
  assert(r && "every edge of the path was checked by the motion validator");
  const Configuration b = space.configuration(s2);
  std::vector<PathState> segment =
      replayLocally(ctx, b, ctx.deformation(b.constraint), r->to, r->steps);
  std::reverse(segment.begin(), segment.end());
  return segment;
}

std::size_t replayedSteps(const ConfigurationSpace& space,
                          const ContinuationMotionValidator& validator, const ob::State* s1,
                          const ob::State* s2) {
  const auto k1 = space.key(s1), k2 = space.key(s2);
  const MotionRecord* r = validator.records().find(k1, k2);
  if (!r)
    r = validator.records().find(k2, k1);
  assert(r && "every edge of the path was checked by the motion validator");
  return r->steps.size();
}

}  // namespace defvol
