#pragma once
// A corridor through the free workspace for a free object's centre line: the curve the pipe can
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
#include "planning/configuration.h"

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

/// A polyline with arc-length parametrization, extended straight beyond both ends.
class Corridor {
 public:
  /// points  #P by 3 (P ≥ 2), consecutive points distinct
  /// room    #P clearances at the points [m], or empty when unknown
  explicit Corridor(std::vector<Eigen::Vector3d> points, std::vector<double> room = {});
  double length() const { return arc_.back(); }
  /// The point at arc length s (any real s: straight extrapolation before 0 and after length).
  Eigen::Vector3d at(double s) const;
  /// The unit direction of travel at s, as the chord over [s − h, s + h].
  Eigen::Vector3d tangent(double s, double h) const;
  /// Arc length of the curve point nearest to p.
  double project(const Eigen::Vector3d& p) const;
  const std::vector<Eigen::Vector3d>& points() const { return points_; }
  /// The arc length up to point i.
  double arcAt(size_t i) const { return arc_[i]; }
  /// The index of the point nearest to arc length s along the curve.
  size_t pointNear(double s) const;
  /// The clearance at arc length s, interpolated between points (+inf when unknown) [m].
  double room(double s) const;
  /// An arc length where the corridor squeezes through: point i drawn with probability
  /// proportional to 1 / room_i², then moved uniformly within half a segment either side.
  ///   u, v  two uniform numbers in [0, 1)
  double narrowArc(double u, double v) const;

 private:
  size_t segmentAt(double s) const;
  std::vector<Eigen::Vector3d> points_;
  std::vector<double> arc_;         ///< arc_[i]: length up to points_[i]
  std::vector<double> room_;        ///< room_[i]: clearance at points_[i], or empty
  std::vector<double> narrow_cdf_;  ///< cumulative 1 / room², normalized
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
};
CorridorSet findCorridors(CollisionWorld& world, const Eigen::Vector3d& from,
                          const Eigen::Vector3d& to, const Eigen::AlignedBox3d& box,
                          const CorridorSettings& settings, int count,
                          const std::function<bool()>& stop = {});

/// Corridors and which way the pipe lies along each: direction +1 when face B leads (is further
/// along the curve than face A) at both start and goal, −1 when A leads at both, 0 when they
/// disagree. For an anchored object the corridors are face B's (from where B starts to where it
/// ends).
struct CorridorGuide {
  struct Route {
    Corridor corridor;
    int direction = 0;
    /// Per point of the corridor, where it is too narrow for the section at any roll: the
    /// opening's long axis there (opening_axis.h), along which the section's width must lie;
    /// elsewhere zero. Empty when the routes have room for any roll.
    std::vector<Eigen::Vector3d> across;
    /// The long axis at arc length s, or nullptr where any roll fits.
    const Eigen::Vector3d* acrossAt(double s) const;
  };
  std::vector<Route> routes;  ///< at least one
  bool anchored = false;
  double min_clearance = 0.0;  ///< the clearance the routes were searched with [m]
};

/// Face A and face B centres, and their axes (A's pointing towards B, B's outward), in the world.
struct PipeEnds {
  Eigen::Vector3d a, b;
  Eigen::Vector3d axis_a, axis_b;
};

/// The ends of a pipe of arc length `length` laid along the corridor centred at arc length s:
/// forward puts face A at s − length/2 and face B at s + length/2, each axis along the curve
/// (the chord over ± length/6); backward the other way round.
PipeEnds layAlong(const Corridor& corridor, double s, double length, bool forward);

/// The configuration with these ends: face A at ends.a with its x axis along ends.axis_a,
/// rolled by `roll` [rad] about it; the constraint puts face B at ends.b with axis ends.axis_b.
Configuration configurationOf(const PipeEnds& ends, double roll);

}  // namespace defvol
