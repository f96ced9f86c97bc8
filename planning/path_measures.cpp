#include "planning/path_measures.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planning/planning_workers.h"

namespace defvol {

namespace {

/// The clearances of the dense path's states, computed only where they can decide a measure,
/// because measuring every state was most of a plan's time after its search. A state's
/// clearance to an obstacle changes by at most the largest mass motion to another state (a
/// cell is the hull of its masses), which is at most the path's motion in between. So from
/// "anchors" measured a reach beyond the cap, at most a reach of motion from every state, each
/// other state has a lower bound, and it is measured only when that bound could undercut a
/// minimum. The minima are those of measuring every state.
class SparseClearances {
  /// What a bound gives away for the round-off of the motions and of Bullet's distances [m].
  static constexpr double kSlack = 1e-6;

 public:
  SparseClearances(PlanningContext& ctx, PlanningWorkers* workers,
                   const std::vector<PathState>& path, double cap)
      : ctx_(ctx),
        workers_(workers),
        path_(path),
        cap_(cap),
        reach_(4.0 * ctx.stepBound()),
        obstacles_(static_cast<size_t>(ctx.world().obstacleCount())),
        value_(path.size()),
        bound_(path.size()),
        step_(path.size(), 0.0),
        motion_(path.size(), 0.0) {
    for (size_t k = 1; k < path.size(); ++k) {
      const PathState &p = path[k - 1], &s = path[k];
      step_[k] = maxMassMotion(p.shape, p.configuration.pose, s.shape, s.configuration.pose);
      motion_[k] = motion_[k - 1] + step_[k];
    }
  }

  /// The largest mass motion from state k − 1 to k [m].
  double step(size_t k) const { return step_[k]; }

  /// Exact clearances (capped) at the anchors, then at every state whose bound could undercut
  /// a per-obstacle or overall minimum.
  void measureStates(const std::vector<bool>& base) {
    base_ = base;
    measure(anchors(), cap_ + reach_);
    boundUnmeasured();
    std::vector<double> best(obstacles_, cap_);
    double best_here = cap_;
    for (size_t k = 0; k < path_.size(); ++k)
      if (measured(k)) {
        for (size_t o = 0; o < obstacles_; ++o)
          best[o] = std::min(best[o], value_[k][o]);
        best_here = std::min(best_here, here(k));
      }
    std::vector<size_t> wanted;
    for (size_t k = 0; k < path_.size(); ++k) {
      if (measured(k))
        continue;
      bool undercuts = hereBound(k) < best_here;
      for (size_t o = 0; o < obstacles_ && !undercuts; ++o)
        undercuts = bound_[k][o] < best[o];
      if (undercuts)
        wanted.push_back(k);
    }
    measure(wanted, cap_);
  }

  /// Then the pairs of consecutive states whose bound between them could undercut the smallest
  /// measured one.
  void measurePairs() {
    double best = cap_;
    for (size_t k = 1; k < path_.size(); ++k)
      if (measured(k - 1) && measured(k))
        best = std::min(best, between(k, here(k - 1), here(k)));
    std::vector<size_t> wanted;
    for (size_t k = 1; k < path_.size(); ++k) {
      if (measured(k - 1) && measured(k))
        continue;
      if (between(k, lowest(k - 1), lowest(k)) >= best)
        continue;
      for (size_t j : {k - 1, k})
        if (!measured(j) && (wanted.empty() || wanted.back() != j))
          wanted.push_back(j);
    }
    measure(wanted, cap_);
  }

  bool measured(size_t k) const { return obstacles_ == 0 || !value_[k].empty(); }
  const std::vector<double>& value(size_t k) const { return value_[k]; }

  /// A measured state's clearance to the obstacles other than the anchor's base.
  double here(size_t k) const { return leavingOutTheBase(value_[k]); }

  /// The bound between states k − 1 and k with clearances a and b.
  double between(size_t k, double a, double b) const { return 0.5 * (a + b - step_[k]); }

 private:
  /// States 0, the last, and one every two reaches of motion: each state is within reach of one.
  std::vector<size_t> anchors() const {
    std::vector<size_t> a = {0};
    for (size_t k = 1; k < path_.size(); ++k)
      if (k + 1 == path_.size() || motion_[k + 1] - motion_[a.back()] > 2.0 * reach_)
        a.push_back(k);
    return a;
  }

  /// Clearances at the states `which`, measured up to `up_to` ≥ cap; kept up to the cap, and
  /// up to `up_to` for the bounds.
  void measure(const std::vector<size_t>& which, double up_to) {
    if (obstacles_ == 0)
      return;
    std::vector<std::vector<double>> raw(which.size());
    forEach(workers_, ctx_, which.size(), [&](PlanningContext& c, size_t i) {
      const PathState& s = path_[which[i]];
      raw[i] = c.clearances(s.shape, s.configuration.pose, up_to);
    });
    for (size_t i = 0; i < which.size(); ++i) {
      std::vector<double>& v = value_[which[i]];
      bound_[which[i]] = raw[i];
      v = raw[i];
      for (double& x : v)
        x = std::clamp(x, -cap_, cap_);
    }
  }

  /// Each unmeasured state's lower bounds from the nearest anchors before and after it.
  void boundUnmeasured() {
    if (obstacles_ == 0)
      return;
    size_t before = 0;
    for (size_t k = 0; k < path_.size(); ++k) {
      if (measured(k)) {
        before = k;
        continue;
      }
      size_t after = k + 1;
      while (!measured(after))
        ++after;
      std::vector<double>& b = bound_[k];
      b.resize(obstacles_);
      const double from_before = motion_[k] - motion_[before] + kSlack;
      const double to_after = motion_[after] - motion_[k] + kSlack;
      for (size_t o = 0; o < obstacles_; ++o)
        b[o] = std::max(bound_[before][o] - from_before, bound_[after][o] - to_after);
    }
  }

  /// The smallest of per-obstacle clearances (or bounds), the anchor's base left out, at most
  /// the cap.
  double leavingOutTheBase(const std::vector<double>& per_obstacle) const {
    return clearanceBesidesTheBase(per_obstacle, base_, cap_);
  }

  double hereBound(size_t k) const { return leavingOutTheBase(bound_[k]); }

  /// The measured clearance, or the lower bound of an unmeasured one.
  double lowest(size_t k) const { return measured(k) ? here(k) : hereBound(k); }

  PlanningContext& ctx_;
  PlanningWorkers* workers_;
  const std::vector<PathState>& path_;
  const double cap_, reach_;
  const size_t obstacles_;
  std::vector<bool> base_;
  std::vector<std::vector<double>> value_;  ///< per state, exact and capped, or empty
  std::vector<std::vector<double>> bound_;  ///< per state, a lower bound (exact where measured)
  std::vector<double> step_;                ///< #S, the motion from the state before [m]
  std::vector<double> motion_;              ///< #S, path motion from state 0 [m]
};

}  // namespace

PathMeasures measurePath(PlanningContext& ctx, const std::vector<PathState>& path, double cap,
                         PlanningWorkers* workers) {
  PathMeasures m;
  if (path.empty())
    return m;
  const size_t obstacles = static_cast<size_t>(ctx.world().obstacleCount());
  SparseClearances clearances(ctx, workers, path, cap);
  clearances.measureStates(ctx.problem().anchor_base);
  clearances.measurePairs();
  m.clearance_by_obstacle.assign(obstacles, cap);
  m.min_clearance = cap;
  m.min_clearance_between = cap;
  for (size_t k = 0; k < path.size(); ++k) {
    if (k > 0) {
      m.max_step = std::max(m.max_step, clearances.step(k));
      if (clearances.measured(k - 1) && clearances.measured(k))
        m.min_clearance_between =
            std::min(m.min_clearance_between,
                     clearances.between(k, clearances.here(k - 1), clearances.here(k)));
    }
    if (!clearances.measured(k))
      continue;
    for (size_t o = 0; o < obstacles; ++o)
      m.clearance_by_obstacle[o] = std::min(m.clearance_by_obstacle[o], clearances.value(k)[o]);
    m.min_clearance = std::min(m.min_clearance, clearances.here(k));
  }
  return m;
}

double clearanceBesidesTheBase(const std::vector<double>& per_obstacle,
                               const std::vector<bool>& base, double cap) {
  double h = cap;
  for (size_t o = 0; o < per_obstacle.size(); ++o)
    if (o >= base.size() || !base[o])
      h = std::min(h, per_obstacle[o]);
  return h;
}

std::vector<bool> anchorBase(const PlanningProblem& problem, const Lattice& lattice,
                             CollisionWorld& world) {
  std::vector<bool> base(static_cast<size_t>(world.obstacleCount()), false);
  if (!problem.anchor || base.empty())
    return base;
  // Face A alone, as a slab a thousandth of a spacing thick: its clearance per obstacle.
  LatticeSettings face = problem.object;
  face.dims[0] = 2;
  face.spacing[0] = 1e-3 * lattice.spacing()[0];
  const Result<Lattice> slab = Lattice::create(face);
  assert(slab.ok() && "a valid lattice's face is a valid lattice");
  world.setBody(slab.value().cells(), slab.value().rest());
  const double reach = lattice.spacing()[0] + problem.clearance;
  const std::vector<double> c =
      world.at(slab.value().rest(), *problem.anchor).clearances(2.0 * reach);
  world.setBody(lattice.cells(), lattice.rest());  // the slab goes out of scope
  for (size_t o = 0; o < base.size(); ++o)
    base[o] = c[o] <= reach;
  return base;
}

}  // namespace defvol
