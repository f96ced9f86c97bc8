#pragma once
// Corridors through the free workspace for a free object's centre line: the curve the pipe can
// slide along from where it starts to where it ends, kept as far from the obstacles as it can.
//
// Why: a pipe threading a tunnel must have its position inside the tunnel's section and its axis
// along it, both to within centimetres — a uniform sample is that lucky about once in 10^5. The
// workspace tells where the tunnel is; the corridor turns that into samples (DeformationSampler
// lays the pipe along it), and the physics still decides every shape.
//
// Found by A* over a grid of cubes: a cell is admitted when its centre is at least the pipe's
// half-diagonal plus the margin away from every obstacle, and a move between cells costs its
// length times (1 + (c0 / clearance)²), so the path runs near the medial axis where there is
// room and takes the shortest way in the open. Clearances are computed lazily, only for cells
// the search reaches.
#include <Eigen/Geometry>
#include <functional>
#include <optional>
#include <vector>

#include "geometry/collision_world.h"
#include "planning/corridor/corridor.h"

namespace defvol {

/// The most cells a corridor grid holds (24 bytes each): a larger box gets wider cells.
constexpr long kMaxGridCells = 4'000'000;

struct CorridorSettings {
  double cell = 0.04;              ///< grid spacing [m]
  double min_clearance = 0.03;     ///< a centre-line point's least distance to an obstacle [m]
  double max_clearance = 0.25;     ///< clearances are measured up to this [m]
  long max_cells = kMaxGridCells;  ///< give up after expanding this many cells
  double avoid_radius = 0.1;       ///< findCorridors: the neighbourhood of an earlier route [m]
  double avoid_factor = 5.0;       ///< findCorridors: its cost factor

  /// What plan() searches with for a centre line that keeps `need` from the walls [m]: cells of
  /// about that size (within 2–10 cm), earlier routes avoided within two cells or two needs.
  static CorridorSettings forClearance(double need);
};

/// How a corridor search ended.
enum class CorridorOutcome {
  kFound,
  kBlockedEnd,  ///< the start or the goal has no admitted cell within two cells of it
  kNoPassage,   ///< every admitted cell reachable from the start was searched: none joins them
  kCellBudget,  ///< CorridorSettings::max_cells expanded before reaching the goal
  kStopped,     ///< `stop` returned true (the time limit, or Ctrl-C)
};
const char* toString(CorridorOutcome outcome);

struct CorridorSearch {
  CorridorOutcome outcome = CorridorOutcome::kNoPassage;
  std::optional<Corridor> corridor;  ///< set when outcome is kFound
  long expanded = 0;                 ///< cells expanded by A*
};

/// The corridor from `from` to `to` inside `box`, or why there is none. `stop` is asked every
/// thousand cells. The world's obstacles are queried with points only; its lattice is left as it
/// is.
///   avoid  corridors found before: cells within settings.avoid_radius of them cost
///          settings.avoid_factor times as much, so the search returns the next-best route
CorridorSearch findCorridor(CollisionWorld& world, const Eigen::Vector3d& from,
                            const Eigen::Vector3d& to, const Eigen::AlignedBox3d& box,
                            const CorridorSettings& settings,
                            const std::function<bool()>& stop = {},
                            const std::vector<Corridor>& avoid = {});

/// Up to `count` corridors, each the next-best route avoiding those before it; a route that
/// keeps inside an earlier one's free room (its clearance there, at least settings.avoid_radius)
/// for two thirds of its length or more is the same way through, adds nothing and ends the
/// list. The outcome is the first search's.
struct CorridorSet {
  CorridorOutcome outcome = CorridorOutcome::kNoPassage;
  std::vector<Corridor> corridors;
  long expanded = 0;  ///< over all searches
  long measured = 0;  ///< grid cells whose clearance was measured (a point query each)
};
CorridorSet findCorridors(CollisionWorld& world, const Eigen::Vector3d& from,
                          const Eigen::Vector3d& to, const Eigen::AlignedBox3d& box,
                          const CorridorSettings& settings, int count,
                          const std::function<bool()>& stop = {});

}  // namespace defvol
