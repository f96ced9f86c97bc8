#pragma once
// Per-spring energy, gradient and Hessian kernels of the spring model (spring_model.h): its
// energy, gradient and Hessian assembly share them. Internal to body/.

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "body/energy_term.h"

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

/// Eq. 11's extra term as a function of s = c² > ζ, per unit k_extra, and its derivatives in s.
/// The paper's is (s − ζ)/(1 − s): continuous at ζ but not its slope, so a minimum can sit on the
/// kink with a gradient no step removes (measured: Newton stalls at its cap with two angles at
/// c² = ζ to 8 digits). The smooth one subtracts its tangent at ζ, (s − ζ)/(1 − s) − (s − ζ)/(1 −
/// ζ) = (s − ζ)²/((1 − ζ)(1 − s)): zero value and slope at ζ, the same second derivative 2(1 −
/// ζ)/(1 − s)³ and the same growth to s → 1.
inline double extraBendingProfile(double s, double zeta, bool smooth, double* f1, double* f2) {
  const double w = 1.0 - s, d = s - zeta;
  *f2 = 2.0 * (1.0 - zeta) / (w * w * w);
  if (!smooth) {
    *f1 = (1.0 - zeta) / (w * w);
    return d / w;
  }
  *f1 = d * (2.0 - s - zeta) / ((1.0 - zeta) * w * w);
  return d * d / ((1.0 - zeta) * w);
}

/// g(c) = k c² + [c² > ζ] k_extra f(c²) and its first two derivatives in c, with f Eq. 11's term
/// (extraBendingProfile; `smooth` picks its form). +∞ for c² ≥ 1.
inline double angularProfile(double c, double k, double k_extra, double zeta, bool smooth,
                             double* g1, double* g2) {
  const double c2 = c * c;
  const double w = 1.0 - c2;
  if (!(w > 0.0))
    return kInf;
  double e = k * c2;
  double d1 = 2.0 * k * c;
  double d2 = 2.0 * k;
  if (c2 > zeta) {
    double f1, f2;
    e += k_extra * extraBendingProfile(c2, zeta, smooth, &f1, &f2);
    // d/dc f(c²) = 2c f'; d²/dc² = 2 f' + 4c² f''.
    d1 += k_extra * 2.0 * c * f1;
    d2 += k_extra * (2.0 * f1 + 4.0 * c2 * f2);
  }
  if (g1)
    *g1 = d1;
  if (g2)
    *g2 = d2;
  return e;
}

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// The angular term's Hessian in (u, v) with negative eigenvalues clamped to zero, by its
/// structure rather than a 6×6 eigensolver. In the orthonormal frames (û, w, n) for u and
/// (v̂, w', n) for v, with s = sin θ, w = (v̂ − c û)/s, w' = (û − c v̂)/s, n = û × v̂ / s, the
/// Hessian g''∇c∇cᵀ + g'∇²c splits into an in-plane 4×4 block over (û, w, v̂, w') and an
/// out-of-plane 2×2 block over (n_u, n_v) (∇c has no n part and ∇²c couples n only with n).
/// The 2×2 block is clamped in closed form and the 4×4 by a fixed-size eigensolver: measured
/// about 3× cheaper than the 6×6 one.
inline Matrix6d projectedAngularHessian(const Eigen::Vector3d& uh, const Eigen::Vector3d& vh,
                                        double a, double b, double c, double g1, double g2) {
  const double s2 = 1.0 - c * c;
  const double s = std::sqrt(s2);
  const Eigen::Vector3d w = (vh - c * uh) / s, w2 = (uh - c * vh) / s;
  const Eigen::Vector3d n = uh.cross(vh) / s;

  Eigen::Matrix4d plane;
  const double ia2 = 1.0 / (a * a), ib2 = 1.0 / (b * b), iab = 1.0 / (a * b);
  plane << 0.0, -g1 * s * ia2, 0.0, 0.0,                                       //
      -g1 * s * ia2, (g2 * s2 - g1 * c) * ia2, 0.0, (g2 * s2 - g1 * c) * iab,  //
      0.0, 0.0, 0.0, -g1 * s * ib2,                                            //
      0.0, (g2 * s2 - g1 * c) * iab, -g1 * s * ib2, (g2 * s2 - g1 * c) * ib2;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(plane);
  const Eigen::Vector4d lam = eig.eigenvalues().cwiseMax(0.0);
  const Eigen::Matrix4d plane_psd =
      eig.eigenvectors() * lam.asDiagonal() * eig.eigenvectors().transpose();

  // Out of plane: g'·[[−c/a², 1/(ab)], [1/(ab), −c/b²]], eigenvalues m ± r in closed form.
  const double p = -g1 * c * ia2, q = -g1 * c * ib2, o = g1 * iab;
  const double m = 0.5 * (p + q), r = std::sqrt(0.25 * (p - q) * (p - q) + o * o);
  Eigen::Matrix2d normal;
  if (m - r >= 0.0) {
    normal << p, o, o, q;
  } else if (m + r <= 0.0) {
    normal.setZero();
  } else {  // keep the positive eigenpair only
    Eigen::Vector2d e = std::abs(o) > 0.0 ? Eigen::Vector2d(o, m + r - p).normalized()
                                          : (p > q ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1));
    normal = (m + r) * e * e.transpose();
  }

  // Back to world coordinates: H = Q · blockdiag · Qᵀ with Q's columns the frame vectors.
  Eigen::Matrix<double, 6, 4> Qp = Eigen::Matrix<double, 6, 4>::Zero();
  Qp.block<3, 1>(0, 0) = uh;
  Qp.block<3, 1>(0, 1) = w;
  Qp.block<3, 1>(3, 2) = vh;
  Qp.block<3, 1>(3, 3) = w2;
  Eigen::Matrix<double, 6, 2> Qn = Eigen::Matrix<double, 6, 2>::Zero();
  Qn.block<3, 1>(0, 0) = n;
  Qn.block<3, 1>(3, 1) = n;
  return Qp * plane_psd * Qp.transpose() + Qn * normal * Qn.transpose();
}

/// Eq. 10 + 11 as a function of the two edge vectors u = x_a − x_p, v = x_b − x_p; k, k_extra
/// as in AngularSpring, smooth as in angularProfile.
/// grad = (∂E/∂u, ∂E/∂v); hess is the 6×6 Hessian in (u, v). +∞ outside the domain.
/// hess follows model (see HessianModel in body/energy_term.h).
/// Always inlined: with three callers in spring_model.cpp GCC kept one out of line, and
/// Newton's minimizations took 5 % longer (bench minimize, springs).
[[gnu::always_inline]] inline double angularTerm(const Eigen::Vector3d& u, const Eigen::Vector3d& v,
                                                 double k, double k_extra, double zeta, bool smooth,
                                                 Vector6d* grad, Matrix6d* hess,
                                                 HessianModel model = HessianModel::kExact) {
  const double a = u.norm(), b = v.norm();
  const double c = (a > 0.0 && b > 0.0) ? u.dot(v) / (a * b) : 1.0;
  double g1 = 0.0, g2 = 0.0;
  const double e = angularProfile(c, k, k_extra, zeta, smooth, &g1, &g2);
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
    switch (model) {
      case HessianModel::kExact: {
        const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
        const Eigen::Matrix3d uu = uh * uh.transpose(), vv = vh * vh.transpose();
        const Eigen::Matrix3d uv = uh * vh.transpose();
        Matrix6d d2c;
        d2c.topLeftCorner<3, 3>() = (3.0 * c * uu - c * I - uv.transpose() - uv) / (a * a);
        d2c.bottomRightCorner<3, 3>() = (3.0 * c * vv - c * I - uv - uv.transpose()) / (b * b);
        d2c.topRightCorner<3, 3>() = ((I - uu) * (I - vv)) / (a * b);
        d2c.bottomLeftCorner<3, 3>() = d2c.topRightCorner<3, 3>().transpose();
        *hess = g2 * dc * dc.transpose() + g1 * d2c;
        break;
      }
      case HessianModel::kEigenClamped:
        *hess = projectedAngularHessian(uh, vh, a, b, c, g1, g2);
        break;
      case HessianModel::kGaussNewton:
        *hess = g2 * dc * dc.transpose();
        break;
    }
  }
  return e;
}

}  // namespace defvol::detail
