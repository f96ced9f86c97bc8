#include "render/lattice_surface.h"

#include <Eigen/Geometry>
#include <cassert>
#include <cmath>

namespace defvol::render {

LatticeSurface latticeSurface(const BodyGrid& body) {
  LatticeSurface s;
  const int* n = body.dims.data();
  assert(n[0] >= 2 && n[1] >= 2 && n[2] >= 2 && body.rest.rows() == n[0] * n[1] * n[2]);
  std::vector<Eigen::Vector2f> grid;
  std::vector<Eigen::Vector3i> faces;
  const Points& rest = body.rest;
  for (int axis = 0; axis < 3; ++axis) {
    // The side's two in-plane axes a < b.
    const int a = axis == 0 ? 1 : 0, b = axis == 2 ? 1 : 2;
    for (int end = 0; end < 2; ++end) {
      const int first = static_cast<int>(s.mass.size());
      for (int u = 0; u < n[a]; ++u) {
        for (int v = 0; v < n[b]; ++v) {
          int ijk[3];
          ijk[axis] = end ? n[axis] - 1 : 0;
          ijk[a] = u;
          ijk[b] = v;
          s.mass.push_back((ijk[0] * n[1] + ijk[1]) * n[2] + ijk[2]);
          grid.emplace_back(static_cast<float>(u), static_cast<float>(v));
        }
      }
      const auto vert = [&](int u, int v) { return first + u * n[b] + v; };
      Eigen::Vector3d outward = Eigen::Vector3d::Zero();
      outward[axis] = end ? 1.0 : -1.0;
      for (int u = 0; u + 1 < n[a]; ++u) {
        for (int v = 0; v + 1 < n[b]; ++v) {
          int q[4] = {vert(u, v), vert(u + 1, v), vert(u + 1, v + 1), vert(u, v + 1)};
          const Eigen::Vector3d p0 = rest.row(s.mass[q[0]]), p1 = rest.row(s.mass[q[1]]),
                                p2 = rest.row(s.mass[q[2]]);
          if ((p1 - p0).cross(p2 - p0).dot(outward) < 0.0)
            std::swap(q[1], q[3]);
          faces.emplace_back(q[0], q[1], q[2]);
          faces.emplace_back(q[0], q[2], q[3]);
        }
      }
    }
  }
  s.grid.resize(static_cast<Eigen::Index>(grid.size()), 2);
  for (size_t i = 0; i < grid.size(); ++i)
    s.grid.row(static_cast<Eigen::Index>(i)) = grid[i].transpose();
  s.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t i = 0; i < faces.size(); ++i)
    s.F.row(static_cast<Eigen::Index>(i)) = faces[i].transpose();
  return s;
}

void surfaceGeometry(const LatticeSurface& s, const Points& X, Eigen::MatrixX3f& V,
                     Eigen::MatrixX3f& N) {
  const Eigen::Index nv = static_cast<Eigen::Index>(s.mass.size());
  V.resize(nv, 3);
  for (Eigen::Index i = 0; i < nv; ++i)
    V.row(i) = X.row(s.mass[static_cast<size_t>(i)]).cast<float>();
  N.setZero(nv, 3);
  for (Eigen::Index f = 0; f < s.F.rows(); ++f) {
    const Eigen::Vector3f p0 = V.row(s.F(f, 0)), p1 = V.row(s.F(f, 1)), p2 = V.row(s.F(f, 2));
    const Eigen::Vector3f area_normal = (p1 - p0).cross(p2 - p0);  // twice the area, outward
    for (int c = 0; c < 3; ++c)
      N.row(s.F(f, c)) += area_normal.transpose();
  }
  for (Eigen::Index i = 0; i < nv; ++i) {
    const float len = N.row(i).norm();
    if (len > 0.0f && std::isfinite(len))
      N.row(i) /= len;
    else
      N.row(i) << 0.0f, 0.0f, 1.0f;  // a degenerate patch: any unit normal keeps shading finite
  }
}

}  // namespace defvol::render
