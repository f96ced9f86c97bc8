#include "output/dense_path.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/units.h"
#include "planning/configuration.h"
#include "sim/minimize.h"

namespace defvol {

namespace {

struct PathError {
  std::string message;
};

const nlohmann::json& need(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key))
    throw PathError{where + ": '" + key + "' is missing"};
  return j.at(key);
}

double number(const nlohmann::json& j, const std::string& where) {
  if (!j.is_number())
    throw PathError{where + ": expected a number, got " + std::string(j.type_name())};
  const double v = j.get<double>();
  if (!std::isfinite(v))
    throw PathError{where + ": not a finite number"};
  return v;
}

Eigen::VectorXd numbers(const nlohmann::json& j, size_t n, const std::string& where) {
  if (!j.is_array() || j.size() != n)
    throw PathError{where + ": expected a list of " + std::to_string(n) + " numbers"};
  Eigen::VectorXd v(static_cast<Eigen::Index>(n));
  for (size_t i = 0; i < n; ++i)
    v[static_cast<Eigen::Index>(i)] = number(j[i], where + "[" + std::to_string(i) + "]");
  return v;
}

}  // namespace

Result<DensePath> readPathFile(const std::string& file) {
  std::ifstream in(file);
  if (!in)
    return Error{"cannot read " + file + " (a path.json written by defvol plan or run)"};
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    return Error{file + ": not valid JSON (" + std::string(e.what()) +
                 "); expected a path.json written by defvol plan"};
  }
  DensePath p;
  try {
    if (j.contains("scenario_file") && j["scenario_file"].is_string())
      p.scenario_file = j["scenario_file"].get<std::string>();
    if (j.contains("scenario") && j["scenario"].is_string())
      p.scenario_name = j["scenario"].get<std::string>();
    const Eigen::VectorXd dims = numbers(need(j, "lattice", file), 3, file + ": lattice");
    const Eigen::VectorXd spacing = numbers(need(j, "spacing", file), 3, file + ": spacing");
    for (int k = 0; k < 3; ++k) {
      if (dims[k] < 2 || dims[k] > 100000 || dims[k] != std::floor(dims[k]))
        throw PathError{file + ": lattice: each dimension must be a whole number >= 2"};
      if (spacing[k] <= 0)
        throw PathError{file + ": spacing: each must be positive"};
      p.dims[size_t(k)] = static_cast<int>(dims[k]);
      p.spacing[size_t(k)] = spacing[k];
    }
    const long masses = long(p.dims[0]) * p.dims[1] * p.dims[2];
    const nlohmann::json& states = need(j, "states", file);
    if (!states.is_array() || states.empty())
      throw PathError{file + ": states: expected a non-empty list (a solved plan)"};
    for (size_t s = 0; s < states.size(); ++s) {
      const std::string where = file + ": states[" + std::to_string(s) + "]";
      const nlohmann::json& st = states[s];
      const nlohmann::json& k = need(st, "constraint", where);
      Configuration c;
      c.constraint.x = number(need(k, "x", where + ".constraint"), where + ".constraint.x");
      c.constraint.y = number(need(k, "y", where + ".constraint"), where + ".constraint.y");
      c.constraint.z = number(need(k, "z", where + ".constraint"), where + ".constraint.z");
      c.constraint.theta =
          number(need(k, "theta", where + ".constraint"), where + ".constraint.theta") * kDegree;
      c.constraint.phi =
          number(need(k, "phi", where + ".constraint"), where + ".constraint.phi") * kDegree;
      const Eigen::VectorXd t = numbers(need(st, "position", where), 3, where + ".position");
      const Eigen::VectorXd q = numbers(need(st, "quaternion", where), 4, where + ".quaternion");
      if (q.norm() < 1e-9)
        throw PathError{where + ".quaternion: zero length"};
      c.pose = Eigen::Isometry3d::Identity();
      c.pose.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
      c.pose.translation() = t;
      const nlohmann::json& pos = need(st, "positions", where);
      if (!pos.is_array() || long(pos.size()) != masses) {
        throw PathError{where + ".positions: expected " + std::to_string(masses) +
                        " [x, y, z] (one per mass of the " + std::to_string(p.dims[0]) + "x" +
                        std::to_string(p.dims[1]) + "x" + std::to_string(p.dims[2]) + " lattice)"};
      }
      Positions X(masses, 3);
      for (long m = 0; m < masses; ++m)
        X.row(m) =
            numbers(pos[size_t(m)], 3, where + ".positions[" + std::to_string(m) + "]").transpose();
      p.configurations.push_back(c);
      p.world.push_back(std::move(X));
    }
  } catch (const PathError& e) {
    return Error{e.message};
  }
  return p;
}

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
    const Configuration c = interpolate(path.configurations[seg], path.configurations[seg + 1], t);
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
