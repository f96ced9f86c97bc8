#include "planning/planner.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <mutex>

#include "body/initial_guess.h"
#include "core/stopwatch.h"
#include "planning/configuration_space.h"
#include "planning/configuration_validity_checker.h"
#include "planning/continuation_motion_validator.h"
#include "planning/corridor/corridor_guide.h"
#include "planning/deformation_sampler.h"
#include "planning/passages/passage_sampler.h"
#include "planning/passages/threading_sampler.h"
#include "planning/path_check.h"
#include "planning/path_measures.h"
#include "planning/path_replay.h"
#include "planning/path_smoothing.h"
#include "planning/phase_deadline.h"
#include "planning/planning_workers.h"
#include "planning/search.h"
#include "solve/configuration_check.h"

namespace defvol {

namespace ob = ompl::base;

namespace {

/// Clearances along the path are measured up to this [m]: the query grows every cell's hull by
/// it, so its cost grows with it, and beyond a few lattice spacings the number says little.
constexpr double kClearanceCap = 0.25;

/// The search leaves this share of the time limit, at most kMostReserved, to what follows it
/// (smoothing, the dense path, its measures and check), so that a path found late still comes out
/// within about the limit.
constexpr double kReservedShare = 0.05;
constexpr double kMostReserved = 5.0;  // [s]

/// OMPL seeds every RNG it creates from a process-wide generator that, unless seeded once
/// before any RNG exists, starts from the clock. Ours are all seeded locally per run; this only
/// keeps the rest of OMPL from reading the clock.
void seedOmplOnce() {
  static std::once_flag once;
  std::call_once(once, [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(1);
  });
}

/// A per-purpose seed from the run's seed (OMPL's local seeds are 32-bit and must not be 0).
std::uint32_t subSeed(std::uint64_t seed, std::uint32_t purpose) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * purpose;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<std::uint32_t>(z % 0xFFFFFFFBull) + 1u;
}

/// Why a start's or goal's shape is not valid, in the verdict's words.
std::string describe(PlanningContext& ctx, const Deformation& d) {
  const bool converged = d.status == SolveStatus::kConverged;
  const ShapeReport shape = converged ? checkShape(ctx.lattice(), d.shape) : ShapeReport{};
  const Verdict v = judgeShape(d.status, converged ? &shape : nullptr, ctx.problem().limits);
  return v.reasons.empty() ? toString(d.verdict) : v.reasons.front();
}

/// OMPL's side of one plan: our space, validity checker, continuation validator and sampler on
/// one SpaceInformation, the corridors the sampler follows, and the query. Built in place and
/// never moved: the sampler and the checkers hold references into it.
struct OmplProblem {
  OmplProblem(const Lattice& lattice, PlanningContext& ctx, const PlannerSettings& settings,
              const StopCondition& stopped)
      : space(lattice, ctx.problem().bounds, ctx.problem().anchor, subSeed(settings.seed, 1)),
        si(std::make_shared<ob::SpaceInformation>(space.space())) {
    si->setStateValidityChecker(std::make_shared<ConfigurationValidityChecker>(si, space, ctx));
    validator = std::make_shared<ContinuationMotionValidator>(si, space, ctx, records);
    si->setMotionValidator(validator);
    GuideSearch search = corridorGuide(ctx, stopped);
    guide = std::move(search.guide);
    corridor = search.stats;
    const std::uint32_t sampler_seed = subSeed(settings.seed, 2);
    const CorridorGuide* guide_ptr = guide ? &*guide : nullptr;
    const ConfigurationSpace& sp = space;
    si->setValidStateSamplerAllocator([this, &sp, &ctx, sampler_seed,
                                       guide_ptr](const ob::SpaceInformation* s) {
      return std::make_shared<DeformationSampler>(s, sp, ctx, sampling, sampler_seed, guide_ptr);
    });
    if (guide && !ctx.problem().anchored() && settings.passages > 0)
      passages.emplace(*guide, ctx, passage_counts, subSeed(settings.seed, 4));
    if (ctx.problem().anchored() && settings.passages > 0)
      threading.emplace(ctx, passage_counts, subSeed(settings.seed, 4),
                        [this](const Configuration& a, const Configuration& b) {
                          ob::ScopedState<> from(si), to(si);
                          space.setState(a, from.get());
                          space.setState(b, to.get());
                          return validator->keep(validator->check(from.get(), to.get(), nullptr));
                        });
    si->setup();
    ob::ScopedState<> start(si), goal(si);
    space.setState(ctx.problem().start, start.get());
    space.setState(ctx.problem().goal, goal.get());
    pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(start, goal);
  }
  OmplProblem(const OmplProblem&) = delete;
  OmplProblem& operator=(const OmplProblem&) = delete;

  const ConfigurationSpace space;
  const ob::SpaceInformationPtr si;
  MotionRecords records;  ///< the accepted motions, which the path is recomputed from
  std::shared_ptr<ContinuationMotionValidator> validator;
  std::optional<CorridorGuide> guide;
  CorridorStats corridor;                     ///< what the search for the guide did
  SamplingCounts sampling;                    ///< the sampler's draws
  PassageCounts passage_counts;               ///< the passages' draws
  std::optional<PassageSampler> passages;     ///< free objects with a corridor, passages on
  std::optional<ThreadingSampler> threading;  ///< anchored objects, passages on
  ob::ProblemDefinitionPtr pdef;
};

/// The start and the goal are valid configurations; else the report says which is not, and why.
bool startAndGoalValid(PlanningContext& ctx, PlanReport& report) {
  if (const std::string why = configurationProblem(ctx, ctx.problem().start); !why.empty()) {
    report.status = PlanStatus::kInvalidStart;
    report.message = "the start is not valid: " + why;
    return false;
  }
  if (const std::string why = configurationProblem(ctx, ctx.problem().goal); !why.empty()) {
    report.status = PlanStatus::kInvalidGoal;
    report.message = "the goal is not valid: " + why;
    return false;
  }
  return true;
}

/// The roadmap (our PRM) or one of OMPL's planners, until a path or the stop: its waypoints,
/// start to goal (empty: none), owned by the caller.
std::vector<ob::State*> search(OmplProblem& ompl, const Lattice& lattice,
                               const PlannerSettings& settings, PlanningWorkers* workers,
                               const StopCondition& stopped, const PlanCallbacks& callbacks,
                               const Stopwatch& watch, PlanReport& report) {
  const auto progress = [&](const SearchProgress& p) {
    if (callbacks.progress)
      callbacks.progress({p.nodes, p.edges, p.components, watch.seconds(), p.closest});
  };
  const std::uint32_t seed = subSeed(settings.seed, 3);
  PassageSource passages;
  if (ompl.passages) {
    passages.next = [&ompl] { return ompl.passages->next(); };
    passages.between = [&ompl](const PassageRun& run, std::size_t k, double f) {
      return ompl.passages->between(run, k, f);
    };
  }
  if (ompl.threading) {
    // A threading row costs about what a round of the roadmap does, and an anchored cable's
    // rounds are slow (each bounce a long continuation): it is asked for from the first round.
    passages.after = 0;
    passages.next = [&ompl] { return ompl.threading->next(); };
    passages.between = [&ompl](const PassageRun& run, std::size_t k, double f) {
      return ompl.threading->between(run, k, f);
    };
  }
  SearchResult found =
      settings.algorithm == PlannerAlgorithm::kPRM
          ? searchRoadmap(ompl.si, ompl.pdef, settings, seed, ompl.space, workers, passages,
                          stopped, progress)
          : searchOmpl(ompl.si, ompl.pdef, settings, seed, lattice.length(), stopped, progress);
  report.nodes = found.nodes;
  report.edges = found.edges;
  report.components = found.components;
  return std::move(found.states);
}

/// Shortcut smoothing of the waypoints, with the path's measures before and after.
void smooth(const OmplProblem& ompl, std::vector<ob::State*>& states, const StopCondition& stopped,
            PlanReport& report) {
  const PathSmoother smoother(ompl.si, ompl.space, *ompl.validator);
  const auto before = smoother.measure(states, 0, states.size() - 1);
  report.waypoints_before_smoothing = static_cast<int>(states.size());
  report.length_before_smoothing = before.length;
  report.max_energy_before_smoothing = before.max_energy;
  const Stopwatch smoothing;
  smoother.shortcut(states, stopped);
  report.phases.smoothing = smoothing.seconds();
  const auto after = smoother.measure(states, 0, states.size() - 1);
  report.waypoints = static_cast<int>(states.size());
  report.length = after.length;
  report.max_energy = after.max_energy;
}

/// What the dense path through `states` will take to replay, measure and check [s]: each state
/// at the mean minimization and a few collision checks so far, shared by the threads. An
/// estimate to stop smoothing by, from the work the search has timed.
double densePathSeconds(const OmplProblem& ompl, const PlanningContext& ctx,
                        const PlanningWorkers* workers, const std::vector<ob::State*>& states) {
  constexpr double kChecksPerState = 10.0;  // measured: clearances, the check, their set-up
  WorkCounts work = ctx.work();
  if (workers)
    work += workers->work();
  const double per_state =
      work.secondsPerMinimization() + kChecksPerState * work.secondsPerCollisionCheck();
  std::size_t steps = 1;
  for (size_t k = 0; k + 1 < states.size(); ++k)
    steps += replayedSteps(ompl.space, *ompl.validator, states[k], states[k + 1]);
  return per_state * static_cast<double>(steps) / std::max(1, ctx.settings().threads);
}

/// Every accepted step between the waypoints, recomputed exactly: each edge on its own (from the
/// validator's records, which no one writes now), then joined in order.
std::vector<PathState> densePath(const OmplProblem& ompl, PlanningContext& ctx,
                                 PlanningWorkers* workers, const std::vector<ob::State*>& states) {
  std::vector<std::vector<PathState>> segments(states.size() - 1);
  forEach(workers, ctx, segments.size(), [&](PlanningContext& c, size_t k) {
    segments[k] = replayEdge(c, ompl.space, *ompl.validator, states[k], states[k + 1]);
  });
  std::vector<PathState> path;
  for (std::vector<PathState>& segment : segments) {
    // At a waypoint the arriving continuation and the node's own shape are both kept unless
    // identical: they share a configuration and lie within one step bound of each other.
    appendSegment(path, std::move(segment));
  }
  return path;
}

/// The path's clearances and largest step into the report, then the planner's own check of
/// every promise: solved, or failed_check (a bug) with the reason.
void measureAndCheck(PlanningContext& ctx, PlanningWorkers* workers, PlanResult& result) {
  PlanReport& report = result.report;
  const PathMeasures measures = measurePath(ctx, result.path, kClearanceCap, workers);
  report.min_clearance = measures.min_clearance;
  report.min_clearance_between = measures.min_clearance_between;
  report.clearance_by_obstacle = measures.clearance_by_obstacle;
  report.max_step = measures.max_step;
  if (const std::string why = pathProblem(ctx, result.path, measures, workers); !why.empty()) {
    report.status = PlanStatus::kFailedCheck;
    report.message =
        "internal error, please report it: the path found fails the planner's own check: " + why;
    return;
  }
  report.status = PlanStatus::kSolved;
}

/// The report's statistics, put together from the parts that counted them: the context's work,
/// the sampler's draws, the kept checks' edges, the corridor search, and the workers' (ompl and
/// workers are null before the search).
PlanningStats collectStats(const PlanningContext& ctx, const OmplProblem* ompl,
                           const PlanningWorkers* workers) {
  PlanningStats stats;
  stats.work = ctx.work();
  if (ompl) {
    stats.sampling = ompl->sampling;
    stats.passages = ompl->passage_counts;
    stats.edges = ompl->records.edges();
    stats.corridor = ompl->corridor;
  }
  if (workers) {
    stats.work += workers->work();
    stats.edges += workers->edges();
    stats.parallel = workers->parallel();
  }
  return stats;
}

}  // namespace

const char* toString(PlanStatus s) {
  switch (s) {
    case PlanStatus::kSolved:
      return "solved";
    case PlanStatus::kNoPath:
      return "no_path";
    case PlanStatus::kInterrupted:
      return "interrupted";
    case PlanStatus::kInvalidStart:
      return "invalid_start";
    case PlanStatus::kInvalidGoal:
      return "invalid_goal";
    case PlanStatus::kFailedCheck:
      return "failed_check";
  }
  return "?";
}

std::string configurationProblem(PlanningContext& ctx, const Configuration& c) {
  const Bounds& bounds = ctx.problem().bounds;
  if (!bounds.contains(c.constraint))
    return "its constraint is outside the bounds";
  if (!ctx.problem().anchor && !bounds.contains(Eigen::Vector3d(c.pose.translation())))
    return "its position is outside the bounds";
  if (Status ok = c.constraint.validate(ctx.lattice()); !ok)
    return ok.error().message;
  const Deformation d = ctx.deformation(c.constraint);
  if (!d.valid())
    return describe(ctx, d);
  ctx.markNode(c.constraint);
  if (!ctx.collisionFree(d.shape, c.pose))
    return collisionProblem(ctx.clearance(d.shape, c.pose, 1.0), ctx.problem().clearance);
  return "";
}

PlanResult plan(const PlanningProblem& problem_in, CollisionWorld& world,
                const PlannerSettings& settings, const PlanCallbacks& callbacks) {
  const Stopwatch watch;
  // The readers (scenario, command line, Python) refuse bad settings with their own messages.
  assert(settings.validate() && "plan() takes validated settings (PlannerSettings::validate)");
  seedOmplOnce();
  const Lattice lattice = Lattice::create(problem_in.object).value();
  PlanningProblem problem = problem_in;
  problem.anchor_base = anchorBase(problem, lattice, world);
  PlanningContext ctx(lattice, problem, world, settings);
  PlanResult result;
  PlanReport& report = result.report;
  report.step_bound = ctx.stepBound();
  report.anchor_base = problem.anchor_base;
  std::unique_ptr<PlanningWorkers> workers;  // from the search on, with threads > 1
  const auto finish = [&](const OmplProblem* ompl) -> PlanResult& {
    report.seconds = watch.seconds();
    report.stats = collectStats(ctx, ompl, workers.get());
    return result;
  };

  const Stopwatch start_and_goal;
  const bool ends_valid = startAndGoalValid(ctx, report);
  report.phases.start_and_goal = start_and_goal.seconds();
  if (!ends_valid)
    return finish(nullptr);
  PhaseDeadline deadline(callbacks.stop, watch);
  deadline.stopAt(settings.time_limit -
                  std::min(kReservedShare * settings.time_limit, kMostReserved));
  const StopCondition stopped = [&deadline] { return deadline(); };
  ctx.setStop(stopped);
  const Stopwatch setup;
  OmplProblem ompl(lattice, ctx, settings, stopped);  // its records fill as motions are accepted
  if (settings.threads > 1)
    workers = std::make_unique<PlanningWorkers>(settings.threads, ompl.si, ompl.space, ctx,
                                                *ompl.validator, ompl.records);
  report.phases.setup = setup.seconds();
  const Stopwatch searching;
  std::vector<ob::State*> states =
      search(ompl, lattice, settings, workers.get(), stopped, callbacks, watch, report);
  report.phases.search = searching.seconds();
  if (states.empty()) {
    report.status = deadline.requested() ? PlanStatus::kInterrupted : PlanStatus::kNoPath;
    return finish(&ompl);
  }
  // Smoothing stops in time for the dense path of the path as it stands (smoothing only
  // shortens it).
  const double dense_seconds = densePathSeconds(ompl, ctx, workers.get(), states);
  deadline.stopAt(settings.time_limit - dense_seconds);
  smooth(ompl, states, stopped, report);
  deadline.never();
  const Stopwatch replay;
  for (const ob::State* s : states)
    result.waypoints.push_back(ompl.space.configuration(s));
  result.path = densePath(ompl, ctx, workers.get(), states);
  for (ob::State* s : states)
    ompl.si->freeState(s);
  measureAndCheck(ctx, workers.get(), result);
  report.phases.dense_path = replay.seconds();
  return finish(&ompl);
}

}  // namespace defvol
