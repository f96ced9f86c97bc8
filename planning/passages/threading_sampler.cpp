#include "planning/passages/threading_sampler.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/units.h"

namespace defvol {

namespace {

/// B moves a thirty-second of the length from state to state: the cable's shape changes fast
/// as B turns through an opening, and each state is continued from the one before.
constexpr double kStatesPerLength = 32.0;
/// The spread of a later row's lean: B's axis tilted [rad], B moved aside (times the route's
/// open clearance).
constexpr double kTiltSigma = 25.0 * kPi / 180.0;
constexpr double kOffsetSigma = 0.4;
/// Where a state is not free: this many changes to the lean tried there, each of half a row's
/// spread.
constexpr int kSteers = 8;
constexpr double kSteerShare = 0.5;
/// The most rounds a row waits after rows that moved no frontier on.
constexpr int kMostWait = 8;
/// A route longer than kWinding times the way straight from B's start to its goal winds round
/// something; one that does not waits kRoundsFirst rounds of the roadmap (ten milestones each)
/// before its first row.
constexpr double kWinding = 2.0;
constexpr int kRoundsFirst = 10;

/// The unit u turned a fraction t of the way onto the unit v, about their common normal.
Eigen::Vector3d turnedTowards(const Eigen::Vector3d& u, const Eigen::Vector3d& v, double t) {
  const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(u, v);
  return (Eigen::Quaterniond::Identity().slerp(std::clamp(t, 0.0, 1.0), q) * u).normalized();
}

}  // namespace

ThreadingSampler::ThreadingSampler(PlanningContext& ctx, PassageCounts& counts, std::uint32_t seed,
                                   EdgeCheck check)
    : ctx_(ctx), counts_(counts), check_(std::move(check)) {
  rng_.setLocalSeed(seed);
  const PlanningProblem& problem = ctx.problem();
  start_axis_ = problem.anchor->linear() * problem.start.constraint.axis();
  goal_axis_ = problem.anchor->linear() * problem.goal.constraint.axis();
}

Eigen::Vector3d ThreadingSampler::axisAt(double s) const {
  const Corridor& way = route_->way;
  // The way B travels, over a few cells: the cable behind B cannot turn as sharply as the route
  // does round a post.
  const double h = 0.04 * ctx_.lattice().length();
  if (s <= first_narrow_)
    return turnedTowards(start_axis_, way.tangent(first_narrow_, h),
                         first_narrow_ > 0.0 ? s / first_narrow_ : 1.0);
  if (s >= last_narrow_) {
    const double rest = way.length() - last_narrow_;
    return turnedTowards(way.tangent(last_narrow_, h), goal_axis_,
                         rest > 0.0 ? (s - last_narrow_) / rest : 1.0);
  }
  return way.tangent(s, h);
}

PipeConstraint ThreadingSampler::at(const Lean& lean, double s) const {
  const Corridor& way = route_->way;
  const double w = std::sin(kPi * std::clamp(s / way.length(), 0.0, 1.0));
  const Eigen::Vector3d b = way.at(s) + w * lean.offset;
  const double angle = w * lean.tilt.norm();
  const Eigen::Vector3d axis =
      angle > 0.0 ? Eigen::Vector3d(Eigen::AngleAxisd(angle, lean.tilt.normalized()) * axisAt(s))
                  : axisAt(s);
  const Eigen::Isometry3d& anchor = *ctx_.problem().anchor;
  const Eigen::Vector3d centre = anchor.inverse() * b;
  return PipeConstraint::pointing(centre, anchor.linear().transpose() * axis);
}

ThreadingSampler::Lean ThreadingSampler::drawLean(double tilt, double offset) {
  // One number per statement, in a fixed order: the same seed, the same rows under any
  // compiler.
  Lean lean;
  for (int a = 0; a < 3; ++a)
    lean.tilt[a] = rng_.gaussian(0.0, tilt);
  for (int a = 0; a < 3; ++a)
    lean.offset[a] = rng_.gaussian(0.0, offset);
  return lean;
}

ThreadingSampler::Lean ThreadingSampler::nudged(const Lean& lean) {
  const Lean step = drawLean(kSteerShare * kTiltSigma, kSteerShare * kOffsetSigma * route_->open);
  return {lean.tilt + step.tilt, lean.offset + step.offset};
}

bool ThreadingSampler::advance(PassageRun& run, const Configuration& to) {
  ++counts_.states;
  if (!ctx_.problem().bounds.contains(to.constraint) || !check_(run.states.back(), to))
    return false;
  ++counts_.states_free;
  ctx_.markNode(to.constraint);
  return true;
}

bool ThreadingSampler::reach(Lean& lean, double s, PassageRun& run) {
  const auto attempt = [&](const Lean& l) {
    return advance(run, {at(l, s), *ctx_.problem().anchor});
  };
  bool free = attempt(lean);
  for (int k = 0; k < kSteers && !free; ++k) {
    const Lean steered = nudged(lean);
    ++counts_.steered;
    free = attempt(steered);
    if (free) {
      ++counts_.steered_free;
      lean = steered;
    }
  }
  if (!free)
    return false;
  run.states.push_back({at(lean, s), *ctx_.problem().anchor});
  run.params.push_back(s);
  return true;
}

std::vector<PassageRun> ThreadingSampler::next() {
  if (!searched_) {
    searched_ = true;
    route_ = threadingRoute(ctx_);
    if (route_) {
      // The route's openings: where it could not be pushed out to its open clearance.
      const Corridor& way = route_->way;
      first_narrow_ = last_narrow_ = 0.5 * way.length();
      bool any = false;
      for (std::size_t i = 0; i < way.points().size(); ++i) {
        if (way.room(way.arcAt(i)) >= 0.98 * route_->open)
          continue;
        last_narrow_ = way.arcAt(i);
        first_narrow_ = any ? first_narrow_ : last_narrow_;
        any = true;
      }
      // A route that does not wind (under twice the way straight from B's start to its goal)
      // is one the roadmap's own samples can follow: they get the first rounds, as the free
      // passages wait for a hundred milestones.
      const double straight = (way.points().back() - way.points().front()).norm();
      if (way.length() < kWinding * straight)
        wait_ = kRoundsFirst;
    }
  }
  if (!route_)
    return {};
  // A row that moved neither frontier on makes the next one wait a round longer, up to
  // kMostWait: where the rows cannot pass (a cable pressed along a clip's channel) the roadmap
  // keeps most of the time.
  if (wait_ > 0) {
    --wait_;
    return {};
  }
  ++counts_.proposed;
  ++counts_.threaded;
  const std::size_t dir = static_cast<std::size_t>(rows_ % 2);  // 0: from the start
  const bool fresh = rows_ < 2;
  ++rows_;
  const double span = route_->way.length();
  const int steps =
      std::max(2, static_cast<int>(std::ceil(span / ctx_.lattice().length() * kStatesPerLength)));
  const double ds = (dir == 0 ? 1.0 : -1.0) * span / steps;
  Frontier& frontier = frontier_[dir];
  // The row starts at its end of the problem (so that its first edge is the continuation from
  // that end's own shape), or at the frontier.
  PassageRun run;
  run.edges_checked = true;
  Lean lean;
  double s0 = dir == 0 ? 0.0 : span;
  if (!fresh && frontier.set && rng_.uniform01() < 0.5) {
    lean = nudged(frontier.lean);
    s0 = frontier.s;
    run.states.push_back(frontier.state);
  } else {
    if (!fresh)
      lean = drawLean(kTiltSigma, kOffsetSigma * route_->open);
    run.states.push_back(dir == 0 ? ctx_.problem().start : ctx_.problem().goal);
  }
  run.params.push_back(s0);
  // Each state reached from the one before; the row ends where it breaks (beyond, a state would
  // start from a shape solved afresh, joined to nothing: the rows after it go on from the
  // frontier instead).
  bool moved = false;
  for (int k = 1; !ctx_.stopRequested(); ++k) {
    const double s = s0 + k * ds;
    if (s <= 0.5 * std::abs(ds) || s >= span - 0.5 * std::abs(ds) || !reach(lean, s, run))
      break;
    const double progress = dir == 0 ? s : span - s;
    if (!frontier.set || progress > (dir == 0 ? frontier.s : span - frontier.s)) {
      frontier = {true, run.states.back(), s, lean};
      moved = true;
    }
  }
  patience_ = moved ? 0 : std::min(kMostWait, patience_ + 1);
  wait_ = patience_;
  if (run.states.size() < 2)
    return {};
  ++counts_.runs;
  return {std::move(run)};
}

std::optional<Configuration> ThreadingSampler::between(const PassageRun& run, std::size_t k,
                                                       double f) {
  // Reached from run.states[k] as every state of the row is: the chain joins it to k unchecked.
  ++counts_.between;
  const bool circular = ctx_.problem().bounds.circularTheta();
  const Configuration c = interpolate(run.states[k], run.states[k + 1], f, circular);
  PassageRun from;
  from.states.push_back(run.states[k]);
  if (!advance(from, c))
    return std::nullopt;
  return c;
}

}  // namespace defvol
