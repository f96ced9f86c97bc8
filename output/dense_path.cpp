#include "output/dense_path.h"

#include <algorithm>
#include <cmath>

#include "planning/configuration.h"
#include "solve/shape_solver.h"

namespace defvol {

DensePath densePath(const std::vector<PathState>& states, const LatticeSettings& object) {
  DensePath p;
  p.dims = object.dims;
  p.spacing = object.spacing;
  for (const PathState& s : states) {
    p.configurations.push_back(s.configuration);
    Positions W(s.shape.rows(), 3);
    for (Eigen::Index i = 0; i < s.shape.rows(); ++i)
      W.row(i) = (s.configuration.pose * s.shape.row(i).transpose()).transpose();
    p.world.push_back(std::move(W));
  }
  return p;
}

std::vector<double> arcLength(const DensePath& path) {
  std::vector<double> s(path.world.size(), 0.0);
  for (size_t i = 1; i < path.world.size(); ++i)
    s[i] = s[i - 1] + (path.world[i] - path.world[i - 1]).rowwise().norm().maxCoeff();
  return s;
}

std::vector<Positions> resamplePath(const Lattice& lattice, const DensePath& path, int count,
                                    ResampleStats* stats) {
  ResampleStats local;
  ResampleStats& st = stats ? *stats : local;
  std::vector<Positions> out;
  const std::vector<double> s = arcLength(path);
  const double total = s.empty() ? 0.0 : s.back();
  ShapeSolver solver(lattice, SolverSettings{});
  count = std::max(1, count);
  size_t seg = 0;
  for (int f = 0; f < count; ++f) {
    const double at = count == 1 ? 0.0 : total * f / (count - 1);
    while (seg + 2 < s.size() && s[seg + 1] <= at)
      ++seg;
    if (path.world.size() == 1 || total <= 0.0) {
      out.push_back(path.world.front());
      ++st.exact;
      continue;
    }
    const double len = s[seg + 1] - s[seg];
    const double t = len > 0.0 ? std::clamp((at - s[seg]) / len, 0.0, 1.0) : 0.0;
    if (t < 1e-9 || t > 1.0 - 1e-9) {
      out.push_back(path.world[t < 0.5 ? seg : seg + 1]);
      ++st.exact;
      continue;
    }
    // Consecutive dense states are one small step apart: θ between them is the short way round
    // (the way the planner's steps crossed ±180° on a circular θ, and the only way otherwise).
    const Configuration c =
        interpolate(path.configurations[seg], path.configurations[seg + 1], t, true);
    const size_t near = t < 0.5 ? seg : seg + 1;
    // The nearer state's shape in face A's frame (its own pose), as the warm start.
    const Eigen::Isometry3d inv = path.configurations[near].pose.inverse();
    Positions start(path.world[near].rows(), 3);
    for (Eigen::Index i = 0; i < start.rows(); ++i)
      start.row(i) = (inv * path.world[near].row(i).transpose()).transpose();
    const Positions blend = (1.0 - t) * path.world[seg] + t * path.world[seg + 1];
    bool ok = false;
    Positions W;
    if (c.constraint.validate(lattice)) {
      const SolveResult r = solver.solve(c.constraint.fixedMasses(lattice), start);
      if (r.converged()) {
        W.resize(r.positions.rows(), 3);
        for (Eigen::Index i = 0; i < W.rows(); ++i)
          W.row(i) = (c.pose * r.positions.row(i).transpose()).transpose();
        // Quasi-static: the shape between two states stays near both.
        ok = (W - blend).rowwise().norm().maxCoeff() <= len + 1e-9;
      }
    }
    if (ok) {
      out.push_back(std::move(W));
      ++st.reminimized;
    } else {
      out.push_back(blend);
      ++st.blended;
    }
  }
  return out;
}

}  // namespace defvol
