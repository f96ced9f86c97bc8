#include "output/path_file.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/input_file.h"
#include "core/units.h"
#include "output/json_file.h"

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

/// A configuration as configurationJson writes it; `where` names it in messages.
Configuration readConfiguration(const nlohmann::json& j, const std::string& where) {
  const nlohmann::json& k = need(j, "constraint", where);
  Configuration c;
  c.constraint.x = number(need(k, "x", where + ".constraint"), where + ".constraint.x");
  c.constraint.y = number(need(k, "y", where + ".constraint"), where + ".constraint.y");
  c.constraint.z = number(need(k, "z", where + ".constraint"), where + ".constraint.z");
  c.constraint.theta =
      number(need(k, "theta", where + ".constraint"), where + ".constraint.theta") * kDegree;
  c.constraint.phi =
      number(need(k, "phi", where + ".constraint"), where + ".constraint.phi") * kDegree;
  const Eigen::VectorXd t = numbers(need(j, "position", where), 3, where + ".position");
  const Eigen::VectorXd q = numbers(need(j, "quaternion", where), 4, where + ".quaternion");
  if (q.norm() < 1e-9)
    throw PathError{where + ".quaternion: zero length"};
  c.pose = Eigen::Isometry3d::Identity();
  c.pose.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  c.pose.translation() = t;
  return c;
}

}  // namespace

// ---- the writer ----

nlohmann::json configurationJson(const Configuration& c) {
  const PipeConstraint& k = c.constraint;
  const Eigen::Quaterniond q(c.pose.linear());
  const Eigen::Vector3d p = c.pose.translation();
  return {{"constraint",
           {{"x", k.x},
            {"y", k.y},
            {"z", k.z},
            {"theta", k.theta * kDegreesPerRadian},
            {"phi", k.phi * kDegreesPerRadian}}},
          {"position", {p.x(), p.y(), p.z()}},
          {"quaternion", {q.w(), q.x(), q.y(), q.z()}}};
}

nlohmann::json pathJson(const Scenario& sc, const PlannerSettings& settings,
                        const PlanResult& result) {
  const auto& sp = sc.problem.object.spacing;
  nlohmann::json j;
  j["scenario"] = sc.name;
  // Absolute, so that `defvol render` finds the obstacles from any working directory.
  j["scenario_file"] = std::filesystem::absolute(sc.path).lexically_normal().string();
  j["seed"] = settings.seed;
  j["lattice"] = {sc.problem.object.dims[0], sc.problem.object.dims[1], sc.problem.object.dims[2]};
  j["spacing"] = {sp[0], sp[1], sp[2]};
  j["anchored"] = sc.anchored();
  j["step_bound"] = result.report.step_bound;  // the bound the plan kept
  j["waypoints"] = nlohmann::json::array();
  for (const Configuration& c : result.waypoints)
    j["waypoints"].push_back(configurationJson(c));
  j["states"] = nlohmann::json::array();
  for (const PathState& s : result.path) {
    nlohmann::json state = configurationJson(s.configuration);
    state["energy"] = s.energy;
    nlohmann::json positions = nlohmann::json::array();
    for (Eigen::Index i = 0; i < s.shape.rows(); ++i) {
      const Eigen::Vector3d x = s.configuration.pose * s.shape.row(i).transpose();
      positions.push_back({x.x(), x.y(), x.z()});
    }
    state["positions"] = std::move(positions);
    j["states"].push_back(std::move(state));
  }
  return j;
}

Status writePathFile(const std::string& path, const Scenario& scenario,
                     const PlannerSettings& settings, const PlanResult& result) {
  return writeJsonFile(path, pathJson(scenario, settings, result));
}

// ---- the reader ----

Result<DensePath> readPathFile(const std::string& file) {
  Result<std::string> text = readInputFile(file, "path.json", kMaxPathFileBytes);
  if (!text)
    return Error{text.error().message + " (expected a path.json written by defvol plan or run)"};
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.value());
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number beyond a double (1e999).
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
      const Configuration c = readConfiguration(st, where);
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

}  // namespace defvol
