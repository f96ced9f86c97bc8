#include "planning/planning_context.h"

#include <algorithm>

#include "body/initial_guess.h"
#include "core/stopwatch.h"

namespace defvol {

namespace {

SolverSettings solverSettings(const PlannerSettings& settings) {
  SolverSettings s;
  s.kind = settings.solver;
  return s;
}

}  // namespace

PlanningContext::PlanningContext(const Lattice& lattice, const PlanningProblem& problem,
                                 CollisionWorld& world, const PlannerSettings& settings)
    : lattice_(lattice),
      problem_(problem),
      world_(world),
      settings_(settings),
      solver_(lattice, solverSettings(settings)),
      shapes_(std::make_shared<Shapes>()) {
  step_bound_ = defvol::stepBound(lattice.spacing(), settings.resolution);
  world_.setBody(lattice_.cells(), lattice_.rest());
}

PlanningContext::PlanningContext(const PlanningContext& parent, CollisionWorld& world)
    : lattice_(parent.lattice_),
      problem_(parent.problem_),
      world_(world),
      settings_(parent.settings_),
      solver_(parent.lattice_, solverSettings(parent.settings_)),
      step_bound_(parent.step_bound_),
      shapes_(parent.shapes_) {
  world_.setBody(lattice_.cells(), lattice_.rest());
}

Fault PlanningContext::judge(const SolveResult& r) const {
  // A solve that did not converge is judged on its status alone: its shape is not checked.
  const ShapeReport shape = r.converged() ? checkShape(lattice_, r.positions) : ShapeReport{};
  return judgeShape(r.status, r.converged() ? &shape : nullptr, problem_.limits).fault;
}

Deformation PlanningContext::solve(const PipeConstraint& c, const Positions& start) {
  SolveResult r;
  {
    ScopedTimer timer(work_.minimization_seconds);
    r = solver_.solve(c.fixedMasses(lattice_), start);
    ++work_.minimizations;
  }
  Deformation d;
  d.verdict = judge(r);
  d.status = r.status;
  d.energy = r.energy;
  d.shape = std::move(r.positions);
  return d;
}

const Deformation& PlanningContext::deformation(const PipeConstraint& c) {
  const Key key = keyOf(c);
  {
    std::lock_guard<std::mutex> lock(shapes_->mutex);
    if (auto it = shapes_->continued.find(key); it != shapes_->continued.end())
      return it->second;
    if (settings_.cache)
      if (auto it = shapes_->cache.find(key); it != shapes_->cache.end())
        return it->second;
  }
  // Minimized outside the lock: a sibling missing the same key computes the same shape, and the
  // first to store it wins.
  Deformation d = solve(c, hermiteGuess(lattice_, c));
  if (!settings_.cache) {
    scratch_ = std::move(d);
    return scratch_;
  }
  std::lock_guard<std::mutex> lock(shapes_->mutex);
  return shapes_->cache.emplace(key, std::move(d)).first->second;
}

void PlanningContext::remember(const PipeConstraint& c, Deformation d) {
  std::lock_guard<std::mutex> lock(shapes_->mutex);
  shapes_->continued[keyOf(c)] = std::move(d);
}

void PlanningContext::markNode(const PipeConstraint& c) {
  std::lock_guard<std::mutex> lock(shapes_->mutex);
  shapes_->nodes.insert(keyOf(c));
}

bool PlanningContext::known(const PipeConstraint& c) const {
  const Key key = keyOf(c);
  std::lock_guard<std::mutex> lock(shapes_->mutex);
  return shapes_->continued.count(key) > 0 || shapes_->nodes.count(key) > 0;
}

bool PlanningContext::collisionFree(const Positions& X, const Eigen::Isometry3d& pose) {
  return collisionFree(X, pose, problem_.clearance);
}

bool PlanningContext::collisionFree(const Positions& X, const Eigen::Isometry3d& pose,
                                    double margin) {
  ScopedTimer timer(work_.collision_seconds);
  ++work_.collision_checks;
  return !world_.at(X, pose).inCollision(margin);
}

double PlanningContext::clearance(const Positions& X, const Eigen::Isometry3d& pose, double cap) {
  ScopedTimer timer(work_.collision_seconds);
  ++work_.collision_checks;
  return world_.obstacleCount() > 0 ? world_.at(X, pose).clearance(cap) : cap;
}

std::vector<double> PlanningContext::clearances(const Positions& X, const Eigen::Isometry3d& pose,
                                                double cap) {
  ScopedTimer timer(work_.collision_seconds);
  ++work_.collision_checks;
  return world_.at(X, pose).clearances(cap);
}

}  // namespace defvol
