#pragma once
// Passages: whole ways through an opening, proposed at once as rows of configurations a small
// motion apart, whose free states go into the roadmap in order as chains
// (QuasiStaticPRM::addChains): passing an opening bent is one family of edges, not a lucky pair
// of milestones sampled apart. The shapes follow the way; the constraint is solved from it.
// - Tracks (track.h), first and once: the start's and the goal's own centre lines extended
//   straight or round their own bend (end_track.h: a rod fed into a coil along its goal's arc),
//   and the way from the start's line through the first route's narrowest point onto the goal's
//   (opening_track.h: a pole fed from one room into the next). Where the shape laid on a track
//   is not free, its constraint is fitted to the track (track_fit.h).
// - Then, one per call, a bent equilibrium laid on a circle through a narrow point of a route
//   (arc_track.h) and moved rigidly through it — round the circle, or along the circle's axis
//   (a plate bent to a cylinder passes a slot sideways, its curvature chosen so the arc fits the
//   opening as measured) — and unbent about its middle at both ends of its free run.
// - Every run's ends also relax: the start's and the goal's shape placed with face A, or face B,
//   where the run's end has it, so that the roadmap joins the run to its ends' placements.
#include <ompl/util/RandomNumbers.h>

#include <cstdint>
#include <deque>
#include <vector>

#include "planning/corridor/corridor_guide.h"
#include "planning/passages/arc_track.h"
#include "planning/passages/end_track.h"
#include "planning/passages/opening_track.h"
#include "planning/passages/passage_run.h"
#include "planning/planning_context.h"
#include "planning/planning_stats.h"

namespace defvol {

/// The largest curvature a passage's arc is given [1/m]: the limits' curvature, the strain limit
/// over the section's half-depth in the bending plane (the bending strain κ c), and 90 % of a
/// full turn over the length (past it the pipe would meet itself).
///   half_depth  the section's half extent in the bending plane [m]
double curvatureLimit(const ShapeLimits& limits, double length, double half_depth);

class PassageSampler {
 public:
  /// guide has at least one route; guide, ctx and counts outlive the sampler. Free objects only.
  PassageSampler(const CorridorGuide& guide, PlanningContext& ctx, PassageCounts& counts,
                 std::uint32_t seed);

  /// The next passage (a track while any is left, likeliest first; then a rigid pass): its free
  /// states in order, split where a state is not free; none when no state is free. Every
  /// state's constraint is marked as a node's.
  std::vector<PassageRun> next();

  /// The free state a fraction f in (0, 1) of the way from run.states[k] to run.states[k + 1]
  /// along their row — on the track (fitted to it where it must be) or round the circle — or
  /// nullopt; its constraint is marked as a node's.
  std::optional<Configuration> between(const PassageRun& run, std::size_t k, double f);

  /// A centre line's middle and the unit tangent there.
  struct Middle {
    Eigen::Vector3d point, tangent;
  };

 private:
  /// c's centre-line middle and tangent, in the world (c.pose's frame).
  Middle middleOf(const Configuration& c);
  struct Pass {
    ArcTrack track;
    /// Round the circle: face A's arc length runs over [from, to]; along the axis: the pipe
    /// centred on p moves by offsets in [from, to] along n.
    bool round = true;
    double from = 0.0, to = 0.0;
  };
  /// What a row of states follows: an end shape's track (param: face A's arc length), a rigid
  /// pass of one shape (param: the pass's), or an arc unbent about its middle, which stays put
  /// with its tangent (param: the curvature; middle.p and .t the middle and its tangent).
  struct Row {
    const Track* track = nullptr;
    Pass pass;
    bool unbend = false;
    ArcTrack middle;
  };
  /// The rows that unbend the run's first and last state about its middle (rigid passes only),
  /// to a straight pipe: a bent shape that passed an opening is straightened where it came out.
  std::vector<PassageRun> unbendEnds(const Pass& pass, const PassageRun& run);

  /// Runs of two from each end of each run (with `fronts`; else from its last state only) to the
  /// start's and the goal's shape placed with face A, or face B, where the run's end has it —
  /// turned as that face is, or (with `as_lies`: the ways through an opening, and their held
  /// ends) as the end shape lies — or centred on its middle (centredOn), when that placement is
  /// free: the passage's bent end relaxes there, and the relaxed shape joins its end's rigid
  /// placements.
  std::vector<PassageRun> relaxEnds(const std::vector<PassageRun>& runs, bool fronts, bool as_lies);
  /// Where a track's run stops short of its row's ends (the pole's tail at the near wall, or its
  /// front at the far one), runs from that end on along the row, up to four steps of it, with the
  /// face that leads that way held where the run left it and the other face going on along the
  /// track: a pole whose tail is at the wall draws its front back out of the window, one whose
  /// front is at the far wall draws its tail out. (From there, relaxEnds straightens it.)
  ///   params  the row's parameters in order
  std::vector<PassageRun> heldEnds(std::size_t row, const std::vector<double>& params,
                                   const std::vector<PassageRun>& runs);
  /// Is cfg within the bounds, and is its equilibrium continued from `before`'s shape valid and
  /// free? Then that shape is the node's.
  bool followsFrom(const Configuration& cfg, const Configuration& before);
  /// The end shapes' tracks, out through face A's side and face B's, for the goal and start;
  /// then the ways through the opening between their lines (queueOpeningTracks).
  void queueEndTracks();
  /// The tracks from the start's line through the first route's narrowest point onto the
  /// goal's, each line either way (opening_track.h).
  void queueOpeningTracks(const Line& start, const Line& goal);
  Pass drawPass();
  /// The row's state at `param`, as laid (not yet checked); on a track, rolled as little as it
  /// can be from `previous` (a pose a small motion away).
  Configuration laid(const Row& row, double param, const Eigen::Isometry3d& previous) const;
  /// From run's last state to the row's parameter `to` in quarter steps, each fitted from the
  /// state before and appended while free: whether `to` was reached.
  bool creep(std::size_t row, PassageRun& run, double to);
  /// The row's free states at `params` in order, in runs of two or more.
  std::vector<PassageRun> freeRuns(std::size_t row, const std::vector<double>& params,
                                   const Eigen::Isometry3d& first_previous);
  /// Is cfg free (bounds, a valid shape, no collision)? Else, on a track, is its fit to the
  /// track (fitted from the laying, else from `near`, a free state a small motion away) free?
  /// Then cfg becomes the fit, its shape remembered as the node's. Marks a free state's constraint
  /// as a node's. With fit_anyway, a state free as laid is fitted all the same (and kept as laid
  /// when its fit is not free).
  bool makeFree(Configuration& cfg, const Track* track, double arc, const Configuration* near,
                bool fit_anyway);

  const CorridorGuide& guide_;
  PlanningContext& ctx_;
  PassageCounts& counts_;
  ompl::RNG rng_;
  double length_;
  Eigen::Vector3d extent_;    ///< the rest shape's extent along face A's x, y, z [m]
  std::deque<Track> tracks_;  ///< the tracks rows follow (kept in place: rows point at them)
  std::deque<Row> rows_;      ///< every row given so far
  /// The tracks' rows not yet given: row, face A's arc lengths, and the pose to roll from.
  struct Queued {
    std::size_t row;
    std::vector<double> arcs;
    Eigen::Isometry3d pose;
    int rank = 0;  ///< the order they are given in, lowest first
    /// Through an opening: where the row is cut short, its ends go on held (heldEnds). (An end
    /// track is straight or round its own bend: held, it would only press the pipe together.)
    bool through = false;
  };
  std::vector<Queued> queued_;
};

}  // namespace defvol
