#include "output/minimize_json.h"

#include "body/elastic_model.h"
#include "output/equilibrium_json.h"

namespace defvol {

namespace {

nlohmann::json positionsJson(const Positions& X) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < X.rows(); ++i)
    a.push_back({X(i, 0), X(i, 1), X(i, 2)});
  return a;
}

}  // namespace

nlohmann::json minimizeJson(const Lattice& lattice, const PipeConstraint& c,
                            const SolverSettings& settings, const PipeMinimization& m) {
  const auto& s = lattice.settings();
  const auto& sp = lattice.spacing();
  const SolveResult& r = m.solve;
  nlohmann::json j;
  j["lattice"] = {s.dims[0], s.dims[1], s.dims[2]};
  j["spacing"] = {sp[0], sp[1], sp[2]};
  j["material"] = {{"lambda", s.material.lambda}, {"mu", s.material.mu}, {"zeta", s.springs.zeta}};
  j["model"] = s.modelName();
  for (const auto& [key, value] : modelParameters(s))
    j[key] = value;
  j["constraint"] = {{"x", c.x}, {"y", c.y}, {"z", c.z}, {"theta", c.theta}, {"phi", c.phi}};
  j["solver"] = toString(settings.kind);
  j["tolerance"] = settings.tolerance;
  j["force_scale"] = lattice.forceScale();
  j["status"] = toString(r.status);
  j["iterations"] = r.iterations;
  j["saddle_escapes"] = r.saddle_escapes;
  j["seconds"] = r.seconds;
  j["energy"] = r.energy;
  j["grad_norm"] = r.grad_norm;
  j["positions"] = positionsJson(r.positions);
  j["fixed"] = m.fixed.indices;
  j.update(equilibriumJson(m.check));
  j["within_limits"] = m.check.within_limits;
  j["valid"] = m.verdict.valid();
  j["problems"] = m.verdict.reasons;
  return j;
}

}  // namespace defvol
