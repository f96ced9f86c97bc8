#include "solve/verdict.h"

#include <cmath>

namespace defvol {

namespace {

std::string instability(const std::optional<StabilityCheck>& stability) {
  std::string s = "its minimum-energy shape is not a stable equilibrium";
  if (stability && !std::isnan(stability->min_eigenvalue))
    s += " (smallest eigenvalue " + formatNumber(stability->min_eigenvalue) + " N/m)";
  return s;
}

}  // namespace

const char* toString(Fault fault) {
  switch (fault) {
    case Fault::kNone:
      return "none";
    case Fault::kNotConverged:
      return "not_converged";
    case Fault::kUnstable:
      return "unstable";
    case Fault::kLimits:
      return "limits";
    case Fault::kInverted:
      return "inverted_cells";
    case Fault::kSelfIntersection:
      return "self_intersection";
    case Fault::kCollision:
      return "collision";
    case Fault::kSnapThrough:
      return "snap_through";
    case Fault::kOtherEndShape:
      return "other_end_shape";
    case Fault::kStopped:
      return "stopped";
    case Fault::kBlendCollides:
      return "blend_collides";
    case Fault::kOutOfBounds:
      return "out_of_bounds";
  }
  return "?";
}

void Verdict::add(Fault f, std::string reason) {
  if (fault == Fault::kNone)
    fault = f;
  reasons.push_back(std::move(reason));
}

Verdict judgeShape(SolveStatus status, const ShapeReport* shape, const ShapeLimits& limits,
                   const std::optional<StabilityCheck>& stability) {
  Verdict v;
  // The solver's saddle verdict stands even if a later check disagrees: it is the safer answer.
  const bool unstable = status == SolveStatus::kUnstable || (stability && !stability->stable);
  if (unstable)
    v.add(Fault::kUnstable, instability(stability));
  if (status != SolveStatus::kConverged && status != SolveStatus::kUnstable) {
    v.add(Fault::kNotConverged,
          std::string("its shape minimization did not converge (") + toString(status) + ")");
  }
  if (shape == nullptr || status == SolveStatus::kInvalidStart)
    return v;
  if (shape->strain_max > limits.strain) {
    v.add(Fault::kLimits, "its strain " + formatNumber(shape->strain_max) + " exceeds the limit " +
                              formatNumber(limits.strain));
  }
  if (shape->curvature_max > limits.curvature) {
    v.add(Fault::kLimits, "its curvature " + formatNumber(shape->curvature_max) +
                              " 1/m exceeds the limit " + formatNumber(limits.curvature) + " 1/m");
  }
  if (shape->inverted_cells > 0) {
    v.add(Fault::kInverted, std::to_string(shape->inverted_cells) + " of its cells are inverted");
  }
  if (shape->self_intersecting)
    v.add(Fault::kSelfIntersection, "its shape intersects itself");
  return v;
}

}  // namespace defvol
