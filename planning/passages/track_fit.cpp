#include "planning/passages/track_fit.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

#include "body/centre_line.h"

namespace defvol {

namespace {

/// The constraint's five (x, y, z, θ, φ), then face A moved across its own axis (dy, dz along its
/// y and z) and tilted about them (ry, rz): the four of a pose that neither slide face A along
/// the track (its arc length is the laying's) nor roll the section about the pipe.
using Params = Eigen::Matrix<double, 9, 1>;
constexpr int kConstraintParams = 5;

PipeConstraint constraintOf(const Params& p) {
  return {p[0], p[1], p[2], p[3], p[4]};
}
Eigen::Isometry3d poseOf(const Eigen::Isometry3d& laid, const Params& p) {
  return laid * Eigen::Translation3d(0.0, p[5], p[6]) *
         Eigen::AngleAxisd(p[7], Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(p[8], Eigen::Vector3d::UnitZ());
}

/// The track's points at the lattice slices' rest arc lengths from sigma: #nx by 3.
Eigen::MatrixX3d targets(const Lattice& lattice, const Corridor& curve, double sigma) {
  Eigen::MatrixX3d Y(lattice.nx(), 3);
  for (int i = 0; i < lattice.nx(); ++i)
    Y.row(i) = curve.at(sigma + i * lattice.spacing()[0]).transpose();
  return Y;
}

/// The residuals of a shape's centre line placed at face A's pose from Y (#nx by 3).
Eigen::VectorXd residual(const Lattice& lattice, const Positions& shape,
                         const Eigen::Isometry3d& pose, const Eigen::MatrixX3d& Y) {
  const Eigen::MatrixX3d C = centreLine(lattice, shape);
  const Eigen::MatrixX3d placed =
      (C * pose.linear().transpose()).rowwise() + pose.translation().transpose();
  const Eigen::MatrixX3d d = placed - Y;
  return Eigen::Map<const Eigen::VectorXd>(d.data(), d.size());
}

}  // namespace

std::optional<TrackFit> fitToCurve(PlanningContext& ctx, const Corridor& curve, double sigma,
                                   const Configuration& start, const Deformation& shape,
                                   const std::function<bool(const TrackFit&)>& good,
                                   int iterations) {
  const Lattice& lattice = ctx.lattice();
  const Bounds& bounds = ctx.problem().bounds;
  const Eigen::MatrixX3d Y = targets(lattice, curve, sigma);
  // Finite-difference steps: a millimetre per metre of length, a milliradian.
  const double h_length = 1e-3 * lattice.length();
  const std::array<double, 9> h{h_length, h_length, h_length, 1e-3, 1e-3,
                                h_length, h_length, 1e-3,     1e-3};
  const PipeConstraint& c0 = start.constraint;
  Params p;
  p << c0.x, c0.y, c0.z, c0.theta, c0.phi, 0.0, 0.0, 0.0, 0.0;
  Deformation d = shape;
  // Face A stays at the laying's arc length with the laying's roll: it moves only across the
  // pipe and tilts, so that the elastic shape can be centred in the way (with face A held, a
  // shape that cuts a corner must leave it at the end). (A rigid fit of the whole pose leaves
  // the roll free, and neighbouring fits rolled tens of degrees apart, so that the motion between
  // them, interpolating constraint and pose, swung the pipe sideways.)
  const auto residualOf = [&](const Positions& X, const Params& q) {
    return residual(lattice, X, poseOf(start.pose, q), Y);
  };
  Eigen::VectorXd best = residualOf(d.shape, p);
  const double first = best.squaredNorm();
  // Already on the track (a straight pipe laid on a straight track): a fit cannot move it off
  // an obstacle.
  if (std::sqrt(first / lattice.nx()) < 1e-3 * lattice.length())
    return std::nullopt;
  const auto fitOf = [&] {
    TrackFit fit;
    fit.configuration.constraint = constraintOf(p);
    fit.configuration.pose = poseOf(start.pose, p);
    fit.deformation = d;
    fit.rms = std::sqrt(best.squaredNorm() / lattice.nx());
    return fit;
  };
  double lambda = 1e-2;
  for (int it = 0; it < iterations; ++it) {
    Eigen::MatrixXd J(best.size(), 9);
    for (int k = 0; k < kConstraintParams; ++k) {
      // Forward, or backward where forward leaves the valid shapes (a limit reached).
      double hk = h[static_cast<size_t>(k)];
      Params q = p;
      q[k] += hk;
      Deformation probe = ctx.solve(constraintOf(q), d.shape);
      if (!probe.valid()) {
        hk = -hk;
        q[k] = p[k] + hk;
        probe = ctx.solve(constraintOf(q), d.shape);
      }
      if (!probe.valid()) {
        return std::nullopt;
      }
      J.col(k) = (residualOf(probe.shape, p) - best) / hk;
    }
    // The pose's columns move the shape rigidly: no minimization.
    for (int k = kConstraintParams; k < 9; ++k) {
      Params q = p;
      q[k] += h[static_cast<size_t>(k)];
      J.col(k) = (residualOf(d.shape, q) - best) / h[static_cast<size_t>(k)];
    }
    // Levenberg–Marquardt on the scaled normal equations: one try per iteration, the damping
    // raised after a step that does not improve and lowered after one that does.
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    const Eigen::Matrix<double, 9, 9> A =
        JtJ + lambda * Eigen::Matrix<double, 9, 9>(JtJ.diagonal().asDiagonal());
    const Params step = A.ldlt().solve(-J.transpose() * best);
    Params q = p + step;
    for (int k = 0; k < kConstraintParams; ++k)
      q[k] = std::clamp(q[k], bounds.constraint_min[static_cast<size_t>(k)],
                        bounds.constraint_max[static_cast<size_t>(k)]);
    // On a circle θ passes ±180° (its bounds are no wall there), kept within a half turn.
    if (bounds.circularTheta())
      q[3] = std::remainder(p[3] + step[3], 2.0 * M_PI);
    Deformation trial = ctx.solve(constraintOf(q), d.shape);
    if (!trial.valid()) {
      lambda *= 10.0;
      continue;
    }
    Eigen::VectorXd r = residualOf(trial.shape, q);
    if (r.squaredNorm() >= best.squaredNorm()) {
      lambda *= 10.0;
      continue;
    }
    lambda = std::max(1e-6, 0.3 * lambda);
    const double gain = 1.0 - r.squaredNorm() / best.squaredNorm();
    p = q;
    d = std::move(trial);
    best = std::move(r);
    if (gain < 1e-3 || good(fitOf()))
      break;
  }
  if (!(best.squaredNorm() < first) || !good(fitOf())) {
    return std::nullopt;
  }
  return fitOf();
}

}  // namespace defvol
