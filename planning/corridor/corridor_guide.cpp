#include "planning/corridor/corridor_guide.h"

#include <array>
#include <cmath>
#include <optional>
#include <utility>

#include "core/stopwatch.h"
#include "planning/corridor/grid_search.h"
#include "planning/corridor/opening_axis.h"

namespace defvol {

const Eigen::Vector3d* CorridorGuide::Route::acrossAt(double s) const {
  if (across.empty())
    return nullptr;
  const Eigen::Vector3d& a = across[corridor.pointNear(s)];
  return a.isZero() ? nullptr : &a;
}

namespace {

/// The mid-point of the centre line of shape X (#N by 3): the mean of the middle cross-section's
/// masses (of the two middle ones' when the lattice has an even number along it).
Eigen::Vector3d middleOfCentreLine(const Lattice& lattice, const Positions& X) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (int i : {(lattice.nx() - 1) / 2, lattice.nx() / 2})
    for (int j = 0; j < lattice.ny(); ++j)
      for (int k = 0; k < lattice.nz(); ++k, ++n)
        sum += X.row(lattice.index(i, j, k)).transpose();
  return sum / n;
}

/// Per point of the corridor: where its room is below `any_roll` (what the section needs at any
/// roll), the long axis of the opening there; elsewhere zero.
std::vector<Eigen::Vector3d> acrossAxes(CollisionWorld& world, const Corridor& corridor,
                                        double any_roll, double half_width, double h) {
  std::vector<Eigen::Vector3d> across;
  for (size_t i = 0; i < corridor.points().size(); ++i) {
    const double s = corridor.arcAt(i);
    across.push_back(
        corridor.room(s) < any_roll
            ? openingLongAxis(world, corridor.points()[i], corridor.tangent(s, h), half_width)
            : Eigen::Vector3d::Zero());
  }
  return across;
}

/// Routes whose centre line keeps needs[0] from the walls, or, when there are none and needs[1]
/// is less, needs[1] (`edgewise` then true); `settings` the search's.
CorridorSet searchRoutes(PlanningContext& ctx, const Eigen::Vector3d& from,
                         const Eigen::Vector3d& to, const Eigen::AlignedBox3d& box,
                         std::array<double, 2> needs, const std::function<bool()>& stop,
                         CorridorSettings& settings, bool& edgewise) {
  settings = CorridorSettings::forClearance(needs[0]);
  CorridorSet set =
      findCorridors(ctx.world(), from, to, box, settings, ctx.settings().corridors, stop);
  edgewise =
      needs[1] < needs[0] && set.corridors.empty() && set.outcome != CorridorOutcome::kStopped;
  if (!edgewise)
    return set;
  settings = CorridorSettings::forClearance(needs[1]);
  const long expanded = set.expanded, measured = set.measured;
  set = findCorridors(ctx.world(), from, to, box, settings, ctx.settings().corridors, stop);
  set.expanded += expanded;
  set.measured += measured;
  return set;
}

}  // namespace

GuideSearch corridorGuide(PlanningContext& ctx, const std::function<bool()>& stop) {
  GuideSearch out;
  const PlanningProblem& problem = ctx.problem();
  if (ctx.settings().corridor_fraction <= 0.0 || ctx.settings().corridors <= 0 ||
      (problem.anchor && !ctx.settings().face_b_corridor))
    return out;
  const Stopwatch watch;
  const Lattice& lattice = ctx.lattice();
  const Eigen::Array3d extent = lattice.rest().colwise().maxCoeff().transpose().array() -
                                lattice.rest().colwise().minCoeff().transpose().array();
  // The centre line must keep the section's half-diagonal plus the margin from the walls: room
  // for the section at any roll.
  const double any_roll = 0.5 * std::hypot(extent.y(), extent.z()) + problem.clearance;
  Eigen::AlignedBox3d box;
  Eigen::Vector3d from, to;
  // A bent free shape's centroid may lie outside it, in an obstacle (a U's, between its legs, in
  // the wall they straddle): the mid-point of its centre line is always in the shape, so a route
  // is searched from there when none can start at the centroid.
  std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> on_the_shape;
  if (problem.anchor) {
    // Face B stays in the constraint bounds, in A's frame.
    const Bounds& b = problem.bounds;
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d local(corner & 1 ? b.constraint_max[0] : b.constraint_min[0],
                                  corner & 2 ? b.constraint_max[1] : b.constraint_min[1],
                                  corner & 4 ? b.constraint_max[2] : b.constraint_min[2]);
      box.extend(*problem.anchor * local);
    }
    from = *problem.anchor * problem.start.constraint.centre();
    to = *problem.anchor * problem.goal.constraint.centre();
  } else {
    // Face A stays in the position bounds, and where the way is narrow the pipe lies along the
    // corridor, so face A goes where the centroid goes: a route outside the bounds (under an open
    // floor, over a wall top) leads where face A cannot follow. So the box is the bounds, grown
    // only to take in the start's and goal's centroids.
    const auto centroid = [&](const Configuration& c) -> Eigen::Vector3d {
      return c.pose * Eigen::Vector3d(ctx.deformation(c.constraint).shape.colwise().mean());
    };
    const auto middle = [&](const Configuration& c) -> Eigen::Vector3d {
      return c.pose * middleOfCentreLine(lattice, ctx.deformation(c.constraint).shape);
    };
    from = centroid(problem.start);
    to = centroid(problem.goal);
    on_the_shape.emplace(middle(problem.start), middle(problem.goal));
    box = Eigen::AlignedBox3d(problem.bounds.position_min, problem.bounds.position_max);
    for (const Eigen::Vector3d& p : {from, to, on_the_shape->first, on_the_shape->second})
      box.extend(p);
    const Eigen::Vector3d pad = Eigen::Vector3d::Constant(any_roll);
    box = Eigen::AlignedBox3d(box.min() - pad, box.max() + pad);
  }
  // A flat free section also passes where only its thickness fits, rolled to match (a strip
  // through a slot): when there is no route for any roll, one edge-on. Only for a section at
  // least twice as wide as it is thick: for a squarer one the second search, over the whole
  // workspace at a finer grid when the first found no passage, costs more than it can find.
  const bool flat = extent.tail<2>().maxCoeff() >= 2.0 * extent.tail<2>().minCoeff();
  const double edge_on =
      problem.anchor || !flat ? any_roll : 0.5 * extent.tail<2>().minCoeff() + problem.clearance;
  CorridorSettings settings;
  bool edgewise = false;
  CorridorSet set = searchRoutes(ctx, from, to, box, {any_roll, edge_on}, stop, settings, edgewise);
  if (set.outcome == CorridorOutcome::kBlockedEnd && on_the_shape &&
      (on_the_shape->first != from || on_the_shape->second != to)) {
    const long expanded = set.expanded, measured = set.measured;
    set = searchRoutes(ctx, on_the_shape->first, on_the_shape->second, box, {any_roll, edge_on},
                       stop, settings, edgewise);
    set.expanded += expanded;
    set.measured += measured;
  }
  out.stats.seconds = watch.seconds();
  out.stats.outcome = toString(set.outcome);
  out.stats.cells = set.expanded;
  out.stats.measured = set.measured;
  out.stats.routes = static_cast<long>(set.corridors.size());
  if (set.corridors.empty())
    return out;
  out.stats.length = set.corridors.front().length();
  CorridorGuide& guide = out.guide.emplace();
  guide.anchored = problem.anchor.has_value();
  guide.min_clearance = settings.min_clearance;
  const double h = 2.0 * lattice.spacing()[0];
  for (Corridor& corridor : set.corridors) {
    // Free: which face leads along the corridor. Anchored: does B face the way it travels.
    const auto leads = [&](const Configuration& c) {
      const Eigen::Vector3d b = c.pose * c.constraint.centre();
      if (guide.anchored) {
        const double s = corridor.project(b);
        const Eigen::Vector3d axis = c.pose.linear() * c.constraint.axis();
        return axis.dot(corridor.tangent(s, h)) >= 0.0 ? 1 : -1;
      }
      return corridor.project(b) > corridor.project(c.pose.translation()) ? 1 : -1;
    };
    const int at_start = leads(problem.start), at_goal = leads(problem.goal);
    std::vector<Eigen::Vector3d> across;
    if (edgewise)
      across = acrossAxes(ctx.world(), corridor, any_roll,
                          0.5 * extent.tail<2>().maxCoeff() + problem.clearance, h);
    guide.routes.push_back(
        {std::move(corridor), at_start == at_goal ? at_start : 0, std::move(across)});
  }
  return out;
}

}  // namespace defvol
