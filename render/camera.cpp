#include "render/camera.h"

#include <algorithm>
#include <cmath>

namespace defvol::render {

namespace {

/// Camera axes: right, true up, and back (from the target to the eye).
void axes(const CameraView& c, Eigen::Vector3d* right, Eigen::Vector3d* up, Eigen::Vector3d* back) {
  *back = (c.eye - c.target).normalized();
  Eigen::Vector3d r = c.up.cross(*back);
  if (r.squaredNorm() < 1e-18)  // looking along up: any perpendicular will do
    r = back->unitOrthogonal();
  *right = r.normalized();
  *up = back->cross(*right);
}

}  // namespace

Eigen::Matrix4d viewMatrix(const CameraView& c) {
  Eigen::Vector3d r, u, b;
  axes(c, &r, &u, &b);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = r.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = b.transpose();
  m(0, 3) = -r.dot(c.eye);
  m(1, 3) = -u.dot(c.eye);
  m(2, 3) = -b.dot(c.eye);
  return m;
}

Eigen::Matrix4d projectionMatrix(double fov, double aspect, double near, double far) {
  const double f = 1.0 / std::tan(0.5 * fov);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = f / aspect;
  p(1, 1) = f;
  p(2, 2) = (far + near) / (near - far);
  p(2, 3) = 2.0 * far * near / (near - far);
  p(3, 2) = -1.0;
  return p;
}

void depthRange(const CameraView& c, const Eigen::AlignedBox3d& box, double* near, double* far) {
  const Eigen::Vector3d back = (c.eye - c.target).normalized();
  double lo = 1e300, hi = -1e300;
  for (int k = 0; k < 8; ++k) {
    const double d =
        -(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)) - c.eye).dot(back);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  const double extent = std::max(hi - lo, 1e-3);
  *far = std::max(hi + 0.05 * extent, 1e-2);
  // A near plane close to the camera costs depth precision; the box's nearest point, or a small
  // fraction of the far distance when the camera is inside the box.
  *near = std::max(lo - 0.05 * extent, *far * 1e-3);
}

CameraView frameBox(const Eigen::AlignedBox3d& box, double aspect, double azimuth, double elevation,
                    double fov, double fill) {
  CameraView c;
  c.fov = fov;
  c.target = box.center();
  const Eigen::Vector3d back(std::cos(elevation) * std::cos(azimuth),
                             std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
  c.eye = c.target + back;
  Eigen::Vector3d r, u, b;
  axes(c, &r, &u, &b);
  const double tv = std::tan(0.5 * fov) * fill, th = tv * aspect;
  double distance = 1e-3;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d p =
        box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)) - c.target;
    // A corner at depth (distance − p·b) in front of the camera fits when |p·r| ≤ th × depth.
    distance = std::max(
        {distance, std::abs(p.dot(r)) / th + p.dot(b), std::abs(p.dot(u)) / tv + p.dot(b)});
  }
  c.eye = c.target + distance * b;
  return c;
}

Projection::Projection(const CameraView& camera, int w, int h, const Eigen::AlignedBox3d& scene)
    : width(w), height(h) {
  depthRange(camera, scene, &near, &far);
  view_projection =
      projectionMatrix(camera.fov, double(w) / double(h), near, far) * viewMatrix(camera);
}

bool Projection::toPixel(const Eigen::Vector3d& world, Eigen::Vector2d* pixel) const {
  const Eigen::Vector4d clip = view_projection * world.homogeneous();
  if (clip.w() <= 0.0)
    return false;
  const double x = clip.x() / clip.w(), y = clip.y() / clip.w();
  *pixel = {0.5 * (x + 1.0) * width, 0.5 * (1.0 - y) * height};
  return true;
}

}  // namespace defvol::render
