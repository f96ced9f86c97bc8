#include "planning/local_planner.h"

#include <algorithm>
#include <cmath>

#include "body/initial_guess.h"

namespace defvol {

namespace {

/// A rough bound of the mass motion from a to b [m], to size the first step: translation, plus
/// rotation times the pipe's length, plus B's motion, plus B's turn times half the length.
double motionEstimate(const Lattice& lattice, const Configuration& a, const Configuration& b,
                      bool circular_theta) {
  const double L = lattice.length();
  const double rotation = Eigen::AngleAxisd(a.pose.linear().transpose() * b.pose.linear()).angle();
  const PipeConstraint &p = a.constraint, &q = b.constraint;
  const double turn = std::hypot(thetaChange(p.theta, q.theta, circular_theta), q.phi - p.phi);
  return (b.pose.translation() - a.pose.translation()).norm() + L * rotation +
         std::hypot(q.x - p.x, q.y - p.y, q.z - p.z) + 0.5 * L * turn;
}

/// The shapes along a motion from a to b, one solve per step. Shared by planLocally and
/// replayLocally so that a replay repeats the planning's arithmetic exactly.
/// Each solve starts from a predictor: the secant through the last two accepted shapes, or, for
/// the first step, the last shape moved by the change of the Hermite guess (cutting a warm
/// start's Newton iterations from about 5 to about 2). A predictor outside the energy's domain
/// falls back to the last shape. With warm starts off (the paper's scheme) every step starts
/// from the Hermite guess.
class Continuation {
 public:
  Continuation(PlanningContext& ctx, const Configuration& a, const Configuration& b,
               const Deformation& shape_a)
      : ctx_(ctx),
        a_(a),
        b_(b),
        rigid_(sameConstraint(a.constraint, b.constraint)),
        circular_(ctx.problem().bounds.circularTheta()),
        last_(shape_a) {}

  const Deformation& last() const { return last_; }
  double t() const { return t_; }

  /// The shape at t_next > t(), not yet accepted.
  Deformation trial(double t_next) const {
    if (rigid_)
      return last_;  // a rigid motion keeps the shape
    const PipeConstraint c = interpolate(a_, b_, t_next, circular_).constraint;
    if (!ctx_.settings().warm_start)
      return ctx_.solve(c, hermiteGuess(ctx_.lattice(), c));
    Positions predicted;
    if (has_previous_) {
      predicted = last_.shape + (last_.shape - previous_) * ((t_next - t_) / (t_ - t_previous_));
    } else {
      const PipeConstraint now = interpolate(a_, b_, t_, circular_).constraint;
      predicted = last_.shape + hermiteGuess(ctx_.lattice(), c) - hermiteGuess(ctx_.lattice(), now);
    }
    Deformation d = ctx_.solve(c, predicted);
    if (d.verdict == Fault::kNotConverged && !std::isfinite(d.energy))
      d = ctx_.solve(c, last_.shape);
    return d;
  }

  void accept(double t, Deformation d) {
    previous_ = std::move(last_.shape);
    t_previous_ = t_;
    has_previous_ = true;
    t_ = t;
    last_ = std::move(d);
  }

 private:
  PlanningContext& ctx_;
  Configuration a_, b_;
  bool rigid_;
  bool circular_;
  Deformation last_;
  double t_ = 0.0;
  Positions previous_;
  double t_previous_ = 0.0;
  bool has_previous_ = false;
};

}  // namespace

double maxMassMotion(const Positions& X, const Eigen::Isometry3d& P, const Positions& Y,
                     const Eigen::Isometry3d& Q) {
  double worst = 0.0;
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    const Eigen::Vector3d x = P * X.row(i).transpose();
    const Eigen::Vector3d y = Q * Y.row(i).transpose();
    worst = std::max(worst, (x - y).squaredNorm());
  }
  return std::sqrt(worst);
}

bool blendCollides(PlanningContext& ctx, const Configuration& a, const Positions& shape_a,
                   const Configuration& b, const Positions& shape_b) {
  // Coarse to fine, so that a collision near the middle, the likeliest place, is met first.
  for (const double t : {0.5, 0.25, 0.75, 0.125, 0.375, 0.625, 0.875}) {
    const Positions blend = (1.0 - t) * shape_a + t * shape_b;
    if (!ctx.collisionFree(blend, interpolate(a, b, t, ctx.problem().bounds.circularTheta()).pose,
                           0.0))
      return true;
  }
  return false;
}

namespace {

/// A bound of how fast any point of the body moves along a rigid motion from a to b [m per unit
/// of t]: the translation's length plus the turn's angle times the farthest mass from face A's
/// origin (the interpolation turns about that origin at a constant rate, slerp). A point of a
/// cell's hull moves as the same convex combination of its masses, so no faster.
double rigidSpeed(const Positions& X, const Configuration& a, const Configuration& b) {
  const double turn = Eigen::AngleAxisd(a.pose.linear().transpose() * b.pose.linear()).angle();
  return (b.pose.translation() - a.pose.translation()).norm() +
         turn * X.rowwise().norm().maxCoeff();
}

/// A motion that keeps the shape (a and b share their constraint) by conservative advancement:
/// a checked pose whose clearance d exceeds the margin certifies the motion onwards while no
/// point has moved further than d − margin, so the next pose checked is that far on. Where d
/// is under the margin plus the step bound, the step is the bound's, as a deforming motion's.
/// The steps recorded are at most the bound apart (the dense path's promise) and cost nothing:
/// the shape is known. In the open this checks a tenth of the poses stepping by the bound does.
LocalPlan planRigidly(PlanningContext& ctx, const Configuration& a, const Deformation& shape,
                      const Configuration& b, const Positions* shape_b) {
  // How far beyond the margin the clearance is measured, in step bounds: farther certifies
  // longer steps, but each query meets more of the obstacles and costs more. So the reach
  // doubles while nothing is within it, up to kMaxReach, and shrinks to twice the room found.
  constexpr double kMaxReach = 8.0;
  LocalPlan plan;
  plan.max_energy = shape.energy;
  plan.last = shape;
  const double margin = ctx.problem().clearance, bound = ctx.stepBound();
  const double speed = rigidSpeed(shape.shape, a, b);
  double reach = 1.0;
  const auto clearanceAt = [&](double t) {
    const double cap = margin + reach * bound;
    const double d = ctx.clearance(
        shape.shape, interpolate(a, b, t, ctx.problem().bounds.circularTheta()).pose, cap);
    reach = std::clamp(d >= cap ? 2.0 * reach : 2.0 * (d - margin) / bound, 1.0, kMaxReach);
    return d;
  };
  double t = 0.0, d = clearanceAt(0.0);
  while (t < 1.0) {
    if (ctx.stopRequested()) {
      plan.rejection = Fault::kStopped;
      break;
    }
    const double length = std::max(d - margin, bound);
    const double t_next = speed > 0.0 ? std::min(1.0, t + length / speed) : 1.0;
    d = clearanceAt(t_next);
    if (d <= margin) {
      plan.rejection = Fault::kCollision;
      break;
    }
    t = t_next;
  }
  // The steps recorded: evenly a step bound of motion apart, whatever poses were checked.
  const double h = speed > 0.0 ? bound / speed : 1.0;
  for (double k = 1.0; k * h < t; k += 1.0)
    plan.steps.push_back(k * h);
  if (t > 0.0)
    plan.steps.push_back(t);
  plan.reached = t;
  if (plan.valid() && shape_b &&
      maxMassMotion(shape.shape, b.pose, *shape_b, b.pose) > ctx.stepBound())
    plan.rejection = Fault::kOtherEndShape;
  return plan;
}

}  // namespace

LocalPlan planLocally(PlanningContext& ctx, const Configuration& a, const Deformation& shape_a,
                      const Configuration& b, const Positions* shape_b) {
  LocalPlan plan;
  plan.max_energy = shape_a.energy;
  if (shape_b && ctx.settings().blend_probe && blendCollides(ctx, a, shape_a.shape, b, *shape_b)) {
    plan.rejection = Fault::kBlendCollides;
    plan.last = shape_a;
    return plan;
  }
  if (sameConstraint(a.constraint, b.constraint) && ctx.settings().conservative_advancement)
    return planRigidly(ctx, a, shape_a, b, shape_b);
  const double bound = ctx.stepBound();
  const double estimate = motionEstimate(ctx.lattice(), a, b, ctx.problem().bounds.circularTheta());
  const double first = std::min(1.0, bound / std::max(estimate, 1e-12));
  const double smallest = first * 1e-3;
  Continuation path(ctx, a, b, shape_a);
  Configuration at = a;
  double dt = first;
  const bool deforms = !sameConstraint(a.constraint, b.constraint);
  const auto done = [&](Fault why) {
    plan.rejection = why;
    plan.reached = path.t();
    plan.last = path.last();
    return plan;
  };
  while (path.t() < 1.0) {
    if (ctx.stopRequested())
      return done(Fault::kStopped);
    const double t_next = std::min(1.0, path.t() + dt);
    const Configuration next = interpolate(a, b, t_next, ctx.problem().bounds.circularTheta());
    Deformation d = path.trial(t_next);
    const double moved = maxMassMotion(path.last().shape, at.pose, d.shape, next.pose);
    if (moved > bound) {
      if (dt <= smallest)
        return done(Fault::kSnapThrough);
      dt = std::max(0.5 * dt, smallest);
      continue;
    }
    if (!d.valid())
      return done(d.verdict);
    // Face A's position is inside the bounds at both ends, but where face B is held while the
    // shape changes (interpolate) it swings and can leave them between. (A rigid motion moves
    // it straight.)
    if (deforms && !ctx.problem().anchored() &&
        !ctx.problem().bounds.contains(Eigen::Vector3d(next.pose.translation())))
      return done(Fault::kOutOfBounds);
    if (!ctx.collisionFree(d.shape, next.pose))
      return done(Fault::kCollision);
    plan.max_energy = std::max(plan.max_energy, d.energy);
    path.accept(t_next, std::move(d));
    at = next;
    plan.steps.push_back(t_next);
    // Grow again after easy steps: a step that moved masses by less than half the bound.
    if (moved < 0.5 * bound)
      dt = std::min(1.0, 1.5 * dt);
  }
  if (shape_b && maxMassMotion(path.last().shape, b.pose, *shape_b, b.pose) > bound)
    return done(Fault::kOtherEndShape);
  return done(Fault::kNone);
}

std::vector<PathState> replayLocally(PlanningContext& ctx, const Configuration& a,
                                     const Deformation& shape_a, const Configuration& b,
                                     const std::vector<double>& steps) {
  std::vector<PathState> states;
  states.push_back({a, shape_a.energy, shape_a.shape});
  Continuation path(ctx, a, b, shape_a);
  for (double t : steps) {
    path.accept(t, path.trial(t));
    states.push_back({interpolate(a, b, t, ctx.problem().bounds.circularTheta()),
                      path.last().energy, path.last().shape});
  }
  return states;
}

}  // namespace defvol
