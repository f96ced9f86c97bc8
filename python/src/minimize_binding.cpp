// defvol._defvol.minimize: one pipe shape, as `defvol minimize` computes it (minimizePipe) and
// reports it (minimizeJson). The Python layer (defvol/__init__.py) turns its Lattice, Material
// and Constraint into these arguments.
#include <pybind11/stl.h>

#include <cmath>
#include <optional>

#include "core/units.h"
#include "output/minimize_json.h"
#include "python/src/bindings.h"

namespace defvol::python {

namespace {

/// The object's settings, validated as far as LatticeSettings goes; ValueError for bad input.
struct ObjectArgs {
  std::array<int, 3> dims;
  std::optional<std::array<double, 3>> spacing, size;
  double youngs_modulus, poisson_ratio;
  std::optional<std::array<double, 2>> lame;  ///< λ, μ [Pa] instead of E, ν
  double zeta;
  std::string model, law;
  long long max_masses;
};

template <typename T>
T valueOrRaise(Result<T> r, const std::string& prefix) {
  if (!r)
    throw py::value_error(prefix + r.error().message);
  return std::move(r.value());
}

void okOrRaise(const Status& s, const std::string& prefix) {
  if (!s)
    throw py::value_error(prefix + s.error().message);
}

LatticeSettings latticeSettings(const ObjectArgs& a) {
  LatticeSettings s;
  s.dims = a.dims;
  s.max_masses = a.max_masses;
  if (a.spacing && a.size)
    throw py::value_error("Lattice: give spacing or size, not both");
  if (a.spacing) {
    s.spacing = *a.spacing;
  } else {
    const std::array<double, 3> size = a.size.value_or(std::array<double, 3>{1.0, 0.1, 0.1});
    for (double v : size)
      if (!(v > 0.0) || !std::isfinite(v))
        throw py::value_error("Lattice.size: lengths must be positive finite metres");
    for (int d : a.dims)
      if (d < 2)
        throw py::value_error("Lattice.dims: every dimension must be at least 2");
    s.spacing = LatticeSettings::spacingForSize(a.dims, size);
  }
  s.material = valueOrRaise(a.lame ? materialFromLame((*a.lame)[0], (*a.lame)[1])
                                   : materialFromYoungPoisson(a.youngs_modulus, a.poisson_ratio),
                            "Material: ");
  s.springs.zeta = a.zeta;
  okOrRaise(s.setModel(a.model), "model: ");
  s.fem.law = valueOrRaise(femLawFromString(a.law), "law: ");
  return s;
}

struct MinimizeOutcome {
  SolveResult solve;
  bool valid = false;
  std::vector<std::string> problems;
  nlohmann::json report;
};

MinimizeOutcome minimizeShape(const ObjectArgs& object, const std::array<double, 5>& constraint,
                              const std::string& solver, const std::string& psd_model,
                              double tolerance, int max_iterations, double strain_limit,
                              double curvature_limit) {
  const Lattice lattice = valueOrRaise(Lattice::create(latticeSettings(object)), "Lattice: ");
  SolverSettings settings;
  settings.kind = valueOrRaise(solverKindFromString(solver), "solver: ");
  settings.psd_model = valueOrRaise(psdModelFromString(psd_model), "psd_model: ");
  settings.tolerance = tolerance;
  settings.max_iterations = max_iterations;
  okOrRaise(settings.validate(), "");
  const ShapeLimits limits{strain_limit, curvature_limit};
  okOrRaise(limits.validate(), "");
  for (double v : constraint)
    if (!std::isfinite(v))
      throw py::value_error("Constraint: x, y, z, theta, phi must be finite numbers");
  // Degrees in, as `--constraint` takes them.
  const PipeConstraint c{constraint[0], constraint[1], constraint[2], constraint[3] * kDegree,
                         constraint[4] * kDegree};
  okOrRaise(c.validate(lattice), "Constraint: ");

  MinimizeOutcome out;
  {
    const py::gil_scoped_release release;
    const PipeMinimization m = minimizePipe(lattice, c, settings, limits);
    out.report = minimizeJson(lattice, c, settings, m);
    out.solve = m.solve;
    out.valid = m.verdict.valid();
    out.problems = m.verdict.reasons;
  }
  return out;
}

}  // namespace

void bindMinimize(py::module_& m) {
  py::class_<MinimizeOutcome>(m, "MinimizeResult",
                              "One minimum-energy shape: positions #N x 3 (float64, the "
                              "lattice's index order), energy [J], status, and the report.")
      .def_property_readonly(
          "positions", [](const MinimizeOutcome& o) { return positionsArray(o.solve.positions); })
      .def_property_readonly("energy", [](const MinimizeOutcome& o) { return o.solve.energy; })
      .def_property_readonly("status",
                             [](const MinimizeOutcome& o) { return toString(o.solve.status); })
      .def_property_readonly("converged",
                             [](const MinimizeOutcome& o) { return o.solve.converged(); })
      .def_property_readonly("iterations",
                             [](const MinimizeOutcome& o) { return o.solve.iterations; })
      .def_property_readonly("valid", [](const MinimizeOutcome& o) { return o.valid; })
      .def_property_readonly("problems", [](const MinimizeOutcome& o) { return o.problems; })
      .def_property_readonly(
          "report", [](const MinimizeOutcome& o) { return toPython(o.report); },
          "the shape report: the same keys and values as `defvol minimize --json` writes")
      .def("__repr__", [](const MinimizeOutcome& o) {
        return "<defvol.MinimizeResult " + std::string(toString(o.solve.status)) + ", energy " +
               std::to_string(o.solve.energy) + " J>";
      });

  m.def(
      "_minimize",
      [](const std::array<int, 3>& dims, std::optional<std::array<double, 3>> spacing,
         std::optional<std::array<double, 3>> size, double youngs_modulus, double poisson_ratio,
         std::optional<std::array<double, 2>> lame, double zeta, const std::string& model,
         const std::string& law, long long max_masses, const std::array<double, 5>& constraint,
         const std::string& solver, const std::string& psd_model, double tolerance,
         int max_iterations, double strain_limit, double curvature_limit) {
        const ObjectArgs object{dims, spacing, size, youngs_modulus, poisson_ratio, lame,
                                zeta, model,   law,  max_masses};
        return minimizeShape(object, constraint, solver, psd_model, tolerance, max_iterations,
                             strain_limit, curvature_limit);
      },
      py::kw_only(), py::arg("dims"), py::arg("spacing"), py::arg("size"),
      py::arg("youngs_modulus"), py::arg("poisson_ratio"), py::arg("lame"), py::arg("zeta"),
      py::arg("model"), py::arg("law"), py::arg("max_masses"), py::arg("constraint"),
      py::arg("solver"), py::arg("psd_model"), py::arg("tolerance"), py::arg("max_iterations"),
      py::arg("strain_limit"), py::arg("curvature_limit"),
      "The compiled half of defvol.minimize (use that).");
}

}  // namespace defvol::python
