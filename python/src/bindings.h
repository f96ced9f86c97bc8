#pragma once
// The Python module's parts, one per topic (scenario, minimize, plan, render), and the small
// conversions they share. Thin glue: every result is computed by the libraries the CLI uses.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "body/lattice.h"
#include "output/dense_path.h"
#include "planning/planner.h"
#include "scenario/scenario.h"

namespace defvol::python {

namespace py = pybind11;

/// A loaded scenario, shared by the plans and renders made from it.
using ScenarioHandle = std::shared_ptr<Scenario>;  // never changed once loaded

/// A plan and what it was planned from: report.json and path.json are drawn from these.
struct PlanOutcome {
  ScenarioHandle scenario;
  PlannerSettings settings;
  PlanResult result;
  DensePath dense;  ///< the dense path in the world, for snapshots
};

void bindScenario(py::module_& m);
void bindMinimize(py::module_& m);
void bindPlan(py::module_& m);
void bindRender(py::module_& m);

/// The JSON as Python objects (dict, list, float, ...), through Python's json module: the
/// doubles defvol prints read back exactly, so the values are the files' values.
py::object toPython(const nlohmann::json& j);

/// #N by 3 positions as a new float64 array of shape (N, 3).
py::array_t<double> positionsArray(const Positions& X);
/// S states of #N by 3 positions as a new float64 array of shape (S, N, 3).
py::array_t<double> statesArray(const std::vector<Positions>& states, int masses);
/// A float64 array of shape (N, 3) or (S, N, 3) as S states of #N by 3 positions; ValueError
/// (naming `what`) for another shape, another N than `masses`, or a value that is not finite.
std::vector<Positions> statesFromArray(const py::handle& array, int masses,
                                       const std::string& what);

/// Each configuration as path.json writes it (configurationJson): #S by 5 constraints (x, y, z
/// [m], θ, φ [deg]) and #S by 7 poses of face A (position x, y, z [m], quaternion w, x, y, z).
py::array_t<double> constraintsArray(const std::vector<Configuration>& configurations);
py::array_t<double> posesArray(const std::vector<Configuration>& configurations);

}  // namespace defvol::python
