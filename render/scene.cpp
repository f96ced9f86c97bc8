#include "render/scene.h"

#include <cmath>

#include "core/units.h"

namespace defvol::render {

namespace {

SceneMesh flatFromTriangles(const std::vector<Eigen::Vector3d>& corners) {
  SceneMesh m;
  const Eigen::Index nf = static_cast<Eigen::Index>(corners.size() / 3);
  m.V.resize(3 * nf, 3);
  m.N.resize(3 * nf, 3);
  m.F.resize(nf, 3);
  for (Eigen::Index f = 0; f < nf; ++f) {
    const Eigen::Vector3d& a = corners[3 * f];
    const Eigen::Vector3d& b = corners[3 * f + 1];
    const Eigen::Vector3d& c = corners[3 * f + 2];
    Eigen::Vector3d n = (b - a).cross(c - a);
    n = n.norm() > 0.0 ? n.normalized() : Eigen::Vector3d::UnitZ();
    for (int k = 0; k < 3; ++k) {
      m.V.row(3 * f + k) = corners[3 * f + k].cast<float>().transpose();
      m.N.row(3 * f + k) = n.cast<float>().transpose();
      m.F(f, k) = static_cast<int>(3 * f + k);
    }
  }
  return m;
}

}  // namespace

SceneMesh flatMesh(const TriangleMesh& mesh, const Eigen::Isometry3d& pose,
                   const Eigen::Vector3d& scale) {
  std::vector<Eigen::Vector3d> corners;
  corners.reserve(static_cast<size_t>(3 * mesh.F.rows()));
  // A mirroring scale flips the winding; swap two corners to keep it counter-clockwise.
  const bool mirrored = scale.prod() < 0.0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    for (int k : {0, mirrored ? 2 : 1, mirrored ? 1 : 2}) {
      const Eigen::Vector3d v = mesh.V.row(mesh.F(f, k)).transpose();
      corners.push_back(pose * v.cwiseProduct(scale));
    }
  }
  return flatFromTriangles(corners);
}

SceneMesh boxMesh(const Eigen::Vector3d& size, const Eigen::Isometry3d& pose) {
  TriangleMesh box;
  box.V.resize(8, 3);
  for (int i = 0; i < 8; ++i)
    box.V.row(i) << (i & 1 ? 0.5 : -0.5), (i & 2 ? 0.5 : -0.5), (i & 4 ? 0.5 : -0.5);
  box.F.resize(12, 3);
  box.F << 0, 2, 3, 0, 3, 1,  // z−
      4, 5, 7, 4, 7, 6,       // z+
      0, 1, 5, 0, 5, 4,       // y−
      2, 6, 7, 2, 7, 3,       // y+
      0, 4, 6, 0, 6, 2,       // x−
      1, 3, 7, 1, 7, 5;       // x+
  return flatMesh(box, pose, size);
}

SceneMesh sphereMesh(double radius, const Eigen::Isometry3d& pose) {
  const int slices = 32, stacks = 16;
  SceneMesh m;
  m.V.resize((slices + 1) * (stacks + 1), 3);
  m.N.resize(m.V.rows(), 3);
  for (int i = 0; i <= stacks; ++i) {
    const double t = kPi * i / stacks;
    for (int j = 0; j <= slices; ++j) {
      const double p = 2.0 * kPi * j / slices;
      const Eigen::Vector3d n(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t));
      const int v = i * (slices + 1) + j;
      m.V.row(v) = (pose * (radius * n)).cast<float>().transpose();
      m.N.row(v) = (pose.linear() * n).cast<float>().transpose();
    }
  }
  m.F.resize(2 * slices * stacks, 3);
  int f = 0;
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const int a = i * (slices + 1) + j, b = a + slices + 1;
      m.F.row(f++) << a, b, b + 1;
      m.F.row(f++) << a, b + 1, a + 1;
    }
  }
  return m;
}

SceneMesh cylinderMesh(double radius, double height, const Eigen::Isometry3d& pose) {
  const int slices = 48;
  const double h = 0.5 * height;
  SceneMesh m;
  // Sides: 2 rings with radial normals; caps: a centre and a ring each, with axial normals.
  const int side = 2 * (slices + 1), cap = slices + 2;
  m.V.resize(side + 2 * cap, 3);
  m.N.resize(m.V.rows(), 3);
  const auto put = [&](int v, const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
    m.V.row(v) = (pose * p).cast<float>().transpose();
    m.N.row(v) = (pose.linear() * n).cast<float>().transpose();
  };
  for (int j = 0; j <= slices; ++j) {
    const double a = 2.0 * kPi * j / slices;
    const Eigen::Vector3d r(std::cos(a), std::sin(a), 0.0);
    put(2 * j, radius * r + Eigen::Vector3d(0, 0, -h), r);
    put(2 * j + 1, radius * r + Eigen::Vector3d(0, 0, h), r);
  }
  std::vector<Eigen::Vector3i> faces;
  for (int j = 0; j < slices; ++j) {
    faces.emplace_back(2 * j, 2 * j + 2, 2 * j + 3);
    faces.emplace_back(2 * j, 2 * j + 3, 2 * j + 1);
  }
  for (int top = 0; top < 2; ++top) {
    const int c = side + top * cap;
    const double z = top ? h : -h;
    const Eigen::Vector3d n(0, 0, top ? 1.0 : -1.0);
    put(c, {0, 0, z}, n);
    for (int j = 0; j <= slices; ++j) {
      const double a = 2.0 * kPi * j / slices;
      put(c + 1 + j, {radius * std::cos(a), radius * std::sin(a), z}, n);
    }
    for (int j = 0; j < slices; ++j) {
      if (top)
        faces.emplace_back(c, c + 1 + j, c + 2 + j);
      else
        faces.emplace_back(c, c + 2 + j, c + 1 + j);
    }
  }
  m.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t i = 0; i < faces.size(); ++i)
    m.F.row(static_cast<Eigen::Index>(i)) = faces[i].transpose();
  return m;
}

SceneMesh arrowMesh(const Eigen::Vector3d& tail, const Eigen::Vector3d& tip, double radius) {
  const Eigen::Vector3d d = tip - tail;
  const double length = d.norm();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(),
                                                     length > 0 ? d : Eigen::Vector3d::UnitZ())
                      .toRotationMatrix();
  pose.translation() = tail;
  const double head = std::min(0.4 * length, 6.0 * radius), shaft = length - head;
  const int slices = 24;
  // Rings (z, r) from the tail: shaft bottom cap, shaft, head base, tip.
  std::vector<Eigen::Vector3d> corners;
  const auto ring = [&](int j, double z, double r) {
    const double a = 2.0 * kPi * j / slices;
    return Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z);
  };
  const double R = 2.5 * radius;
  for (int j = 0; j < slices; ++j) {
    const int k = j + 1;
    const Eigen::Vector3d b0 = ring(j, 0, radius), b1 = ring(k, 0, radius);
    const Eigen::Vector3d s0 = ring(j, shaft, radius), s1 = ring(k, shaft, radius);
    const Eigen::Vector3d h0 = ring(j, shaft, R), h1 = ring(k, shaft, R);
    const Eigen::Vector3d top(0, 0, length), bottom(0, 0, 0), base(0, 0, shaft);
    for (const Eigen::Vector3d& p :
         {bottom, b1, b0, b0, b1, s1, b0, s1, s0, base, h1, h0, h0, h1, top})
      corners.push_back(pose * p);
  }
  SceneMesh m = flatFromTriangles(corners);
  return m;
}

Eigen::AlignedBox3d sceneBounds(const std::vector<SceneObstacle>& obstacles,
                                const std::vector<const Points*>& states) {
  Eigen::AlignedBox3d box;
  for (const SceneObstacle& o : obstacles) {
    for (Eigen::Index i = 0; i < o.mesh.V.rows(); ++i)
      box.extend(o.mesh.V.row(i).transpose().cast<double>());
  }
  for (const Points* X : states) {
    for (Eigen::Index i = 0; i < X->rows(); ++i)
      box.extend(X->row(i).transpose());
  }
  if (box.isEmpty())
    box.extend(Eigen::Vector3d::Zero());
  return box;
}

}  // namespace defvol::render
