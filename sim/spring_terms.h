#pragma once
// Per-spring energy, gradient and Hessian kernels shared by the whole-lattice energy functions
// and the solvers' reduced Hessian. Internal to sim/.

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

namespace defvol::detail {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Eq. 7 for the spring p→q: d = x_q − x_p. Returns +∞ when the masses coincide.
/// grad is ∂E/∂x_q (∂E/∂x_p = −grad); hess is ∂²E/∂x_q² (the 6×6 block is [[H,−H],[−H,H]]).
/// With project, the transverse term (1 − rest/l), negative under compression, is clamped to 0,
/// which makes the 6×6 block positive semidefinite.
inline double straightTerm(const Eigen::Vector3d& d, double rest, double k, Eigen::Vector3d* grad,
                           Eigen::Matrix3d* hess, bool project) {
  const double l = d.norm();
  if (!(l > 0.0)) {
    if (grad)
      grad->setZero();
    if (hess)
      hess->setZero();
    return kInf;
  }
  const double s = l - rest;
  if (grad)
    *grad = (2.0 * k * s / l) * d;
  if (hess) {
    const Eigen::Vector3d n = d / l;
    double t = 1.0 - rest / l;
    if (project && t < 0.0)
      t = 0.0;
    *hess = (2.0 * k) * (t * Eigen::Matrix3d::Identity() + (1.0 - t) * n * n.transpose());
  }
  return k * s * s;
}

/// g(c) = k c² + [c² > ζ](c² − ζ)/(1 − c²) and its first two derivatives in c. +∞ for c² ≥ 1.
inline double angularProfile(double c, double k, double zeta, double* g1, double* g2) {
  const double c2 = c * c;
  const double w = 1.0 - c2;
  if (!(w > 0.0))
    return kInf;
  double e = k * c2;
  double d1 = 2.0 * k * c;
  double d2 = 2.0 * k;
  if (c2 > zeta) {
    e += (c2 - zeta) / w;
    d1 += 2.0 * c * (1.0 - zeta) / (w * w);
    d2 += 2.0 * (1.0 - zeta) * (1.0 + 3.0 * c2) / (w * w * w);
  }
  if (g1)
    *g1 = d1;
  if (g2)
    *g2 = d2;
  return e;
}

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Eq. 10 + 11 as a function of the two edge vectors u = x_a − x_p, v = x_b − x_p.
/// grad = (∂E/∂u, ∂E/∂v); hess is the 6×6 Hessian in (u, v). +∞ outside the domain.
/// With project, negative eigenvalues of hess are clamped to zero.
inline double angularTerm(const Eigen::Vector3d& u, const Eigen::Vector3d& v, double k, double zeta,
                          Vector6d* grad, Matrix6d* hess, bool project) {
  const double a = u.norm(), b = v.norm();
  const double c = (a > 0.0 && b > 0.0) ? u.dot(v) / (a * b) : 1.0;
  double g1 = 0.0, g2 = 0.0;
  const double e = angularProfile(c, k, zeta, &g1, &g2);
  if (!std::isfinite(e)) {
    if (grad)
      grad->setZero();
    if (hess)
      hess->setZero();
    return kInf;
  }
  const Eigen::Vector3d uh = u / a, vh = v / b;
  if (!grad && !hess)
    return e;

  Vector6d dc;
  dc.head<3>() = (vh - c * uh) / a;
  dc.tail<3>() = (uh - c * vh) / b;
  if (grad)
    *grad = g1 * dc;
  if (hess) {
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d uu = uh * uh.transpose(), vv = vh * vh.transpose();
    const Eigen::Matrix3d uv = uh * vh.transpose();
    Matrix6d d2c;
    d2c.topLeftCorner<3, 3>() = (3.0 * c * uu - c * I - uv.transpose() - uv) / (a * a);
    d2c.bottomRightCorner<3, 3>() = (3.0 * c * vv - c * I - uv - uv.transpose()) / (b * b);
    d2c.topRightCorner<3, 3>() = ((I - uu) * (I - vv)) / (a * b);
    d2c.bottomLeftCorner<3, 3>() = d2c.topRightCorner<3, 3>().transpose();
    *hess = g2 * dc * dc.transpose() + g1 * d2c;
    if (project) {
      // Most terms near a smooth shape are already semidefinite; a Cholesky attempt is far
      // cheaper than the eigendecomposition it saves.
      Eigen::LLT<Matrix6d> llt(*hess);
      if (llt.info() != Eigen::Success) {
        Eigen::SelfAdjointEigenSolver<Matrix6d> eig(*hess);
        const Vector6d lam = eig.eigenvalues().cwiseMax(0.0);
        *hess = eig.eigenvectors() * lam.asDiagonal() * eig.eigenvectors().transpose();
      }
    }
  }
  return e;
}

}  // namespace defvol::detail
