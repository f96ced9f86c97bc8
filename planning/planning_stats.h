#pragma once
// What a plan counted, part by part. Each part of the planner counts its own work in a value of
// its own — the context its minimizations and collision checks, the sampler its draws, the kept
// motion checks their edges, the workers their parallel loops, the corridor search its search —
// and plan() puts the parts together once, at the end, into the report's PlanningStats.
#include <array>
#include <string>

#include "solve/verdict.h"

namespace defvol {

/// The physics and geometry a context was asked for (PlanningContext::work()); summed over the
/// threads, so it includes checks run ahead and dropped.
struct WorkCounts {
  double minimization_seconds = 0.0;
  double collision_seconds = 0.0;
  long minimizations = 0;
  long collision_checks = 0;

  WorkCounts& operator+=(const WorkCounts& o);
  /// Mean time of one minimization and of one collision check [s] (0 before the first).
  double secondsPerMinimization() const;
  double secondsPerCollisionCheck() const;
};

/// The roadmap sampler's draws (DeformationSampler).
struct SamplingCounts {
  long deformations_sampled = 0;  ///< random constraints minimized for new nodes
  long deformations_valid = 0;
  long deformations_laid = 0;  ///< of those sampled, laid along the corridor
  long deformations_laid_valid = 0;
  long end_shapes_placed = 0;  ///< deformations that re-place the start's or the goal's shape
  long placements_tried = 0;   ///< rigid transforms of valid deformations
  long placements_free = 0;
  long placements_laid_free = 0;
};

/// The passages proposed (passages/passage_sampler.h).
struct PassageCounts {
  long proposed = 0;  ///< rows of states proposed
  long tracks =
      0;  ///< of those, along a track (an end shape's or the opening's; the rest rigid arcs)
  long arcs_valid = 0;   ///< rigid passes whose bent shape is a valid equilibrium in the bounds
  long states = 0;       ///< placements along them
  long states_free = 0;  ///< of those, clear of the obstacles (as laid or fitted)
  long fitted = 0;       ///< states along an end's track fitted to it (not free as laid)
  long fitted_free = 0;  ///< of those, free once fitted
  long between = 0;      ///< states asked for between two of a run whose motion failed
  long crept = 0;  ///< states asked for in quarter steps towards one not free (creep), or between
                   ///< two of a threading row whose masses move far apart
  long threaded = 0;      ///< rows along an anchored object's threading route (of `proposed`)
  long steered = 0;       ///< of their states not free as led, leant otherwise to try again
  long steered_free = 0;  ///< of those, free so
  long relaxed = 0;       ///< end shapes placed free at a run's end (each a run of two)
  long held = 0;          ///< states free past a track's cut-short run, its leading face held
  long runs = 0;          ///< chains of consecutive free states (two or more) given to the roadmap
};

/// The motion checks kept (MotionRecords::keep): a plan's edges, the same for any number of
/// threads.
struct EdgeCounts {
  long tried = 0;
  long valid = 0;
  std::array<long, kFaultCount> rejected{};  ///< by Fault
  long local_steps = 0;                      ///< accepted continuation steps
  /// Asked again after a definite rejection (any fault but kStopped) and answered from it,
  /// without a check (not counted in tried).
  long cached = 0;
  /// Checked again after a definite rejection: 0, unless the cache is bypassed.
  long retried = 0;

  EdgeCounts& operator+=(const EdgeCounts& o);
};

/// The worker threads' loops (PlanningWorkers::parallel()).
struct ParallelCounts {
  int threads = 1;           ///< edge-checking threads
  long edges_discarded = 0;  ///< checked ahead on another thread, then not needed
  /// With threads > 1: the wall time of the parallel loops, and the workers' busy time in them
  /// (their ratio over threads is how well the workers were used).
  double seconds = 0.0, worker_busy_seconds = 0.0;
};

/// What a plan's corridor search did (corridor/corridor_guide.h).
struct CorridorStats {
  double seconds = 0.0;  ///< finding the corridors
  double length = 0.0;   ///< of the first [m]; 0 when there is none
  std::string outcome;   ///< toString(CorridorOutcome), "" when none was searched for
  long cells = 0;        ///< cells the search expanded
  long measured = 0;     ///< cells whose clearance it measured, a point query of the world each
  long routes = 0;       ///< corridors found (the first, then next-best routes)
};

struct PlanningStats {
  WorkCounts work;
  SamplingCounts sampling;
  PassageCounts passages;
  EdgeCounts edges;
  ParallelCounts parallel;
  CorridorStats corridor;
};

}  // namespace defvol
