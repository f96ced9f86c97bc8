#include "solve/shape_verdict.h"

#include <cmath>

namespace defvol {

namespace {

void add(ShapeVerdict& v, ShapeFault fault, std::string reason) {
  if (v.fault == ShapeFault::kNone)
    v.fault = fault;
  v.reasons.push_back(std::move(reason));
}

std::string instability(const std::optional<StabilityCheck>& stability) {
  std::string s = "its minimum-energy shape is not a stable equilibrium";
  if (stability && !std::isnan(stability->min_eigenvalue))
    s += " (smallest eigenvalue " + formatNumber(stability->min_eigenvalue) + " N/m)";
  return s;
}

}  // namespace

ShapeVerdict judgeShape(SolveStatus status, const ShapeReport* shape, const ShapeLimits& limits,
                        const std::optional<StabilityCheck>& stability) {
  ShapeVerdict v;
  // The solver's saddle verdict stands even if a later check disagrees: it is the safer answer.
  const bool unstable = status == SolveStatus::kUnstable || (stability && !stability->stable);
  if (unstable)
    add(v, ShapeFault::kUnstable, instability(stability));
  if (status != SolveStatus::kConverged && status != SolveStatus::kUnstable) {
    add(v, ShapeFault::kNotConverged,
        std::string("its shape minimization did not converge (") + toString(status) + ")");
  }
  if (shape == nullptr || status == SolveStatus::kInvalidStart)
    return v;
  if (shape->strain_max > limits.strain) {
    add(v, ShapeFault::kLimits,
        "its strain " + formatNumber(shape->strain_max) + " exceeds the limit " +
            formatNumber(limits.strain));
  }
  if (shape->curvature_max > limits.curvature) {
    add(v, ShapeFault::kLimits,
        "its curvature " + formatNumber(shape->curvature_max) + " 1/m exceeds the limit " +
            formatNumber(limits.curvature) + " 1/m");
  }
  if (shape->inverted_cells > 0) {
    add(v, ShapeFault::kInverted,
        std::to_string(shape->inverted_cells) + " of its cells are inverted");
  }
  if (shape->self_intersecting)
    add(v, ShapeFault::kSelfIntersection, "its shape intersects itself");
  return v;
}

}  // namespace defvol
