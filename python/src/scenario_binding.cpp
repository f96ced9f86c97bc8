// defvol.load_scenario and the Scenario class: a scenario file read by the C++ loader.
#include <pybind11/stl.h>

#include "python/src/bindings.h"
#include "scenario/scenario_loader.h"

namespace defvol::python {

namespace {

ScenarioHandle loadScenarioOrRaise(const std::string& path) {
  Result<Scenario> loaded = [&] {
    const py::gil_scoped_release release;  // meshes of millions of triangles take seconds
    return loadScenario(path);
  }();
  if (!loaded)
    throw py::value_error(loaded.error().message);  // file:line:column: key: what; expected
  return std::make_shared<Scenario>(std::move(loaded.value()));
}

}  // namespace

void bindScenario(py::module_& m) {
  py::class_<Scenario, std::shared_ptr<Scenario>>(
      m, "Scenario", "A scenario file, loaded and validated (scenarios/README.md).")
      .def_property_readonly("name", [](const Scenario& s) { return s.name; })
      .def_property_readonly("path", [](const Scenario& s) { return s.path; })
      .def_property_readonly(
          "kind",
          [](const Scenario& s) { return s.kind == Scenario::Kind::kPlan ? "plan" : "shapes"; })
      .def_property_readonly(
          "dims", [](const Scenario& s) { return s.problem.object.dims; },
          "masses along x (the pipe), y, z")
      .def_property_readonly(
          "spacing", [](const Scenario& s) { return s.problem.object.spacing; },
          "rest spring lengths lx, ly, lz [m]")
      .def_property_readonly("masses",
                             [](const Scenario& s) {
                               const auto& d = s.problem.object.dims;
                               return d[0] * d[1] * d[2];
                             })
      .def_property_readonly("seed", [](const Scenario& s) { return s.planner.seed; })
      .def_property_readonly(
          "time_limit", [](const Scenario& s) { return s.planner.time_limit; }, "[s]")
      .def_property_readonly("obstacles",
                             [](const Scenario& s) {
                               std::vector<std::string> names;
                               for (const Obstacle& o : s.obstacles)
                                 names.push_back(o.name);
                               return names;
                             })
      .def("__repr__", [](const Scenario& s) {
        return "<defvol.Scenario '" + s.name + "' from " + s.path + ">";
      });

  m.def("load_scenario", &loadScenarioOrRaise, py::arg("path"),
        "Reads and validates a scenario file. A mistake raises ValueError with the CLI's one-line "
        "message, 'file:line:column: key: what is wrong; expected what'.");
}

}  // namespace defvol::python
