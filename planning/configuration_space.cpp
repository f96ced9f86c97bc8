#include "planning/configuration_space.h"

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <algorithm>
#include <cmath>

namespace defvol {

namespace ob = ompl::base;

namespace {

using R = ob::RealVectorStateSpace::StateType;
using SE3 = ob::SE3StateSpace::StateType;

/// Uniform and near sampling of a configuration with its own seeded generator: the same seed
/// gives the same sequence whatever else ran before in the process.
class ConfigurationSampler : public ob::StateSampler {
 public:
  ConfigurationSampler(const ob::StateSpace* space, const Bounds& bounds, bool anchored,
                       std::uint32_t seed)
      : ob::StateSampler(space), bounds_(bounds), anchored_(anchored) {
    rng_.setLocalSeed(seed);
  }

  void sampleUniform(ob::State* state) override {
    auto* c = state->as<ob::CompoundState>();
    const int first = anchored_ ? 0 : 1;
    if (!anchored_) {
      auto* pose = c->as<SE3>(0);
      // One draw at a time, z first: arguments are evaluated in an order C++ leaves to the
      // compiler, and GCC's (right to left) planned the stored paths.
      const double z = rng_.uniformReal(bounds_.position_min.z(), bounds_.position_max.z());
      const double y = rng_.uniformReal(bounds_.position_min.y(), bounds_.position_max.y());
      const double x = rng_.uniformReal(bounds_.position_min.x(), bounds_.position_max.x());
      pose->setXYZ(x, y, z);
      double q[4];
      rng_.quaternion(q);  // x, y, z, w
      auto& rot = pose->rotation();
      rot.x = q[0];
      rot.y = q[1];
      rot.z = q[2];
      rot.w = q[3];
    }
    auto* xyz = c->as<R>(first);
    auto* angles = c->as<R>(first + 1);
    for (int d = 0; d < 3; ++d)
      xyz->values[d] = rng_.uniformReal(bounds_.constraint_min[d], bounds_.constraint_max[d]);
    for (int d = 0; d < 2; ++d)
      angles->values[d] =
          rng_.uniformReal(bounds_.constraint_min[3 + d], bounds_.constraint_max[3 + d]);
  }

  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    // A uniform sample, pulled towards `near` until it is within `distance` (interpolation is
    // along the space's own geodesics, so bounds and rotations stay valid).
    sampleUniform(state);
    const double d = space_->distance(near, state);
    if (d > distance)
      space_->interpolate(near, state, distance / d, state);
  }

  void sampleGaussian(ob::State* state, const ob::State* mean, double stddev) override {
    sampleUniformNear(state, mean, std::abs(rng_.gaussian(0.0, stddev)));
  }

 private:
  Bounds bounds_;
  bool anchored_;
};

/// B's axis angles (θ, φ): a box, or, where θ's range is a whole turn (Bounds::circularTheta),
/// a cylinder, θ measured and interpolated the short way round (thetaChange). An interpolated θ
/// is kept inside the range (θ and θ ± 2π are one axis); the shapes along a motion take it
/// from interpolate() the same way.
class AxisAngleSpace : public ob::RealVectorStateSpace {
 public:
  explicit AxisAngleSpace(bool circular) : ob::RealVectorStateSpace(2), circular_(circular) {}

  double distance(const ob::State* a, const ob::State* b) const override {
    if (!circular_)
      return ob::RealVectorStateSpace::distance(a, b);
    const double* p = a->as<R>()->values;
    const double* q = b->as<R>()->values;
    return std::hypot(thetaChange(p[0], q[0], true), q[1] - p[1]);
  }
  void interpolate(const ob::State* from, const ob::State* to, double t,
                   ob::State* state) const override {
    if (!circular_) {
      ob::RealVectorStateSpace::interpolate(from, to, t, state);
      return;
    }
    const double* p = from->as<R>()->values;
    const double* q = to->as<R>()->values;
    double* out = state->as<R>()->values;
    double theta = p[0] + t * thetaChange(p[0], q[0], true);
    const double low = getBounds().low[0];
    if (theta < low)
      theta += 2.0 * M_PI;
    else if (theta >= low + 2.0 * M_PI)
      theta -= 2.0 * M_PI;
    out[0] = theta;
    out[1] = p[1] + t * (q[1] - p[1]);
  }
  bool satisfiesBounds(const ob::State* state) const override {
    if (!circular_)
      return ob::RealVectorStateSpace::satisfiesBounds(state);
    const double phi = state->as<R>()->values[1];
    return phi >= getBounds().low[1] && phi <= getBounds().high[1];
  }

 private:
  bool circular_;
};

/// For planners that grid a projection of the space (KPIECE): where face A is for a free object,
/// where face B is for an anchored one, in cells of a fifth of the pipe's length.
class EndProjection : public ob::ProjectionEvaluator {
 public:
  EndProjection(const ob::StateSpace* space, bool anchored, double length)
      : ob::ProjectionEvaluator(space), anchored_(anchored), length_(length) {}
  unsigned int getDimension() const override { return 3; }
  void defaultCellSizes() override { cellSizes_.assign(3, 0.2 * length_); }
  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> out) const override {
    const auto* c = state->as<ob::CompoundState>();
    if (anchored_) {
      const auto* xyz = c->as<R>(0);
      out << xyz->values[0], xyz->values[1], xyz->values[2];
    } else {
      const auto* pose = c->as<SE3>(0);
      out << pose->getX(), pose->getY(), pose->getZ();
    }
  }

 private:
  bool anchored_;
  double length_;
};

}  // namespace

ConfigurationSpace::ConfigurationSpace(const Lattice& lattice, const Bounds& bounds,
                                       std::optional<Eigen::Isometry3d> anchor, std::uint64_t seed)
    : anchor_(anchor), bounds_(bounds), length_(lattice.length()) {
  const double L = lattice.length();
  auto compound = std::make_shared<ob::CompoundStateSpace>();
  if (!anchor_) {
    auto se3 = std::make_shared<ob::SE3StateSpace>();
    ob::RealVectorBounds b(3);
    for (int a = 0; a < 3; ++a) {
      b.setLow(a, bounds.position_min[a]);
      b.setHigh(a, bounds.position_max[a]);
    }
    se3->setBounds(b);
    se3->setSubspaceWeight(1, L);
    compound->addSubspace(se3, 1.0);
  }
  auto xyz = std::make_shared<ob::RealVectorStateSpace>(3);
  auto angles = std::make_shared<AxisAngleSpace>(bounds.circularTheta());
  ob::RealVectorBounds bx(3), ba(2);
  for (int d = 0; d < 3; ++d) {
    bx.setLow(d, bounds.constraint_min[d]);
    bx.setHigh(d, bounds.constraint_max[d]);
  }
  for (int d = 0; d < 2; ++d) {
    ba.setLow(d, bounds.constraint_min[3 + d]);
    ba.setHigh(d, bounds.constraint_max[3 + d]);
  }
  xyz->setBounds(bx);
  angles->setBounds(ba);
  compound->addSubspace(xyz, 1.0);
  compound->addSubspace(angles, 0.5 * L);
  compound->lock();
  compound->registerDefaultProjection(
      std::make_shared<EndProjection>(compound.get(), anchor_.has_value(), L));

  const bool anchored = anchor_.has_value();
  // Each allocated sampler gets its own seed from the run's seed and its order of allocation.
  auto allocations = std::make_shared<std::uint32_t>(0);
  const Bounds b = bounds_;
  compound->setStateSamplerAllocator([b, anchored, seed, allocations](const ob::StateSpace* s) {
    const auto local = static_cast<std::uint32_t>(seed * 2654435761u + 97u * ++*allocations);
    return std::make_shared<ConfigurationSampler>(s, b, anchored,
                                                  std::max<std::uint32_t>(local, 1));
  });
  space_ = compound;
}

Configuration ConfigurationSpace::configuration(const ob::State* state) const {
  const auto* c = state->as<ob::CompoundState>();
  Configuration out;
  int first = 0;
  if (anchor_) {
    out.pose = *anchor_;
  } else {
    const auto* pose = c->as<SE3>(0);
    out.pose.setIdentity();
    out.pose.translation() << pose->getX(), pose->getY(), pose->getZ();
    const auto& r = pose->rotation();
    out.pose.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
    first = 1;
  }
  const auto* xyz = c->as<R>(first);
  const auto* angles = c->as<R>(first + 1);
  out.constraint = {xyz->values[0], xyz->values[1], xyz->values[2], angles->values[0],
                    angles->values[1]};
  return out;
}

void ConfigurationSpace::setState(const Configuration& cfg, ob::State* state) const {
  auto* c = state->as<ob::CompoundState>();
  int first = 0;
  if (!anchor_) {
    auto* pose = c->as<SE3>(0);
    const Eigen::Vector3d p = cfg.pose.translation();
    pose->setXYZ(p.x(), p.y(), p.z());
    // Normalized: a pose composed of many rotations drifts off unit length by round-off, and
    // OMPL's SO(3) asserts unit quaternions.
    const Eigen::Quaterniond q = Eigen::Quaterniond(cfg.pose.linear()).normalized();
    auto& r = pose->rotation();
    r.w = q.w();
    r.x = q.x();
    r.y = q.y();
    r.z = q.z();
    first = 1;
  }
  auto* xyz = c->as<R>(first);
  auto* angles = c->as<R>(first + 1);
  xyz->values[0] = cfg.constraint.x;
  xyz->values[1] = cfg.constraint.y;
  xyz->values[2] = cfg.constraint.z;
  angles->values[0] = cfg.constraint.theta;
  angles->values[1] = cfg.constraint.phi;
}

std::vector<double> ConfigurationSpace::key(const ob::State* state) const {
  const auto* c = state->as<ob::CompoundState>();
  std::vector<double> k;
  int first = 0;
  if (!anchor_) {
    const auto* pose = c->as<SE3>(0);
    const auto& r = pose->rotation();
    k = {pose->getX(), pose->getY(), pose->getZ(), r.w, r.x, r.y, r.z};
    first = 1;
  }
  const auto* xyz = c->as<R>(first);
  const auto* angles = c->as<R>(first + 1);
  k.insert(k.end(),
           {xyz->values[0], xyz->values[1], xyz->values[2], angles->values[0], angles->values[1]});
  return k;
}

}  // namespace defvol
