#pragma once
// A look-at camera with a perspective projection (OpenGL conventions: the camera looks down its
// −z, clip depth −1..1), automatic framing of a box, and the projection of world points to pixels.
#include <Eigen/Geometry>

namespace defvol::render {

struct CameraView {
  Eigen::Vector3d eye{2.0, -2.0, 1.5};
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  double fov = 0.6981317007977318;  ///< vertical field of view [rad] (40°)
};

/// World to camera.
Eigen::Matrix4d viewMatrix(const CameraView& camera);
/// Camera to clip space.
///   aspect  width / height
Eigen::Matrix4d projectionMatrix(double fov, double aspect, double near, double far);

/// Near and far planes that hold the box (with a margin), for depth precision.
void depthRange(const CameraView& camera, const Eigen::AlignedBox3d& box, double* near,
                double* far);

/// Looks at the box's centre along the direction given by azimuth (about +z, from +x) and
/// elevation (above the xy plane) [rad], from the nearest distance at which all eight corners lie
/// inside the central `fill` fraction of the image in both directions.
CameraView frameBox(const Eigen::AlignedBox3d& box, double aspect, double azimuth, double elevation,
                    double fov, double fill = 0.9);

/// A camera's full transform for one image size: projects world points to pixels.
struct Projection {
  Eigen::Matrix4d view_projection;
  int width = 0, height = 0;
  double near = 0.0, far = 0.0;

  Projection(const CameraView& camera, int width, int height, const Eigen::AlignedBox3d& scene);
  /// Pixel coordinates of a world point: x to the right, y down from the top-left corner, pixel
  /// (i, j) covering [i, i+1) × [j, j+1). False when the point is behind the camera.
  bool toPixel(const Eigen::Vector3d& world, Eigen::Vector2d* pixel) const;
};

}  // namespace defvol::render
