#include "output/render_scene.h"

#include <algorithm>
#include <cmath>

#include "core/units.h"
#include "solve/shape_checks.h"

namespace defvol {

namespace {}  // namespace

std::optional<size_t> floorObstacle(const Scenario& sc) {
  for (size_t i = 0; i < sc.obstacles.size(); ++i) {
    const Obstacle& f = sc.obstacles[i];
    if (f.kind != Obstacle::Kind::kBox || !f.pose.linear().isApprox(Eigen::Matrix3d::Identity()) ||
        f.size.z() > 0.25 * std::min(f.size.x(), f.size.y()))
      continue;
    const Eigen::Vector3d c = f.pose.translation();
    const Eigen::AlignedBox3d box(c - 0.5 * f.size, c + 0.5 * f.size);
    const double eps = 1e-6 * f.size.norm();
    bool under_all = true;
    for (size_t j = 0; j < sc.obstacles.size() && under_all; ++j) {
      if (j == i)
        continue;
      const render::SceneMesh m = obstacleMesh(sc, j);
      for (Eigen::Index v = 0; v < m.V.rows() && under_all; ++v) {
        const Eigen::Vector3d p = m.V.row(v).transpose().cast<double>();
        under_all = p.z() >= box.max().z() - eps && p.x() >= box.min().x() &&
                    p.x() <= box.max().x() && p.y() >= box.min().y() && p.y() <= box.max().y();
      }
    }
    if (under_all)
      return i;
  }
  return std::nullopt;
}

render::SceneMesh obstacleMesh(const Scenario& sc, size_t i) {
  const Obstacle& o = sc.obstacles[i];
  switch (o.kind) {
    case Obstacle::Kind::kMesh:
      return render::flatMesh(o.mesh, o.pose, o.scale);
    case Obstacle::Kind::kBox:
      return render::boxMesh(o.size, o.pose);
    case Obstacle::Kind::kSphere:
      return render::sphereMesh(o.radius, o.pose);
    case Obstacle::Kind::kCylinder:
      return render::cylinderMesh(o.radius, o.height, o.pose);
  }
  return {};
}

render::View sceneView(const Scenario& sc, const std::vector<render::SceneObstacle>& drawn,
                       const std::vector<Positions>& states, int width, int height) {
  std::vector<const Positions*> ptrs;
  for (const Positions& X : states)
    ptrs.push_back(&X);
  render::View view;
  view.width = width;
  view.height = height;
  view.bounds = render::sceneBounds(drawn, ptrs);
  if (const auto floor = floorObstacle(sc)) {
    const Obstacle& f = sc.obstacles[*floor];
    view.ground_height = f.pose.translation().z() + 0.5 * f.size.z();
    // The slab is the ground, gridded like it: no second plane under it (which would cost
    // about a third of a frame's shading for the few pixels beyond the slab's edges).
    view.ground = false;
    // Frame on what stands on the floor, not on the floor's whole extent.
    std::vector<render::SceneObstacle> rest;
    for (size_t i = 0; i < drawn.size(); ++i) {
      if (i != *floor)
        rest.push_back(drawn[i]);
    }
    Eigen::AlignedBox3d standing = render::sceneBounds(rest, ptrs);
    standing.extend(
        Eigen::Vector3d(standing.center().x(), standing.center().y(), *view.ground_height));
    view.bounds = standing;
  }
  view.camera = sceneCamera(sc, view.bounds, double(width) / double(height));
  return view;
}

std::vector<render::SceneObstacle> sceneObstacles(const Scenario& sc) {
  std::vector<render::SceneObstacle> out;
  const std::optional<size_t> floor = floorObstacle(sc);
  for (size_t i = 0; i < sc.obstacles.size(); ++i) {
    const Obstacle& o = sc.obstacles[i];
    render::SceneObstacle s;
    s.mesh = obstacleMesh(sc, i);
    if (o.colour)
      s.colour = o.colour->cast<float>();
    else if (floor && *floor == i)
      s.colour = Eigen::Vector3f(0.93f, 0.93f, 0.92f);
    s.casts_shadow = !(floor && *floor == i);
    s.opacity = static_cast<float>(o.opacity);
    out.push_back(std::move(s));
  }
  return out;
}

render::CameraView sceneCamera(const Scenario& sc, const Eigen::AlignedBox3d& bounds,
                               double aspect) {
  if (sc.render.camera) {
    render::CameraView c;
    c.eye = sc.render.camera->eye;
    c.target = sc.render.camera->target;
    c.up = sc.render.camera->up;
    c.fov = sc.render.camera->fov;
    return c;
  }
  return render::frameBox(bounds, aspect, -62.0 * kDegree, 28.0 * kDegree, 35.0 * kDegree, 0.86);
}

render::BodyGrid bodyGrid(const Lattice& lattice) {
  return {{lattice.nx(), lattice.ny(), lattice.nz()}, lattice.rest()};
}

void setDrawnShape(const Lattice& lattice, const Positions& X, double strain_range,
                   render::LatticeDrawing& drawing) {
  drawing.X = X;
  if (strain_range > 0.0)
    drawing.values = massStrain(lattice, X);
  else
    drawing.values.resize(0);
}

std::vector<render::SceneObstacle> constraintMarks(const Lattice& lattice, const ShapeCase& shape) {
  std::vector<render::SceneObstacle> marks;
  const std::vector<bool> fixed = shape.fixed.mask(lattice.massCount());
  std::vector<bool> on_clamp(static_cast<size_t>(lattice.massCount()), false);
  Positions X = lattice.rest();
  shape.fixed.apply(X);
  const int n[3] = {lattice.nx(), lattice.ny(), lattice.nz()};
  const auto& sp = lattice.spacing();
  const double thick = 0.5 * std::min({sp[0], sp[1], sp[2]});
  for (int axis = 0; axis < 3; ++axis) {
    for (int end = 0; end < 2; ++end) {
      std::vector<int> face;
      for (int m = 0; m < lattice.massCount(); ++m) {
        const auto c = lattice.coords(m);
        if (c[axis] == (end ? n[axis] - 1 : 0))
          face.push_back(m);
      }
      if (!std::all_of(face.begin(), face.end(), [&](int m) { return fixed[size_t(m)]; }))
        continue;
      // A slab over the face's targets, just outside the lattice: the clamp holding it.
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      for (int m : face)
        centre += X.row(m).transpose();
      centre /= double(face.size());
      // The face's frame from its targets: normal from the rest direction rotated with the face.
      Eigen::Vector3d outward = Eigen::Vector3d::Zero();
      outward[axis] = end ? 1.0 : -1.0;
      const int a = axis == 0 ? 1 : 0, b = axis == 2 ? 1 : 2;
      const auto corner = [&](int ua, int ub) {
        int ijk[3];
        ijk[axis] = end ? n[axis] - 1 : 0;
        ijk[a] = ua ? n[a] - 1 : 0;
        ijk[b] = ub ? n[b] - 1 : 0;
        return Eigen::Vector3d(X.row(lattice.index(ijk[0], ijk[1], ijk[2])).transpose());
      };
      Eigen::Vector3d ea = corner(1, 0) - corner(0, 0), eb = corner(0, 1) - corner(0, 0);
      const double la = ea.norm(), lb = eb.norm();
      Eigen::Vector3d normal = ea.cross(eb).normalized();
      // Orient the normal outward: compare with the rest direction rotated by the face's turn.
      const Eigen::Vector3d rest_normal = Eigen::Vector3d::Unit(a).cross(Eigen::Vector3d::Unit(b));
      if (rest_normal.dot(outward) < 0.0)
        normal = -normal;
      Eigen::Matrix3d R;
      R.col(0) = ea / la;
      R.col(1) = normal.cross(R.col(0)).normalized();
      R.col(2) = normal;
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() = R;
      pose.translation() = centre + normal * (0.5 * thick + 0.15 * thick);
      render::SceneObstacle clamp;
      clamp.mesh = render::boxMesh(Eigen::Vector3d(la + 2 * thick, lb + 2 * thick, thick), pose);
      clamp.colour = Eigen::Vector3f(0.42f, 0.45f, 0.50f);
      marks.push_back(std::move(clamp));
      for (int m : face)
        on_clamp[size_t(m)] = true;
    }
  }
  // Arrows onto the other fixed masses, along their displacement, ending just short of them.
  const double length = 4.0 * std::max({sp[0], sp[1], sp[2]});
  for (size_t r = 0; r < shape.fixed.indices.size(); ++r) {
    const int m = shape.fixed.indices[r];
    if (on_clamp[size_t(m)])
      continue;
    const Eigen::Vector3d target = shape.fixed.targets.row(Eigen::Index(r)).transpose();
    Eigen::Vector3d d = target - lattice.rest().row(m).transpose();
    if (d.norm() < 1e-12)
      d = -Eigen::Vector3d::UnitZ();
    d.normalize();
    render::SceneObstacle arrow;
    arrow.mesh = render::arrowMesh(target - d * (length + 0.3 * thick), target - d * 0.3 * thick,
                                   0.35 * thick);
    arrow.colour = Eigen::Vector3f(0.15f, 0.17f, 0.2f);
    marks.push_back(std::move(arrow));
  }
  return marks;
}

int labelFont(int height) {
  return std::clamp(height / 40, 12, 30);
}

}  // namespace defvol
