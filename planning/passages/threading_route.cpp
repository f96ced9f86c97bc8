#include "planning/passages/threading_route.h"

#include <algorithm>
#include <vector>

#include "body/centre_line.h"
#include "planning/passages/taut_way.h"

namespace defvol {

namespace {

/// An end's centre line in the world, face A to face B: #M by 3.
std::optional<Eigen::MatrixX3d> worldCentreLine(PlanningContext& ctx, const Configuration& end) {
  const Deformation& d = ctx.deformation(end.constraint);
  if (!d.valid())
    return std::nullopt;
  Eigen::MatrixX3d line = centreLine(ctx.lattice(), d.shape);
  for (Eigen::Index i = 0; i < line.rows(); ++i)
    line.row(i) = (end.pose * Eigen::Vector3d(line.row(i).transpose())).transpose();
  return line;
}

}  // namespace

std::optional<ThreadingRoute> threadingRoute(PlanningContext& ctx) {
  const PlanningProblem& problem = ctx.problem();
  if (!problem.anchored())
    return std::nullopt;
  const std::optional<Eigen::MatrixX3d> start = worldCentreLine(ctx, problem.start);
  const std::optional<Eigen::MatrixX3d> goal = worldCentreLine(ctx, problem.goal);
  if (!start || !goal)
    return std::nullopt;
  const Positions& rest = ctx.lattice().rest();
  const Eigen::Vector3d extent =
      rest.colwise().maxCoeff().transpose() - rest.colwise().minCoeff().transpose();
  const double length = ctx.lattice().length();
  const double thin = 0.5 * extent.tail<2>().minCoeff() + problem.clearance;
  const double wide = 0.5 * extent.tail<2>().norm() + problem.clearance;
  CollisionWorld& world = ctx.world();
  const ClearanceField clearance = [&world, length](const Eigen::Vector3d& p) {
    return world.pointClearance(p, length);
  };
  TautSettings settings;
  settings.keep = 0.9 * thin;
  settings.want = wide + 0.1 * length;
  settings.spacing = length / 16.0;
  // Back along the start's centre line to face A, out along the goal's; the points an anchor's
  // base crowds (where face A rests on it) left out, where the chord that replaces them is free.
  std::vector<Eigen::Vector3d> way;
  const auto add = [&](const Eigen::Vector3d& p) {
    if (clearance(p) < settings.keep)
      return true;
    if (!way.empty() && (way.back() - p).norm() > ctx.lattice().spacing()[0] * 1.5 &&
        !triangleFree(clearance, way.back(), p, p, settings.keep))
      return false;
    way.push_back(p);
    return true;
  };
  for (Eigen::Index i = start->rows() - 1; i >= 0; --i)
    if (!add(start->row(i).transpose()))
      return std::nullopt;
  for (Eigen::Index i = 0; i < goal->rows(); ++i)
    if (!add(goal->row(i).transpose()))
      return std::nullopt;
  if (way.size() < 2)
    return std::nullopt;
  Eigen::MatrixX3d points(static_cast<Eigen::Index>(way.size()), 3);
  for (std::size_t i = 0; i < way.size(); ++i)
    points.row(static_cast<Eigen::Index>(i)) = way[i].transpose();
  const Eigen::MatrixX3d taut = pullTaut(points, clearance, settings);
  std::vector<Eigen::Vector3d> kept;
  std::vector<double> room;
  for (Eigen::Index i = 0; i < taut.rows(); ++i) {
    const Eigen::Vector3d p = taut.row(i).transpose();
    if (!kept.empty() && (p - kept.back()).norm() < 1e-9)
      continue;
    kept.push_back(p);
    room.push_back(clearance(p));
  }
  if (kept.size() < 2)
    return std::nullopt;
  return ThreadingRoute{Corridor(std::move(kept), std::move(room)), settings.want};
}

}  // namespace defvol
