#include "planning/corridor/grid_search.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <queue>

namespace defvol {

CorridorSettings CorridorSettings::forClearance(double need) {
  CorridorSettings settings;
  settings.min_clearance = need;
  settings.cell = std::clamp(need, 0.02, 0.1);
  settings.avoid_radius = std::max(2.0 * need, 2.0 * settings.cell);
  return settings;
}

namespace {

// The grid and its lazily measured clearances. Its cells are settings.cell wide, or wider
// where the box would need more than kMaxGridCells of them (the grid is dense: a box of
// kilometres at centimetres would not fit in memory).
class ClearanceGrid {
 public:
  ClearanceGrid(CollisionWorld& world, const Eigen::AlignedBox3d& box,
                const CorridorSettings& settings)
      : world_(world), settings_(settings), origin_(box.min()), cell_(gridCell(box, settings)) {
    for (int a = 0; a < 3; ++a)
      n_[a] = std::max(2, static_cast<int>(std::ceil(box.sizes()[a] / cell_)) + 1);
    clearance_.assign(size(), std::numeric_limits<float>::quiet_NaN());
  }
  double cell() const { return cell_; }
  long size() const { return static_cast<long>(n_[0]) * n_[1] * n_[2]; }
  long index(int i, int j, int k) const { return (static_cast<long>(k) * n_[1] + j) * n_[0] + i; }
  Eigen::Vector3i cellOf(long id) const {
    return {static_cast<int>(id % n_[0]), static_cast<int>((id / n_[0]) % n_[1]),
            static_cast<int>(id / (static_cast<long>(n_[0]) * n_[1]))};
  }
  bool inside(const Eigen::Vector3i& c) const {
    return (c.array() >= 0).all() && c[0] < n_[0] && c[1] < n_[1] && c[2] < n_[2];
  }
  Eigen::Vector3d centre(const Eigen::Vector3i& c) const {
    return origin_ + cell_ * c.cast<double>();
  }
  Eigen::Vector3i nearest(const Eigen::Vector3d& p) const {
    Eigen::Vector3i c;
    for (int a = 0; a < 3; ++a)
      c[a] = std::clamp(static_cast<int>(std::lround((p[a] - origin_[a]) / cell_)), 0, n_[a] - 1);
    return c;
  }
  double clearance(long id) {
    float& c = clearance_[id];
    if (std::isnan(c)) {
      c = static_cast<float>(
          world_.pointClearance(centre(cellOf(id)), std::max(settings_.max_clearance, cell_)));
      ++measured_;
    }
    return c;
  }
  /// Cells whose clearance was measured: the grid's queries of the world.
  long measured() const { return measured_; }
  bool admitted(long id) { return clearance(id) >= settings_.min_clearance; }

 private:
  static double gridCell(const Eigen::AlignedBox3d& box, const CorridorSettings& settings) {
    const Eigen::Array3d sizes = box.sizes().array().max(0.0);
    const double cells = ((sizes / settings.cell).floor() + 2.0).prod();
    if (cells <= static_cast<double>(kMaxGridCells))
      return settings.cell;
    return std::cbrt((sizes + 2.0 * settings.cell).prod() / static_cast<double>(kMaxGridCells));
  }

  CollisionWorld& world_;
  const CorridorSettings& settings_;
  Eigen::Vector3d origin_;
  double cell_;
  int n_[3];
  std::vector<float> clearance_;
  long measured_ = 0;
};

// The admitted cell nearest to p with the most room, within two cells, or -1.
long entryCell(ClearanceGrid& grid, const Eigen::Vector3d& p) {
  const Eigen::Vector3i c0 = grid.nearest(p);
  long best = -1;
  double best_clearance = -1.0;
  for (int dk = -2; dk <= 2; ++dk)
    for (int dj = -2; dj <= 2; ++dj)
      for (int di = -2; di <= 2; ++di) {
        const Eigen::Vector3i c = c0 + Eigen::Vector3i(di, dj, dk);
        if (!grid.inside(c))
          continue;
        const long id = grid.index(c[0], c[1], c[2]);
        if (grid.admitted(id) && grid.clearance(id) > best_clearance) {
          best = id;
          best_clearance = grid.clearance(id);
        }
      }
  return best;
}

}  // namespace

const char* toString(CorridorOutcome outcome) {
  switch (outcome) {
    case CorridorOutcome::kFound:
      return "found";
    case CorridorOutcome::kBlockedEnd:
      return "blocked_end";
    case CorridorOutcome::kNoPassage:
      return "no_passage";
    case CorridorOutcome::kCellBudget:
      return "cell_budget";
    case CorridorOutcome::kStopped:
      return "stopped";
  }
  return "?";
}

namespace {

double distanceToPolyline(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    const Eigen::Vector3d d = points[i + 1] - points[i];
    const double t = std::clamp((p - points[i]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (points[i] + t * d - p).squaredNorm());
  }
  return std::sqrt(best);
}

/// Is p inside the free room around the corridor: nearer to its curve than the clearance at the
/// nearest point, or than `radius` where that is less?
bool withinRoom(const Corridor& corridor, const Eigen::Vector3d& p, double radius) {
  const double s = corridor.project(p);
  return (corridor.at(s) - p).norm() < std::max(radius, corridor.room(s));
}

CorridorSearch searchGrid(ClearanceGrid& grid, CollisionWorld& world, const Eigen::Vector3d& from,
                          const Eigen::Vector3d& to, const CorridorSettings& settings,
                          const std::function<bool()>& stop, const std::vector<Corridor>& avoid);

}  // namespace

CorridorSearch findCorridor(CollisionWorld& world, const Eigen::Vector3d& from,
                            const Eigen::Vector3d& to, const Eigen::AlignedBox3d& box,
                            const CorridorSettings& settings, const std::function<bool()>& stop,
                            const std::vector<Corridor>& avoid) {
  ClearanceGrid grid(world, box, settings);
  return searchGrid(grid, world, from, to, settings, stop, avoid);
}

namespace {

/// Cost factor per cell: avoid_factor near an earlier route, else 1 (computed once per cell).
class AvoidFactor {
 public:
  AvoidFactor(const ClearanceGrid& grid, const std::vector<Corridor>& avoid,
              const CorridorSettings& settings)
      : avoid_(avoid),
        settings_(settings),
        factor_(avoid.empty() ? 0 : static_cast<size_t>(grid.size()), 0.0f) {}
  double operator()(long id, const Eigen::Vector3d& centre) {
    if (avoid_.empty())
      return 1.0;
    float& f = factor_[static_cast<size_t>(id)];
    if (f == 0.0f) {
      f = 1.0f;
      for (const Corridor& c : avoid_)
        if (distanceToPolyline(c.points(), centre) < settings_.avoid_radius)
          f = static_cast<float>(settings_.avoid_factor);
    }
    return f;
  }

 private:
  const std::vector<Corridor>& avoid_;
  const CorridorSettings& settings_;
  std::vector<float> factor_;
};

/// The cells from source to target (centres), or none: search.outcome and search.expanded say
/// why and how far it went.
std::vector<Eigen::Vector3d> aStar(ClearanceGrid& grid, long source, long target,
                                   const CorridorSettings& settings,
                                   const std::function<bool()>& stop, AvoidFactor& costFactor,
                                   CorridorSearch& search) {
  // A* with the straight-line distance as heuristic (admissible: every move costs at least its
  // length). Each queue entry carries the cost it was pushed with, compared exactly with the
  // cell's best: an entry is stale only when a cheaper one was pushed since.
  const double c0 = 2.0 * settings.min_clearance;
  const Eigen::Vector3d goal_centre = grid.centre(grid.cellOf(target));
  std::vector<double> cost(grid.size(), std::numeric_limits<double>::infinity());
  std::vector<long> parent(grid.size(), -1);
  struct Entry {
    double f, g;
    long id;
    bool operator>(const Entry& o) const { return f != o.f ? f > o.f : id > o.id; }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  cost[source] = 0.0;
  open.push({(grid.centre(grid.cellOf(source)) - goal_centre).norm(), 0.0, source});
  long& expanded = search.expanded;
  bool reached = false;
  while (!open.empty() && expanded < settings.max_cells) {
    const Entry top = open.top();
    open.pop();
    const long id = top.id;
    if (top.g > cost[id])
      continue;  // a stale entry
    const Eigen::Vector3i c = grid.cellOf(id);
    if (id == target) {
      reached = true;
      break;
    }
    if (++expanded % 1000 == 0 && stop && stop()) {
      search.outcome = CorridorOutcome::kStopped;
      return {};
    }
    for (int dk = -1; dk <= 1; ++dk)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const Eigen::Vector3i n = c + Eigen::Vector3i(di, dj, dk);
          if ((di == 0 && dj == 0 && dk == 0) || !grid.inside(n))
            continue;
          const long nid = grid.index(n[0], n[1], n[2]);
          if (!grid.admitted(nid))
            continue;
          const double room = grid.clearance(nid);
          const double length = grid.cell() * std::sqrt(double(di * di + dj * dj + dk * dk));
          // The free balls around the two centres must overlap, or the move may cross a wall of
          // no thickness (cells wider than the clearance): either side of such a wall the balls
          // only touch, on it. With cells no wider than the clearance they always overlap.
          if (grid.clearance(id) + room <= 1.001 * length)
            continue;
          const double step =
              length * (1.0 + (c0 / room) * (c0 / room)) * costFactor(nid, grid.centre(n));
          const double g = cost[id] + step;
          if (g < cost[nid]) {
            cost[nid] = g;
            parent[nid] = id;
            open.push({g + (grid.centre(n) - goal_centre).norm(), g, nid});
          }
        }
  }
  if (!reached) {
    search.outcome = open.empty() ? CorridorOutcome::kNoPassage : CorridorOutcome::kCellBudget;
    return {};
  }

  std::vector<Eigen::Vector3d> cells;
  for (long id = target; id >= 0; id = parent[id])
    cells.push_back(grid.centre(grid.cellOf(id)));
  std::reverse(cells.begin(), cells.end());
  return cells;
}

/// The grid's staircase, relaxed: each interior point moves to its neighbours' mean when that
/// keeps its room, a few times over; repeated points dropped.
std::vector<Eigen::Vector3d> relaxStaircase(std::vector<Eigen::Vector3d> cells,
                                            CollisionWorld& world,
                                            const CorridorSettings& settings) {
  for (int pass = 0; pass < 8; ++pass)
    for (size_t i = 1; i + 1 < cells.size(); ++i) {
      const Eigen::Vector3d mean = 0.5 * (cells[i - 1] + cells[i + 1]);
      if (world.pointClearance(mean, settings.max_clearance) >= settings.min_clearance)
        cells[i] = 0.5 * (cells[i] + mean);
    }
  std::vector<Eigen::Vector3d> points;
  for (const Eigen::Vector3d& p : cells)
    if (points.empty() || (p - points.back()).norm() > 1e-9)
      points.push_back(p);
  return points;
}

/// findCorridor on a grid whose clearances may already be known (from an earlier search).
CorridorSearch searchGrid(ClearanceGrid& grid, CollisionWorld& world, const Eigen::Vector3d& from,
                          const Eigen::Vector3d& to, const CorridorSettings& settings,
                          const std::function<bool()>& stop, const std::vector<Corridor>& avoid) {
  CorridorSearch search;
  const long source = entryCell(grid, from), target = entryCell(grid, to);
  if (source < 0 || target < 0) {
    search.outcome = CorridorOutcome::kBlockedEnd;
    return search;
  }
  AvoidFactor costFactor(grid, avoid, settings);
  std::vector<Eigen::Vector3d> cells =
      aStar(grid, source, target, settings, stop, costFactor, search);
  if (cells.empty())
    return search;
  cells.front() = from;
  cells.back() = to;
  std::vector<Eigen::Vector3d> points = relaxStaircase(std::move(cells), world, settings);
  if (points.size() < 2) {
    // Start and goal share a cell: a straight corridor between them, when they differ at all.
    if ((to - from).norm() <= 1e-9) {
      search.outcome = CorridorOutcome::kNoPassage;
      return search;
    }
    points = {from, to};
  }
  std::vector<double> room;
  for (const Eigen::Vector3d& p : points)
    room.push_back(world.pointClearance(p, settings.max_clearance));
  search.outcome = CorridorOutcome::kFound;
  search.corridor = Corridor(std::move(points), std::move(room));
  return search;
}

}  // namespace

CorridorSet findCorridors(CollisionWorld& world, const Eigen::Vector3d& from,
                          const Eigen::Vector3d& to, const Eigen::AlignedBox3d& box,
                          const CorridorSettings& settings, int count,
                          const std::function<bool()>& stop) {
  CorridorSet set;
  ClearanceGrid grid(world, box, settings);  // shared: each cell's clearance is computed once
  for (int k = 0; k < count; ++k) {
    CorridorSearch search = searchGrid(grid, world, from, to, settings, stop, set.corridors);
    set.expanded += search.expanded;
    if (k == 0)
      set.outcome = search.outcome;
    if (!search.corridor)
      break;
    // New only if at least a third of it lies away from every earlier route: outside the free
    // room around it (its clearance there, at least avoid_radius). Within a tunnel wider than
    // avoid_radius the search's next-best route is the same tunnel along its wall, which is no
    // other way through.
    const Corridor& c = *search.corridor;
    int away = 0, samples = 0;
    for (double s = 0.0; s <= c.length(); s += 0.5 * settings.cell, ++samples) {
      bool near = false;
      for (const Corridor& old : set.corridors)
        near = near || withinRoom(old, c.at(s), settings.avoid_radius);
      away += near ? 0 : 1;
    }
    if (k > 0 && 3 * away < samples)
      break;
    set.corridors.push_back(std::move(*search.corridor));
  }
  set.measured = grid.measured();
  return set;
}

}  // namespace defvol
